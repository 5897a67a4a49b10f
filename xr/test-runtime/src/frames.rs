//! Events and the frame loop: the fake clock advances one 90 Hz period a `xrWaitFrame`;
//! `xrEndFrame` moves the session state on.

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::entry_points;
use crate::layer::take_layer;
use crate::state::{log, with_entry, with_rt, Event, PERIOD_NS, START_NS};

entry_points! {
    fn poll_event(_instance: sys::Instance, buffer: *mut sys::EventDataBuffer) {
        with_rt(|rt| match rt.events.pop_front() {
            None => sys::Result::EVENT_UNAVAILABLE,
            Some(Event::State(session, state, time)) => {
                let e = buffer as *mut sys::EventDataSessionStateChanged;
                e.write(sys::EventDataSessionStateChanged {
                    ty: sys::EventDataSessionStateChanged::TYPE,
                    next: std::ptr::null(),
                    session: sys::Session::from_raw(session),
                    state,
                    time: sys::Time::from_nanos(time),
                });
                sys::Result::SUCCESS
            }
            Some(Event::ProfileChanged(session)) => {
                let e = buffer as *mut sys::EventDataInteractionProfileChanged;
                e.write(sys::EventDataInteractionProfileChanged {
                    ty: sys::EventDataInteractionProfileChanged::TYPE,
                    next: std::ptr::null(),
                    session: sys::Session::from_raw(session),
                });
                sys::Result::SUCCESS
            }
        })
    }

    fn wait_frame(session: sys::Session, _info: *const sys::FrameWaitInfo,
        out: *mut sys::FrameState) {
        with_rt(|rt| {
            let h = session.into_raw();
            let state = rt.state(h);
            let Some(s) = rt.sessions.get_mut(&h) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if !s.running {
                return sys::Result::ERROR_SESSION_NOT_RUNNING;
            }
            s.frames_waited += 1;
            let time = START_NS + s.frames_waited as i64 * PERIOD_NS;
            let o = &mut *out;
            o.predicted_display_time = sys::Time::from_nanos(time);
            o.predicted_display_period = sys::Duration::from_nanos(PERIOD_NS);
            o.should_render =
                (state == sys::SessionState::VISIBLE || state == sys::SessionState::FOCUSED).into();
            if state == sys::SessionState::READY {
                rt.set_state(h, sys::SessionState::SYNCHRONIZED);
            }
            sys::Result::SUCCESS
        })
    }

    fn begin_frame(session: sys::Session, _info: *const sys::FrameBeginInfo) {
        with_entry(session.into_raw(), |rt| &mut rt.sessions, |s| {
            if !s.running {
                return sys::Result::ERROR_SESSION_NOT_RUNNING;
            }
            if s.in_frame {
                return sys::Result::FRAME_DISCARDED;
            }
            s.in_frame = true;
            sys::Result::SUCCESS
        })
    }

    fn end_frame(session: sys::Session, info: *const sys::FrameEndInfo) {
        let info = &*info;
        if info.environment_blend_mode != sys::EnvironmentBlendMode::OPAQUE {
            return sys::Result::ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
        }
        with_rt(|rt| {
            let h = session.into_raw();
            for i in 0..info.layer_count as usize {
                let r = take_layer(rt, h, *info.layers.add(i));
                if r != sys::Result::SUCCESS {
                    log(&format!("layer rejected: {r:?}"));
                    return r;
                }
            }
            if info.layer_count > 0 {
                log(&format!(
                    "frame {} layers {}",
                    rt.layers_submitted, info.layer_count
                ));
            }
            let state = rt.state(h);
            let frames_limit = rt.script.frames;
            let Some(s) = rt.sessions.get_mut(&h) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if !s.in_frame {
                return sys::Result::ERROR_CALL_ORDER_INVALID;
            }
            s.in_frame = false;
            s.frames_ended += 1;
            let stop = s.exit_requested || s.frames_ended >= frames_limit;
            if stop {
                s.exit_requested = false;
                s.frames_ended = u64::MAX / 2; // stop once
                if state == sys::SessionState::FOCUSED {
                    rt.set_state(h, sys::SessionState::VISIBLE);
                }
                if state != sys::SessionState::STOPPING {
                    rt.set_state(h, sys::SessionState::SYNCHRONIZED);
                    rt.set_state(h, sys::SessionState::STOPPING);
                }
            } else if state == sys::SessionState::SYNCHRONIZED {
                rt.set_state(h, sys::SessionState::VISIBLE);
                rt.set_state(h, sys::SessionState::FOCUSED);
            }
            sys::Result::SUCCESS
        })
    }
}
