//! Finding an adapter (a GPU, or Mesa's software rasteriser) and opening a device, headless.

use wgpu::util::DeviceExt;

use super::RenderError;

/// An open device and its queue, with a description of the adapter for messages.
pub(crate) struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    /// Adapter name and backend, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan".
    pub adapter: String,
    /// Whether the adapter is a software rasteriser (llvmpipe/lavapipe).
    pub software: bool,
}

impl Gpu {
    /// A 2D texture (or array of `size.2` layers) of one mip level, `size` in texels.
    pub fn texture(
        &self,
        label: &str,
        size: (u32, u32, u32),
        samples: u32,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
    ) -> wgpu::Texture {
        self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: size.2,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    }

    /// A buffer holding `data` (vertices, indices or uniforms, as `usage` says).
    pub fn buffer<T: bytemuck::Pod>(
        &self,
        label: &str,
        data: &[T],
        usage: wgpu::BufferUsages,
    ) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(data),
                usage,
            })
    }
}

/// Opens a device on the best adapter found, with no window or display.
///
/// Tries Vulkan, Metal or DX12 first, then GL; wgpu's usual `WGPU_BACKEND` environment
/// variable (`vulkan`, `gl`) picks one instead. Fails with [`RenderError::NoAdapter`], naming the Mesa packages, when
/// none is found.
pub(crate) fn open() -> Result<Gpu, RenderError> {
    if std::env::var_os("WGPU_BACKEND").is_some() {
        return open_with(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    }
    // Vulkan (lavapipe on CPU machines) first; GL only as a fallback, since probing it
    // looks for a display server and complains on headless machines.
    let with = |backends| {
        let mut d = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        d.backends = backends;
        open_with(d)
    };
    match with(wgpu::Backends::PRIMARY) {
        Err(RenderError::NoAdapter { detail }) => match with(wgpu::Backends::GL) {
            Err(RenderError::NoAdapter { .. }) => Err(RenderError::NoAdapter { detail }),
            other => other,
        },
        other => other,
    }
}

/// [`open`] with explicit instance settings (tests narrow the backends).
fn open_with(descriptor: wgpu::InstanceDescriptor) -> Result<Gpu, RenderError> {
    let instance = wgpu::Instance::new(descriptor);
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        force_fallback_adapter: false,
        compatible_surface: None,
        apply_limit_buckets: false,
    }))
    .map_err(|e| RenderError::NoAdapter {
        detail: e.to_string(),
    })?;
    let info = adapter.get_info();
    let name = format!("{} on {:?}", info.name, info.backend);
    let software = info.device_type == wgpu::DeviceType::Cpu;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("mosculp render"),
        required_features: wgpu::Features::empty(),
        required_limits: adapter.limits(),
        experimental_features: wgpu::ExperimentalFeatures::disabled(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: wgpu::Trace::Off,
    }))
    .map_err(|e| RenderError::Device {
        adapter: name.clone(),
        detail: e.to_string(),
    })?;
    Ok(Gpu {
        device,
        queue,
        adapter: name,
        software,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_adapter_names_the_packages_to_install() {
        let mut d = wgpu::InstanceDescriptor::new_without_display_handle();
        d.backends = wgpu::Backends::empty();
        match open_with(d) {
            Err(e @ RenderError::NoAdapter { .. }) => {
                let msg = e.to_string();
                assert!(msg.contains("apt-get install mesa-vulkan-drivers"), "{msg}");
            }
            Err(e) => panic!("wrong error {e}"),
            Ok(g) => panic!("found {} with no backends", g.adapter),
        }
    }
}
