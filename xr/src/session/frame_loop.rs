//! The session's frame loop, for any kind of graphics: the runtime's events, then a frame
//! (wait, begin, input, views, eyes, end) while the session runs, until the runtime ends
//! it; after `max_frames` frames the viewer asks to leave.

use std::time::{Duration, Instant};

use openxr as xr;

use super::context::{eye_size, Context};
use super::draw::{Eyes, Frame};
use super::events::{poll_events, Flow, Next};
use super::input::read_input;
use super::present::{FrameEnd, Present};
use super::save_eyes::save_eyes;
use super::spaces::Spaces;
use super::summary::{matrix, RunSummary};
use super::views::locate_eyes;
use crate::error::{Call, XrError};
use crate::eyes::eye_camera;
use crate::interaction::Viewer;

/// What the loop keeps from frame to frame.
struct Frames<'c, 'a, G: xr::Graphics> {
    cx: &'c Context<'a>,
    session: &'c xr::Session<G>,
    summary: RunSummary,
    eyes: Eyes,
    viewer: Viewer,
    spaces: Spaces,
    exit_requested: bool,
    /// CPU time per frame outside waiting and eye drawing, summed.
    frame_time: Duration,
}

/// The session's frame loop, for any kind of graphics.
pub(super) fn drive<G: xr::Graphics, P: Present<G>>(
    cx: &Context<'_>,
    session: xr::Session<G>,
    mut waiter: xr::FrameWaiter,
    mut stream: xr::FrameStream<G>,
    out: &mut P,
) -> Result<RunSummary, XrError> {
    let spaces = Spaces::new(&session, cx.actions)?;
    let viewer = Viewer::new(cx.scene, cx.options.mode);
    let mut frames = Frames {
        cx,
        session: &session,
        summary: RunSummary::start(cx, P::KIND, matrix(&viewer.model)),
        eyes: Eyes::new(eye_size(cx)),
        viewer,
        spaces,
        exit_requested: false,
        frame_time: Duration::ZERO,
    };
    let mut event_buffer = xr::EventDataBuffer::new();
    let mut flow = Flow::default();
    loop {
        match poll_events(
            cx,
            &session,
            &mut event_buffer,
            &mut flow,
            &mut frames.summary,
        )? {
            Next::Leave => break,
            Next::Wait => std::thread::sleep(Duration::from_millis(5)),
            Next::Frame => frames.frame(&mut waiter, &mut stream, out)?,
        }
    }
    let Frames {
        mut summary,
        eyes,
        viewer,
        frame_time,
        ..
    } = frames;
    if let Some(dir) = &cx.options.eyes_dir {
        save_eyes(dir, "last", &eyes.last_images, &mut summary.eye_images)?;
    }
    summary.finish(cx, &viewer, frame_time, eyes.time);
    Ok(summary)
}

impl<G: xr::Graphics> Frames<'_, '_, G> {
    /// One frame: waited, begun, input read, eyes located and (every `render_every`
    /// frames) drawn, ended; asks to leave after `max_frames`.
    fn frame<P: Present<G>>(
        &mut self,
        waiter: &mut xr::FrameWaiter,
        stream: &mut xr::FrameStream<G>,
        out: &mut P,
    ) -> Result<(), XrError> {
        let (cx, session, options) = (self.cx, self.session, self.cx.options);
        let frame_state = waiter.wait().call("xrWaitFrame")?;
        let started = Instant::now();
        stream.begin().call("xrBeginFrame")?;
        let time = frame_state.predicted_display_time;

        let input = read_input(session, cx.actions, &self.spaces, time)?;
        self.viewer.update(&input);

        let draw = options.render_every > 0
            && frame_state.should_render
            && self.summary.frames % options.render_every == 0;
        let (eye_views, xr_views) = if frame_state.should_render {
            locate_eyes(session, cx.view_type, time, &self.spaces.stage)?
        } else {
            (Vec::new(), Vec::new())
        };
        let visible = self.viewer.visible_parts(cx.scene);
        // The eye cameras (the per-frame CPU work of drawing, short of the rasteriser).
        let (w, h) = self.eyes.size;
        let aspect = w as f64 / h as f64;
        let _cameras: Vec<_> = eye_views
            .iter()
            .map(|e| eye_camera(e, &self.viewer.model, aspect))
            .collect();
        self.frame_time += started.elapsed();
        let mut images = Vec::new();
        if draw && !eye_views.is_empty() {
            let frame = Frame {
                viewer: &self.viewer,
                visible: &visible,
                eye_views: &eye_views,
                left_hand: input.hands[0].pose.as_ref(),
            };
            images = self
                .eyes
                .draw(cx, &frame, || out.renderer(), &mut self.summary)?;
        }
        let end = FrameEnd {
            stage: &self.spaces.stage,
            time,
            blend: cx.blend,
            views: &xr_views,
            images: &images,
        };
        if out.end(stream, &end)? {
            self.summary.layers_submitted += 1;
        }
        self.summary.frames += 1;
        if !self.exit_requested && options.max_frames.is_some_and(|m| self.summary.frames >= m) {
            session.request_exit().call("xrRequestExitSession")?;
            self.exit_requested = true;
        }
        Ok(())
    }
}
