//! Each eye's picture through `mosculp::render`: the eye pose and field of view become a
//! [`Camera`] in the sculpture's own coordinates (the model transform is folded into the
//! camera, so the scene is uploaded once per change of what is shown, not per frame), and
//! the panel, when shown, as a billboard over the scene (its picture made again only when
//! its lines change).

use std::sync::Arc;

use mosculp::mesh::Scene;
use mosculp::render::camera::{Camera, CameraProjection};
use mosculp::render::{
    text_image, Billboard, BillboardTexture, PreparedScene, RenderError, RenderOptions, Renderer,
    RgbaImage, Style,
};
use nalgebra::{Isometry3, Similarity3, Vector3};

use crate::panel::PanelQuad;
use crate::scene::ViewerScene;

/// Near and far clipping distances in the stage, metres.
pub const CLIP_M: (f64, f64) = (0.05, 100.0);

/// One eye: pose in Z-up stage space (looking along its +Y, +Z up) and field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeView {
    /// Eye pose, converted by [`crate::convert::pose_from_xr`].
    pub pose: Isometry3<f64>,
    /// Angles of the view's edges from its axis, radians: left (negative), right, up,
    /// down (negative), as OpenXR gives them.
    pub fov: [f64; 4],
}

/// The camera that sees the model-space scene as `eye` sees the sculpture placed by `model`.
///
/// The projection is the eye's own frustum (off-axis: a headset's eyes look past the
/// nose, so their fields of view are asymmetric), so the picture spans exactly the angles
/// the compositor maps it onto; `aspect` (width / height of the picture) is kept on the
/// camera for reference only.
pub fn eye_camera(eye: &EyeView, model: &Similarity3<f64>, aspect: f64) -> Camera {
    let inv = model.inverse();
    let r = eye.pose.rotation;
    let un = inv.isometry.rotation;
    let [left, right, up, down] = eye.fov;
    let s = model.scaling();
    Camera {
        eye: inv * nalgebra::Point3::from(eye.pose.translation.vector),
        right: un * (r * Vector3::x()),
        up: un * (r * Vector3::z()),
        forward: un * (r * Vector3::y()),
        projection: CameraProjection::OffAxis {
            left,
            right,
            up,
            down,
        },
        aspect,
        near: CLIP_M.0 / s,
        far: CLIP_M.1 / s,
    }
}

/// Draws the shown parts for each eye; keeps the uploaded scene while the shown set stays.
pub struct EyeRenderer {
    renderer: Arc<Renderer>,
    style: Style,
    options: RenderOptions,
    uploaded: Option<(Vec<usize>, PreparedScene)>,
    /// Uploads so far (one per change of the shown parts).
    pub uploads: usize,
    /// The panel's lines and their picture on the device.
    panel: Option<(Vec<String>, BillboardTexture)>,
    /// Panel pictures made so far (one per change of its lines).
    pub panel_pictures: usize,
}

/// The billboard that draws a stage-space panel quad with a camera of [`eye_camera`] (in
/// the sculpture's own coordinates, placed by `model`).
pub fn panel_billboard<'a>(
    quad: &PanelQuad,
    model: &Similarity3<f64>,
    texture: &'a BillboardTexture,
) -> Billboard<'a> {
    let inv = model.inverse();
    Billboard {
        texture,
        centre: inv * quad.centre,
        half_right: inv.transform_vector(&quad.half_right),
        half_up: inv.transform_vector(&quad.half_up),
    }
}

impl EyeRenderer {
    /// A renderer for eye pictures of `width` x `height` pixels.
    ///
    /// # Errors
    /// As [`Renderer::shared`].
    pub fn new(width: u32, height: u32, style: Style) -> Result<EyeRenderer, RenderError> {
        Ok(EyeRenderer::with_renderer(
            Renderer::shared()?,
            width,
            height,
            style,
        ))
    }

    /// [`EyeRenderer::new`] on a given renderer (e.g. on the device an OpenXR runtime asks
    /// for).
    pub fn with_renderer(
        renderer: Arc<Renderer>,
        width: u32,
        height: u32,
        style: Style,
    ) -> EyeRenderer {
        EyeRenderer {
            renderer,
            style,
            options: RenderOptions {
                samples: 1,
                shadow_map_size: 1024,
                ..RenderOptions::with_size(width, height)
            },
            uploaded: None,
            uploads: 0,
            panel: None,
            panel_pictures: 0,
        }
    }

    /// Makes the panel's picture of `lines` (and uploads it) unless it already shows them;
    /// returns its size in pixels (width, height), for [`crate::panel::panel_quad`].
    pub fn panel_picture(&mut self, lines: &[String]) -> (u32, u32) {
        match &mut self.panel {
            Some((shown, texture)) if shown.as_slice() == lines => return texture.size(),
            Some((shown, texture)) => {
                let picture = text_image(lines);
                self.renderer.update_billboard_texture(texture, &picture);
                *shown = lines.to_vec();
            }
            None => {
                let picture = text_image(lines);
                let texture = self.renderer.billboard_texture(&picture);
                self.panel = Some((lines.to_vec(), texture));
            }
        }
        self.panel_pictures += 1;
        self.panel.as_ref().map_or((0, 0), |p| p.1.size())
    }

    /// The adapter in use.
    pub fn adapter(&self) -> &str {
        self.renderer.adapter()
    }

    /// Pictures of the `visible` parts for each eye; none when nothing is shown.
    ///
    /// # Errors
    /// As [`Renderer::prepare`] and [`Renderer::render_camera`].
    pub fn render(
        &mut self,
        scene: &ViewerScene,
        visible: &[usize],
        model: &Similarity3<f64>,
        eyes: &[EyeView],
    ) -> Result<Vec<RgbaImage>, RenderError> {
        self.render_with_panel(scene, visible, model, eyes, None)
    }

    /// [`EyeRenderer::render`], with the panel's last picture ([`EyeRenderer::panel_picture`])
    /// on `panel` (stage metres) when given.
    ///
    /// # Errors
    /// As [`EyeRenderer::render`].
    pub fn render_with_panel(
        &mut self,
        scene: &ViewerScene,
        visible: &[usize],
        model: &Similarity3<f64>,
        eyes: &[EyeView],
        panel: Option<&PanelQuad>,
    ) -> Result<Vec<RgbaImage>, RenderError> {
        if visible.is_empty() {
            return Ok(Vec::new());
        }
        if self.uploaded.as_ref().map(|u| u.0.as_slice()) != Some(visible) {
            let shown = Scene {
                parts: visible
                    .iter()
                    .map(|&i| scene.parts[i].part.clone())
                    .collect(),
            };
            let prepared = self.renderer.prepare(&shown, &self.style)?;
            self.uploaded = Some((visible.to_vec(), prepared));
            self.uploads += 1;
        }
        let Some((_, prepared)) = &self.uploaded else {
            return Ok(Vec::new());
        };
        let aspect = self.options.width as f64 / self.options.height as f64;
        let billboards: Vec<Billboard<'_>> = match (panel, &self.panel) {
            (Some(quad), Some((_, texture))) => vec![panel_billboard(quad, model, texture)],
            _ => Vec::new(),
        };
        eyes.iter()
            .map(|eye| {
                let camera = eye_camera(eye, model, aspect);
                self.renderer
                    .render_camera_with(prepared, &camera, &self.options, &billboards)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, Translation3, UnitQuaternion};

    #[test]
    fn camera_in_model_space_sees_what_the_eye_sees() {
        let model = Similarity3::from_parts(
            Translation3::new(0.0, 1.0, 0.8),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3),
            0.25,
        );
        let eye = EyeView {
            pose: Isometry3::translation(0.0, 0.0, 1.6),
            fov: [-0.8, 0.8, 0.8, -0.8],
        };
        let cam = eye_camera(&eye, &model, 1.0);
        // A model point and the world point it is placed at project to the same pixel.
        let p_model = Point3::new(0.3, -0.2, 0.5);
        let p_world = model * p_model;
        let world_cam = eye_camera(&eye, &Similarity3::identity(), 1.0);
        let a = cam.project(&p_model).unwrap();
        let b = world_cam.project(&p_world).unwrap();
        assert!((a.x - b.x).abs() < 1e-9 && (a.y - b.y).abs() < 1e-9);
        assert_eq!(
            cam.projection,
            CameraProjection::OffAxis {
                left: -0.8,
                right: 0.8,
                up: 0.8,
                down: -0.8
            }
        );
        // An asymmetric eye: a point on the left edge of its view lands on the picture's
        // left edge (not inside a widened symmetric one).
        let eye = EyeView {
            fov: [-0.9, 0.7, 0.8, -0.85],
            ..eye
        };
        let cam = eye_camera(&eye, &Similarity3::identity(), 1.0);
        let ahead = eye.pose.rotation * Vector3::y();
        let left = eye.pose.rotation * Vector3::new(-(0.9f64).tan(), 0.0, 0.0);
        let p = Point3::from(eye.pose.translation.vector) + 2.0 * (ahead + left);
        let ndc = cam.project(&p).unwrap();
        // Level with the eye: as far below the middle as the frustum is taller upward.
        let (u, d) = (0.8f64.tan(), (-0.85f64).tan());
        let y = -(u + d) / (u - d);
        assert!(
            (ndc.x + 1.0).abs() < 1e-9 && (ndc.y - y).abs() < 1e-9,
            "{ndc:?}"
        );
    }

    #[test]
    fn panel_picture_is_made_again_only_when_the_lines_change() {
        let mut eyes = match EyeRenderer::new(8, 8, Style::default()) {
            Ok(e) => e,
            Err(e) => {
                eprintln!("SKIPPED: {e}");
                return;
            }
        };
        let one = vec!["key 1 of 2".to_owned()];
        let small = eyes.panel_picture(&one);
        eyes.panel_picture(&one);
        assert_eq!(eyes.panel_pictures, 1);
        let two = vec!["key 1 of 2".to_owned(), "> volumes: hidden".to_owned()];
        let big = eyes.panel_picture(&two);
        eyes.panel_picture(&two);
        assert_eq!(eyes.panel_pictures, 2);
        assert!(big.0 > small.0 && big.1 > small.1, "{small:?} -> {big:?}");
    }
}
