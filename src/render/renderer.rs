//! The renderer: a device with its bindings, pipelines and kept render targets, and the
//! checks made before drawing. What it draws, pass by pass, is in [`super::passes`].
//!
//! What keeps a 470k-triangle preview cheap on a software rasteriser (lavapipe), where every
//! shaded fragment and every rasterised triangle costs CPU time: an opaque scene gets a depth
//! pre-pass (the same invariant vertex shader, no fragment shader), so the expensive material
//! and lighting shader runs once per pixel instead of once per layer of a self-overlapping
//! sculpture (the object shader never discards, which would turn early depth testing off);
//! closed, outward parts are drawn with their back faces culled in every pass; pipelines are
//! built once per renderer and kept.

use std::sync::{Arc, Mutex};

use image::RgbaImage;

use super::bindings::Bindings;
use super::camera::View;
use super::gpu::{self, Gpu};
use super::pipeline_key::PipelineKey;
use super::pipelines::Pipelines;
use super::style::Style;
use super::targets::Targets;
use super::{RenderError, RenderOptions};
use crate::mesh::Scene;

/// A device with the renderer's shaders and pipelines; reusable for many pictures.
///
/// Making one opens a device (tens to hundreds of milliseconds, more on a software
/// driver); [`Renderer::shared`] keeps one for the whole process. Safe to use from several
/// threads.
pub struct Renderer {
    pub(super) gpu: Gpu,
    pub(super) bindings: Bindings,
    pipelines: Pipelines,
    /// Render targets kept between draws ([`super::targets`]).
    pub(super) targets: Mutex<Vec<Targets>>,
}

static SHARED: Mutex<Option<Arc<Renderer>>> = Mutex::new(None);

impl Renderer {
    /// Opens a device and builds the shaders.
    ///
    /// # Errors
    /// [`RenderError::NoAdapter`] (with the packages to install) or [`RenderError::Device`].
    pub fn new() -> Result<Renderer, RenderError> {
        Renderer::with_gpu(gpu::open()?)
    }

    /// Builds the shaders on an open device.
    pub(crate) fn with_gpu(gpu: Gpu) -> Result<Renderer, RenderError> {
        let bindings = Bindings::new(&gpu.device);
        let pipelines = Pipelines::new(&gpu.device, &bindings);
        Ok(Renderer {
            gpu,
            bindings,
            pipelines,
            targets: Mutex::new(Vec::new()),
        })
    }

    /// The process-wide renderer, made on first use (a failed attempt is retried next time).
    ///
    /// # Errors
    /// As [`Renderer::new`].
    pub fn shared() -> Result<Arc<Renderer>, RenderError> {
        let mut slot = SHARED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(r) = slot.as_ref() {
            return Ok(Arc::clone(r));
        }
        let r = Arc::new(Renderer::new()?);
        *slot = Some(Arc::clone(&r));
        Ok(r)
    }

    /// The adapter in use, e.g. `"llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan"`.
    pub fn adapter(&self) -> &str {
        &self.gpu.adapter
    }

    /// Whether the adapter is a software rasteriser (Mesa's llvmpipe/lavapipe), where
    /// automatic anti-aliasing is off.
    pub fn is_software(&self) -> bool {
        self.gpu.software
    }

    /// Renders one picture (see [`super::render_with`]).
    ///
    /// # Errors
    /// As [`super::render_with`].
    pub fn render(
        &self,
        scene: &Scene,
        view: &View,
        style: &Style,
        options: &RenderOptions,
    ) -> Result<RgbaImage, RenderError> {
        self.check(view, style, options)?;
        let gpu_scene = self.upload(scene, style)?;
        let camera = view.frame(&gpu_scene.positions, options.aspect());
        self.draw(&gpu_scene, &camera, style, options, &[])
    }

    /// Validates the settings against each other and the device.
    pub(crate) fn check(
        &self,
        view: &View,
        style: &Style,
        options: &RenderOptions,
    ) -> Result<(), RenderError> {
        view.validate()?;
        style.validate()?;
        let max = self.gpu.device.limits().max_texture_dimension_2d;
        if options.width == 0 || options.height == 0 || options.width > max || options.height > max
        {
            return Err(RenderError::BadSetting(format!(
                "image size {}x{} must be between 1x1 and {max}x{max} on {}",
                options.width, options.height, self.gpu.adapter
            )));
        }
        if options.shadow_map_size < 16 || options.shadow_map_size > max {
            return Err(RenderError::BadSetting(format!(
                "shadow map size {} must be between 16 and {max}",
                options.shadow_map_size
            )));
        }
        if ![0, 1, 4].contains(&options.samples) {
            return Err(RenderError::BadSetting(format!(
                "{} samples per pixel: use 1 or 4 (or 0 for automatic)",
                options.samples
            )));
        }
        Ok(())
    }

    /// The pipeline for `key` (built on first use, then kept).
    pub(super) fn pipeline(&self, key: PipelineKey) -> Arc<wgpu::RenderPipeline> {
        self.pipelines.get(&self.gpu.device, key)
    }

    /// Samples per pixel of a draw: the options' count, or for 0 (automatic) 4 on a GPU and
    /// 1 on a software rasteriser.
    pub(super) fn samples(&self, options: &RenderOptions) -> u32 {
        match options.samples {
            0 if self.gpu.software => 1,
            0 => 4,
            n => n,
        }
    }
}

/// Renders `scene` seen from `view` in `style` at the default size (1024x768).
///
/// Uses a renderer shared by the whole process (made on first use, see [`Renderer::shared`]).
///
/// # Example
/// ```no_run
/// use mosculp::render::{render, Style, View};
/// # let scene = mosculp::mesh::Scene::default();
/// let image = render(&scene, &View::default(), &Style::default())?;
/// image.save("preview.png").ok();
/// # Ok::<(), mosculp::render::RenderError>(())
/// ```
///
/// # Errors
/// [`RenderError::NoAdapter`] where the machine has no GPU and no software driver,
/// [`RenderError::EmptyScene`] and [`RenderError::BadMesh`] for bad input,
/// [`RenderError::BadSetting`] for an out-of-range style.
pub fn render(scene: &Scene, view: &View, style: &Style) -> Result<RgbaImage, RenderError> {
    render_with(scene, view, style, &RenderOptions::default())
}

/// [`render`] with explicit [`RenderOptions`] (size, anti-aliasing, shadow map size).
///
/// # Errors
/// As [`render`], and [`RenderError::BadSetting`] for a size the device cannot hold.
pub fn render_with(
    scene: &Scene,
    view: &View,
    style: &Style,
    options: &RenderOptions,
) -> Result<RgbaImage, RenderError> {
    Renderer::shared()?.render(scene, view, style, options)
}
