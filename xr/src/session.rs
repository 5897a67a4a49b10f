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

use std::path::PathBuf;
use std::time::{Duration, Instant};

use nalgebra::{Similarity3, Vector2};
use openxr as xr;

use crate::convert::pose_from_sys;
use std::sync::Arc;

use mosculp::render::{Renderer, RgbaImage};

use crate::eyes::{eye_camera, EyeRenderer, EyeView};
use crate::interaction::{FrameInput, ScaleMode, Viewer, ViewerEvent};
use crate::panel::{panel_lines, panel_quad, PartDeviation};
use crate::scene::ViewerScene;

/// The runtimes a user can install, for the message when none is found.
pub const RUNTIMES: &str = "Monado (start monado-service), SteamVR (SteamVR > Settings > \
     OpenXR > Set SteamVR as OpenXR runtime) or Meta's runtime (Meta Quest Link app > \
     Settings > General > OpenXR Runtime)";

/// Interaction profiles with suggested bindings.
pub const PROFILES: [&str; 3] = [
    "/interaction_profiles/khr/simple_controller",
    "/interaction_profiles/oculus/touch_controller",
    "/interaction_profiles/valve/index_controller",
];

/// What can go wrong in a session.
#[derive(Debug, thiserror::Error)]
pub enum XrError {
    /// No OpenXR runtime could be loaded.
    #[error(
        "no OpenXR runtime is available ({detail}). Install and start one and make it the \
         active runtime: {RUNTIMES}; or set XR_RUNTIME_JSON to a runtime's manifest file \
         (e.g. XR_RUNTIME_JSON=/usr/share/openxr/1/openxr_monado.json)"
    )]
    NoRuntime {
        /// What the loader said.
        detail: String,
    },
    /// The Khronos OpenXR loader library could not be opened.
    #[error(
        "the OpenXR loader {library} could not be loaded ({detail}). Install it (Debian and \
         Ubuntu: apt-get install libopenxr-loader1; Arch: openxr; it also comes with SteamVR \
         and Monado) or set {LOADER_VARIABLE} to the loader library's path"
    )]
    NoLoader {
        /// The library asked for.
        library: String,
        /// What the dynamic linker said.
        detail: String,
    },
    /// The runtime lacks something this viewer needs.
    #[error(
        "the OpenXR runtime {runtime:?} does not offer {what}, which mosculp-xr needs \
         (--graphics vulkan: XR_KHR_vulkan_enable2; --graphics headless: XR_MND_headless)"
    )]
    Unsupported {
        /// Runtime name.
        runtime: String,
        /// What is missing.
        what: String,
    },
    /// An OpenXR call failed.
    #[error("OpenXR call {call} failed: {result}")]
    Call {
        /// The call.
        call: &'static str,
        /// Its result.
        result: xr::sys::Result,
    },
    /// Setting up Vulkan or a swapchain failed.
    #[error("Vulkan: {0}")]
    Vulkan(String),
    /// Rendering an eye failed.
    #[error("rendering an eye failed: {0}")]
    Render(mosculp::render::RenderError),
    /// Writing an eye picture failed.
    #[error("cannot write {path}: {detail}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        detail: String,
    },
}

trait Call<T> {
    fn call(self, call: &'static str) -> Result<T, XrError>;
}

impl<T> Call<T> for xr::Result<T> {
    fn call(self, call: &'static str) -> Result<T, XrError> {
        self.map_err(|result| XrError::Call { call, result })
    }
}

/// How a session runs.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// First placement. Default [`ScaleMode::TABLETOP`].
    pub mode: ScaleMode,
    /// Ask to leave after this many frames; `None` runs until the runtime stops the
    /// session. Default `None`.
    pub max_frames: Option<u64>,
    /// Draw the eyes every this many frames (1 = every frame, 0 = never). Default 1.
    pub render_every: u64,
    /// Eye picture size in pixels; `None` takes the runtime's recommendation. Default `None`.
    pub eye_size: Option<(u32, u32)>,
    /// Folder for the eye pictures of the first and last drawn frames. Default `None`.
    pub eyes_dir: Option<PathBuf>,
    /// Deviation figures for the panel. Default empty.
    pub deviations: Vec<PartDeviation>,
    /// Which kind of session. Default [`GraphicsChoice::Auto`].
    pub graphics: GraphicsChoice,
}

/// Which kind of session to ask the runtime for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GraphicsChoice {
    /// Vulkan when the runtime offers `XR_KHR_vulkan_enable2`, else headless.
    #[default]
    Auto,
    /// `XR_KHR_vulkan_enable2`: eyes drawn into the runtime's swapchains.
    Vulkan,
    /// `XR_MND_headless`: no swapchains; eyes drawn offscreen only.
    Headless,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            mode: ScaleMode::TABLETOP,
            max_frames: None,
            render_every: 1,
            eye_size: None,
            eyes_dir: None,
            deviations: Vec::new(),
            graphics: GraphicsChoice::Auto,
        }
    }
}

/// What a session did (printed as JSON by `mosculp-xr --summary`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct RunSummary {
    /// Runtime name and version.
    pub runtime: String,
    /// System name.
    pub system: String,
    /// Interaction profile of the right hand, once known.
    pub profile: Option<String>,
    /// Session states in the order they came.
    pub states: Vec<String>,
    /// Whether the session ended through STOPPING, `xrEndSession` and EXITING.
    pub ended_cleanly: bool,
    /// Frames run (waited, begun and ended).
    pub frames: u64,
    /// Frames whose eyes were drawn.
    pub rendered_frames: u64,
    /// Mean CPU time per frame outside waiting and eye drawing (input, state, views), ms.
    pub frame_ms: f64,
    /// Mean time to draw both eyes, ms (0 when none were drawn).
    pub eyes_ms: f64,
    /// The adapter that drew the eyes.
    pub adapter: Option<String>,
    /// `vulkan` or `headless`.
    pub graphics: String,
    /// Frames that submitted a projection layer (Vulkan sessions).
    pub layers_submitted: u64,
    /// Model transform at the start, column-major 4x4 (stage metres, Z-up).
    pub initial_model: Vec<f64>,
    /// Model transform at the end.
    pub final_model: Vec<f64>,
    /// Part groups and whether each is shown at the end.
    pub groups: Vec<(String, bool)>,
    /// Names of the parts shown at the end.
    pub visible_parts: Vec<String>,
    /// What the user did: `frame: event`.
    pub events: Vec<String>,
    /// The panel's lines at the end.
    pub panel: Vec<String>,
    /// Eye pictures written.
    pub eye_images: Vec<PathBuf>,
    /// The last drawn eyes: pose (column-major 4x4, Z-up stage) and field of view.
    pub last_eyes: Vec<(Vec<f64>, [f64; 4])>,
    /// The panel in the last drawn eyes, when it was shown: its lines and its quad (centre,
    /// half right, half up; Z-up stage metres, see [`crate::panel::panel_quad`]).
    pub last_panel: Option<(Vec<String>, [[f64; 3]; 3])>,
    /// Panel pictures made (one per change of its lines while shown).
    pub panel_pictures: usize,
}

fn matrix(m: &Similarity3<f64>) -> Vec<f64> {
    m.to_homogeneous().as_slice().to_vec()
}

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

/// The viewer's actions.
struct Actions {
    set: xr::ActionSet,
    hands: [xr::Path; 2],
    grab: xr::Action<bool>,
    pose: xr::Action<xr::Posef>,
    stick: xr::Action<xr::Vector2f>,
    toggle: xr::Action<bool>,
    next_group: xr::Action<bool>,
    switch_set: xr::Action<bool>,
    panel: xr::Action<bool>,
}

impl Actions {
    fn new(instance: &xr::Instance) -> Result<Actions, XrError> {
        let set = instance
            .create_action_set("viewer", "Sculpture viewer", 0)
            .call("xrCreateActionSet")?;
        let hands = [
            instance
                .string_to_path("/user/hand/left")
                .call("xrStringToPath")?,
            instance
                .string_to_path("/user/hand/right")
                .call("xrStringToPath")?,
        ];
        let a = Actions {
            grab: set
                .create_action("grab", "Grab the sculpture", &hands)
                .call("xrCreateAction")?,
            pose: set
                .create_action("hand_pose", "Hand pose", &hands)
                .call("xrCreateAction")?,
            stick: set
                .create_action("step_keys", "Step through key timings", &hands)
                .call("xrCreateAction")?,
            toggle: set
                .create_action("toggle_group", "Show or hide the part group", &[])
                .call("xrCreateAction")?,
            next_group: set
                .create_action("next_group", "Select the next part group", &[])
                .call("xrCreateAction")?,
            switch_set: set
                .create_action("switch_set", "Switch comparison sets", &[])
                .call("xrCreateAction")?,
            panel: set
                .create_action("toggle_panel", "Show or hide the panel", &[])
                .call("xrCreateAction")?,
            hands,
            set,
        };
        a.suggest(instance)?;
        Ok(a)
    }

    fn suggest(&self, instance: &xr::Instance) -> Result<(), XrError> {
        let p = |s: &str| instance.string_to_path(s).call("xrStringToPath");
        let both = |suffix: &str| -> Result<[xr::Path; 2], XrError> {
            Ok([
                p(&format!("/user/hand/left/input/{suffix}"))?,
                p(&format!("/user/hand/right/input/{suffix}"))?,
            ])
        };
        for profile in PROFILES {
            let mut b: Vec<xr::Binding> = Vec::new();
            let pose = both("grip/pose")?;
            let (grab, stick, buttons) = match profile {
                "/interaction_profiles/khr/simple_controller" => (
                    both("select/click")?,
                    None,
                    // toggle, next group, switch set, panel
                    [
                        None,
                        Some(p("/user/hand/right/input/menu/click")?),
                        Some(p("/user/hand/left/input/menu/click")?),
                        None,
                    ],
                ),
                "/interaction_profiles/oculus/touch_controller" => (
                    both("squeeze/value")?,
                    Some(both("thumbstick")?),
                    [
                        Some(p("/user/hand/right/input/a/click")?),
                        Some(p("/user/hand/right/input/b/click")?),
                        Some(p("/user/hand/left/input/x/click")?),
                        Some(p("/user/hand/left/input/y/click")?),
                    ],
                ),
                _ => (
                    both("squeeze/value")?,
                    Some(both("thumbstick")?),
                    [
                        Some(p("/user/hand/right/input/a/click")?),
                        Some(p("/user/hand/right/input/b/click")?),
                        Some(p("/user/hand/left/input/a/click")?),
                        Some(p("/user/hand/left/input/b/click")?),
                    ],
                ),
            };
            for h in 0..2 {
                b.push(xr::Binding::new(&self.pose, pose[h]));
                b.push(xr::Binding::new(&self.grab, grab[h]));
                if let Some(s) = stick {
                    b.push(xr::Binding::new(&self.stick, s[h]));
                }
            }
            let [toggle, next, switch, panel] = buttons;
            for (action, path) in [
                (&self.toggle, toggle),
                (&self.next_group, next),
                (&self.switch_set, switch),
                (&self.panel, panel),
            ] {
                if let Some(path) = path {
                    b.push(xr::Binding::new(action, path));
                }
            }
            instance
                .suggest_interaction_profile_bindings(p(profile)?, &b)
                .call("xrSuggestInteractionProfileBindings")?;
        }
        Ok(())
    }
}

/// Environment variable naming the OpenXR loader library to use instead of the system's
/// `libopenxr_loader.so.1` (for example the one a runtime ships).
pub const LOADER_VARIABLE: &str = "MOSCULP_XR_LOADER";

/// Opens the Khronos OpenXR loader: the library named by [`LOADER_VARIABLE`], else the
/// system's. The loader is opened at run time rather than built in, so the workspace builds
/// with nothing but Rust and a C compiler (the static loader needs cmake and g++), and a
/// machine without OpenXR gets this clear error instead of a failed build.
///
/// # Errors
/// [`XrError::NoLoader`] when the library cannot be opened or lacks the loader's symbols.
pub fn load_entry() -> Result<xr::Entry, XrError> {
    let custom = std::env::var_os(LOADER_VARIABLE).filter(|p| !p.is_empty());
    // SAFETY: the library is the Khronos loader (or one the user named as such), which
    // defines every core OpenXR entry point as the specification requires.
    let loaded = match &custom {
        Some(path) => unsafe { xr::Entry::load_from(std::path::Path::new(path), &()) },
        None => unsafe { xr::Entry::load(&()) },
    };
    loaded.map_err(|e| XrError::NoLoader {
        library: custom.map_or_else(
            || "libopenxr_loader.so.1".to_owned(),
            |p| p.to_string_lossy().into_owned(),
        ),
        detail: e.to_string(),
    })
}

/// Runs the viewer on the active OpenXR runtime until the session ends.
///
/// # Errors
/// [`XrError::NoLoader`] when the OpenXR loader library is missing,
/// [`XrError::NoRuntime`] when no runtime can be loaded (the message names
/// `XR_RUNTIME_JSON` and the runtimes to install), [`XrError::Unsupported`] when the
/// runtime lacks the graphics extension asked for, [`XrError::Vulkan`] when the Vulkan
/// device or a swapchain cannot be set up, [`XrError::Call`] when a call fails,
/// [`XrError::Render`] / [`XrError::Write`] for eye pictures.
pub fn run(scene: &ViewerScene, options: &RunOptions) -> Result<RunSummary, XrError> {
    let no_runtime = |r: xr::sys::Result| XrError::NoRuntime {
        detail: format!("the loader says {r}"),
    };
    let entry = load_entry()?;
    let available = entry.enumerate_extensions().map_err(no_runtime)?;
    let vulkan = match options.graphics {
        GraphicsChoice::Vulkan => true,
        GraphicsChoice::Headless => false,
        GraphicsChoice::Auto => available.khr_vulkan_enable2,
    };
    let mut extensions = xr::ExtensionSet::default();
    let (has, what) = if vulkan {
        extensions.khr_vulkan_enable2 = true;
        (available.khr_vulkan_enable2, "XR_KHR_vulkan_enable2")
    } else {
        extensions.mnd_headless = true;
        (available.mnd_headless, "XR_MND_headless")
    };
    if !has {
        // Name the runtime if it lets us make an instance at all.
        let runtime = entry
            .create_instance(&app_info(), &xr::ExtensionSet::default(), &[], &())
            .and_then(|i| i.properties())
            .map(|p| p.runtime_name)
            .unwrap_or_else(|_| "?".to_owned());
        return Err(XrError::Unsupported {
            runtime,
            what: what.into(),
        });
    }
    let instance = entry
        .create_instance(&app_info(), &extensions, &[], &())
        .map_err(|r| match r {
            xr::sys::Result::ERROR_RUNTIME_UNAVAILABLE
            | xr::sys::Result::ERROR_RUNTIME_FAILURE
            | xr::sys::Result::ERROR_INSTANCE_LOST => no_runtime(r),
            result => XrError::Call {
                call: "xrCreateInstance",
                result,
            },
        })?;
    let props = instance.properties().call("xrGetInstanceProperties")?;
    let system = instance
        .system(xr::FormFactor::HEAD_MOUNTED_DISPLAY)
        .call("xrGetSystem")?;
    let system_props = instance
        .system_properties(system)
        .call("xrGetSystemProperties")?;
    let view_type = xr::ViewConfigurationType::PRIMARY_STEREO;
    let config_views = instance
        .enumerate_view_configuration_views(system, view_type)
        .call("xrEnumerateViewConfigurationViews")?;
    let blend_modes = instance
        .enumerate_environment_blend_modes(system, view_type)
        .call("xrEnumerateEnvironmentBlendModes")?;
    let blend = if blend_modes.contains(&xr::EnvironmentBlendMode::OPAQUE) {
        xr::EnvironmentBlendMode::OPAQUE
    } else {
        *blend_modes.first().ok_or(XrError::Unsupported {
            runtime: props.runtime_name.clone(),
            what: "an environment blend mode".into(),
        })?
    };
    let actions = Actions::new(&instance)?;

    let cx = Context {
        instance: &instance,
        props: &props,
        system_name: system_props.system_name.clone(),
        view_type,
        config_views: &config_views,
        blend,
        actions: &actions,
        scene,
        options,
    };
    if vulkan {
        // SAFETY: the instance has XR_KHR_vulkan_enable2; the device outlives the session
        // (dropped after it, in `drive`'s caller order below).
        let device = unsafe { crate::vulkan::open(&instance, system)? };
        let (session, waiter, stream) =
            unsafe { instance.create_session::<xr::Vulkan>(system, &device.session_info) }
                .call("xrCreateSession")?;
        let size = eye_size(&cx);
        let swapchains = (0..2)
            .map(|_| crate::vulkan::EyeSwapchain::new(&session, &device.renderer, size))
            .collect::<Result<Vec<_>, _>>()?;
        let mut out = VulkanOut {
            renderer: device.renderer.clone(),
            swapchains,
        };
        let summary = drive(&cx, session, waiter, stream, &mut out);
        drop(out);
        drop(device);
        summary
    } else {
        // SAFETY: a headless session has no graphics objects whose lifetime could be violated.
        let (session, waiter, stream) = unsafe {
            instance.create_session::<xr::Headless>(system, &xr::headless::SessionCreateInfo {})
        }
        .call("xrCreateSession")?;
        drive(&cx, session, waiter, stream, &mut HeadlessOut)
    }
}

/// What a session needs from the instance.
struct Context<'a> {
    instance: &'a xr::Instance,
    props: &'a xr::InstanceProperties,
    system_name: String,
    view_type: xr::ViewConfigurationType,
    config_views: &'a [xr::ViewConfigurationView],
    blend: xr::EnvironmentBlendMode,
    actions: &'a Actions,
    scene: &'a ViewerScene,
    options: &'a RunOptions,
}

fn eye_size(cx: &Context<'_>) -> (u32, u32) {
    cx.options.eye_size.unwrap_or_else(|| {
        cx.config_views.first().map_or((512, 512), |v| {
            (
                v.recommended_image_rect_width.max(1),
                v.recommended_image_rect_height.max(1),
            )
        })
    })
}

/// Where the eye pictures go at the end of a frame.
trait Present<G: xr::Graphics> {
    /// The renderer to draw with (`None`: the process's shared one).
    fn renderer(&self) -> Option<Arc<Renderer>>;
    /// `vulkan` or `headless`.
    fn kind(&self) -> &'static str;
    /// Ends the frame, with the pictures of `views` when there are any; returns whether a
    /// layer was submitted.
    fn end(
        &mut self,
        stream: &mut xr::FrameStream<G>,
        stage: &xr::Space,
        time: xr::Time,
        blend: xr::EnvironmentBlendMode,
        views: &[xr::View],
        images: &[RgbaImage],
    ) -> Result<bool, XrError>;
}

struct HeadlessOut;

impl Present<xr::Headless> for HeadlessOut {
    fn renderer(&self) -> Option<Arc<Renderer>> {
        None
    }

    fn kind(&self) -> &'static str {
        "headless"
    }

    fn end(
        &mut self,
        stream: &mut xr::FrameStream<xr::Headless>,
        _stage: &xr::Space,
        time: xr::Time,
        blend: xr::EnvironmentBlendMode,
        _views: &[xr::View],
        _images: &[RgbaImage],
    ) -> Result<bool, XrError> {
        stream.end(time, blend, &[]).call("xrEndFrame")?;
        Ok(false)
    }
}

struct VulkanOut {
    renderer: Arc<Renderer>,
    swapchains: Vec<crate::vulkan::EyeSwapchain>,
}

impl Present<xr::Vulkan> for VulkanOut {
    fn renderer(&self) -> Option<Arc<Renderer>> {
        Some(self.renderer.clone())
    }

    fn kind(&self) -> &'static str {
        "vulkan"
    }

    fn end(
        &mut self,
        stream: &mut xr::FrameStream<xr::Vulkan>,
        stage: &xr::Space,
        time: xr::Time,
        blend: xr::EnvironmentBlendMode,
        views: &[xr::View],
        images: &[RgbaImage],
    ) -> Result<bool, XrError> {
        if images.len() != 2 || views.len() != 2 {
            stream.end(time, blend, &[]).call("xrEndFrame")?;
            return Ok(false);
        }
        for (chain, image) in self.swapchains.iter_mut().zip(images) {
            chain.present(&self.renderer, image)?;
        }
        let projection: Vec<xr::CompositionLayerProjectionView<'_, xr::Vulkan>> = views
            .iter()
            .zip(&self.swapchains)
            .map(|(v, chain)| {
                xr::CompositionLayerProjectionView::new()
                    .pose(v.pose)
                    .fov(v.fov)
                    .sub_image(
                        xr::SwapchainSubImage::new()
                            .swapchain(&chain.swapchain)
                            .image_array_index(0)
                            .image_rect(xr::Rect2Di {
                                offset: xr::Offset2Di { x: 0, y: 0 },
                                extent: xr::Extent2Di {
                                    width: chain.size.0 as i32,
                                    height: chain.size.1 as i32,
                                },
                            }),
                    )
            })
            .collect();
        let layer = xr::CompositionLayerProjection::new()
            .space(stage)
            .views(&projection);
        stream.end(time, blend, &[&layer]).call("xrEndFrame")?;
        Ok(true)
    }
}

/// The session's frame loop, for any kind of graphics.
fn drive<G: xr::Graphics, P: Present<G>>(
    cx: &Context<'_>,
    session: xr::Session<G>,
    mut waiter: xr::FrameWaiter,
    mut stream: xr::FrameStream<G>,
    out: &mut P,
) -> Result<RunSummary, XrError> {
    let Context {
        instance,
        props,
        view_type,
        blend,
        actions,
        scene,
        options,
        ..
    } = *cx;
    session
        .attach_action_sets(&[&actions.set])
        .call("xrAttachSessionActionSets")?;
    let spaces = session
        .enumerate_reference_spaces()
        .call("xrEnumerateReferenceSpaces")?;
    let base_type = if spaces.contains(&xr::ReferenceSpaceType::STAGE) {
        xr::ReferenceSpaceType::STAGE
    } else {
        xr::ReferenceSpaceType::LOCAL
    };
    let stage = session
        .create_reference_space(base_type, xr::Posef::IDENTITY)
        .call("xrCreateReferenceSpace")?;
    let hand_spaces = [
        actions
            .pose
            .create_space(&session, actions.hands[0], xr::Posef::IDENTITY)
            .call("xrCreateActionSpace")?,
        actions
            .pose
            .create_space(&session, actions.hands[1], xr::Posef::IDENTITY)
            .call("xrCreateActionSpace")?,
    ];

    let mut viewer = Viewer::new(scene, options.mode);
    let initial_model = matrix(&viewer.model);
    let (w, h) = eye_size(cx);
    let mut eyes: Option<EyeRenderer> = None;
    let mut summary = RunSummary {
        runtime: format!("{} {}", props.runtime_name, props.runtime_version),
        system: cx.system_name.clone(),
        profile: None,
        states: Vec::new(),
        ended_cleanly: false,
        frames: 0,
        rendered_frames: 0,
        frame_ms: 0.0,
        eyes_ms: 0.0,
        adapter: None,
        graphics: out.kind().to_owned(),
        layers_submitted: 0,
        initial_model,
        final_model: Vec::new(),
        groups: Vec::new(),
        visible_parts: Vec::new(),
        events: Vec::new(),
        panel: Vec::new(),
        eye_images: Vec::new(),
        last_eyes: Vec::new(),
        last_panel: None,
        panel_pictures: 0,
    };
    let mut event_buffer = xr::EventDataBuffer::new();
    let mut running = false;
    let mut ended = false;
    let mut exit_requested = false;
    let mut frame_time = Duration::ZERO;
    let mut eyes_time = Duration::ZERO;
    let mut last_images = Vec::new();
    'frames: loop {
        while let Some(event) = instance.poll_event(&mut event_buffer).call("xrPollEvent")? {
            match event {
                xr::Event::SessionStateChanged(e) => {
                    let state = e.state();
                    summary.states.push(state_name(state));
                    match state {
                        xr::SessionState::READY => {
                            session.begin(view_type).call("xrBeginSession")?;
                            running = true;
                        }
                        xr::SessionState::STOPPING => {
                            session.end().call("xrEndSession")?;
                            running = false;
                            ended = true;
                        }
                        xr::SessionState::EXITING => {
                            summary.ended_cleanly = ended;
                            break 'frames;
                        }
                        xr::SessionState::LOSS_PENDING => break 'frames,
                        _ => {}
                    }
                }
                xr::Event::InstanceLossPending(_) => break 'frames,
                xr::Event::InteractionProfileChanged(_) => {
                    let p = session
                        .current_interaction_profile(actions.hands[1])
                        .call("xrGetCurrentInteractionProfile")?;
                    summary.profile = (p != xr::Path::NULL)
                        .then(|| instance.path_to_string(p).ok())
                        .flatten();
                }
                _ => {}
            }
        }
        if !running {
            std::thread::sleep(Duration::from_millis(5));
            continue;
        }
        let frame_state = waiter.wait().call("xrWaitFrame")?;
        let started = Instant::now();
        stream.begin().call("xrBeginFrame")?;
        let time = frame_state.predicted_display_time;

        session
            .sync_actions(&[xr::ActiveActionSet::new(&actions.set)])
            .call("xrSyncActions")?;
        let mut input = FrameInput::default();
        for (hand, (&path, space)) in actions.hands.iter().zip(&hand_spaces).enumerate() {
            let grab = actions
                .grab
                .state(&session, path)
                .call("xrGetActionStateBoolean")?;
            let stick = actions
                .stick
                .state(&session, path)
                .call("xrGetActionStateVector2f")?;
            let loc = space.locate(&stage, time).call("xrLocateSpace")?;
            let valid =
                xr::SpaceLocationFlags::POSITION_VALID | xr::SpaceLocationFlags::ORIENTATION_VALID;
            input.hands[hand].pose = loc
                .location_flags
                .contains(valid)
                .then(|| pose_from_sys(&loc.pose));
            input.hands[hand].grab = grab.is_active && grab.current_state;
            if stick.is_active {
                input.hands[hand].thumbstick = Vector2::new(
                    f64::from(stick.current_state.x),
                    f64::from(stick.current_state.y),
                );
            }
        }
        let button = |a: &xr::Action<bool>| -> Result<bool, XrError> {
            let s = a
                .state(&session, xr::Path::NULL)
                .call("xrGetActionStateBoolean")?;
            Ok(s.is_active && s.current_state)
        };
        input.toggle_group = button(&actions.toggle)?;
        input.next_group = button(&actions.next_group)?;
        input.switch_set = button(&actions.switch_set)?;
        input.toggle_panel = button(&actions.panel)?;
        viewer.update(&input);

        let draw = options.render_every > 0
            && frame_state.should_render
            && summary.frames % options.render_every == 0;
        let mut eye_views = Vec::new();
        let mut xr_views = Vec::new();
        if frame_state.should_render {
            let (flags, views) = session
                .locate_views(view_type, time, &stage)
                .call("xrLocateViews")?;
            let valid = xr::ViewStateFlags::POSITION_VALID | xr::ViewStateFlags::ORIENTATION_VALID;
            if flags.contains(valid) {
                eye_views = views
                    .iter()
                    .map(|v| EyeView {
                        pose: pose_from_sys(&v.pose),
                        fov: [
                            v.fov.angle_left,
                            v.fov.angle_right,
                            v.fov.angle_up,
                            v.fov.angle_down,
                        ]
                        .map(f64::from),
                    })
                    .collect();
                xr_views = views;
            }
        }
        let visible = viewer.visible_parts(scene);
        // The eye cameras (the per-frame CPU work of drawing, short of the rasteriser).
        let aspect = w as f64 / h as f64;
        let _cameras: Vec<_> = eye_views
            .iter()
            .map(|e| eye_camera(e, &viewer.model, aspect))
            .collect();
        frame_time += started.elapsed();
        let mut images = Vec::new();
        if draw && !eye_views.is_empty() {
            let t0 = Instant::now();
            let renderer = match &mut eyes {
                Some(r) => r,
                None => {
                    let style = mosculp::render::Style::default();
                    let r = match out.renderer() {
                        Some(renderer) => EyeRenderer::with_renderer(renderer, w, h, style),
                        None => EyeRenderer::new(w, h, style).map_err(XrError::Render)?,
                    };
                    summary.adapter = Some(r.adapter().to_owned());
                    eyes.insert(r)
                }
            };
            // The panel's lines are made only on drawn frames; its picture only when they
            // change.
            let panel = viewer.panel_visible.then(|| {
                let lines = panel_lines(scene, &viewer, &options.deviations);
                let size = renderer.panel_picture(&lines);
                let n = eye_views.len().max(1) as f64;
                let head = nalgebra::Point3::from(
                    eye_views
                        .iter()
                        .map(|e| e.pose.translation.vector)
                        .sum::<nalgebra::Vector3<f64>>()
                        / n,
                );
                let forward = eye_views[0].pose.rotation * nalgebra::Vector3::y();
                let quad = panel_quad(input.hands[0].pose.as_ref(), &head, &forward, size);
                (lines, quad)
            });
            images = renderer
                .render_with_panel(
                    scene,
                    &visible,
                    &viewer.model,
                    &eye_views,
                    panel.as_ref().map(|p| &p.1),
                )
                .map_err(XrError::Render)?;
            summary.panel_pictures = renderer.panel_pictures;
            summary.last_panel = panel.map(|(lines, quad)| (lines, quad.to_arrays()));
            eyes_time += t0.elapsed();
            summary.rendered_frames += 1;
            summary.last_eyes = eye_views
                .iter()
                .map(|e| (e.pose.to_homogeneous().as_slice().to_vec(), e.fov))
                .collect();
            if let Some(dir) = &options.eyes_dir {
                if summary.rendered_frames == 1 {
                    save_eyes(dir, "first", &images, &mut summary.eye_images)?;
                }
                last_images = images.clone();
            }
        }
        if out.end(&mut stream, &stage, time, blend, &xr_views, &images)? {
            summary.layers_submitted += 1;
        }
        summary.frames += 1;
        if !exit_requested && options.max_frames.is_some_and(|m| summary.frames >= m) {
            session.request_exit().call("xrRequestExitSession")?;
            exit_requested = true;
        }
    }
    if let Some(dir) = &options.eyes_dir {
        save_eyes(dir, "last", &last_images, &mut summary.eye_images)?;
    }
    let frames = summary.frames.max(1) as f64;
    summary.frame_ms = frame_time.as_secs_f64() * 1000.0 / frames;
    summary.eyes_ms = if summary.rendered_frames > 0 {
        eyes_time.as_secs_f64() * 1000.0 / summary.rendered_frames as f64
    } else {
        0.0
    };
    summary.final_model = matrix(&viewer.model);
    summary.groups = scene
        .groups
        .iter()
        .cloned()
        .zip(viewer.group_visible.iter().copied())
        .collect();
    summary.visible_parts = viewer
        .visible_parts(scene)
        .into_iter()
        .map(|i| scene.parts[i].part.name.clone())
        .collect();
    summary.events = viewer
        .events
        .iter()
        .map(|(f, e)| format!("{f}: {}", describe(scene, e)))
        .collect();
    summary.panel = panel_lines(scene, &viewer, &options.deviations);
    Ok(summary)
}

fn app_info() -> xr::ApplicationInfo<'static> {
    xr::ApplicationInfo {
        application_name: "mosculp-xr",
        application_version: 1,
        engine_name: "mosculp",
        engine_version: 1,
        api_version: xr::Version::new(1, 0, 0),
    }
}

fn save_eyes(
    dir: &std::path::Path,
    tag: &str,
    images: &[mosculp::render::RgbaImage],
    out: &mut Vec<PathBuf>,
) -> Result<(), XrError> {
    std::fs::create_dir_all(dir).map_err(|e| XrError::Write {
        path: dir.to_path_buf(),
        detail: e.to_string(),
    })?;
    for (i, image) in images.iter().enumerate() {
        let eye = if i == 0 { "left" } else { "right" };
        let path = dir.join(format!("{tag}-{eye}.png"));
        image.save(&path).map_err(|e| XrError::Write {
            path: path.clone(),
            detail: e.to_string(),
        })?;
        out.push(path);
    }
    Ok(())
}

fn describe(scene: &ViewerScene, e: &ViewerEvent) -> String {
    let group = |g: &usize| scene.groups.get(*g).cloned().unwrap_or_default();
    match e {
        ViewerEvent::GrabStarted(h) => format!("grab {}", if *h == 0 { "left" } else { "right" }),
        ViewerEvent::TwoHandStarted => "two-hand grab".into(),
        ViewerEvent::Released => "released".into(),
        ViewerEvent::GroupToggled(g, shown) => {
            format!("{} {}", group(g), if *shown { "shown" } else { "hidden" })
        }
        ViewerEvent::GroupSelected(g) => format!("selected {}", group(g)),
        ViewerEvent::KeySelected(k) => match k.and_then(|k| scene.keys.get(k)) {
            Some(t) => format!("key {}", t.label),
            None => "all keys".into(),
        },
        ViewerEvent::SetShown(v) => format!("comparison {v:?}"),
        ViewerEvent::PanelShown(s) => format!("panel {}", if *s { "shown" } else { "hidden" }),
    }
}
