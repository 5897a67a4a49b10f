//! Shadow maps: the scene's depth seen from each light that is on, one layer per light, for
//! the shaded passes to test against.

use nalgebra::{Matrix4, Vector3};

use super::super::bindings::Group;
use super::super::camera::{Camera, CameraProjection};
use super::super::lighting::PlacedLight;
use super::super::pipeline_key::{Cull, PipelineKey};
use super::attachments::depth_attachment;
use super::scene_draw::SceneDraw;

/// A light's shadow camera: perspective from the light centre to the scene's bounding sphere.
pub(super) fn light_view_proj(light: &PlacedLight, radius: f64) -> Matrix4<f64> {
    let d = (light.target - light.position).norm().max(1e-9);
    let forward = (light.target - light.position) / d;
    let right = forward
        .cross(&light.shadow_up)
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::x);
    let up = right.cross(&forward);
    let r = 1.1 * radius;
    let fov = 2.0 * (r / d).min(0.95).asin();
    let camera = Camera {
        eye: light.position,
        right,
        up,
        forward,
        projection: CameraProjection::Perspective { fov_y: fov },
        aspect: 1.0,
        near: (d - r).max(0.02 * d),
        far: d + 2.0 * r,
    };
    camera.view_proj()
}

/// Draws the scene's depth into `layers[i]` for each light `i` that is on, with the frame's
/// `globals` and the light's pass uniform `passes[i]`.
pub(super) fn shadow_maps(
    object: &SceneDraw<'_>,
    encoder: &mut wgpu::CommandEncoder,
    lights: &[PlacedLight; 3],
    globals: &wgpu::Buffer,
    passes: &[wgpu::Buffer],
    layers: &[wgpu::TextureView; 3],
) {
    let renderer = object.renderer;
    for (i, light) in lights.iter().enumerate() {
        if light.intensity <= 0.0 {
            continue;
        }
        let layer = &layers[i];
        let group = renderer.bindings.group(
            &renderer.gpu.device,
            Group::Globals {
                globals,
                pass: &passes[i],
            },
        );
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("shadow"),
            color_attachments: &[],
            depth_stencil_attachment: Some(depth_attachment(layer)),
            ..Default::default()
        });
        pass.set_bind_group(0, &group, &[]);
        object.draw(&mut pass, &|cull| PipelineKey::Shadow { cull }, Cull::Back);
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::*;

    #[test]
    fn light_camera_sees_the_scene_centre_in_the_middle() {
        let l = PlacedLight {
            position: Point3::new(0.0, -3.0, 2.0),
            half_u: Vector3::zeros(),
            half_v: Vector3::zeros(),
            intensity: 1.0,
            target: Point3::new(0.0, 0.0, 0.5),
            shadow_up: Vector3::z(),
        };
        let m = light_view_proj(&l, 1.0);
        let c = m * nalgebra::Vector4::new(0.0, 0.0, 0.5, 1.0);
        assert!((c.x / c.w).abs() < 1e-9 && (c.y / c.w).abs() < 1e-9);
        let z = c.z / c.w;
        assert!(z > 0.0 && z < 1.0);
    }
}
