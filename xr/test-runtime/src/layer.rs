//! A submitted projection layer checked and its images read back (and captured).

use openxr_sys as sys;
use sys::Handle;

use crate::state::Rt;
use crate::vulkan::read_image;

/// Checks a submitted projection layer and reads its images back.
pub(crate) unsafe fn take_layer(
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
