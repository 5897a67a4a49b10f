//! A scripted, headless OpenXR runtime for `mosculp-xr`'s tests (never for users).
//!
//! The real Khronos loader selects it through `XR_RUNTIME_JSON` (a manifest whose
//! `library_path` is this cdylib) and calls [`xrNegotiateLoaderRuntimeInterface`]; from then
//! on every call goes loader -> API layers (the core validation layer in the tests) -> here.
//!
//! What it implements: one instance, one head-mounted system with a stereo view
//! configuration, `XR_MND_headless` sessions (no graphics binding, no swapchains), reference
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

#[derive(Default)]
struct SessionSt {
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
    *count = 1;
    if cap == 0 {
        return sys::Result::SUCCESS;
    }
    let p = &mut *out;
    put_str(&mut p.extension_name, "XR_MND_headless");
    p.extension_version = sys::MND_headless_SPEC_VERSION;
    sys::Result::SUCCESS
}

unsafe extern "system" fn create_instance(
    info: *const sys::InstanceCreateInfo,
    instance: *mut sys::Instance,
) -> sys::Result {
    let info = &*info;
    for i in 0..info.enabled_extension_count as usize {
        let name = cstr(*info.enabled_extension_names.add(i));
        if name != "XR_MND_headless" {
            return sys::Result::ERROR_EXTENSION_NOT_PRESENT;
        }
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
    if !(*info).next.is_null() {
        // A graphics binding: this runtime only does XR_MND_headless.
        return sys::Result::ERROR_GRAPHICS_DEVICE_INVALID;
    }
    if (*info).system_id.into_raw() != SYSTEM_ID {
        return sys::Result::ERROR_SYSTEM_INVALID;
    }
    with_rt(|rt| {
        let h = rt.handle();
        rt.sessions.insert(h, SessionSt::default());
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
    if info.layer_count > 0 {
        // Headless: no swapchains, so no layer can be valid.
        return sys::Result::ERROR_LAYER_INVALID;
    }
    with_rt(|rt| {
        let h = session.into_raw();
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
    _session: sys::Session,
    cap: u32,
    count: *mut u32,
    out: *mut i64,
) -> sys::Result {
    // XR_MND_headless: no formats.
    fill(cap, count, out, &[])
}

unsafe extern "system" fn create_swapchain(
    _session: sys::Session,
    _info: *const sys::SwapchainCreateInfo,
    _out: *mut sys::Swapchain,
) -> sys::Result {
    sys::Result::ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED
}

unsafe extern "system" fn destroy_swapchain(_swapchain: sys::Swapchain) -> sys::Result {
    sys::Result::ERROR_HANDLE_INVALID
}

unsafe extern "system" fn swapchain_images(
    _swapchain: sys::Swapchain,
    _cap: u32,
    _count: *mut u32,
    _out: *mut sys::SwapchainImageBaseHeader,
) -> sys::Result {
    sys::Result::ERROR_HANDLE_INVALID
}

unsafe extern "system" fn acquire_image(
    _swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageAcquireInfo,
    _index: *mut u32,
) -> sys::Result {
    sys::Result::ERROR_HANDLE_INVALID
}

unsafe extern "system" fn wait_image(
    _swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageWaitInfo,
) -> sys::Result {
    sys::Result::ERROR_HANDLE_INVALID
}

unsafe extern "system" fn release_image(
    _swapchain: sys::Swapchain,
    _info: *const sys::SwapchainImageReleaseInfo,
) -> sys::Result {
    sys::Result::ERROR_HANDLE_INVALID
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
