//! Drawing an uploaded scene's triangles into a pass: the closed, outward parts (first in the
//! index buffer) with their back faces culled, the rest two-sided; and the depth pre-pass.

use super::super::gpu_scene::GpuScene;
use super::super::pipeline_key::{Cull, Faces, PipelineKey, Target};
use super::super::renderer::Renderer;
use super::attachments::depth_attachment;

/// A scene on the device with the renderer whose pipelines draw it.
pub(super) struct SceneDraw<'a> {
    /// The renderer (pipelines).
    pub renderer: &'a Renderer,
    /// The scene's buffers.
    pub scene: &'a GpuScene,
}

impl SceneDraw<'_> {
    /// Draws the scene: the closed parts with `closed_cull`, the rest two-sided, each with
    /// the pipeline `key` gives for its culling.
    pub(super) fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        key: &dyn Fn(Cull) -> PipelineKey,
        closed_cull: Cull,
    ) {
        let scene = self.scene;
        let (closed_n, all_n) = (scene.closed_index_count, scene.index_count);
        pass.set_vertex_buffer(0, scene.vertices.slice(..));
        pass.set_index_buffer(scene.indices.slice(..), wgpu::IndexFormat::Uint32);
        for (range, cull) in [(0..closed_n, closed_cull), (closed_n..all_n, Cull::None)] {
            if !range.is_empty() {
                pass.set_pipeline(&self.renderer.pipeline(key(cull)));
                pass.draw_indexed(range, 0, 0..1);
            }
        }
    }

    /// Draws the shaded scene's `faces` into `target`, the closed parts culled by
    /// `closed_cull` where opaque.
    pub(super) fn shaded(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        target: Target,
        faces: Faces,
        closed_cull: Cull,
    ) {
        self.draw(
            pass,
            &|cull| PipelineKey::object(target, faces, cull),
            closed_cull,
        );
    }

    /// Writes the opaque scene's depth into `depth` (cleared first), for the shading pass that
    /// follows to shade only the nearest fragment of each pixel.
    pub(super) fn depth_prepass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        depth: &wgpu::TextureView,
        globals: &wgpu::BindGroup,
        target: Target,
        closed_cull: Cull,
    ) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("depth pre-pass"),
            color_attachments: &[],
            depth_stencil_attachment: Some(depth_attachment(depth)),
            ..Default::default()
        });
        pass.set_bind_group(0, globals, &[]);
        self.draw(
            &mut pass,
            &|cull| PipelineKey::Depth { target, cull },
            closed_cull,
        );
    }
}
