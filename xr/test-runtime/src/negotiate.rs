//! Loader negotiation and the table of the functions this runtime implements.

use std::ffi::c_char;

use openxr_sys as sys;
use sys::pfn;

use crate::action_state::action_state;
use crate::actions::{
    attach_action_sets, bound_sources, create_action, create_action_set, current_profile,
    destroy_action, destroy_action_set, localized_name, suggest_bindings, sync_actions,
};
use crate::ffi::{cstr, entry_points};
use crate::frames::{begin_frame, end_frame, poll_event, wait_frame};
use crate::haptics::{apply_haptics, stop_haptics};
use crate::instance::{
    api_layers, create_instance, destroy_instance, enumerate_extensions, instance_properties,
    name_to_string,
};
use crate::paths::{path_to_string, string_to_path};
use crate::session::{begin_session, create_session, destroy_session, end_session, request_exit};
use crate::spaces::{
    bounds_rect, create_action_space, create_reference_space, destroy_space, locate_space,
    locate_views, reference_spaces,
};
use crate::swapchain::{
    acquire_image, create_swapchain, destroy_swapchain, release_image, swapchain_formats,
    swapchain_images, wait_image,
};
use crate::system::{
    blend_modes, get_system, system_properties, view_configuration_properties,
    view_configuration_views, view_configurations,
};
use crate::vulkan::{vk_create_device, vk_create_instance, vk_graphics_device, vk_requirements};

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

/// The function table: `Type => function` hands out `function` (of type `pfn::Type`) for the
/// name `xrType`, the one name OpenXR gives a function of that type.
macro_rules! functions {
    ($name:expr, $out:expr, { $($ty:ident => $f:path),* $(,)? }) => {
        match $name {
            $(concat!("xr", stringify!($ty)) => {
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

entry_points! {
    fn get_instance_proc_addr(_instance: sys::Instance, name: *const c_char,
        out: *mut Option<pfn::VoidFunction>) {
        if name.is_null() || out.is_null() {
            return sys::Result::ERROR_VALIDATION_FAILURE;
        }
        let name = cstr(name);
        functions!(name.as_str(), out, {
            GetInstanceProcAddr => get_instance_proc_addr,
            EnumerateInstanceExtensionProperties => enumerate_extensions,
            CreateInstance => create_instance,
            DestroyInstance => destroy_instance,
            GetInstanceProperties => instance_properties,
            GetSystem => get_system,
            GetSystemProperties => system_properties,
            EnumerateViewConfigurations => view_configurations,
            GetViewConfigurationProperties => view_configuration_properties,
            EnumerateViewConfigurationViews => view_configuration_views,
            EnumerateEnvironmentBlendModes => blend_modes,
            StringToPath => string_to_path,
            PathToString => path_to_string,
            CreateActionSet => create_action_set,
            DestroyActionSet => destroy_action_set,
            CreateAction => create_action,
            DestroyAction => destroy_action,
            SuggestInteractionProfileBindings => suggest_bindings,
            AttachSessionActionSets => attach_action_sets,
            GetCurrentInteractionProfile => current_profile,
            SyncActions => sync_actions,
            CreateSession => create_session,
            DestroySession => destroy_session,
            BeginSession => begin_session,
            EndSession => end_session,
            RequestExitSession => request_exit,
            EnumerateReferenceSpaces => reference_spaces,
            CreateReferenceSpace => create_reference_space,
            CreateActionSpace => create_action_space,
            DestroySpace => destroy_space,
            LocateSpace => locate_space,
            PollEvent => poll_event,
            WaitFrame => wait_frame,
            BeginFrame => begin_frame,
            EndFrame => end_frame,
            LocateViews => locate_views,
            EnumerateApiLayerProperties => api_layers,
            EnumerateSwapchainFormats => swapchain_formats,
            CreateSwapchain => create_swapchain,
            DestroySwapchain => destroy_swapchain,
            EnumerateSwapchainImages => swapchain_images,
            AcquireSwapchainImage => acquire_image,
            WaitSwapchainImage => wait_image,
            ReleaseSwapchainImage => release_image,
            ApplyHapticFeedback => apply_haptics,
            StopHapticFeedback => stop_haptics,
            GetReferenceSpaceBoundsRect => bounds_rect,
            EnumerateBoundSourcesForAction => bound_sources,
            GetInputSourceLocalizedName => localized_name,
            GetVulkanGraphicsRequirements2KHR => vk_requirements,
            CreateVulkanInstanceKHR => vk_create_instance,
            GetVulkanGraphicsDevice2KHR => vk_graphics_device,
            CreateVulkanDeviceKHR => vk_create_device,
            // The generic ones: one instantiation a name.
            ResultToString => name_to_string::<sys::Result>,
            StructureTypeToString => name_to_string::<sys::StructureType>,
            GetActionStateBoolean => action_state::<sys::ActionStateBoolean>,
            GetActionStateFloat => action_state::<sys::ActionStateFloat>,
            GetActionStateVector2f => action_state::<sys::ActionStateVector2f>,
            GetActionStatePose => action_state::<sys::ActionStatePose>,
        })
    }
}
