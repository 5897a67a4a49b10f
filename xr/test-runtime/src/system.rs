//! The one head-mounted system: its properties, stereo view configuration and blend mode.

use openxr_sys as sys;

use crate::ffi::{count_out, entry_points, fill, put_str};

pub(crate) const SYSTEM_ID: u64 = 1;

entry_points! {
    fn get_system(_instance: sys::Instance, info: *const sys::SystemGetInfo,
        system: *mut sys::SystemId) {
        if (*info).form_factor != sys::FormFactor::HEAD_MOUNTED_DISPLAY {
            return sys::Result::ERROR_FORM_FACTOR_UNAVAILABLE;
        }
        *system = sys::SystemId::from_raw(SYSTEM_ID);
        sys::Result::SUCCESS
    }

    fn system_properties(_instance: sys::Instance, system: sys::SystemId,
        props: *mut sys::SystemProperties) {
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

    fn view_configurations(_instance: sys::Instance, _system: sys::SystemId, cap: u32,
        count: *mut u32, out: *mut sys::ViewConfigurationType) {
        fill(
            cap,
            count,
            out,
            &[sys::ViewConfigurationType::PRIMARY_STEREO],
        )
    }

    fn view_configuration_properties(_instance: sys::Instance, _system: sys::SystemId,
        ty: sys::ViewConfigurationType, props: *mut sys::ViewConfigurationProperties) {
        if ty != sys::ViewConfigurationType::PRIMARY_STEREO {
            return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
        }
        (*props).view_configuration_type = ty;
        (*props).fov_mutable = false.into();
        sys::Result::SUCCESS
    }

    fn view_configuration_views(_instance: sys::Instance, _system: sys::SystemId,
        ty: sys::ViewConfigurationType, cap: u32, count: *mut u32,
        out: *mut sys::ViewConfigurationView) {
        if ty != sys::ViewConfigurationType::PRIMARY_STEREO {
            return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
        }
        if let Some(r) = count_out(cap, count, 2) {
            return r;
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

    fn blend_modes(_instance: sys::Instance, _system: sys::SystemId,
        _ty: sys::ViewConfigurationType, cap: u32, count: *mut u32,
        out: *mut sys::EnvironmentBlendMode) {
        fill(cap, count, out, &[sys::EnvironmentBlendMode::OPAQUE])
    }
}
