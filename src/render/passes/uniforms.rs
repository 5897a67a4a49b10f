//! The uniform blocks of `scene.wgsl`, field by field: `Globals` (scene, lights, style, once
//! a picture) and `Pass` (camera and mode, once a pass), and the buffers of one picture.

use nalgebra::Matrix4;

use super::super::camera::{Camera, CameraProjection, SceneBounds};
use super::super::gpu::Gpu;
use super::super::lighting::PlacedLight;
use super::super::style::{Background, Floor, Style};
use super::super::RenderOptions;
use super::reflection::mirror_matrix;
use super::shadow::light_view_proj;

/// The uniform buffers of one picture.
pub(super) struct FrameUniforms {
    /// `Globals`.
    pub globals: wgpu::Buffer,
    /// `Pass` of the main camera.
    pub main: wgpu::Buffer,
    /// `Pass` of the camera mirrored about the floor.
    pub reflection: wgpu::Buffer,
    /// `Pass` of each light's shadow camera.
    pub shadows: Vec<wgpu::Buffer>,
}

impl FrameUniforms {
    /// The uniforms for drawing a scene of `bounds` from `camera` with `lights`, the floor at
    /// height `floor_z` (metres).
    pub(super) fn new(
        gpu: &Gpu,
        bounds: &SceneBounds,
        lights: &[PlacedLight; 3],
        camera: &Camera,
        floor_z: f64,
        style: &Style,
        options: &RenderOptions,
    ) -> FrameUniforms {
        let uniform = |label, data: &[f32]| gpu.buffer(label, data, wgpu::BufferUsages::UNIFORM);
        let light_cams: Vec<Matrix4<f64>> = lights
            .iter()
            .map(|l| light_view_proj(l, bounds.radius))
            .collect();
        let globals = uniform(
            "globals",
            &globals_data(bounds, lights, &light_cams, floor_z, style, options),
        );
        let mirror = mirror_matrix(floor_z);
        let main = uniform(
            "main pass",
            &pass_data(&camera.view_proj(), &Matrix4::identity(), camera, None, 0.0),
        );
        let reflection = uniform(
            "reflection pass",
            &pass_data(
                &(camera.view_proj() * mirror),
                &Matrix4::identity(),
                camera,
                Some(floor_z),
                1.0,
            ),
        );
        let shadows = light_cams
            .iter()
            .map(|m| {
                uniform(
                    "shadow pass",
                    &pass_data(m, &Matrix4::identity(), camera, None, 2.0),
                )
            })
            .collect();
        FrameUniforms {
            globals,
            main,
            reflection,
            shadows,
        }
    }
}

fn push_matrix(out: &mut Vec<f32>, m: &Matrix4<f64>) {
    out.extend(m.as_slice().iter().map(|&x| x as f32));
}

fn push4(out: &mut Vec<f32>, v: [f64; 4]) {
    out.extend(v.map(|x| x as f32));
}

/// The `Globals` uniform of `scene.wgsl`, field by field.
fn globals_data(
    scene: &SceneBounds,
    lights: &[PlacedLight; 3],
    light_cams: &[Matrix4<f64>],
    floor_z: f64,
    style: &Style,
    options: &RenderOptions,
) -> Vec<f32> {
    let mut d = Vec::with_capacity(128);
    for m in light_cams {
        push_matrix(&mut d, m);
    }
    for l in lights {
        push4(
            &mut d,
            [l.position.x, l.position.y, l.position.z, l.intensity],
        );
    }
    for l in lights {
        let area = if l.half_u.norm() > 0.0 { 1.0 } else { 0.0 };
        push4(&mut d, [l.half_u.x, l.half_u.y, l.half_u.z, area]);
    }
    for l in lights {
        let ref_d2 = (l.target - l.position).norm_squared();
        push4(&mut d, [l.half_v.x, l.half_v.y, l.half_v.z, ref_d2]);
    }
    let (c, r) = (scene.centre, scene.radius);
    push4(&mut d, [c.x, c.y, c.z, r]);
    let half = (scene.hi - scene.lo) / 2.0;
    push4(&mut d, [half.x, half.y, 2.5 * r, floor_z]);
    push4(
        &mut d,
        [
            style.material.shader_index() as f64,
            style.specularity as f64,
            style.opacity as f64,
            style.texture_scale as f64,
        ],
    );
    let floor = match style.floor {
        Floor::None => 0.0,
        Floor::Matte => 1.0,
        Floor::Glossy => 2.0,
    };
    let shadows = if style.shadows { 1.0 } else { 0.0 };
    let background = match style.background {
        Background::Studio => 0.0,
        Background::Transparent => 1.0,
    };
    push4(
        &mut d,
        [
            floor,
            shadows,
            background,
            1.0 / options.shadow_map_size as f64,
        ],
    );
    let (w, h) = (options.width as f64, options.height as f64);
    push4(&mut d, [w, h, 1.0 / w, 1.0 / h]);
    d
}

/// The `Pass` uniform of `scene.wgsl`. With `mirror_floor`, the eye and view direction are
/// mirrored about that plane (the reflection pass shades as seen from the mirrored camera).
fn pass_data(
    view_proj: &Matrix4<f64>,
    model: &Matrix4<f64>,
    camera: &Camera,
    mirror_floor: Option<f64>,
    mode: f64,
) -> Vec<f32> {
    let mut d = Vec::with_capacity(40);
    push_matrix(&mut d, view_proj);
    push_matrix(&mut d, model);
    let mut eye = camera.eye;
    let mut toward = -camera.forward;
    if let Some(f) = mirror_floor {
        eye.z = 2.0 * f - eye.z;
        toward.z = -toward.z;
    }
    push4(&mut d, [eye.x, eye.y, eye.z, mode]);
    let ortho = matches!(camera.projection, CameraProjection::Orthographic { .. });
    push4(
        &mut d,
        [toward.x, toward.y, toward.z, if ortho { 1.0 } else { 0.0 }],
    );
    d
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::super::super::camera::View;
    use super::super::super::lighting::place_lights;
    use super::*;

    /// Size in floats of a WGSL struct made of vec4, mat4x4 and arrays of them.
    fn wgsl_struct_floats(shader: &str, name: &str) -> usize {
        let body = shader
            .split(&format!("struct {name} {{"))
            .nth(1)
            .and_then(|s| s.split("};").next())
            .unwrap();
        body.lines()
            .map(|l| l.trim())
            .filter(|l| !l.starts_with("//") && l.contains(':'))
            .map(|l| {
                let ty = l.split_once(':').unwrap().1;
                let one = if ty.contains("mat4x4") { 16 } else { 4 };
                let count = ty
                    .split(", ")
                    .nth(1)
                    .and_then(|n| n.trim_end_matches(['>', ',']).parse().ok())
                    .unwrap_or(1);
                one * count
            })
            .sum()
    }

    #[test]
    fn uniform_layouts_match_the_shader() {
        let shader = include_str!("../shaders/scene.wgsl");
        let pts = [Point3::origin(), Point3::new(1.0, 1.0, 1.0)];
        let cam = View::default().frame(&pts, 1.0);
        let pass = pass_data(&Matrix4::identity(), &Matrix4::identity(), &cam, None, 0.0);
        assert_eq!(pass.len(), wgsl_struct_floats(shader, "Pass"));
        let b = SceneBounds {
            lo: pts[0],
            hi: pts[1],
            centre: Point3::new(0.5, 0.5, 0.5),
            radius: 0.9,
        };
        let lights = place_lights(crate::render::Lights::ALL, b.centre, b.radius, &cam);
        let cams: Vec<_> = lights.iter().map(|l| light_view_proj(l, 0.9)).collect();
        let g = globals_data(
            &b,
            &lights,
            &cams,
            0.0,
            &Style::default(),
            &RenderOptions::default(),
        );
        assert_eq!(g.len(), wgsl_struct_floats(shader, "Globals"));
        assert_eq!(g.len(), 104);
    }
}
