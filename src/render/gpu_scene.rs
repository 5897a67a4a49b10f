//! Scenes on the device: the checked, flattened meshes ([`super::scene_buffers`]) in vertex
//! and index buffers, with the positions and bounds that framing and lighting need.

use nalgebra::Point3;

use super::camera::SceneBounds;
use super::renderer::Renderer;
use super::scene_buffers::{self, SceneBuffers};
use super::style::Style;
use super::RenderError;
use crate::mesh::Scene;

/// A scene uploaded to the device, with what framing and lighting need.
pub(crate) struct GpuScene {
    pub(super) vertices: wgpu::Buffer,
    pub(super) indices: wgpu::Buffer,
    pub(super) index_count: u32,
    /// The first `closed_index_count` indices are those of closed, outward parts.
    pub(super) closed_index_count: u32,
    /// World positions, for framing.
    pub positions: Vec<Point3<f64>>,
    pub(super) bounds: SceneBounds,
}

impl Renderer {
    /// Checks and uploads a scene.
    pub(crate) fn upload(&self, scene: &Scene, style: &Style) -> Result<GpuScene, RenderError> {
        let SceneBuffers {
            vertices,
            indices,
            closed_index_count,
            positions,
        } = scene_buffers::build(scene, style.colour)?;
        let vertices_buf = self
            .gpu
            .buffer("vertices", &vertices, wgpu::BufferUsages::VERTEX);
        let indices_buf = self
            .gpu
            .buffer("indices", &indices, wgpu::BufferUsages::INDEX);
        let bounds = SceneBounds::of(&positions);
        Ok(GpuScene {
            vertices: vertices_buf,
            indices: indices_buf,
            index_count: indices.len() as u32,
            closed_index_count: closed_index_count as u32,
            positions,
            bounds,
        })
    }
}
