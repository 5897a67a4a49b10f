//! Swapchains of real `VkImage`s (Vulkan sessions; headless ones have no formats).

use std::collections::VecDeque;

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::{count_out, entry_points, fill};
use crate::state::{with_entry, with_rt, SwapchainSt};
use crate::vulkan::memory_type;

entry_points! {
    fn swapchain_formats(session: sys::Session, cap: u32, count: *mut u32, out: *mut i64) {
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

    fn create_swapchain(session: sys::Session, info: *const sys::SwapchainCreateInfo,
        out: *mut sys::Swapchain) {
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

    fn destroy_swapchain(swapchain: sys::Swapchain) {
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

    fn swapchain_images(swapchain: sys::Swapchain, cap: u32, count: *mut u32,
        out: *mut sys::SwapchainImageBaseHeader) {
        use ash::vk::Handle as _;
        with_entry(swapchain.into_raw(), |rt| &mut rt.swapchains, |sc| {
            if let Some(r) = count_out(cap, count, sc.images.len()) {
                return r;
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

    fn acquire_image(swapchain: sys::Swapchain, _info: *const sys::SwapchainImageAcquireInfo,
        index: *mut u32) {
        with_entry(swapchain.into_raw(), |rt| &mut rt.swapchains, |sc| {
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

    fn wait_image(swapchain: sys::Swapchain, _info: *const sys::SwapchainImageWaitInfo) {
        with_entry(swapchain.into_raw(), |rt| &mut rt.swapchains, |sc| {
            if sc.acquired.is_empty() {
                return sys::Result::ERROR_CALL_ORDER_INVALID;
            }
            sys::Result::SUCCESS
        })
    }

    fn release_image(swapchain: sys::Swapchain, _info: *const sys::SwapchainImageReleaseInfo) {
        with_entry(swapchain.into_raw(), |rt| &mut rt.swapchains, |sc| {
            match sc.acquired.pop_front() {
                Some(i) => {
                    sc.released = Some(i);
                    sys::Result::SUCCESS
                }
                None => sys::Result::ERROR_CALL_ORDER_INVALID,
            }
        })
    }
}
