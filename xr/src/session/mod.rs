//! The OpenXR side: instance, actions with suggested bindings, the session and its frame
//! loop, on `openxr` 0.22 with the Khronos loader opened at run time ([`load_entry`]).
//!
//! The session state machine follows the runtime's events: READY -> `xrBeginSession`,
//! STOPPING -> `xrEndSession`, EXITING or LOSS_PENDING -> leave. After `max_frames` frames
//! the viewer asks to leave (`xrRequestExitSession`) and follows the runtime down through
//! STOPPING. Each eye is drawn through `mosculp::render` (see [`crate::eyes`]); in a Vulkan
//! session (`XR_KHR_vulkan_enable2`, see [`crate::vulkan`]) on the device the runtime asks
//! for and into its swapchains, submitted as a projection layer; in an `XR_MND_headless`
//! session offscreen only.
//!
//! One file a step:
//! - `options`: [`RunOptions`] and [`GraphicsChoice`], how a session runs;
//! - `loader`: [`load_entry`], the Khronos loader opened at run time;
//! - `start`: [`run`], the instance, the system and the kind of session;
//! - `context`: what a session needs from the instance;
//! - `actions`: the viewer's actions and their suggested bindings ([`PROFILES`]);
//! - `spaces`: the stage and hand spaces;
//! - `frame_loop`: the frame loop, one frame after another;
//! - `events`: the runtime's events -> the session state machine;
//! - `input`: controller state -> [`crate::FrameInput`];
//! - `views`: where the eyes are;
//! - `draw`: the eyes (and the panel) drawn;
//! - `present`: the pictures handed to the runtime (Vulkan) or not (headless);
//! - `save_eyes`: eye pictures written as PNG;
//! - `summary`: [`RunSummary`], what a session did.

mod actions;
mod context;
mod draw;
mod events;
mod frame_loop;
mod input;
mod loader;
mod options;
mod present;
mod save_eyes;
mod spaces;
mod start;
mod summary;
mod views;

pub use crate::error::{XrError, LOADER_VARIABLE, RUNTIMES};
pub use actions::PROFILES;
pub use loader::load_entry;
pub use options::{GraphicsChoice, RunOptions};
pub use start::run;
pub use summary::RunSummary;
