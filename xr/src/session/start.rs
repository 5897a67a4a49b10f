//! [`run`]: the instance with the graphics extension asked for, the head-mounted system,
//! its views and blend mode, then a Vulkan or a headless session driven by
//! [`super::frame_loop::drive`].

use openxr as xr;

use super::actions::Actions;
use super::context::{eye_size, Context};
use super::frame_loop::drive;
use super::loader::load_entry;
use super::options::{GraphicsChoice, RunOptions};
use super::present::{HeadlessOut, VulkanOut};
use super::summary::RunSummary;
use crate::error::{Call, XrError};
use crate::scene::ViewerScene;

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
    let entry = load_entry()?;
    let (instance, vulkan) = create_instance(&entry, options.graphics)?;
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
        run_vulkan(&cx, system)
    } else {
        run_headless(&cx, system)
    }
}

/// [`XrError::NoRuntime`] with what the loader said.
fn no_runtime(r: xr::sys::Result) -> XrError {
    XrError::NoRuntime {
        detail: format!("the loader says {r}"),
    }
}

/// The instance with the graphics extension `graphics` asks for, and whether that is
/// Vulkan (else headless).
fn create_instance(
    entry: &xr::Entry,
    graphics: GraphicsChoice,
) -> Result<(xr::Instance, bool), XrError> {
    let available = entry.enumerate_extensions().map_err(no_runtime)?;
    let vulkan = match graphics {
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
    Ok((instance, vulkan))
}

/// A Vulkan session on the device the runtime asks for, eyes into its swapchains.
fn run_vulkan(cx: &Context<'_>, system: xr::SystemId) -> Result<RunSummary, XrError> {
    let instance = cx.instance;
    // SAFETY: the instance has XR_KHR_vulkan_enable2; the device outlives the session
    // (dropped after it, in `drive`'s caller order below).
    let device = unsafe { crate::vulkan::open(instance, system)? };
    let (session, waiter, stream) =
        unsafe { instance.create_session::<xr::Vulkan>(system, &device.session_info) }
            .call("xrCreateSession")?;
    let size = eye_size(cx);
    let swapchains = (0..2)
        .map(|_| crate::vulkan::EyeSwapchain::new(&session, &device.renderer, size))
        .collect::<Result<Vec<_>, _>>()?;
    let mut out = VulkanOut {
        renderer: device.renderer.clone(),
        swapchains,
    };
    let summary = drive(cx, session, waiter, stream, &mut out);
    drop(out);
    drop(device);
    summary
}

/// A headless session: eyes drawn offscreen only.
fn run_headless(cx: &Context<'_>, system: xr::SystemId) -> Result<RunSummary, XrError> {
    // SAFETY: a headless session has no graphics objects whose lifetime could be violated.
    let (session, waiter, stream) = unsafe {
        cx.instance
            .create_session::<xr::Headless>(system, &xr::headless::SessionCreateInfo {})
    }
    .call("xrCreateSession")?;
    drive(cx, session, waiter, stream, &mut HeadlessOut)
}

/// The application as the runtime sees it.
fn app_info() -> xr::ApplicationInfo<'static> {
    xr::ApplicationInfo {
        application_name: "mosculp-xr",
        application_version: 1,
        engine_name: "mosculp",
        engine_version: 1,
        api_version: xr::Version::new(1, 0, 0),
    }
}
