//! The eyes drawn through `mosculp::render`: the renderer made on the first drawn frame
//! (on the session's device, or the process's shared one), the panel placed when it is
//! shown, and the first eye pictures saved when asked for.

use std::sync::Arc;
use std::time::{Duration, Instant};

use mosculp::render::{Renderer, RgbaImage};
use nalgebra::{Isometry3, Point3, Vector3};

use super::context::Context;
use super::save_eyes::save_eyes;
use super::summary::RunSummary;
use crate::error::XrError;
use crate::eyes::{EyeRenderer, EyeView};
use crate::interaction::Viewer;
use crate::panel::{panel_lines, panel_quad, PanelQuad};

/// What a frame draws.
pub(super) struct Frame<'f> {
    /// The viewer: model transform, panel shown or not.
    pub(super) viewer: &'f Viewer,
    /// The parts shown.
    pub(super) visible: &'f [usize],
    /// The eyes, located.
    pub(super) eye_views: &'f [EyeView],
    /// The left hand's grip, which the panel floats above.
    pub(super) left_hand: Option<&'f Isometry3<f64>>,
}

/// The eyes' renderer and what drawing has cost and made so far.
pub(super) struct Eyes {
    /// Made on the first drawn frame.
    renderer: Option<EyeRenderer>,
    /// Eye picture size in pixels.
    pub(super) size: (u32, u32),
    /// Time spent drawing.
    pub(super) time: Duration,
    /// The last drawn pictures, kept when they are to be saved.
    pub(super) last_images: Vec<RgbaImage>,
}

impl Eyes {
    /// No renderer yet; pictures of `size` pixels.
    pub(super) fn new(size: (u32, u32)) -> Eyes {
        Eyes {
            renderer: None,
            size,
            time: Duration::ZERO,
            last_images: Vec::new(),
        }
    }

    /// Draws both eyes of `frame`; `shared` gives the renderer to draw with (`None`: the
    /// process's shared one) the first time. Notes in `summary` what was drawn.
    pub(super) fn draw(
        &mut self,
        cx: &Context<'_>,
        frame: &Frame<'_>,
        shared: impl FnOnce() -> Option<Arc<Renderer>>,
        summary: &mut RunSummary,
    ) -> Result<Vec<RgbaImage>, XrError> {
        let (scene, options) = (cx.scene, cx.options);
        let (viewer, eye_views) = (frame.viewer, frame.eye_views);
        let t0 = Instant::now();
        let (w, h) = self.size;
        let renderer = match &mut self.renderer {
            Some(r) => r,
            None => {
                let style = mosculp::render::Style::default();
                let r = match shared() {
                    Some(renderer) => EyeRenderer::with_renderer(renderer, w, h, style),
                    None => EyeRenderer::new(w, h, style).map_err(XrError::Render)?,
                };
                summary.adapter = Some(r.adapter().to_owned());
                self.renderer.insert(r)
            }
        };
        // The panel's lines are made only on drawn frames; its picture only when they
        // change.
        let panel = viewer.panel_visible.then(|| {
            let lines = panel_lines(scene, viewer, &options.deviations);
            let size = renderer.panel_picture(&lines);
            (lines, place_panel(eye_views, frame.left_hand, size))
        });
        let images = renderer
            .render_with_panel(
                scene,
                frame.visible,
                &viewer.model,
                eye_views,
                panel.as_ref().map(|p| &p.1),
            )
            .map_err(XrError::Render)?;
        summary.panel_pictures = renderer.panel_pictures;
        summary.last_panel = panel.map(|(lines, quad)| (lines, quad.to_arrays()));
        self.time += t0.elapsed();
        summary.rendered_frames += 1;
        summary.last_eyes = eye_views
            .iter()
            .map(|e| (e.pose.to_homogeneous().as_slice().to_vec(), e.fov))
            .collect();
        if let Some(dir) = &options.eyes_dir {
            if summary.rendered_frames == 1 {
                save_eyes(dir, "first", &images, &mut summary.eye_images)?;
            }
            self.last_images = images.clone();
        }
        Ok(images)
    }
}

/// The panel's quad for a picture of `size` pixels: above the left hand, facing the head
/// (the mean of the eyes, looking along the first eye's +Y).
fn place_panel(
    eye_views: &[EyeView],
    left_hand: Option<&Isometry3<f64>>,
    size: (u32, u32),
) -> PanelQuad {
    let n = eye_views.len().max(1) as f64;
    let head = Point3::from(
        eye_views
            .iter()
            .map(|e| e.pose.translation.vector)
            .sum::<Vector3<f64>>()
            / n,
    );
    let forward = eye_views[0].pose.rotation * Vector3::y();
    panel_quad(left_hand, &head, &forward, size)
}
