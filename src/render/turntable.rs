//! Turntables: N views at equal steps of azimuth around the scene, at one distance.

use std::f64::consts::TAU;

use image::RgbaImage;

use super::camera::{Fit, View};
use super::renderer::Renderer;
use super::style::Style;
use super::{RenderError, RenderOptions};
use crate::mesh::Scene;

/// Renders `frames` views of `scene` turning once around it (default size and options).
///
/// Frame `k` looks from the view's azimuth plus `k / frames` of a full turn, at the view's
/// elevation; the camera keeps one distance (the farthest any frame needs) so the scene
/// keeps its size, and the lights turn with the camera.
///
/// # Errors
/// As [`super::render`], and [`RenderError::BadSetting`] for zero frames.
pub fn turntable(
    scene: &Scene,
    view: &View,
    style: &Style,
    frames: usize,
) -> Result<Vec<RgbaImage>, RenderError> {
    turntable_with(scene, view, style, frames, &RenderOptions::default())
}

/// [`turntable`] with explicit [`RenderOptions`].
///
/// # Errors
/// As [`turntable`].
pub fn turntable_with(
    scene: &Scene,
    view: &View,
    style: &Style,
    frames: usize,
    options: &RenderOptions,
) -> Result<Vec<RgbaImage>, RenderError> {
    if frames == 0 || frames > 10_000 {
        return Err(RenderError::BadSetting(format!(
            "a turntable needs 1 to 10000 frames, not {frames}"
        )));
    }
    let renderer = Renderer::shared()?;
    renderer.check(view, style, options)?;
    let gpu_scene = renderer.upload(scene, style)?;
    let points = &gpu_scene.positions;
    let (az0, el) = view.angles(points);
    let aspect = options.aspect();
    let fits: Vec<Fit> = (0..frames)
        .map(|k| {
            let az = az0 + TAU * k as f64 / frames as f64;
            Fit::new(points, az, el, view.projection, aspect, view.margin)
        })
        .collect();
    let distance = fits.iter().map(|f| f.distance).fold(0.0, f64::max);
    let half_height = fits.iter().map(|f| f.half_height).fold(0.0, f64::max);
    fits.iter()
        .map(|f| {
            let mut f = *f;
            f.half_height = half_height;
            renderer.draw(&gpu_scene, &f.camera(distance), style, options, &[])
        })
        .collect()
}
