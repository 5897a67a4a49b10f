//! Vulkan sessions (`XR_KHR_vulkan_enable2`): the runtime makes the Vulkan instance and
//! device (so they are the ones the headset needs), wgpu 30's Vulkan backend is built on
//! them (`wgpu-hal` `from_raw`), `mosculp::render`'s [`Renderer`] draws on that device, and
//! each eye's picture goes into a swapchain image wrapped as a wgpu texture.

use std::sync::Arc;

use ash::vk;
use ash::vk::Handle as _;
use mosculp::render::{Renderer, RgbaImage};
use openxr as xr;
use wgpu::hal;

use crate::error::XrError;

fn failed(what: &str, detail: impl std::fmt::Display) -> XrError {
    XrError::Vulkan(format!("{what}: {detail}"))
}

/// The device the runtime asked for, with the renderer on it.
pub struct VulkanDevice {
    /// The renderer, drawing on the runtime's device.
    pub renderer: Arc<Renderer>,
    /// What the session needs to know about the device.
    pub session_info: xr::vulkan::SessionCreateInfo,
}

/// Makes the Vulkan instance and device through the runtime and wgpu on them.
///
/// # Safety
/// `instance` must have `XR_KHR_vulkan_enable2` enabled.
pub unsafe fn open(instance: &xr::Instance, system: xr::SystemId) -> Result<VulkanDevice, XrError> {
    let req = instance
        .graphics_requirements::<xr::Vulkan>(system)
        .map_err(|r| failed("xrGetVulkanGraphicsRequirements2KHR", r))?;
    let entry = unsafe { ash::Entry::load() }.map_err(|e| failed("loading libvulkan", e))?;
    let api_version = api_version(&entry, &req)?;
    let gipa = entry.static_fn().get_instance_proc_addr;
    // SAFETY: ash's and OpenXR's vkGetInstanceProcAddr types are the same C signature.
    let gipa_xr: xr::sys::platform::VkGetInstanceProcAddr = unsafe { std::mem::transmute(gipa) };
    let (raw_instance, ash_instance, hal_instance) =
        unsafe { create_instance(instance, system, entry, gipa_xr, api_version)? };
    let raw_phd = unsafe { instance.vulkan_graphics_device(system, raw_instance) }
        .map_err(|r| failed("xrGetVulkanGraphicsDevice2KHR", r))?;
    let phd = vk::PhysicalDevice::from_raw(raw_phd as u64);
    let exposed = hal_instance
        .expose_adapter(phd)
        .ok_or_else(|| failed("wgpu adapter", "the runtime's device is not usable by wgpu"))?;
    let family = unsafe { ash_instance.get_physical_device_queue_family_properties(phd) }
        .iter()
        .position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS))
        .ok_or_else(|| failed("queue family", "no graphics queue"))? as u32;
    let dev_extensions = exposed.adapter.required_device_extensions(FEATURES);
    let device = RuntimeDevice {
        system,
        gipa: gipa_xr,
        physical: raw_phd,
        family,
    };
    let raw_device = unsafe { create_device(instance, &device, &exposed, &dev_extensions)? };
    let ash_device = unsafe {
        ash::Device::load(
            ash_instance.fp_v1_0(),
            vk::Device::from_raw(raw_device as u64),
        )
    };
    let renderer =
        unsafe { wgpu_renderer(hal_instance, exposed, ash_device, &dev_extensions, family)? };
    Ok(VulkanDevice {
        renderer: Arc::new(renderer),
        session_info: xr::vulkan::SessionCreateInfo {
            instance: raw_instance,
            physical_device: raw_phd,
            device: raw_device,
            queue_family_index: family,
            queue_index: 0,
        },
    })
}

/// The wgpu features asked of the device: none beyond the defaults.
const FEATURES: wgpu::Features = wgpu::Features::empty();

/// The newest Vulkan up to 1.3 that the loader and the runtime take (wgpu uses 1.2's
/// timeline semaphores when they are there); at least 1.1.
fn api_version(entry: &ash::Entry, req: &xr::vulkan::Requirements) -> Result<u32, XrError> {
    let loader = unsafe { entry.try_enumerate_instance_version() }
        .ok()
        .flatten()
        .unwrap_or(vk::API_VERSION_1_0);
    let max = req.max_api_version_supported;
    let runtime_max = vk::make_api_version(0, u32::from(max.major()), u32::from(max.minor()), 0);
    let api_version = loader.min(runtime_max).min(vk::API_VERSION_1_3);
    let want = xr::Version::new(
        vk::api_version_major(api_version) as u16,
        vk::api_version_minor(api_version) as u16,
        0,
    );
    if req.min_api_version_supported > want || api_version < vk::API_VERSION_1_1 {
        return Err(failed(
            "Vulkan version",
            format!(
                "runtime wants {}..{}",
                req.min_api_version_supported, req.max_api_version_supported
            ),
        ));
    }
    Ok(api_version)
}

/// The Vulkan instance made through the runtime (`xrCreateVulkanInstanceKHR`) with the
/// extensions wgpu wants: its raw handle, ash's functions on it and wgpu-hal on it.
///
/// # Safety
/// `instance` must have `XR_KHR_vulkan_enable2` enabled; `gipa` is `entry`'s
/// `vkGetInstanceProcAddr`.
unsafe fn create_instance(
    instance: &xr::Instance,
    system: xr::SystemId,
    entry: ash::Entry,
    gipa: xr::sys::platform::VkGetInstanceProcAddr,
    api_version: u32,
) -> Result<
    (
        xr::sys::platform::VkInstance,
        ash::Instance,
        hal::vulkan::Instance,
    ),
    XrError,
> {
    let flags = wgpu::InstanceFlags::empty();
    let extensions = hal::vulkan::Instance::desired_extensions(&entry, api_version, flags)
        .map_err(|e| failed("Vulkan instance extensions", e))?;
    let ext_ptrs: Vec<*const i8> = extensions.iter().map(|e| e.as_ptr()).collect();
    let app = vk::ApplicationInfo::default()
        .application_name(c"mosculp-xr")
        .engine_name(c"mosculp")
        .api_version(api_version);
    let create = vk::InstanceCreateInfo::default()
        .application_info(&app)
        .enabled_extension_names(&ext_ptrs);
    let raw_instance =
        unsafe { instance.create_vulkan_instance(system, gipa, &create as *const _ as *const _) }
            .map_err(|r| failed("xrCreateVulkanInstanceKHR", r))?
            .map_err(|r| failed("vkCreateInstance", vk::Result::from_raw(r)))?;
    let vk_instance = vk::Instance::from_raw(raw_instance as u64);
    let ash_instance = unsafe { ash::Instance::load(entry.static_fn(), vk_instance) };
    let hal_instance = unsafe {
        hal::vulkan::Instance::from_raw(
            entry,
            ash_instance.clone(),
            api_version,
            0,
            None,
            extensions,
            flags,
            wgpu::MemoryBudgetThresholds::default(),
            false,
            None,
        )
    }
    .map_err(|e| failed("wgpu on the Vulkan instance", e))?;
    Ok((raw_instance, ash_instance, hal_instance))
}

/// The runtime's physical device and what making a device on it needs.
struct RuntimeDevice {
    /// The system the device is for.
    system: xr::SystemId,
    /// `vkGetInstanceProcAddr`.
    gipa: xr::sys::platform::VkGetInstanceProcAddr,
    /// The physical device the runtime asked for.
    physical: xr::sys::platform::VkPhysicalDevice,
    /// The graphics queue family.
    family: u32,
}

/// The Vulkan device made through the runtime (`xrCreateVulkanDeviceKHR`) with one graphics
/// queue and the extensions and features wgpu wants.
///
/// # Safety
/// `instance` must have `XR_KHR_vulkan_enable2` enabled; `exposed` is wgpu-hal's adapter
/// on `device.physical`.
unsafe fn create_device(
    instance: &xr::Instance,
    device: &RuntimeDevice,
    exposed: &hal::ExposedAdapter<hal::api::Vulkan>,
    dev_extensions: &[&'static std::ffi::CStr],
) -> Result<xr::sys::platform::VkDevice, XrError> {
    let dev_ext_ptrs: Vec<*const i8> = dev_extensions.iter().map(|e| e.as_ptr()).collect();
    let mut phd_features = exposed
        .adapter
        .physical_device_features(dev_extensions, FEATURES);
    let priorities = [1.0f32];
    let queue_info = [vk::DeviceQueueCreateInfo::default()
        .queue_family_index(device.family)
        .queue_priorities(&priorities)];
    let device_create = phd_features.add_to_device_create(
        vk::DeviceCreateInfo::default()
            .queue_create_infos(&queue_info)
            .enabled_extension_names(&dev_ext_ptrs),
    );
    unsafe {
        instance.create_vulkan_device(
            device.system,
            device.gipa,
            device.physical,
            &device_create as *const _ as *const _,
        )
    }
    .map_err(|r| failed("xrCreateVulkanDeviceKHR", r))?
    .map_err(|r| failed("vkCreateDevice", vk::Result::from_raw(r)))
}

/// wgpu on the runtime's instance and device, and `mosculp::render`'s renderer on it.
///
/// # Safety
/// `ash_device` is the device made on `exposed`'s physical device with `dev_extensions` and
/// a queue of `family`.
unsafe fn wgpu_renderer(
    hal_instance: hal::vulkan::Instance,
    exposed: hal::ExposedAdapter<hal::api::Vulkan>,
    ash_device: ash::Device,
    dev_extensions: &[&'static std::ffi::CStr],
    family: u32,
) -> Result<Renderer, XrError> {
    let limits = exposed.capabilities.limits.clone();
    let open = unsafe {
        exposed.adapter.device_from_raw(
            ash_device,
            None,
            dev_extensions,
            FEATURES,
            &limits,
            &wgpu::MemoryHints::Performance,
            family,
            0,
        )
    }
    .map_err(|e| failed("wgpu on the Vulkan device", e))?;
    let wgpu_instance = unsafe { wgpu::Instance::from_hal::<hal::api::Vulkan>(hal_instance) };
    let adapter = unsafe { wgpu_instance.create_adapter_from_hal(exposed) };
    let (device, queue) = unsafe {
        adapter.create_device_from_hal(
            open,
            &wgpu::DeviceDescriptor {
                label: Some("mosculp-xr"),
                required_features: FEATURES,
                required_limits: limits,
                ..Default::default()
            },
        )
    }
    .map_err(|e| failed("wgpu device", e))?;
    Renderer::from_device(device, queue, &adapter.get_info()).map_err(|e| failed("renderer", e))
}

/// A swapchain image as a wgpu texture: `extent` pixels, sRGB RGBA, drawn into and
/// written to.
fn texture_descriptor(extent: wgpu::Extent3d) -> wgpu::TextureDescriptor<'static> {
    wgpu::TextureDescriptor {
        label: Some("swapchain image"),
        size: extent,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8UnormSrgb,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    }
}

/// One eye's swapchain with its images as wgpu textures.
pub struct EyeSwapchain {
    // Dropped before the swapchain that owns their images.
    textures: Vec<wgpu::Texture>,
    /// The OpenXR swapchain.
    pub swapchain: xr::Swapchain<xr::Vulkan>,
    /// Size in pixels.
    pub size: (u32, u32),
}

/// The sRGB RGBA format the renderer's pictures are in.
pub const FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;

impl EyeSwapchain {
    /// Makes a swapchain of `size` and wraps its images.
    ///
    /// # Errors
    /// [`XrError::Vulkan`] when the runtime has no RGBA sRGB format or a call fails.
    pub fn new(
        session: &xr::Session<xr::Vulkan>,
        renderer: &Renderer,
        size: (u32, u32),
    ) -> Result<EyeSwapchain, XrError> {
        let formats = session
            .enumerate_swapchain_formats()
            .map_err(|r| failed("xrEnumerateSwapchainFormats", r))?;
        if !formats.contains(&(FORMAT.as_raw() as u32)) {
            return Err(failed(
                "swapchain format",
                "the runtime offers no R8G8B8A8_SRGB",
            ));
        }
        let swapchain = session
            .create_swapchain(&xr::SwapchainCreateInfo {
                create_flags: xr::SwapchainCreateFlags::EMPTY,
                usage_flags: xr::SwapchainUsageFlags::COLOR_ATTACHMENT
                    | xr::SwapchainUsageFlags::TRANSFER_DST,
                format: FORMAT.as_raw() as u32,
                sample_count: 1,
                width: size.0,
                height: size.1,
                face_count: 1,
                array_size: 1,
                mip_count: 1,
            })
            .map_err(|r| failed("xrCreateSwapchain", r))?;
        let images = swapchain
            .enumerate_images()
            .map_err(|r| failed("xrEnumerateSwapchainImages", r))?;
        let device = renderer.device();
        let extent = wgpu::Extent3d {
            width: size.0,
            height: size.1,
            depth_or_array_layers: 1,
        };
        let desc = texture_descriptor(extent);
        // The same texture as wgpu-hal sees it, with the usages wgpu's come to.
        let hal_desc = hal::TextureDescriptor {
            label: desc.label,
            size: desc.size,
            mip_level_count: desc.mip_level_count,
            sample_count: desc.sample_count,
            dimension: desc.dimension,
            format: desc.format,
            usage: wgpu::TextureUses::COLOR_TARGET | wgpu::TextureUses::COPY_DST,
            memory_flags: hal::MemoryFlags::empty(),
            view_formats: Vec::new(),
        };
        let textures = images
            .iter()
            .map(|&image| {
                let hal_device = unsafe { device.as_hal::<hal::api::Vulkan>() }
                    .ok_or_else(|| failed("wgpu device", "not on Vulkan"))?;
                let hal_texture = unsafe {
                    hal_device.texture_from_raw(
                        vk::Image::from_raw(image),
                        &hal_desc,
                        // The runtime owns the image: wgpu must not destroy it.
                        Some(Box::new(|| {})),
                        hal::vulkan::TextureMemory::External,
                    )
                };
                drop(hal_device);
                Ok(unsafe {
                    device.create_texture_from_hal::<hal::api::Vulkan>(
                        hal_texture,
                        &desc,
                        wgpu::TextureUses::UNINITIALIZED,
                    )
                })
            })
            .collect::<Result<Vec<_>, XrError>>()?;
        Ok(EyeSwapchain {
            swapchain,
            textures,
            size,
        })
    }

    /// Acquires an image, writes `picture` into it and releases it.
    ///
    /// # Errors
    /// [`XrError::Vulkan`] when a swapchain call fails.
    pub fn present(&mut self, renderer: &Renderer, picture: &RgbaImage) -> Result<(), XrError> {
        let index = self
            .swapchain
            .acquire_image()
            .map_err(|r| failed("xrAcquireSwapchainImage", r))?;
        self.swapchain
            .wait_image(xr::Duration::INFINITE)
            .map_err(|r| failed("xrWaitSwapchainImage", r))?;
        let texture = &self.textures[index as usize];
        // Eyes are rendered at the swapchain's size; a smaller picture would fill a corner.
        debug_assert_eq!(picture.dimensions(), self.size);
        mosculp::render::write_rgba(renderer.queue(), texture, picture);
        // An empty pass that keeps the picture leaves the image as a colour attachment
        // (COLOR_ATTACHMENT_OPTIMAL), the layout OpenXR wants at release.
        let view = texture.create_view(&Default::default());
        let mut encoder = renderer
            .device()
            .create_command_encoder(&Default::default());
        drop(encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("swapchain image to colour attachment"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        }));
        let submission = renderer.queue().submit([encoder.finish()]);
        renderer
            .device()
            .poll(wgpu::PollType::Wait {
                submission_index: Some(submission),
                timeout: None,
            })
            .map_err(|e| failed("waiting for the device", e))?;
        self.swapchain
            .release_image()
            .map_err(|r| failed("xrReleaseSwapchainImage", r))?;
        Ok(())
    }
}
