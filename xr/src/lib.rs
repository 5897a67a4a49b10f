//! `mosculp-xr`: an OpenXR head-mounted-display viewer of mosculp's GLB scenes.
//!
//! A coach puts on a headset, walks around a trainee's motion volumes or sculpture, picks it
//! up, scales it with two hands, steps through key timings, shows and hides part groups and
//! switches between the two sets of a comparison.
//!
//! The pipeline, one module a stage:
//! - [`scene`]: a GLB (or other mesh file) -> [`scene::ViewerScene`], parts sorted into
//!   part groups, key timings and comparison sets by the names mosculp gives them;
//! - [`interaction`]: controller input per frame -> model transform and what is shown
//!   (pure, unit-tested: grab, two-hand scale, key stepping, toggles);
//! - [`panel`]: the panel's lines, with the deviation figures of a comparison report, and
//!   where it floats (just above the left controller, facing the head);
//! - [`convert`]: OpenXR's Y-up stage space -> the library's Z-up metres;
//! - [`eyes`]: eye pose + field of view -> a `mosculp::render` camera; pictures through the
//!   same renderer as `mosculp render` (materials, lights, floor, shadows), with an
//!   off-axis projection of each eye's own field of view and the panel as a billboard;
//! - [`session`]: the OpenXR instance, actions and suggested bindings (Khronos simple
//!   controller, Oculus Touch, Valve Index), the session state machine and frame loop;
//! - [`error`]: [`XrError`], what can go wrong, shared by the session and the Vulkan side;
//! - [`vulkan`]: `XR_KHR_vulkan_enable2`: wgpu on the Vulkan device the runtime asks for,
//!   swapchain images as wgpu textures.
//!
//! Conventions as in the `mosculp` crate: metres, radians, +Z up inside.

#![warn(missing_docs)]

pub mod convert;
pub mod error;
pub mod eyes;
pub mod interaction;
pub mod panel;
pub mod scene;
pub mod session;
pub mod vulkan;

pub use interaction::{FrameInput, HandInput, ScaleMode, Viewer};
pub use scene::{load_scene, SceneError, ViewerScene};
pub use session::{run, RunOptions, RunSummary, XrError};
