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

#![allow(clippy::missing_safety_doc)]

use std::collections::{HashMap, VecDeque};
use std::ffi::{c_char, CStr};
use std::io::Write;
use std::sync::Mutex;

use openxr_sys as sys;
use sys::pfn;
use sys::Handle;

const RUNTIME_NAME: &str = "mosculp test runtime";
const PERIOD_NS: i64 = 11_111_111;
const START_NS: i64 = 1_000_000_000;
const IPD: f32 = 0.064;
const DEFAULT_PROFILE: &str = "/interaction_profiles/oculus/touch_controller";

/// A rigid pose: unit quaternion `(x, y, z, w)` and position.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pose {
    q: [f32; 4],
    p: [f32; 3],
}

impl Pose {
    const IDENTITY: Pose = Pose {
        q: [0.0, 0.0, 0.0, 1.0],
        p: [0.0; 3],
    };

    fn from_sys(p: &sys::Posef) -> Pose {
        let o = p.orientation;
        Pose {
            q: [o.x, o.y, o.z, o.w],
            p: [p.position.x, p.position.y, p.position.z],
        }
    }

    fn to_sys(self) -> sys::Posef {
        sys::Posef {
            orientation: sys::Quaternionf {
                x: self.q[0],
                y: self.q[1],
                z: self.q[2],
                w: self.q[3],
            },
            position: sys::Vector3f {
                x: self.p[0],
                y: self.p[1],
                z: self.p[2],
            },
        }
    }

    fn rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
        // v + 2 w (u x v) + 2 u x (u x v)
        let u = [q[0], q[1], q[2]];
        let cross = |a: [f32; 3], b: [f32; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(u, v).map(|x| 2.0 * x);
        let ut = cross(u, t);
        [
            v[0] + q[3] * t[0] + ut[0],
            v[1] + q[3] * t[1] + ut[1],
            v[2] + q[3] * t[2] + ut[2],
        ]
    }

    /// `self * other` (other expressed in self's frame).
    fn then(self, other: Pose) -> Pose {
        let (a, b) = (self.q, other.q);
        let q = [
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
        ];
        let r = Pose::rotate(a, other.p);
        Pose {
            q,
            p: [self.p[0] + r[0], self.p[1] + r[1], self.p[2] + r[2]],
        }
    }

    fn inverse(self) -> Pose {
        let q = [-self.q[0], -self.q[1], -self.q[2], self.q[3]];
        let p = Pose::rotate(q, self.p).map(|x| -x);
        Pose { q, p }
    }
}

/// The parsed script.
#[derive(Clone, Debug)]
struct Script {
    profile: String,
    frames: u64,
    /// `(frame, path, values)` in file order.
    entries: Vec<(u64, String, Vec<f32>)>,
}

impl Default for Script {
    fn default() -> Self {
        Script {
            profile: DEFAULT_PROFILE.to_owned(),
            frames: 300,
            entries: Vec::new(),
        }
    }
}

impl Script {
    fn parse(text: &str) -> Result<Script, String> {
        let mut s = Script::default();
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            let words: Vec<&str> = line.split_whitespace().collect();
            let bad = || format!("script line {}: cannot read {line:?}", n + 1);
            match words.as_slice() {
                [] => {}
                ["profile", p] => s.profile = (*p).to_owned(),
                ["frames", f] => s.frames = f.parse().map_err(|_| bad())?,
                ["at", f, path, values @ ..] if !values.is_empty() => {
                    let frame = f.parse().map_err(|_| bad())?;
                    let v: Result<Vec<f32>, _> = values.iter().map(|x| x.parse()).collect();
                    s.entries
                        .push((frame, (*path).to_owned(), v.map_err(|_| bad())?));
                }
                _ => return Err(bad()),
            }
        }
        Ok(s)
    }

    /// Every input's values at `frame`.
    fn at(&self, frame: u64) -> HashMap<String, Vec<f32>> {
        let mut out = HashMap::new();
        let mut e: Vec<&(u64, String, Vec<f32>)> =
            self.entries.iter().filter(|e| e.0 <= frame).collect();
        e.sort_by_key(|e| e.0);
        for (_, path, v) in e {
            out.insert(path.clone(), v.clone());
        }
        out
    }
}

fn pose_of(values: &[f32]) -> Option<Pose> {
    (values.len() >= 7).then(|| {
        let q = [values[3], values[4], values[5], values[6]];
        let n = q.iter().map(|x| x * x).sum::<f32>().sqrt().max(1e-9);
        Pose {
            q: q.map(|x| x / n),
            p: [values[0], values[1], values[2]],
        }
    })
}

struct ActionSt {
    set: u64,
    ty: sys::ActionType,
    subactions: Vec<u64>,
}

enum SpaceSt {
    Reference(sys::ReferenceSpaceType, Pose),
    Action { action: u64, sub: u64, offset: Pose },
}

/// The application's Vulkan device, for a Vulkan session.
struct VkSt {
    device: ash::Device,
    instance: ash::Instance,
    phd: ash::vk::PhysicalDevice,
    queue: ash::vk::Queue,
    family: u32,
}

struct SwapchainSt {
    session: u64,
    images: Vec<(ash::vk::Image, ash::vk::DeviceMemory)>,
    size: (u32, u32),
    next: u32,
    acquired: VecDeque<u32>,
    released: Option<u32>,
}

#[derive(Default)]
struct SessionSt {
    vk: Option<VkSt>,
    state: i32,
    running: bool,
    exit_requested: bool,
    attached: Vec<u64>,
    frames_waited: u64,
    frames_ended: u64,
    in_frame: bool,
    synced: HashMap<String, Vec<f32>>,
    previous: HashMap<String, Vec<f32>>,
    focused_sync: bool,
}

#[derive(Default)]
struct Rt {
    next_handle: u64,
    paths: Vec<String>,
    instance: u64,
    sessions: HashMap<u64, SessionSt>,
    action_sets: HashMap<u64, String>,
    actions: HashMap<u64, ActionSt>,
    spaces: HashMap<u64, (u64, SpaceSt)>,
    bindings: HashMap<String, Vec<(u64, String)>>,
    events: VecDeque<Event>,
    script: Script,
    extensions: Vec<String>,
    vk_entry: Option<ash::Entry>,
    /// The Vulkan instance made by `xrCreateVulkanInstanceKHR`.
    vk_app_instance: usize,
    swapchains: HashMap<u64, SwapchainSt>,
    layers_submitted: u64,
}

enum Event {
    State(u64, sys::SessionState, i64),
    ProfileChanged(u64),
}

static RT: Mutex<Option<Rt>> = Mutex::new(None);

fn with_rt<R>(f: impl FnOnce(&mut Rt) -> R) -> R {
    let mut guard = RT.lock().unwrap_or_else(|e| e.into_inner());
    let rt = guard.get_or_insert_with(Rt::default);
    f(rt)
}

fn log(line: &str) {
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
    fn handle(&mut self) -> u64 {
        self.next_handle += 1;
        self.next_handle
    }

    fn path(&mut self, s: &str) -> u64 {
        if let Some(i) = self.paths.iter().position(|p| p == s) {
            return i as u64 + 1;
        }
        self.paths.push(s.to_owned());
        self.paths.len() as u64
    }

    fn path_str(&self, p: u64) -> Option<&str> {
        (p >= 1)
            .then(|| self.paths.get(p as usize - 1))
            .flatten()
            .map(String::as_str)
    }

    fn now(&self, session: u64) -> i64 {
        let frames = self.sessions.get(&session).map_or(0, |s| s.frames_waited);
        START_NS + frames as i64 * PERIOD_NS
    }

    fn set_state(&mut self, session: u64, state: sys::SessionState) {
        let time = self.now(session);
        if let Some(s) = self.sessions.get_mut(&session) {
            s.state = state.into_raw();
        }
        log(&format!("state {}", state_name(state)));
        self.events.push_back(Event::State(session, state, time));
    }

    fn state(&self, session: u64) -> sys::SessionState {
        sys::SessionState::from_raw(self.sessions.get(&session).map_or(0, |s| s.state))
    }

    /// Values for `binding` in a snapshot, trying the `/click` and `/value` sub-paths too.
    fn lookup<'a>(snap: &'a HashMap<String, Vec<f32>>, binding: &str) -> Option<&'a Vec<f32>> {
        snap.get(binding)
            .or_else(|| snap.get(&format!("{binding}/value")))
            .or_else(|| snap.get(&format!("{binding}/click")))
    }

    /// The bound inputs of `action` filtered by subaction path, for the active profile.
    fn bound(&self, action: u64, sub: u64) -> Vec<String> {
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
    fn space_pose(&self, space: u64) -> Option<Pose> {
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

    fn head(&self, session: u64) -> Pose {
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

fn state_name(s: sys::SessionState) -> &'static str {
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

unsafe fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    CStr::from_ptr(p).to_string_lossy().into_owned()
}

fn put_str(dst: &mut [c_char], s: &str) {
    let n = s.len().min(dst.len() - 1);
    for (d, b) in dst.iter_mut().zip(s.bytes().take(n)) {
        *d = b as c_char;
    }
    dst[n] = 0;
}

/// The two-call idiom: count out, then fill when capacity allows.
unsafe fn fill<T: Copy>(cap: u32, count: *mut u32, out: *mut T, items: &[T]) -> sys::Result {
    if count.is_null() {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    }
    *count = items.len() as u32;
    if cap == 0 {
        return sys::Result::SUCCESS;
    }
    if (cap as usize) < items.len() {
        return sys::Result::ERROR_SIZE_INSUFFICIENT;
    }
    for (i, item) in items.iter().enumerate() {
        *out.add(i) = *item;
    }
    sys::Result::SUCCESS
}

// ---- loader negotiation ----------------------------------------------------------------

/// Called by the loader to agree on the interface and get [`get_instance_proc_addr`].
///
/// # Safety
/// The loader passes valid structures.
#[no_mangle]
pub unsafe extern "system" fn xrNegotiateLoaderRuntimeInterface(
    loader_info: *const sys::NegotiateLoaderInfo,
    request: *mut sys::NegotiateRuntimeRequest,
) -> sys::Result {
    if loader_info.is_null() || request.is_null() {
        return sys::Result::ERROR_INITIALIZATION_FAILED;
    }
    let info = &*loader_info;
    let req = &mut *request;
    if info.struct_type != sys::NegotiateLoaderInfo::TYPE
        || req.struct_type != sys::NegotiateRuntimeRequest::TYPE
        || info.min_interface_version > 1
        || info.max_interface_version < 1
        || info.max_api_version.major() < 1
    {
        return sys::Result::ERROR_INITIALIZATION_FAILED;
    }
    req.runtime_interface_version = 1;
    req.runtime_api_version = sys::Version::new(1, 0, 34);
    req.get_instance_proc_addr = Some(get_instance_proc_addr);
    sys::Result::SUCCESS
}

macro_rules! functions {
    ($name:expr, $out:expr, { $($xr:literal => $f:ident as $ty:ident),* $(,)? }) => {
        match $name {
            $($xr => {
                let f: pfn::$ty = $f;
                *$out = Some(std::mem::transmute::<pfn::$ty, pfn::VoidFunction>(f));
                sys::Result::SUCCESS
            })*
            _ => {
                *$out = None;
                sys::Result::ERROR_FUNCTION_UNSUPPORTED
            }
        }
    };
}

unsafe extern "system" fn get_instance_proc_addr(
    _instance: sys::Instance,
    name: *const c_char,
    out: *mut Option<pfn::VoidFunction>,
) -> sys::Result {
    if name.is_null() || out.is_null() {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    }
    let name = cstr(name);
    functions!(name.as_str(), out, {
        "xrGetInstanceProcAddr" => get_instance_proc_addr as GetInstanceProcAddr,
        "xrEnumerateInstanceExtensionProperties" => enumerate_extensions as EnumerateInstanceExtensionProperties,
        "xrCreateInstance" => create_instance as CreateInstance,
        "xrDestroyInstance" => destroy_instance as DestroyInstance,
        "xrGetInstanceProperties" => instance_properties as GetInstanceProperties,
        "xrResultToString" => result_to_string as ResultToString,
        "xrStructureTypeToString" => structure_type_to_string as StructureTypeToString,
        "xrGetSystem" => get_system as GetSystem,
        "xrGetSystemProperties" => system_properties as GetSystemProperties,
        "xrEnumerateViewConfigurations" => view_configurations as EnumerateViewConfigurations,
        "xrGetViewConfigurationProperties" => view_configuration_properties as GetViewConfigurationProperties,
        "xrEnumerateViewConfigurationViews" => view_configuration_views as EnumerateViewConfigurationViews,
        "xrEnumerateEnvironmentBlendModes" => blend_modes as EnumerateEnvironmentBlendModes,
        "xrStringToPath" => string_to_path as StringToPath,
        "xrPathToString" => path_to_string as PathToString,
        "xrCreateActionSet" => create_action_set as CreateActionSet,
        "xrDestroyActionSet" => destroy_action_set as DestroyActionSet,
        "xrCreateAction" => create_action as CreateAction,
        "xrDestroyAction" => destroy_action as DestroyAction,
        "xrSuggestInteractionProfileBindings" => suggest_bindings as SuggestInteractionProfileBindings,
        "xrAttachSessionActionSets" => attach_action_sets as AttachSessionActionSets,
        "xrGetCurrentInteractionProfile" => current_profile as GetCurrentInteractionProfile,
        "xrSyncActions" => sync_actions as SyncActions,
        "xrGetActionStateBoolean" => state_boolean as GetActionStateBoolean,
        "xrGetActionStateFloat" => state_float as GetActionStateFloat,
        "xrGetActionStateVector2f" => state_vector2 as GetActionStateVector2f,
        "xrGetActionStatePose" => state_pose as GetActionStatePose,
        "xrCreateSession" => create_session as CreateSession,
        "xrDestroySession" => destroy_session as DestroySession,
        "xrBeginSession" => begin_session as BeginSession,
        "xrEndSession" => end_session as EndSession,
        "xrRequestExitSession" => request_exit as RequestExitSession,
        "xrEnumerateReferenceSpaces" => reference_spaces as EnumerateReferenceSpaces,
        "xrCreateReferenceSpace" => create_reference_space as CreateReferenceSpace,
        "xrCreateActionSpace" => create_action_space as CreateActionSpace,
        "xrDestroySpace" => destroy_space as DestroySpace,
        "xrLocateSpace" => locate_space as LocateSpace,
        "xrPollEvent" => poll_event as PollEvent,
        "xrWaitFrame" => wait_frame as WaitFrame,
        "xrBeginFrame" => begin_frame as BeginFrame,
        "xrEndFrame" => end_frame as EndFrame,
        "xrLocateViews" => locate_views as LocateViews,
        "xrEnumerateApiLayerProperties" => api_layers as EnumerateApiLayerProperties,
        "xrEnumerateSwapchainFormats" => swapchain_formats as EnumerateSwapchainFormats,
        "xrCreateSwapchain" => create_swapchain as CreateSwapchain,
        "xrDestroySwapchain" => destroy_swapchain as DestroySwapchain,
        "xrEnumerateSwapchainImages" => swapchain_images as EnumerateSwapchainImages,
        "xrAcquireSwapchainImage" => acquire_image as AcquireSwapchainImage,
        "xrWaitSwapchainImage" => wait_image as WaitSwapchainImage,
        "xrReleaseSwapchainImage" => release_image as ReleaseSwapchainImage,
        "xrApplyHapticFeedback" => apply_haptics as ApplyHapticFeedback,
        "xrStopHapticFeedback" => stop_haptics as StopHapticFeedback,
        "xrGetReferenceSpaceBoundsRect" => bounds_rect as GetReferenceSpaceBoundsRect,
        "xrEnumerateBoundSourcesForAction" => bound_sources as EnumerateBoundSourcesForAction,
        "xrGetInputSourceLocalizedName" => localized_name as GetInputSourceLocalizedName,
        "xrGetVulkanGraphicsRequirements2KHR" => vk_requirements as GetVulkanGraphicsRequirements2KHR,
        "xrCreateVulkanInstanceKHR" => vk_create_instance as CreateVulkanInstanceKHR,
        "xrGetVulkanGraphicsDevice2KHR" => vk_graphics_device as GetVulkanGraphicsDevice2KHR,
        "xrCreateVulkanDeviceKHR" => vk_create_device as CreateVulkanDeviceKHR,
    })
}

// ---- instance and system ---------------------------------------------------------------

unsafe extern "system" fn enumerate_extensions(
    layer: *const c_char,
    cap: u32,
    count: *mut u32,
    out: *mut sys::ExtensionProperties,
) -> sys::Result {
    if !layer.is_null() {
        return sys::Result::ERROR_API_LAYER_NOT_PRESENT;
    }
    if count.is_null() {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    }
    let exts = [
        ("XR_MND_headless", sys::MND_headless_SPEC_VERSION),
        (
            "XR_KHR_vulkan_enable2",
            sys::KHR_vulkan_enable2_SPEC_VERSION,
        ),
    ];
    *count = exts.len() as u32;
    if cap == 0 {
        return sys::Result::SUCCESS;
    }
    if (cap as usize) < exts.len() {
        return sys::Result::ERROR_SIZE_INSUFFICIENT;
    }
    for (i, (name, version)) in exts.iter().enumerate() {
        let p = &mut *out.add(i);
        put_str(&mut p.extension_name, name);
        p.extension_version = *version;
    }
    sys::Result::SUCCESS
}

unsafe extern "system" fn create_instance(
    info: *const sys::InstanceCreateInfo,
    instance: *mut sys::Instance,
) -> sys::Result {
    let info = &*info;
    let mut extensions = Vec::new();
    for i in 0..info.enabled_extension_count as usize {
        let name = cstr(*info.enabled_extension_names.add(i));
        if name != "XR_MND_headless" && name != "XR_KHR_vulkan_enable2" {
            return sys::Result::ERROR_EXTENSION_NOT_PRESENT;
        }
        extensions.push(name);
    }
    if info.application_info.api_version.major() != 1 {
        return sys::Result::ERROR_API_VERSION_UNSUPPORTED;
    }
    let script = match std::env::var_os("MOSCULP_XR_TEST_SCRIPT") {
        Some(path) => match std::fs::read_to_string(&path) {
            Ok(text) => match Script::parse(&text) {
                Ok(s) => s,
                Err(e) => {
                    log(&format!("bad script: {e}"));
                    return sys::Result::ERROR_INITIALIZATION_FAILED;
                }
            },
            Err(e) => {
                log(&format!("cannot read script {path:?}: {e}"));
                return sys::Result::ERROR_INITIALIZATION_FAILED;
            }
        },
        None => Script::default(),
    };
    with_rt(|rt| {
        if rt.instance != 0 {
            return sys::Result::ERROR_LIMIT_REACHED;
        }
        *rt = Rt {
            next_handle: rt.next_handle,
            script,
            extensions,
            ..Rt::default()
        };
        rt.instance = rt.handle();
        *instance = sys::Instance::from_raw(rt.instance);
        log("instance created");
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn destroy_instance(instance: sys::Instance) -> sys::Result {
    with_rt(|rt| {
        if rt.instance != instance.into_raw() {
            return sys::Result::ERROR_HANDLE_INVALID;
        }
        let next = rt.next_handle;
        *rt = Rt {
            next_handle: next,
            ..Rt::default()
        };
        log("instance destroyed");
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn instance_properties(
    _instance: sys::Instance,
    props: *mut sys::InstanceProperties,
) -> sys::Result {
    let p = &mut *props;
    p.runtime_version = sys::Version::new(0, 1, 0);
    put_str(&mut p.runtime_name, RUNTIME_NAME);
    sys::Result::SUCCESS
}

unsafe extern "system" fn result_to_string(
    _instance: sys::Instance,
    value: sys::Result,
    buffer: *mut c_char,
) -> sys::Result {
    let s = format!("XR_{value:?}");
    put_str(
        std::slice::from_raw_parts_mut(buffer, sys::MAX_RESULT_STRING_SIZE),
        &s,
    );
    sys::Result::SUCCESS
}

unsafe extern "system" fn structure_type_to_string(
    _instance: sys::Instance,
    value: sys::StructureType,
    buffer: *mut c_char,
) -> sys::Result {
    let s = format!("XR_TYPE_{value:?}");
    put_str(
        std::slice::from_raw_parts_mut(buffer, sys::MAX_STRUCTURE_NAME_SIZE),
        &s,
    );
    sys::Result::SUCCESS
}

const SYSTEM_ID: u64 = 1;

unsafe extern "system" fn get_system(
    _instance: sys::Instance,
    info: *const sys::SystemGetInfo,
    system: *mut sys::SystemId,
) -> sys::Result {
    if (*info).form_factor != sys::FormFactor::HEAD_MOUNTED_DISPLAY {
        return sys::Result::ERROR_FORM_FACTOR_UNAVAILABLE;
    }
    *system = sys::SystemId::from_raw(SYSTEM_ID);
    sys::Result::SUCCESS
}

unsafe extern "system" fn system_properties(
    _instance: sys::Instance,
    system: sys::SystemId,
    props: *mut sys::SystemProperties,
) -> sys::Result {
    if system.into_raw() != SYSTEM_ID {
        return sys::Result::ERROR_SYSTEM_INVALID;
    }
    let p = &mut *props;
    p.system_id = system;
    p.vendor_id = 0;
    put_str(&mut p.system_name, "mosculp scripted headset");
    p.graphics_properties = sys::SystemGraphicsProperties {
        max_swapchain_image_height: 2048,
        max_swapchain_image_width: 2048,
        max_layer_count: 16,
    };
    p.tracking_properties = sys::SystemTrackingProperties {
        orientation_tracking: true.into(),
        position_tracking: true.into(),
    };
    sys::Result::SUCCESS
}

unsafe extern "system" fn view_configurations(
    _instance: sys::Instance,
    _system: sys::SystemId,
    cap: u32,
    count: *mut u32,
    out: *mut sys::ViewConfigurationType,
) -> sys::Result {
    fill(
        cap,
        count,
        out,
        &[sys::ViewConfigurationType::PRIMARY_STEREO],
    )
}

unsafe extern "system" fn view_configuration_properties(
    _instance: sys::Instance,
    _system: sys::SystemId,
    ty: sys::ViewConfigurationType,
    props: *mut sys::ViewConfigurationProperties,
) -> sys::Result {
    if ty != sys::ViewConfigurationType::PRIMARY_STEREO {
        return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    }
    (*props).view_configuration_type = ty;
    (*props).fov_mutable = false.into();
    sys::Result::SUCCESS
}

unsafe extern "system" fn view_configuration_views(
    _instance: sys::Instance,
    _system: sys::SystemId,
    ty: sys::ViewConfigurationType,
    cap: u32,
    count: *mut u32,
    out: *mut sys::ViewConfigurationView,
) -> sys::Result {
    if ty != sys::ViewConfigurationType::PRIMARY_STEREO {
        return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    }
    *count = 2;
    if cap == 0 {
        return sys::Result::SUCCESS;
    }
    if cap < 2 {
        return sys::Result::ERROR_SIZE_INSUFFICIENT;
    }
    for i in 0..2 {
        let v = &mut *out.add(i);
        v.recommended_image_rect_width = 256;
        v.recommended_image_rect_height = 256;
        v.max_image_rect_width = 2048;
        v.max_image_rect_height = 2048;
        v.recommended_swapchain_sample_count = 1;
        v.max_swapchain_sample_count = 1;
    }
    sys::Result::SUCCESS
}

unsafe extern "system" fn blend_modes(
    _instance: sys::Instance,
    _system: sys::SystemId,
    _ty: sys::ViewConfigurationType,
    cap: u32,
    count: *mut u32,
    out: *mut sys::EnvironmentBlendMode,
) -> sys::Result {
    fill(cap, count, out, &[sys::EnvironmentBlendMode::OPAQUE])
}

// ---- paths, actions ---------------------------------------------------------------------

fn valid_path(s: &str) -> bool {
    s.starts_with('/')
        && !s.ends_with('/')
        && !s.contains("//")
        && s.bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b"-_./".contains(&b))
}

unsafe extern "system" fn string_to_path(
    _instance: sys::Instance,
    s: *const c_char,
    path: *mut sys::Path,
) -> sys::Result {
    let s = cstr(s);
    if !valid_path(&s) {
        return sys::Result::ERROR_PATH_FORMAT_INVALID;
    }
    *path = sys::Path::from_raw(with_rt(|rt| rt.path(&s)));
    sys::Result::SUCCESS
}

unsafe extern "system" fn path_to_string(
    _instance: sys::Instance,
    path: sys::Path,
    cap: u32,
    count: *mut u32,
    buffer: *mut c_char,
) -> sys::Result {
    let Some(s) = with_rt(|rt| rt.path_str(path.into_raw()).map(str::to_owned)) else {
        return sys::Result::ERROR_PATH_INVALID;
    };
    let mut bytes: Vec<c_char> = s.bytes().map(|b| b as c_char).collect();
    bytes.push(0);
    fill(cap, count, buffer, &bytes)
}

unsafe extern "system" fn create_action_set(
    _instance: sys::Instance,
    info: *const sys::ActionSetCreateInfo,
    out: *mut sys::ActionSet,
) -> sys::Result {
    let name = cstr((*info).action_set_name.as_ptr());
    with_rt(|rt| {
        let h = rt.handle();
        rt.action_sets.insert(h, name);
        *out = sys::ActionSet::from_raw(h);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn destroy_action_set(set: sys::ActionSet) -> sys::Result {
    with_rt(|rt| {
        let h = set.into_raw();
        rt.action_sets.remove(&h);
        rt.actions.retain(|_, a| a.set != h);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn create_action(
    set: sys::ActionSet,
    info: *const sys::ActionCreateInfo,
    out: *mut sys::Action,
) -> sys::Result {
    let info = &*info;
    let subactions = (0..info.count_subaction_paths as usize)
        .map(|i| (*info.subaction_paths.add(i)).into_raw())
        .collect();
    with_rt(|rt| {
        let h = rt.handle();
        rt.actions.insert(
            h,
            ActionSt {
                set: set.into_raw(),
                ty: info.action_type,
                subactions,
            },
        );
        *out = sys::Action::from_raw(h);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn destroy_action(action: sys::Action) -> sys::Result {
    with_rt(|rt| {
        rt.actions.remove(&action.into_raw());
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn suggest_bindings(
    _instance: sys::Instance,
    info: *const sys::InteractionProfileSuggestedBinding,
) -> sys::Result {
    let info = &*info;
    with_rt(|rt| {
        if rt.sessions.values().any(|s| !s.attached.is_empty()) {
            return sys::Result::ERROR_ACTIONSETS_ALREADY_ATTACHED;
        }
        let Some(profile) = rt
            .path_str(info.interaction_profile.into_raw())
            .map(str::to_owned)
        else {
            return sys::Result::ERROR_PATH_INVALID;
        };
        let mut list = Vec::new();
        for i in 0..info.count_suggested_bindings as usize {
            let b = *info.suggested_bindings.add(i);
            let Some(p) = rt.path_str(b.binding.into_raw()) else {
                return sys::Result::ERROR_PATH_INVALID;
            };
            list.push((b.action.into_raw(), p.to_owned()));
        }
        rt.bindings.insert(profile, list);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn attach_action_sets(
    session: sys::Session,
    info: *const sys::SessionActionSetsAttachInfo,
) -> sys::Result {
    let info = &*info;
    let sets: Vec<u64> = (0..info.count_action_sets as usize)
        .map(|i| (*info.action_sets.add(i)).into_raw())
        .collect();
    with_rt(|rt| {
        let has_profile = rt.bindings.contains_key(&rt.script.profile);
        let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        if !s.attached.is_empty() {
            return sys::Result::ERROR_ACTIONSETS_ALREADY_ATTACHED;
        }
        s.attached = sets;
        if has_profile {
            rt.events
                .push_back(Event::ProfileChanged(session.into_raw()));
        }
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn current_profile(
    session: sys::Session,
    _user: sys::Path,
    out: *mut sys::InteractionProfileState,
) -> sys::Result {
    with_rt(|rt| {
        let attached = rt
            .sessions
            .get(&session.into_raw())
            .is_some_and(|s| !s.attached.is_empty());
        if !attached {
            return sys::Result::ERROR_ACTIONSET_NOT_ATTACHED;
        }
        let profile = rt.script.profile.clone();
        let p = if rt.bindings.contains_key(&profile) {
            rt.path(&profile)
        } else {
            0
        };
        (*out).interaction_profile = sys::Path::from_raw(p);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn sync_actions(
    session: sys::Session,
    _info: *const sys::ActionsSyncInfo,
) -> sys::Result {
    with_rt(|rt| {
        let focused = rt.state(session.into_raw()) == sys::SessionState::FOCUSED;
        let script = rt.script.clone();
        let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        if s.attached.is_empty() {
            return sys::Result::ERROR_ACTIONSET_NOT_ATTACHED;
        }
        s.previous = std::mem::take(&mut s.synced);
        s.focused_sync = focused;
        if !focused {
            return sys::Result::SESSION_NOT_FOCUSED;
        }
        s.synced = script.at(s.frames_waited.saturating_sub(1));
        sys::Result::SUCCESS
    })
}

/// `(current values, previous values, active)` of an action's bound inputs.
type BoundValues = (Vec<Vec<f32>>, Vec<Vec<f32>>, bool);

/// The [`BoundValues`] of an action.
fn action_values(
    rt: &Rt,
    session: sys::Session,
    info: &sys::ActionStateGetInfo,
    ty: sys::ActionType,
) -> Result<BoundValues, sys::Result> {
    let s = rt
        .sessions
        .get(&session.into_raw())
        .ok_or(sys::Result::ERROR_HANDLE_INVALID)?;
    let a = rt
        .actions
        .get(&info.action.into_raw())
        .ok_or(sys::Result::ERROR_HANDLE_INVALID)?;
    if !s.attached.contains(&a.set) {
        return Err(sys::Result::ERROR_ACTIONSET_NOT_ATTACHED);
    }
    if a.ty != ty {
        return Err(sys::Result::ERROR_ACTION_TYPE_MISMATCH);
    }
    let sub = info.subaction_path.into_raw();
    if sub != 0 && !a.subactions.contains(&sub) {
        return Err(sys::Result::ERROR_PATH_UNSUPPORTED);
    }
    let bound = rt.bound(info.action.into_raw(), sub);
    let active = s.focused_sync && !bound.is_empty();
    let get = |snap: &HashMap<String, Vec<f32>>| -> Vec<Vec<f32>> {
        bound
            .iter()
            .filter_map(|b| Rt::lookup(snap, b).cloned())
            .collect()
    };
    Ok((get(&s.synced), get(&s.previous), active))
}

fn pressed(values: &[Vec<f32>]) -> bool {
    values.iter().any(|v| v.first().is_some_and(|&x| x > 0.5))
}

fn largest(values: &[Vec<f32>]) -> f32 {
    values
        .iter()
        .filter_map(|v| v.first().copied())
        .fold(0.0, f32::max)
}

fn stick(values: &[Vec<f32>]) -> [f32; 2] {
    values
        .iter()
        .find(|v| v.len() >= 2)
        .map_or([0.0; 2], |v| [v[0], v[1]])
}

unsafe extern "system" fn state_boolean(
    session: sys::Session,
    info: *const sys::ActionStateGetInfo,
    out: *mut sys::ActionStateBoolean,
) -> sys::Result {
    with_rt(
        |rt| match action_values(rt, session, &*info, sys::ActionType::BOOLEAN_INPUT) {
            Ok((cur, prev, active)) => {
                let o = &mut *out;
                let (c, p) = (pressed(&cur) && active, pressed(&prev));
                o.current_state = c.into();
                o.changed_since_last_sync = (active && c != p).into();
                o.last_change_time = sys::Time::from_nanos(rt.now(session.into_raw()));
                o.is_active = active.into();
                sys::Result::SUCCESS
            }
            Err(e) => e,
        },
    )
}

unsafe extern "system" fn state_float(
    session: sys::Session,
    info: *const sys::ActionStateGetInfo,
    out: *mut sys::ActionStateFloat,
) -> sys::Result {
    with_rt(
        |rt| match action_values(rt, session, &*info, sys::ActionType::FLOAT_INPUT) {
            Ok((cur, prev, active)) => {
                let o = &mut *out;
                let c = if active { largest(&cur) } else { 0.0 };
                o.current_state = c;
                o.changed_since_last_sync = (active && c != largest(&prev)).into();
                o.last_change_time = sys::Time::from_nanos(rt.now(session.into_raw()));
                o.is_active = active.into();
                sys::Result::SUCCESS
            }
            Err(e) => e,
        },
    )
}

unsafe extern "system" fn state_vector2(
    session: sys::Session,
    info: *const sys::ActionStateGetInfo,
    out: *mut sys::ActionStateVector2f,
) -> sys::Result {
    with_rt(
        |rt| match action_values(rt, session, &*info, sys::ActionType::VECTOR2F_INPUT) {
            Ok((cur, prev, active)) => {
                let o = &mut *out;
                let c = if active { stick(&cur) } else { [0.0; 2] };
                o.current_state = sys::Vector2f { x: c[0], y: c[1] };
                o.changed_since_last_sync = (active && c != stick(&prev)).into();
                o.last_change_time = sys::Time::from_nanos(rt.now(session.into_raw()));
                o.is_active = active.into();
                sys::Result::SUCCESS
            }
            Err(e) => e,
        },
    )
}

unsafe extern "system" fn state_pose(
    session: sys::Session,
    info: *const sys::ActionStateGetInfo,
    out: *mut sys::ActionStatePose,
) -> sys::Result {
    with_rt(
        |rt| match action_values(rt, session, &*info, sys::ActionType::POSE_INPUT) {
            Ok((cur, _, active)) => {
                (*out).is_active = (active && cur.iter().any(|v| v.len() >= 7)).into();
                sys::Result::SUCCESS
            }
            Err(e) => e,
        },
    )
}

// ---- session and spaces -----------------------------------------------------------------

unsafe extern "system" fn create_session(
    _instance: sys::Instance,
    info: *const sys::SessionCreateInfo,
    out: *mut sys::Session,
) -> sys::Result {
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

unsafe extern "system" fn destroy_session(session: sys::Session) -> sys::Result {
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

unsafe extern "system" fn begin_session(
    session: sys::Session,
    info: *const sys::SessionBeginInfo,
) -> sys::Result {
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

unsafe extern "system" fn end_session(session: sys::Session) -> sys::Result {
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

unsafe extern "system" fn request_exit(session: sys::Session) -> sys::Result {
    with_rt(|rt| {
        let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        if !s.running {
            return sys::Result::ERROR_SESSION_NOT_RUNNING;
        }
        s.exit_requested = true;
        log("exit requested");
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn reference_spaces(
    _session: sys::Session,
    cap: u32,
    count: *mut u32,
    out: *mut sys::ReferenceSpaceType,
) -> sys::Result {
    fill(
        cap,
        count,
        out,
        &[
            sys::ReferenceSpaceType::VIEW,
            sys::ReferenceSpaceType::LOCAL,
            sys::ReferenceSpaceType::STAGE,
        ],
    )
}

unsafe extern "system" fn create_reference_space(
    session: sys::Session,
    info: *const sys::ReferenceSpaceCreateInfo,
    out: *mut sys::Space,
) -> sys::Result {
    let info = &*info;
    let ty = info.reference_space_type;
    if ![
        sys::ReferenceSpaceType::VIEW,
        sys::ReferenceSpaceType::LOCAL,
        sys::ReferenceSpaceType::STAGE,
    ]
    .contains(&ty)
    {
        return sys::Result::ERROR_REFERENCE_SPACE_UNSUPPORTED;
    }
    let offset = Pose::from_sys(&info.pose_in_reference_space);
    with_rt(|rt| {
        let h = rt.handle();
        rt.spaces
            .insert(h, (session.into_raw(), SpaceSt::Reference(ty, offset)));
        *out = sys::Space::from_raw(h);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn create_action_space(
    session: sys::Session,
    info: *const sys::ActionSpaceCreateInfo,
    out: *mut sys::Space,
) -> sys::Result {
    let info = &*info;
    with_rt(|rt| {
        match rt.actions.get(&info.action.into_raw()) {
            Some(a) if a.ty == sys::ActionType::POSE_INPUT => {}
            Some(_) => return sys::Result::ERROR_ACTION_TYPE_MISMATCH,
            None => return sys::Result::ERROR_HANDLE_INVALID,
        }
        let h = rt.handle();
        rt.spaces.insert(
            h,
            (
                session.into_raw(),
                SpaceSt::Action {
                    action: info.action.into_raw(),
                    sub: info.subaction_path.into_raw(),
                    offset: Pose::from_sys(&info.pose_in_action_space),
                },
            ),
        );
        *out = sys::Space::from_raw(h);
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn destroy_space(space: sys::Space) -> sys::Result {
    with_rt(|rt| {
        rt.spaces.remove(&space.into_raw());
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn locate_space(
    space: sys::Space,
    base: sys::Space,
    _time: sys::Time,
    out: *mut sys::SpaceLocation,
) -> sys::Result {
    with_rt(|rt| {
        if !rt.spaces.contains_key(&space.into_raw()) || !rt.spaces.contains_key(&base.into_raw()) {
            return sys::Result::ERROR_HANDLE_INVALID;
        }
        let o = &mut *out;
        match (
            rt.space_pose(space.into_raw()),
            rt.space_pose(base.into_raw()),
        ) {
            (Some(s), Some(b)) => {
                o.pose = b.inverse().then(s).to_sys();
                o.location_flags = sys::SpaceLocationFlags::ORIENTATION_VALID
                    | sys::SpaceLocationFlags::POSITION_VALID
                    | sys::SpaceLocationFlags::ORIENTATION_TRACKED
                    | sys::SpaceLocationFlags::POSITION_TRACKED;
            }
            _ => {
                o.pose = Pose::IDENTITY.to_sys();
                o.location_flags = sys::SpaceLocationFlags::EMPTY;
            }
        }
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn locate_views(
    session: sys::Session,
    info: *const sys::ViewLocateInfo,
    state: *mut sys::ViewState,
    cap: u32,
    count: *mut u32,
    views: *mut sys::View,
) -> sys::Result {
    let info = &*info;
    if info.view_configuration_type != sys::ViewConfigurationType::PRIMARY_STEREO {
        return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
    }
    with_rt(|rt| {
        let Some(base) = rt.space_pose(info.space.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        *count = 2;
        if cap == 0 {
            return sys::Result::SUCCESS;
        }
        if cap < 2 {
            return sys::Result::ERROR_SIZE_INSUFFICIENT;
        }
        let head = rt.head(session.into_raw());
        for (i, dx) in [-IPD / 2.0, IPD / 2.0].into_iter().enumerate() {
            let eye = head.then(Pose {
                q: [0.0, 0.0, 0.0, 1.0],
                p: [dx, 0.0, 0.0],
            });
            let v = &mut *views.add(i);
            v.pose = base.inverse().then(eye).to_sys();
            v.fov = sys::Fovf {
                angle_left: -0.8,
                angle_right: 0.8,
                angle_up: 0.8,
                angle_down: -0.8,
            };
        }
        (*state).view_state_flags = sys::ViewStateFlags::ORIENTATION_VALID
            | sys::ViewStateFlags::POSITION_VALID
            | sys::ViewStateFlags::ORIENTATION_TRACKED
            | sys::ViewStateFlags::POSITION_TRACKED;
        sys::Result::SUCCESS
    })
}

// ---- events and frames -----------------------------------------------------------------

unsafe extern "system" fn poll_event(
    _instance: sys::Instance,
    buffer: *mut sys::EventDataBuffer,
) -> sys::Result {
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

unsafe extern "system" fn wait_frame(
    session: sys::Session,
    _info: *const sys::FrameWaitInfo,
    out: *mut sys::FrameState,
) -> sys::Result {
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

unsafe extern "system" fn begin_frame(
    session: sys::Session,
    _info: *const sys::FrameBeginInfo,
) -> sys::Result {
    with_rt(|rt| {
        let Some(s) = rt.sessions.get_mut(&session.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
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

unsafe extern "system" fn end_frame(
    session: sys::Session,
    info: *const sys::FrameEndInfo,
) -> sys::Result {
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

// ---- the rest of the core API: headless has no swapchains, the controllers no haptics ----

unsafe extern "system" fn api_layers(
    cap: u32,
    count: *mut u32,
    out: *mut sys::ApiLayerProperties,
) -> sys::Result {
    fill(cap, count, out, &[])
}

unsafe extern "system" fn swapchain_formats(
    session: sys::Session,
    cap: u32,
    count: *mut u32,
    out: *mut i64,
) -> sys::Result {
    let vulkan = with_rt(|rt| rt.sessions.get(&session.into_raw()).map(|s| s.vk.is_some()));
    match vulkan {
        None => sys::Result::ERROR_HANDLE_INVALID,
        // XR_MND_headless: no formats.
        Some(false) => fill(cap, count, out, &[]),
        Some(true) => fill(
            cap,
            count,
            out,
            &[
                i64::from(ash::vk::Format::R8G8B8A8_SRGB.as_raw()),
                i64::from(ash::vk::Format::B8G8R8A8_SRGB.as_raw()),
            ],
        ),
    }
}

unsafe extern "system" fn create_swapchain(
    session: sys::Session,
    info: *const sys::SwapchainCreateInfo,
    out: *mut sys::Swapchain,
) -> sys::Result {
    use ash::vk;
    let info = &*info;
    with_rt(|rt| {
        let Some(s) = rt.sessions.get(&session.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        let Some(v) = &s.vk else {
            return sys::Result::ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
        };
        let format = vk::Format::from_raw(info.format as i32);
        if ![vk::Format::R8G8B8A8_SRGB, vk::Format::B8G8R8A8_SRGB].contains(&format) {
            return sys::Result::ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
        }
        if info.width == 0 || info.height == 0 || info.width > 2048 || info.height > 2048 {
            return sys::Result::ERROR_SIZE_INSUFFICIENT;
        }
        let memory_types = v.instance.get_physical_device_memory_properties(v.phd);
        let mut images = Vec::new();
        for _ in 0..3 {
            let create = vk::ImageCreateInfo::default()
                .image_type(vk::ImageType::TYPE_2D)
                .format(format)
                .extent(vk::Extent3D {
                    width: info.width,
                    height: info.height,
                    depth: 1,
                })
                .mip_levels(1)
                .array_layers(1)
                .samples(vk::SampleCountFlags::TYPE_1)
                .tiling(vk::ImageTiling::OPTIMAL)
                .usage(
                    vk::ImageUsageFlags::COLOR_ATTACHMENT
                        | vk::ImageUsageFlags::TRANSFER_SRC
                        | vk::ImageUsageFlags::TRANSFER_DST
                        | vk::ImageUsageFlags::SAMPLED,
                )
                .initial_layout(vk::ImageLayout::UNDEFINED);
            let Ok(image) = v.device.create_image(&create, None) else {
                return sys::Result::ERROR_RUNTIME_FAILURE;
            };
            let req = v.device.get_image_memory_requirements(image);
            let Some(kind) = memory_type(
                &memory_types,
                req.memory_type_bits,
                vk::MemoryPropertyFlags::DEVICE_LOCAL,
            ) else {
                return sys::Result::ERROR_RUNTIME_FAILURE;
            };
            let alloc = vk::MemoryAllocateInfo::default()
                .allocation_size(req.size)
                .memory_type_index(kind);
            let Ok(memory) = v.device.allocate_memory(&alloc, None) else {
                return sys::Result::ERROR_RUNTIME_FAILURE;
            };
            if v.device.bind_image_memory(image, memory, 0).is_err() {
                return sys::Result::ERROR_RUNTIME_FAILURE;
            }
            images.push((image, memory));
        }
        let h = rt.handle();
        rt.swapchains.insert(
            h,
            SwapchainSt {
                session: session.into_raw(),
                images,
                size: (info.width, info.height),
                next: 0,
                acquired: VecDeque::new(),
                released: None,
            },
        );
        *out = sys::Swapchain::from_raw(h);
        sys::Result::SUCCESS
    })
}

fn memory_type(
    props: &ash::vk::PhysicalDeviceMemoryProperties,
    bits: u32,
    want: ash::vk::MemoryPropertyFlags,
) -> Option<u32> {
    (0..props.memory_type_count).find(|&i| {
        bits & (1 << i) != 0 && props.memory_types[i as usize].property_flags.contains(want)
    })
}

unsafe extern "system" fn destroy_swapchain(swapchain: sys::Swapchain) -> sys::Result {
    with_rt(|rt| {
        let Some(sc) = rt.swapchains.remove(&swapchain.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        if let Some(v) = rt.sessions.get(&sc.session).and_then(|s| s.vk.as_ref()) {
            let _ = v.device.device_wait_idle();
            for (image, memory) in sc.images {
                v.device.destroy_image(image, None);
                v.device.free_memory(memory, None);
            }
        }
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn swapchain_images(
    swapchain: sys::Swapchain,
    cap: u32,
    count: *mut u32,
    out: *mut sys::SwapchainImageBaseHeader,
) -> sys::Result {
    use ash::vk::Handle as _;
    with_rt(|rt| {
        let Some(sc) = rt.swapchains.get(&swapchain.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        *count = sc.images.len() as u32;
        if cap == 0 {
            return sys::Result::SUCCESS;
        }
        if (cap as usize) < sc.images.len() {
            return sys::Result::ERROR_SIZE_INSUFFICIENT;
        }
        let out = out as *mut sys::SwapchainImageVulkanKHR;
        for (i, (image, _)) in sc.images.iter().enumerate() {
            let o = &mut *out.add(i);
            if o.ty != sys::SwapchainImageVulkanKHR::TYPE {
                return sys::Result::ERROR_VALIDATION_FAILURE;
            }
            o.image = image.as_raw();
        }
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn acquire_image(
    swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageAcquireInfo,
    index: *mut u32,
) -> sys::Result {
    with_rt(|rt| {
        let Some(sc) = rt.swapchains.get_mut(&swapchain.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        if sc.acquired.len() == sc.images.len() {
            return sys::Result::ERROR_CALL_ORDER_INVALID;
        }
        let i = sc.next;
        sc.next = (sc.next + 1) % sc.images.len() as u32;
        sc.acquired.push_back(i);
        *index = i;
        sys::Result::SUCCESS
    })
}

unsafe extern "system" fn wait_image(
    swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageWaitInfo,
) -> sys::Result {
    with_rt(|rt| match rt.swapchains.get(&swapchain.into_raw()) {
        Some(sc) if !sc.acquired.is_empty() => sys::Result::SUCCESS,
        Some(_) => sys::Result::ERROR_CALL_ORDER_INVALID,
        None => sys::Result::ERROR_HANDLE_INVALID,
    })
}

unsafe extern "system" fn release_image(
    swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageReleaseInfo,
) -> sys::Result {
    with_rt(|rt| {
        let Some(sc) = rt.swapchains.get_mut(&swapchain.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        match sc.acquired.pop_front() {
            Some(i) => {
                sc.released = Some(i);
                sys::Result::SUCCESS
            }
            None => sys::Result::ERROR_CALL_ORDER_INVALID,
        }
    })
}

// ---- XR_KHR_vulkan_enable2 ----------------------------------------------------------------

unsafe extern "system" fn vk_requirements(
    _instance: sys::Instance,
    _system: sys::SystemId,
    out: *mut sys::GraphicsRequirementsVulkanKHR,
) -> sys::Result {
    (*out).min_api_version_supported = sys::Version::new(1, 0, 0);
    (*out).max_api_version_supported = sys::Version::new(1, 3, 0);
    sys::Result::SUCCESS
}

unsafe extern "system" fn vk_create_instance(
    _instance: sys::Instance,
    info: *const sys::VulkanInstanceCreateInfoKHR,
    out: *mut sys::platform::VkInstance,
    vk_result: *mut sys::platform::VkResult,
) -> sys::Result {
    use ash::vk;
    let info = &*info;
    let Some(gipa) = info.pfn_get_instance_proc_addr else {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    };
    let Some(f) = gipa(std::ptr::null(), c"vkCreateInstance".as_ptr()) else {
        return sys::Result::ERROR_RUNTIME_FAILURE;
    };
    let create: vk::PFN_vkCreateInstance = std::mem::transmute(f);
    let mut instance = vk::Instance::null();
    let r = create(
        info.vulkan_create_info as *const vk::InstanceCreateInfo,
        info.vulkan_allocator as *const vk::AllocationCallbacks,
        &mut instance,
    );
    *vk_result = r.as_raw();
    let raw = ash::vk::Handle::as_raw(instance) as usize;
    with_rt(|rt| rt.vk_app_instance = raw);
    *out = raw as _;
    sys::Result::SUCCESS
}

/// The Vulkan instance functions of `instance` (loaded from the system's libvulkan).
fn vk_instance(rt: &mut Rt, instance: sys::platform::VkInstance) -> Option<ash::Instance> {
    use ash::vk::Handle as _;
    if rt.vk_entry.is_none() {
        rt.vk_entry = unsafe { ash::Entry::load() }.ok();
    }
    let entry = rt.vk_entry.as_ref()?;
    let handle = ash::vk::Instance::from_raw(instance as usize as u64);
    Some(unsafe { ash::Instance::load(entry.static_fn(), handle) })
}

unsafe extern "system" fn vk_graphics_device(
    _instance: sys::Instance,
    info: *const sys::VulkanGraphicsDeviceGetInfoKHR,
    out: *mut sys::platform::VkPhysicalDevice,
) -> sys::Result {
    use ash::vk::Handle as _;
    with_rt(|rt| {
        let Some(instance) = vk_instance(rt, (*info).vulkan_instance) else {
            return sys::Result::ERROR_RUNTIME_FAILURE;
        };
        match instance.enumerate_physical_devices() {
            Ok(list) if !list.is_empty() => {
                *out = list[0].as_raw() as usize as _;
                sys::Result::SUCCESS
            }
            _ => sys::Result::ERROR_RUNTIME_FAILURE,
        }
    })
}

unsafe extern "system" fn vk_create_device(
    _instance: sys::Instance,
    info: *const sys::VulkanDeviceCreateInfoKHR,
    out: *mut sys::platform::VkDevice,
    vk_result: *mut sys::platform::VkResult,
) -> sys::Result {
    use ash::vk;
    let info = &*info;
    let Some(gipa) = info.pfn_get_instance_proc_addr else {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    };
    // vkCreateDevice is an instance-level function: found through the instance made by
    // xrCreateVulkanInstanceKHR.
    let instance = with_rt(|rt| rt.vk_app_instance);
    if instance == 0 {
        return sys::Result::ERROR_CALL_ORDER_INVALID;
    }
    let Some(f) = gipa(instance as _, c"vkCreateDevice".as_ptr()) else {
        return sys::Result::ERROR_RUNTIME_FAILURE;
    };
    let create: vk::PFN_vkCreateDevice = std::mem::transmute(f);
    let mut device = vk::Device::null();
    let r = create(
        vk::Handle::from_raw(info.vulkan_physical_device as usize as u64),
        info.vulkan_create_info as *const vk::DeviceCreateInfo,
        info.vulkan_allocator as *const vk::AllocationCallbacks,
        &mut device,
    );
    *vk_result = r.as_raw();
    *out = vk::Handle::as_raw(device) as usize as _;
    sys::Result::SUCCESS
}

/// The session's view of the application's device.
unsafe fn vk_session(rt: &mut Rt, b: &sys::GraphicsBindingVulkanKHR) -> Option<VkSt> {
    use ash::vk::Handle as _;
    let instance = vk_instance(rt, b.instance)?;
    let device = ash::Device::load(
        instance.fp_v1_0(),
        ash::vk::Device::from_raw(b.device as usize as u64),
    );
    let queue = device.get_device_queue(b.queue_family_index, b.queue_index);
    Some(VkSt {
        device,
        instance,
        phd: ash::vk::PhysicalDevice::from_raw(b.physical_device as usize as u64),
        queue,
        family: b.queue_family_index,
    })
}

/// Reads a swapchain image back as RGBA bytes (row after row).
///
/// Lavapipe keeps no image layouts, so the copy reads the image as GENERAL whatever layout
/// the application left it in; a runtime for real GPUs would have to honour the layout
/// OpenXR prescribes (COLOR_ATTACHMENT_OPTIMAL on release).
unsafe fn read_image(v: &VkSt, image: ash::vk::Image, (w, h): (u32, u32)) -> Option<Vec<u8>> {
    use ash::vk;
    let d = &v.device;
    let size = u64::from(w) * u64::from(h) * 4;
    let buffer = d
        .create_buffer(
            &vk::BufferCreateInfo::default()
                .size(size)
                .usage(vk::BufferUsageFlags::TRANSFER_DST),
            None,
        )
        .ok()?;
    let req = d.get_buffer_memory_requirements(buffer);
    let props = v.instance.get_physical_device_memory_properties(v.phd);
    let kind = memory_type(
        &props,
        req.memory_type_bits,
        vk::MemoryPropertyFlags::HOST_VISIBLE | vk::MemoryPropertyFlags::HOST_COHERENT,
    )?;
    let memory = d
        .allocate_memory(
            &vk::MemoryAllocateInfo::default()
                .allocation_size(req.size)
                .memory_type_index(kind),
            None,
        )
        .ok()?;
    d.bind_buffer_memory(buffer, memory, 0).ok()?;
    let pool = d
        .create_command_pool(
            &vk::CommandPoolCreateInfo::default().queue_family_index(v.family),
            None,
        )
        .ok()?;
    let cmd = d
        .allocate_command_buffers(
            &vk::CommandBufferAllocateInfo::default()
                .command_pool(pool)
                .level(vk::CommandBufferLevel::PRIMARY)
                .command_buffer_count(1),
        )
        .ok()?[0];
    d.begin_command_buffer(cmd, &vk::CommandBufferBeginInfo::default())
        .ok()?;
    let region = vk::BufferImageCopy::default()
        .image_subresource(vk::ImageSubresourceLayers {
            aspect_mask: vk::ImageAspectFlags::COLOR,
            mip_level: 0,
            base_array_layer: 0,
            layer_count: 1,
        })
        .image_extent(vk::Extent3D {
            width: w,
            height: h,
            depth: 1,
        });
    d.cmd_copy_image_to_buffer(cmd, image, vk::ImageLayout::GENERAL, buffer, &[region]);
    d.end_command_buffer(cmd).ok()?;
    let cmds = [cmd];
    let submit = vk::SubmitInfo::default().command_buffers(&cmds);
    d.queue_submit(v.queue, &[submit], vk::Fence::null()).ok()?;
    d.queue_wait_idle(v.queue).ok()?;
    let ptr = d
        .map_memory(memory, 0, size, vk::MemoryMapFlags::empty())
        .ok()? as *const u8;
    let data = std::slice::from_raw_parts(ptr, size as usize).to_vec();
    d.unmap_memory(memory);
    d.destroy_command_pool(pool, None);
    d.destroy_buffer(buffer, None);
    d.free_memory(memory, None);
    Some(data)
}

/// Checks a submitted projection layer and reads its images back.
unsafe fn take_layer(
    rt: &mut Rt,
    session: u64,
    layer: *const sys::CompositionLayerBaseHeader,
) -> sys::Result {
    if layer.is_null() || (*layer).ty != sys::CompositionLayerProjection::TYPE {
        return sys::Result::ERROR_LAYER_INVALID;
    }
    let p = &*(layer as *const sys::CompositionLayerProjection);
    if p.view_count != 2 || !rt.spaces.contains_key(&p.space.into_raw()) {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    }
    let capture = std::env::var_os("MOSCULP_XR_TEST_CAPTURE_DIR").map(std::path::PathBuf::from);
    for i in 0..2 {
        let view = &*p.views.add(i);
        let Some(sc) = rt.swapchains.get(&view.sub_image.swapchain.into_raw()) else {
            return sys::Result::ERROR_HANDLE_INVALID;
        };
        let Some(released) = sc.released else {
            return sys::Result::ERROR_LAYER_INVALID;
        };
        let r = view.sub_image.image_rect;
        if r.offset.x < 0
            || r.offset.y < 0
            || r.extent.width <= 0
            || r.extent.height <= 0
            || (r.offset.x + r.extent.width) as u32 > sc.size.0
            || (r.offset.y + r.extent.height) as u32 > sc.size.1
        {
            return sys::Result::ERROR_SWAPCHAIN_RECT_INVALID;
        }
        let (image, size) = (sc.images[released as usize].0, sc.size);
        let Some(v) = rt.sessions.get(&session).and_then(|s| s.vk.as_ref()) else {
            return sys::Result::ERROR_LAYER_INVALID;
        };
        if let Some(dir) = &capture {
            let Some(pixels) = read_image(v, image, size) else {
                return sys::Result::ERROR_RUNTIME_FAILURE;
            };
            let mut file = format!(
                "P7\nWIDTH {}\nHEIGHT {}\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
                size.0, size.1
            )
            .into_bytes();
            file.extend_from_slice(&pixels);
            let _ = std::fs::write(dir.join(format!("eye-{i}.pam")), file);
        }
    }
    rt.layers_submitted += 1;
    sys::Result::SUCCESS
}

unsafe extern "system" fn apply_haptics(
    _session: sys::Session,
    _info: *const sys::HapticActionInfo,
    _feedback: *const sys::HapticBaseHeader,
) -> sys::Result {
    sys::Result::SUCCESS
}

unsafe extern "system" fn stop_haptics(
    _session: sys::Session,
    _info: *const sys::HapticActionInfo,
) -> sys::Result {
    sys::Result::SUCCESS
}

unsafe extern "system" fn bounds_rect(
    _session: sys::Session,
    _ty: sys::ReferenceSpaceType,
    bounds: *mut sys::Extent2Df,
) -> sys::Result {
    *bounds = sys::Extent2Df {
        width: 0.0,
        height: 0.0,
    };
    sys::Result::SPACE_BOUNDS_UNAVAILABLE
}

unsafe extern "system" fn bound_sources(
    _session: sys::Session,
    info: *const sys::BoundSourcesForActionEnumerateInfo,
    cap: u32,
    count: *mut u32,
    out: *mut sys::Path,
) -> sys::Result {
    let paths: Vec<sys::Path> = with_rt(|rt| {
        let bound = rt.bound((*info).action.into_raw(), 0);
        bound
            .iter()
            .map(|b| sys::Path::from_raw(rt.path(b)))
            .collect()
    });
    fill(cap, count, out, &paths)
}

unsafe extern "system" fn localized_name(
    _session: sys::Session,
    info: *const sys::InputSourceLocalizedNameGetInfo,
    cap: u32,
    count: *mut u32,
    buffer: *mut c_char,
) -> sys::Result {
    let Some(s) = with_rt(|rt| {
        rt.path_str((*info).source_path.into_raw())
            .map(str::to_owned)
    }) else {
        return sys::Result::ERROR_PATH_INVALID;
    };
    let mut bytes: Vec<c_char> = s.bytes().map(|b| b as c_char).collect();
    bytes.push(0);
    fill(cap, count, buffer, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn script_values_hold_until_changed() {
        let s = Script::parse(
            "profile /interaction_profiles/khr/simple_controller\nframes 10\n\
             at 0 /a 1\nat 5 /a 0 # comment\n",
        )
        .unwrap();
        assert_eq!(s.frames, 10);
        assert_eq!(s.at(4)["/a"], vec![1.0]);
        assert_eq!(s.at(5)["/a"], vec![0.0]);
        assert!(Script::parse("at x /a 1").is_err());
    }

    #[test]
    fn pose_inverse_undoes() {
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let p = Pose {
            q: [0.0, h, 0.0, h],
            p: [1.0, 2.0, 3.0],
        };
        let i = p.then(p.inverse());
        assert!(i.p.iter().all(|x| x.abs() < 1e-6));
        assert!((i.q[3].abs() - 1.0).abs() < 1e-6);
    }
}
