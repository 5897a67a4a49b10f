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

macro_rules! functions {
    ($name:expr, $out:expr, { $($xr:literal => $f:path as $ty:ident),* $(,)? }) => {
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

entry_points! {
    fn get_instance_proc_addr(_instance: sys::Instance, name: *const c_char,
        out: *mut Option<pfn::VoidFunction>) {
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
            "xrResultToString" => name_to_string::<sys::Result> as ResultToString,
            "xrStructureTypeToString" => name_to_string::<sys::StructureType> as StructureTypeToString,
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
            "xrGetActionStateBoolean" => action_state::<sys::ActionStateBoolean> as GetActionStateBoolean,
            "xrGetActionStateFloat" => action_state::<sys::ActionStateFloat> as GetActionStateFloat,
            "xrGetActionStateVector2f" => action_state::<sys::ActionStateVector2f> as GetActionStateVector2f,
            "xrGetActionStatePose" => action_state::<sys::ActionStatePose> as GetActionStatePose,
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
}
