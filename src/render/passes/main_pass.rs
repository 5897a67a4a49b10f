//! The picture: the scene, floor and backdrop, front to back so depth testing spares the
//! shading of hidden pixels, then see-through surfaces and billboards over them.

use super::super::billboards::Billboard;
use super::super::bindings::Group;
use super::super::pipeline_key::{Cull, Faces, PipelineKey, Target};
use super::super::style::{Background, Floor, Style};
use super::super::targets::Targets;
use super::attachments::colour_pass;
use super::scene_draw::SceneDraw;

/// What the main pass draws with, besides the scene and the targets.
pub(super) struct MainPass<'a> {
    /// The frame's `Globals` uniform.
    pub globals: &'a wgpu::Buffer,
    /// The main camera's `Pass` uniform.
    pub pass_uniform: &'a wgpu::Buffer,
    /// Samples per pixel.
    pub samples: u32,
    /// Whether the floor samples the reflection drawn before.
    pub glossy: bool,
    /// Whether the scene is opaque (and its depth pre-passed).
    pub opaque: bool,
    /// Floor and background.
    pub style: &'a Style,
    /// The billboards, and their vertices when there are any.
    pub billboards: &'a [Billboard<'a>],
    /// [`super::super::billboards::BILLBOARD_VERTEX_FLOATS`] floats a vertex, six vertices a
    /// billboard.
    pub billboard_vertices: Option<&'a wgpu::Buffer>,
}

impl MainPass<'_> {
    /// Draws the picture into `targets` (the multisampled one resolved into the read one).
    pub(super) fn encode(
        &self,
        object: &SceneDraw<'_>,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
    ) {
        let renderer = object.renderer;
        let device = &renderer.gpu.device;
        let (samples, opaque, style) = (self.samples, self.opaque, self.style);
        let g0 = renderer.bindings.group(
            device,
            Group::Globals {
                globals: self.globals,
                pass: self.pass_uniform,
            },
        );
        let reflection = if self.glossy {
            &targets.reflection
        } else {
            &targets.no_reflection
        };
        let g1 = renderer.bindings.group(
            device,
            Group::Textures {
                shadow: &targets.shadow_all,
                reflection,
            },
        );
        let (view, resolve) = match &targets.msaa_view {
            Some(m) => (m, Some(&targets.resolved_view)),
            None => (&targets.resolved_view, None),
        };
        if opaque {
            object.depth_prepass(
                encoder,
                &targets.depth,
                &g0,
                Target::Main { samples },
                Cull::Back,
            );
        }
        let mut pass = colour_pass(encoder, "main", view, resolve, &targets.depth, opaque);
        pass.set_bind_group(0, &g0, &[]);
        pass.set_bind_group(1, &g1, &[]);
        // Front to back, so depth testing spares the shading of hidden pixels: opaque
        // scene, floor (which blends into the backdrop itself), backdrop where nothing
        // else is, and see-through scenes last.
        let target = Target::Main { samples };
        if opaque {
            object.shaded(&mut pass, target, Faces::Opaque, Cull::Back);
        }
        if style.floor != Floor::None {
            pass.set_pipeline(&renderer.pipeline(PipelineKey::Floor { samples }));
            pass.draw(0..6, 0..1);
        }
        if style.background == Background::Studio {
            pass.set_pipeline(&renderer.pipeline(PipelineKey::Background { samples }));
            pass.draw(0..3, 0..1);
        }
        if !opaque {
            object.shaded(&mut pass, target, Faces::TransparentCw, Cull::Back);
            object.shaded(&mut pass, target, Faces::TransparentCcw, Cull::Back);
        }
        // Last, over the scene and through its depth: unlit, see-through pictures.
        if let Some(buffer) = self.billboard_vertices {
            pass.set_pipeline(&renderer.pipeline(PipelineKey::Billboard { samples }));
            pass.set_vertex_buffer(0, buffer.slice(..));
            for (i, b) in self.billboards.iter().enumerate() {
                pass.set_bind_group(0, &b.texture.group, &[]);
                let first = 6 * i as u32;
                pass.draw(first..first + 6, 0..1);
            }
        }
    }
}
