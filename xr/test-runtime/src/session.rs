//! Sessions: creation (headless or Vulkan), begin, end and the request to exit.

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::entry_points;
use crate::state::{log, with_entry, with_rt, Event, SessionSt};
use crate::system::SYSTEM_ID;
use crate::vulkan::vk_session;

entry_points! {
    fn create_session(_instance: sys::Instance, info: *const sys::SessionCreateInfo,
        out: *mut sys::Session) {
        if (*info).system_id.into_raw() != SYSTEM_ID {
            return sys::Result::ERROR_SYSTEM_INVALID;
        }
        let binding = (*info).next as *const sys::GraphicsBindingVulkanKHR;
        with_rt(|rt| {
            let mut st = SessionSt::default();
            if binding.is_null() {
                if !rt.extensions.iter().any(|e| e == "XR_MND_headless") {
                    return sys::Result::ERROR_GRAPHICS_DEVICE_INVALID;
                }
            } else {
                let b = &*binding;
                if b.ty != sys::GraphicsBindingVulkanKHR::TYPE
                    || !rt.extensions.iter().any(|e| e == "XR_KHR_vulkan_enable2")
                {
                    return sys::Result::ERROR_GRAPHICS_DEVICE_INVALID;
                }
                match vk_session(rt, b) {
                    Some(v) => st.vk = Some(v),
                    None => return sys::Result::ERROR_GRAPHICS_DEVICE_INVALID,
                }
            }
            let h = rt.handle();
            rt.sessions.insert(h, st);
            *out = sys::Session::from_raw(h);
            rt.set_state(h, sys::SessionState::IDLE);
            rt.set_state(h, sys::SessionState::READY);
            sys::Result::SUCCESS
        })
    }

    fn destroy_session(session: sys::Session) {
        with_rt(|rt| {
            let h = session.into_raw();
            rt.sessions.remove(&h);
            rt.spaces.retain(|_, (s, _)| *s != h);
            rt.events.retain(|e| match e {
                Event::State(s, _, _) | Event::ProfileChanged(s) => *s != h,
            });
            log("session destroyed");
            sys::Result::SUCCESS
        })
    }

    fn begin_session(session: sys::Session, info: *const sys::SessionBeginInfo) {
        if (*info).primary_view_configuration_type != sys::ViewConfigurationType::PRIMARY_STEREO {
            return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
        }
        with_rt(|rt| {
            let state = rt.state(session.into_raw());
            let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if s.running {
                return sys::Result::ERROR_SESSION_RUNNING;
            }
            if state != sys::SessionState::READY {
                return sys::Result::ERROR_SESSION_NOT_READY;
            }
            s.running = true;
            log("session begun");
            sys::Result::SUCCESS
        })
    }

    fn end_session(session: sys::Session) {
        with_rt(|rt| {
            let h = session.into_raw();
            if rt.state(h) != sys::SessionState::STOPPING {
                return sys::Result::ERROR_SESSION_NOT_STOPPING;
            }
            if let Some(s) = rt.sessions.get_mut(&h) {
                s.running = false;
            }
            rt.set_state(h, sys::SessionState::IDLE);
            rt.set_state(h, sys::SessionState::EXITING);
            sys::Result::SUCCESS
        })
    }

    fn request_exit(session: sys::Session) {
        with_entry(session.into_raw(), |rt| &mut rt.sessions, |s| {
            if !s.running {
                return sys::Result::ERROR_SESSION_NOT_RUNNING;
            }
            s.exit_requested = true;
            log("exit requested");
            sys::Result::SUCCESS
        })
    }
}
