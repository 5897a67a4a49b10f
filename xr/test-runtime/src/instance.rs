//! The instance: extensions, creation (reading the script), properties, names of results
//! and structure types, API layers (none).

use std::ffi::c_char;

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::{count_out, cstr, entry_points, fill, put_str};
use crate::script::Script;
use crate::state::{log, with_rt, Rt};

pub(crate) const RUNTIME_NAME: &str = "mosculp test runtime";

entry_points! {
    fn enumerate_extensions(layer: *const c_char, cap: u32, count: *mut u32,
        out: *mut sys::ExtensionProperties) {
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
        if let Some(r) = count_out(cap, count, exts.len()) {
            return r;
        }
        for (i, (name, version)) in exts.iter().enumerate() {
            let p = &mut *out.add(i);
            put_str(&mut p.extension_name, name);
            p.extension_version = *version;
        }
        sys::Result::SUCCESS
    }

    fn create_instance(info: *const sys::InstanceCreateInfo, instance: *mut sys::Instance) {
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

    fn destroy_instance(instance: sys::Instance) {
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

    fn instance_properties(_instance: sys::Instance, props: *mut sys::InstanceProperties) {
        let p = &mut *props;
        p.runtime_version = sys::Version::new(0, 1, 0);
        put_str(&mut p.runtime_name, RUNTIME_NAME);
        sys::Result::SUCCESS
    }
}

/// An enumeration OpenXR names in a buffer of a fixed size.
pub(crate) trait Named: std::fmt::Debug {
    /// What its names start with.
    const PREFIX: &'static str;
    /// The buffer's size, with the terminating NUL.
    const SIZE: usize;
}

impl Named for sys::Result {
    const PREFIX: &'static str = "XR_";
    const SIZE: usize = sys::MAX_RESULT_STRING_SIZE;
}

impl Named for sys::StructureType {
    const PREFIX: &'static str = "XR_TYPE_";
    const SIZE: usize = sys::MAX_STRUCTURE_NAME_SIZE;
}

/// `xrResultToString` and `xrStructureTypeToString`: the name of `value`.
pub(crate) unsafe extern "system" fn name_to_string<V: Named>(
    _instance: sys::Instance,
    value: V,
    buffer: *mut c_char,
) -> sys::Result {
    let s = format!("{}{value:?}", V::PREFIX);
    put_str(std::slice::from_raw_parts_mut(buffer, V::SIZE), &s);
    sys::Result::SUCCESS
}

entry_points! {
    fn api_layers(cap: u32, count: *mut u32, out: *mut sys::ApiLayerProperties) {
        fill(cap, count, out, &[])
    }
}
