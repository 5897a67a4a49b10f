//! XR_KHR_vulkan_enable2: the application's Vulkan instance and device made on the first
//! physical device, and images read back.

use std::ffi::CStr;

use openxr_sys as sys;

use crate::ffi::entry_points;
use crate::state::{with_rt, Rt, VkSt};

pub(crate) fn memory_type(
    props: &ash::vk::PhysicalDeviceMemoryProperties,
    bits: u32,
    want: ash::vk::MemoryPropertyFlags,
) -> Option<u32> {
    (0..props.memory_type_count).find(|&i| {
        bits & (1 << i) != 0 && props.memory_types[i as usize].property_flags.contains(want)
    })
}

entry_points! {
    fn vk_requirements(_instance: sys::Instance, _system: sys::SystemId,
        out: *mut sys::GraphicsRequirementsVulkanKHR) {
        (*out).min_api_version_supported = sys::Version::new(1, 0, 0);
        (*out).max_api_version_supported = sys::Version::new(1, 3, 0);
        sys::Result::SUCCESS
    }

    fn vk_create_instance(_instance: sys::Instance, info: *const sys::VulkanInstanceCreateInfoKHR,
        out: *mut sys::platform::VkInstance, vk_result: *mut sys::platform::VkResult) {
        use ash::vk;
        let info = &*info;
        let gipa = info.pfn_get_instance_proc_addr;
        let f = match vk_function(gipa, || Ok(std::ptr::null()), c"vkCreateInstance") {
            Ok(f) => f,
            Err(r) => return r,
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
}

/// The Vulkan function `name` through the application's `vkGetInstanceProcAddr` (`gipa`),
/// of the instance `instance` gives (null for a global function). `Err` is what the OpenXR
/// call returns: no `gipa`, no instance, or no such function.
unsafe fn vk_function(
    gipa: Option<sys::platform::VkGetInstanceProcAddr>,
    instance: impl FnOnce() -> Result<sys::platform::VkInstance, sys::Result>,
    name: &CStr,
) -> Result<unsafe extern "system" fn(), sys::Result> {
    let gipa = gipa.ok_or(sys::Result::ERROR_VALIDATION_FAILURE)?;
    gipa(instance()?, name.as_ptr()).ok_or(sys::Result::ERROR_RUNTIME_FAILURE)
}

/// The Vulkan instance functions of `instance` (loaded from the system's libvulkan).
pub(crate) fn vk_instance(
    rt: &mut Rt,
    instance: sys::platform::VkInstance,
) -> Option<ash::Instance> {
    use ash::vk::Handle as _;
    if rt.vk_entry.is_none() {
        rt.vk_entry = unsafe { ash::Entry::load() }.ok();
    }
    let entry = rt.vk_entry.as_ref()?;
    let handle = ash::vk::Instance::from_raw(instance as usize as u64);
    Some(unsafe { ash::Instance::load(entry.static_fn(), handle) })
}

entry_points! {
    fn vk_graphics_device(_instance: sys::Instance,
        info: *const sys::VulkanGraphicsDeviceGetInfoKHR,
        out: *mut sys::platform::VkPhysicalDevice) {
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

    fn vk_create_device(_instance: sys::Instance, info: *const sys::VulkanDeviceCreateInfoKHR,
        out: *mut sys::platform::VkDevice, vk_result: *mut sys::platform::VkResult) {
        use ash::vk;
        let info = &*info;
        // vkCreateDevice is an instance-level function: found through the instance made by
        // xrCreateVulkanInstanceKHR.
        let instance = || match with_rt(|rt| rt.vk_app_instance) {
            0 => Err(sys::Result::ERROR_CALL_ORDER_INVALID),
            instance => Ok(instance as _),
        };
        let f = match vk_function(info.pfn_get_instance_proc_addr, instance, c"vkCreateDevice") {
            Ok(f) => f,
            Err(r) => return r,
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
}

/// The session's view of the application's device.
pub(crate) unsafe fn vk_session(rt: &mut Rt, b: &sys::GraphicsBindingVulkanKHR) -> Option<VkSt> {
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
pub(crate) unsafe fn read_image(
    v: &VkSt,
    image: ash::vk::Image,
    (w, h): (u32, u32),
) -> Option<Vec<u8>> {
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
