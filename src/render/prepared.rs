//! Scenes uploaded once and drawn from many cameras: the head-mounted viewer (`mosculp-xr`)
//! draws each eye every frame through the same passes, materials, lights and floor as
//! [`render`](super::render), without uploading the meshes again; pipelines are kept by the
//! [`Renderer`] across calls.

use image::RgbaImage;

use super::billboards::Billboard;
use super::camera::{Camera, View};
use super::gpu::Gpu;
use super::gpu_scene::GpuScene;
use super::renderer::Renderer;
use super::style::Style;
use super::{RenderError, RenderOptions};
use crate::mesh::Scene;

/// A scene on the device with the style it was uploaded for (colour source, material...).
pub struct PreparedScene {
    gpu: GpuScene,
    style: Style,
}

impl PreparedScene {
    /// The style the scene is drawn with.
    pub fn style(&self) -> &Style {
        &self.style
    }
}

impl Renderer {
    /// A renderer on a device opened elsewhere, e.g. the one an OpenXR runtime asks for
    /// (made through `wgpu-hal`'s `from_raw`), so that pictures can go into its swapchains.
    ///
    /// # Errors
    /// None today; a `Result` for the checks a device may need.
    pub fn from_device(
        device: wgpu::Device,
        queue: wgpu::Queue,
        adapter: &wgpu::AdapterInfo,
    ) -> Result<Renderer, RenderError> {
        Renderer::with_gpu(Gpu {
            device,
            queue,
            adapter: format!("{} on {:?}", adapter.name, adapter.backend),
            software: adapter.device_type == wgpu::DeviceType::Cpu,
        })
    }

    /// The device the renderer draws on.
    pub fn device(&self) -> &wgpu::Device {
        &self.gpu.device
    }

    /// The device's queue.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.gpu.queue
    }

    /// Checks `style` and uploads `scene` for drawing from any number of cameras.
    ///
    /// # Errors
    /// [`RenderError::EmptyScene`], [`RenderError::BadMesh`] for bad input,
    /// [`RenderError::BadSetting`] for an out-of-range style.
    pub fn prepare(&self, scene: &Scene, style: &Style) -> Result<PreparedScene, RenderError> {
        style.validate()?;
        Ok(PreparedScene {
            gpu: self.upload(scene, style)?,
            style: style.clone(),
        })
    }

    /// Draws a prepared scene from an explicit camera (eye position, basis, projection and
    /// depth range, in the scene's metres), e.g. one eye of a headset.
    ///
    /// # Errors
    /// [`RenderError::BadSetting`] for a size or sample count the device cannot do;
    /// [`RenderError::Internal`] when reading the picture back fails.
    pub fn render_camera(
        &self,
        scene: &PreparedScene,
        camera: &Camera,
        options: &RenderOptions,
    ) -> Result<RgbaImage, RenderError> {
        self.render_camera_with(scene, camera, options, &[])
    }

    /// [`Renderer::render_camera`], then `billboards` (in the scene's coordinates) over the
    /// scene: unlit, alpha blended and hidden where the scene is nearer (see
    /// [`Billboard`]).
    ///
    /// # Errors
    /// As [`Renderer::render_camera`].
    pub fn render_camera_with(
        &self,
        scene: &PreparedScene,
        camera: &Camera,
        options: &RenderOptions,
        billboards: &[Billboard<'_>],
    ) -> Result<RgbaImage, RenderError> {
        self.check(&View::default(), &scene.style, options)?;
        self.draw(&scene.gpu, camera, &scene.style, options, billboards)
    }
}
