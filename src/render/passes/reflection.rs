//! The floor's reflection: the scene mirrored about the floor plane, drawn at half
//! resolution for the glossy floor to sample (blurred) in the main pass.

use nalgebra::Matrix4;

use super::super::bindings::Group;
use super::super::pipeline_key::{Cull, Faces, Target};
use super::super::targets::Targets;
use super::attachments::colour_pass;
use super::scene_draw::SceneDraw;

/// Reflection about the horizontal plane z = `floor_z`.
pub(super) fn mirror_matrix(floor_z: f64) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m[(2, 2)] = -1.0;
    m[(2, 3)] = 2.0 * floor_z;
    m
}

/// Draws the mirrored scene into `targets.reflection`, with the frame's `globals` and the
/// reflection's pass uniform `pass`; an `opaque` scene gets a depth pre-pass first.
pub(super) fn reflection(
    object: &SceneDraw<'_>,
    encoder: &mut wgpu::CommandEncoder,
    targets: &Targets,
    globals: &wgpu::Buffer,
    pass_uniform: &wgpu::Buffer,
    opaque: bool,
) {
    let renderer = object.renderer;
    let device = &renderer.gpu.device;
    let object_faces: &[Faces] = if opaque {
        &[Faces::Opaque]
    } else {
        &[Faces::TransparentCw, Faces::TransparentCcw]
    };
    let g0 = renderer.bindings.group(
        device,
        Group::Globals {
            globals,
            pass: pass_uniform,
        },
    );
    let g1 = renderer.bindings.group(
        device,
        Group::Textures {
            shadow: &targets.shadow_all,
            reflection: &targets.no_reflection,
        },
    );
    if opaque {
        object.depth_prepass(
            encoder,
            &targets.reflection_depth,
            &g0,
            Target::Reflection,
            Cull::Front,
        );
    }
    let mut pass = colour_pass(
        encoder,
        "reflection",
        &targets.reflection,
        None,
        &targets.reflection_depth,
        opaque,
    );
    pass.set_bind_group(0, &g0, &[]);
    pass.set_bind_group(1, &g1, &[]);
    // Mirroring flips the screen winding: back faces are now counter-clockwise.
    for &faces in object_faces {
        object.shaded(&mut pass, Target::Reflection, faces.mirrored(), Cull::Front);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_reflects_about_the_floor() {
        let m = mirror_matrix(0.5);
        let p = m * nalgebra::Vector4::new(1.0, 2.0, 1.25, 1.0);
        assert_eq!(p, nalgebra::Vector4::new(1.0, 2.0, -0.25, 1.0));
    }
}
