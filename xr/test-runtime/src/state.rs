//! The runtime's state behind one lock: handles, paths, sessions, actions, spaces,
//! swapchains, events and the fake clock.

use std::collections::{HashMap, VecDeque};
use std::io::Write;
use std::sync::Mutex;

use openxr_sys as sys;

use crate::pose::{pose_of, Pose};
use crate::script::Script;

pub(crate) const PERIOD_NS: i64 = 11_111_111;

pub(crate) const START_NS: i64 = 1_000_000_000;

pub(crate) struct ActionSt {
    pub(crate) set: u64,
    pub(crate) ty: sys::ActionType,
    pub(crate) subactions: Vec<u64>,
}

pub(crate) enum SpaceSt {
    Reference(sys::ReferenceSpaceType, Pose),
    Action { action: u64, sub: u64, offset: Pose },
}

/// The application's Vulkan device, for a Vulkan session.
pub(crate) struct VkSt {
    pub(crate) device: ash::Device,
    pub(crate) instance: ash::Instance,
    pub(crate) phd: ash::vk::PhysicalDevice,
    pub(crate) queue: ash::vk::Queue,
    pub(crate) family: u32,
}

pub(crate) struct SwapchainSt {
    pub(crate) session: u64,
    pub(crate) images: Vec<(ash::vk::Image, ash::vk::DeviceMemory)>,
    pub(crate) size: (u32, u32),
    pub(crate) next: u32,
    pub(crate) acquired: VecDeque<u32>,
    pub(crate) released: Option<u32>,
}

#[derive(Default)]
pub(crate) struct SessionSt {
    pub(crate) vk: Option<VkSt>,
    pub(crate) state: i32,
    pub(crate) running: bool,
    pub(crate) exit_requested: bool,
    pub(crate) attached: Vec<u64>,
    pub(crate) frames_waited: u64,
    pub(crate) frames_ended: u64,
    pub(crate) in_frame: bool,
    pub(crate) synced: HashMap<String, Vec<f32>>,
    pub(crate) previous: HashMap<String, Vec<f32>>,
    pub(crate) focused_sync: bool,
}

#[derive(Default)]
pub(crate) struct Rt {
    pub(crate) next_handle: u64,
    pub(crate) paths: Vec<String>,
    pub(crate) instance: u64,
    pub(crate) sessions: HashMap<u64, SessionSt>,
    pub(crate) action_sets: HashMap<u64, String>,
    pub(crate) actions: HashMap<u64, ActionSt>,
    pub(crate) spaces: HashMap<u64, (u64, SpaceSt)>,
    pub(crate) bindings: HashMap<String, Vec<(u64, String)>>,
    pub(crate) events: VecDeque<Event>,
    pub(crate) script: Script,
    pub(crate) extensions: Vec<String>,
    pub(crate) vk_entry: Option<ash::Entry>,
    /// The Vulkan instance made by `xrCreateVulkanInstanceKHR`.
    pub(crate) vk_app_instance: usize,
    pub(crate) swapchains: HashMap<u64, SwapchainSt>,
    pub(crate) layers_submitted: u64,
}

pub(crate) enum Event {
    State(u64, sys::SessionState, i64),
    ProfileChanged(u64),
}

pub(crate) static RT: Mutex<Option<Rt>> = Mutex::new(None);

pub(crate) fn with_rt<R>(f: impl FnOnce(&mut Rt) -> R) -> R {
    let mut guard = RT.lock().unwrap_or_else(|e| e.into_inner());
    let rt = guard.get_or_insert_with(Rt::default);
    f(rt)
}

pub(crate) fn log(line: &str) {
    if let Some(path) = std::env::var_os("MOSCULP_XR_TEST_LOG") {
        if let Ok(mut f) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
        {
            let _ = writeln!(f, "{line}");
        }
    }
}

impl Rt {
    pub(crate) fn handle(&mut self) -> u64 {
        self.next_handle += 1;
        self.next_handle
    }

    pub(crate) fn path(&mut self, s: &str) -> u64 {
        if let Some(i) = self.paths.iter().position(|p| p == s) {
            return i as u64 + 1;
        }
        self.paths.push(s.to_owned());
        self.paths.len() as u64
    }

    pub(crate) fn path_str(&self, p: u64) -> Option<&str> {
        (p >= 1)
            .then(|| self.paths.get(p as usize - 1))
            .flatten()
            .map(String::as_str)
    }

    pub(crate) fn now(&self, session: u64) -> i64 {
        let frames = self.sessions.get(&session).map_or(0, |s| s.frames_waited);
        START_NS + frames as i64 * PERIOD_NS
    }

    pub(crate) fn set_state(&mut self, session: u64, state: sys::SessionState) {
        let time = self.now(session);
        if let Some(s) = self.sessions.get_mut(&session) {
            s.state = state.into_raw();
        }
        log(&format!("state {}", state_name(state)));
        self.events.push_back(Event::State(session, state, time));
    }

    pub(crate) fn state(&self, session: u64) -> sys::SessionState {
        sys::SessionState::from_raw(self.sessions.get(&session).map_or(0, |s| s.state))
    }

    /// Values for `binding` in a snapshot, trying the `/click` and `/value` sub-paths too.
    pub(crate) fn lookup<'a>(
        snap: &'a HashMap<String, Vec<f32>>,
        binding: &str,
    ) -> Option<&'a Vec<f32>> {
        snap.get(binding)
            .or_else(|| snap.get(&format!("{binding}/value")))
            .or_else(|| snap.get(&format!("{binding}/click")))
    }

    /// The bound inputs of `action` filtered by subaction path, for the active profile.
    pub(crate) fn bound(&self, action: u64, sub: u64) -> Vec<String> {
        let sub = self.path_str(sub).map(str::to_owned);
        self.bindings
            .get(&self.script.profile)
            .map(|b| {
                b.iter()
                    .filter(|(a, p)| {
                        *a == action && sub.as_ref().is_none_or(|s| p.starts_with(&format!("{s}/")))
                    })
                    .map(|(_, p)| p.clone())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Pose of a space in stage coordinates, if located.
    pub(crate) fn space_pose(&self, space: u64) -> Option<Pose> {
        let (session, st) = self.spaces.get(&space)?;
        match st {
            SpaceSt::Reference(ty, offset) => {
                if *ty == sys::ReferenceSpaceType::VIEW {
                    Some(self.head(*session).then(*offset))
                } else {
                    Some(*offset)
                }
            }
            SpaceSt::Action {
                action,
                sub,
                offset,
            } => {
                let s = self.sessions.get(session)?;
                if !s.focused_sync {
                    return None;
                }
                self.bound(*action, *sub)
                    .iter()
                    .find_map(|b| s.synced.get(b).and_then(|v| pose_of(v)))
                    .map(|p| p.then(*offset))
            }
        }
    }

    pub(crate) fn head(&self, session: u64) -> Pose {
        let frame = self
            .sessions
            .get(&session)
            .map_or(0, |s| s.frames_waited.saturating_sub(1));
        self.script
            .at(frame)
            .get("/user/head")
            .and_then(|v| pose_of(v))
            .unwrap_or(Pose {
                q: [0.0, 0.0, 0.0, 1.0],
                p: [0.0, 1.6, 0.0],
            })
    }
}

pub(crate) fn state_name(s: sys::SessionState) -> &'static str {
    match s {
        sys::SessionState::IDLE => "IDLE",
        sys::SessionState::READY => "READY",
        sys::SessionState::SYNCHRONIZED => "SYNCHRONIZED",
        sys::SessionState::VISIBLE => "VISIBLE",
        sys::SessionState::FOCUSED => "FOCUSED",
        sys::SessionState::STOPPING => "STOPPING",
        sys::SessionState::EXITING => "EXITING",
        sys::SessionState::LOSS_PENDING => "LOSS_PENDING",
        _ => "UNKNOWN",
    }
}

/// `f` on the entry of `handle` in the table `table` picks out of the state (its sessions,
/// its swapchains), under the lock; `ERROR_HANDLE_INVALID`, what OpenXR answers for a handle
/// the runtime did not make, where there is none.
pub(crate) fn with_entry<T>(
    handle: u64,
    table: impl FnOnce(&mut Rt) -> &mut HashMap<u64, T>,
    f: impl FnOnce(&mut T) -> sys::Result,
) -> sys::Result {
    with_rt(|rt| match table(rt).get_mut(&handle) {
        Some(entry) => f(entry),
        None => sys::Result::ERROR_HANDLE_INVALID,
    })
}
