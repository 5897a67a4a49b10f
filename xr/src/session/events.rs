//! The runtime's events -> the session state machine: READY -> `xrBeginSession`,
//! STOPPING -> `xrEndSession`, EXITING or LOSS_PENDING (or a lost instance) -> leave; a
//! changed interaction profile is noted in the summary.

use openxr as xr;

use super::context::Context;
use super::summary::RunSummary;
use crate::error::{Call, XrError};

/// Where the session state machine stands.
#[derive(Debug, Default)]
pub(super) struct Flow {
    /// Between `xrBeginSession` and `xrEndSession`: frames are run.
    pub(super) running: bool,
    /// `xrEndSession` was called (after STOPPING).
    pub(super) ended: bool,
}

/// Whether the frame loop goes on after the events.
#[derive(Debug, PartialEq, Eq)]
pub(super) enum Next {
    /// Run a frame.
    Frame,
    /// Not running yet (or any more): poll again.
    Wait,
    /// The session is over.
    Leave,
}

/// Handles every event the runtime has queued.
pub(super) fn poll_events<G: xr::Graphics>(
    cx: &Context<'_>,
    session: &xr::Session<G>,
    buffer: &mut xr::EventDataBuffer,
    flow: &mut Flow,
    summary: &mut RunSummary,
) -> Result<Next, XrError> {
    let instance = cx.instance;
    while let Some(event) = instance.poll_event(buffer).call("xrPollEvent")? {
        match event {
            xr::Event::SessionStateChanged(e) => {
                let state = e.state();
                summary.states.push(state_name(state));
                match state {
                    xr::SessionState::READY => {
                        session.begin(cx.view_type).call("xrBeginSession")?;
                        flow.running = true;
                    }
                    xr::SessionState::STOPPING => {
                        session.end().call("xrEndSession")?;
                        flow.running = false;
                        flow.ended = true;
                    }
                    xr::SessionState::EXITING => {
                        summary.ended_cleanly = flow.ended;
                        return Ok(Next::Leave);
                    }
                    xr::SessionState::LOSS_PENDING => return Ok(Next::Leave),
                    _ => {}
                }
            }
            xr::Event::InstanceLossPending(_) => return Ok(Next::Leave),
            xr::Event::InteractionProfileChanged(_) => {
                let p = session
                    .current_interaction_profile(cx.actions.hands[1])
                    .call("xrGetCurrentInteractionProfile")?;
                summary.profile = (p != xr::Path::NULL)
                    .then(|| instance.path_to_string(p).ok())
                    .flatten();
            }
            _ => {}
        }
    }
    Ok(if flow.running {
        Next::Frame
    } else {
        Next::Wait
    })
}

/// A session state by its name in the specification (without `XR_SESSION_STATE_`).
fn state_name(s: xr::SessionState) -> String {
    match s {
        xr::SessionState::IDLE => "IDLE",
        xr::SessionState::READY => "READY",
        xr::SessionState::SYNCHRONIZED => "SYNCHRONIZED",
        xr::SessionState::VISIBLE => "VISIBLE",
        xr::SessionState::FOCUSED => "FOCUSED",
        xr::SessionState::STOPPING => "STOPPING",
        xr::SessionState::LOSS_PENDING => "LOSS_PENDING",
        xr::SessionState::EXITING => "EXITING",
        _ => "UNKNOWN",
    }
    .to_owned()
}
