//! One picture, pass by pass: uniforms and targets, shadow maps, the floor's reflection, the
//! main pass, and the read-back picture.

use image::RgbaImage;

use super::super::billboards::{Billboard, BILLBOARD_VERTEX_FLOATS};
use super::super::camera::Camera;
use super::super::gpu_scene::GpuScene;
use super::super::lighting::place_lights;
use super::super::renderer::Renderer;
use super::super::style::{Background, Floor, Style};
use super::super::targets::{self, TargetsKey};
use super::super::{RenderError, RenderOptions};
use super::main_pass::MainPass;
use super::readback::{read_back, unpremultiply};
use super::reflection::reflection;
use super::scene_draw::SceneDraw;
use super::shadow::shadow_maps;
use super::uniforms::FrameUniforms;

impl Renderer {
    /// Draws an uploaded scene from a framed camera, then `billboards` over it.
    pub(crate) fn draw(
        &self,
        scene: &GpuScene,
        camera: &Camera,
        style: &Style,
        options: &RenderOptions,
        billboards: &[Billboard<'_>],
    ) -> Result<RgbaImage, RenderError> {
        let (w, h) = (options.width, options.height);
        let samples = self.samples(options);
        let b = scene.bounds;
        let lights = place_lights(style.lights, b.centre, b.radius, camera);
        let floor_z = b.lo.z - 1e-4 * b.radius;
        let shadows = style.shadows && style.lights.any();
        let glossy = style.floor == Floor::Glossy;
        let uniforms = FrameUniforms::new(&self.gpu, &b, &lights, camera, floor_z, style, options);

        // Targets, kept between draws of the same size.
        // The reflection is blurred on the floor anyway: half resolution is enough.
        let reflection_size = if glossy {
            (w.div_ceil(2), h.div_ceil(2))
        } else {
            (1, 1)
        };
        let targets = targets::take(
            &self.targets,
            &self.gpu,
            TargetsKey {
                size: (w, h),
                samples,
                shadow_size: if shadows { options.shadow_map_size } else { 16 },
                reflection: reflection_size,
            },
        );
        let billboard_vertices = self.billboard_vertices(camera, billboards);

        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        let object = SceneDraw {
            renderer: self,
            scene,
        };
        // 1. Shadow maps.
        if shadows {
            shadow_maps(
                &object,
                &mut encoder,
                &lights,
                &uniforms.globals,
                &uniforms.shadows,
                &targets.shadow_layers,
            );
        }
        let opaque = style.opacity >= 1.0;
        // 2. The scene mirrored about the floor, for the glossy floor to sample.
        if glossy {
            let pass = &uniforms.reflection;
            reflection(
                &object,
                &mut encoder,
                &targets,
                &uniforms.globals,
                pass,
                opaque,
            );
        }
        // 3. Background, floor, scene.
        let main = MainPass {
            globals: &uniforms.globals,
            pass_uniform: &uniforms.main,
            samples,
            glossy,
            opaque,
            style,
            billboards,
            billboard_vertices: billboard_vertices.as_ref(),
        };
        main.encode(&object, &mut encoder, &targets);

        // 4. Read back.
        let mut pixels = read_back(&self.gpu, encoder, &targets)?;
        targets::keep(&self.targets, targets);
        if style.background == Background::Transparent {
            unpremultiply(&mut pixels);
        }
        RgbaImage::from_raw(w, h, pixels)
            .ok_or_else(|| RenderError::Internal("picture buffer has the wrong size".into()))
    }

    /// The billboards' quads as seen by `camera`, in one vertex buffer; `None` for none.
    fn billboard_vertices(
        &self,
        camera: &Camera,
        billboards: &[Billboard<'_>],
    ) -> Option<wgpu::Buffer> {
        (!billboards.is_empty()).then(|| {
            let mut v = Vec::with_capacity(billboards.len() * 6 * BILLBOARD_VERTEX_FLOATS);
            for b in billboards {
                b.vertices(camera, &mut v);
            }
            self.gpu
                .buffer("billboards", &v, wgpu::BufferUsages::VERTEX)
        })
    }
}
