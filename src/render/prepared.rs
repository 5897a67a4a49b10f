//! Scenes uploaded once and drawn from many cameras: the head-mounted viewer (`mosculp-xr`)
//! draws each eye every frame through the same passes, materials, lights and floor as
//! [`render`](super::render), without uploading the meshes again; pipelines are kept by the
//! [`Renderer`] across calls.

use image::RgbaImage;

use super::camera::{Camera, View};
use super::renderer::{GpuScene, Renderer};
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
        self.check(&View::default(), &scene.style, options)?;
        self.draw(&scene.gpu, camera, &scene.style, options)
    }
}
