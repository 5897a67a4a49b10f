//! A scripted, headless OpenXR runtime for `mosculp-xr`'s tests (never for users).
//!
//! The real Khronos loader selects it through `XR_RUNTIME_JSON` (a manifest whose
//! `library_path` is this cdylib) and calls [`xrNegotiateLoaderRuntimeInterface`]; from then
//! on every call goes loader -> API layers (the core validation layer in the tests) -> here.
//!
//! What it implements: one instance, one head-mounted system with a stereo view
//! configuration, `XR_MND_headless` sessions (no graphics binding, no swapchains) and
//! `XR_KHR_vulkan_enable2` sessions (the Vulkan instance and device made for the
//! application on the first physical device, swapchains of real `VkImage`s; each submitted
//! projection layer's images are read back and, with `MOSCULP_XR_TEST_CAPTURE_DIR` set,
//! written there as `eye-0.pam` and `eye-1.pam`, RGBA), reference
//! and action spaces, paths, action sets, actions, suggested bindings, action states, events
//! and the frame loop (`xrWaitFrame` never blocks: a fake clock advances one 90 Hz period
//! per frame). The session goes IDLE, READY on creation; SYNCHRONIZED on the first
//! `xrWaitFrame` after `xrBeginSession`; VISIBLE and FOCUSED after the first `xrEndFrame`;
//! VISIBLE, SYNCHRONIZED, STOPPING when the script's frame count is reached or the
//! application calls `xrRequestExitSession`; IDLE, EXITING after `xrEndSession`.
//!
//! # The script
//! `MOSCULP_XR_TEST_SCRIPT` names a text file; one directive a line, `#` starts a comment:
//! - `profile PATH`: the interaction profile the "controllers" are (default
//!   `/interaction_profiles/oculus/touch_controller`);
//! - `frames N`: after N frames the runtime asks the session to stop (default 300);
//! - `at FRAME PATH V...`: from frame FRAME (counted from 0 at the first `xrWaitFrame`) on,
//!   input PATH has values V. Poses (`/user/head`, `.../grip/pose`, `.../aim/pose`) take
//!   `x y z qx qy qz qw` in stage space (OpenXR: metres, +Y up, -Z forward); buttons and
//!   triggers one number; thumbsticks `x y`. A value holds until a later `at` changes it.
//!
//! Action states are read at `xrSyncActions` from the values of the frame last waited for;
//! a binding without `/click` or `/value` (e.g. `.../input/squeeze`) also matches those
//! sub-paths in the script; floats count as pressed above 0.5.
//!
//! With `MOSCULP_XR_TEST_LOG` set to a file, the runtime appends one line per state change.
//!
//! One file a part of the API: `negotiate` (the loader's entry and the function table),
//! `instance`, `system`, `paths`, `actions`, `action_state`, `session`, `spaces`, `frames`,
//! `layer`, `swapchain`, `vulkan`, `haptics`; under them `state` (the runtime's state
//! behind one lock), `script`, `pose` and `ffi`.

#![allow(clippy::missing_safety_doc)]

mod action_state;
mod actions;
mod ffi;
mod frames;
mod haptics;
mod instance;
mod layer;
mod negotiate;
mod paths;
mod pose;
mod script;
mod session;
mod spaces;
mod state;
mod swapchain;
mod system;
mod vulkan;

pub use negotiate::xrNegotiateLoaderRuntimeInterface;
