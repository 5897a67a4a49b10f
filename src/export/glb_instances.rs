//! The glTF reader's bound on instancing (see [`super::instance_count`]): nodes may share a
//! mesh and a node may list a child more than once, so a small file can name a scene of
//! more triangles than any machine holds. Counted before the reader walks the nodes.

use std::path::Path;

use super::instance_count::{InstanceCounter, MAX_INSTANCED_ELEMENTS};
use super::ExportError;

/// Vertices plus triangles of one mesh, as its accessors declare them.
fn mesh_elements(mesh: &gltf::Mesh) -> u64 {
    mesh.primitives()
        .map(|p| {
            let vertices = p
                .get(&gltf::Semantic::Positions)
                .map_or(0, |a| a.count() as u64);
            let corners = p.indices().map_or(vertices, |a| a.count() as u64);
            vertices.saturating_add(corners / 3)
        })
        .fold(0, u64::saturating_add)
}

/// Refuses, naming the root node, a scene whose nodes would expand it past
/// [`MAX_INSTANCED_ELEMENTS`] vertices and triangles and past what the file's meshes store.
pub(super) fn check_instancing(
    document: &gltf::Document,
    roots: &[gltf::Node],
    path: &Path,
) -> Result<(), ExportError> {
    let nodes: Vec<gltf::Node> = document.nodes().collect();
    let own = |i: usize| nodes[i].mesh().map_or(0, |m| mesh_elements(&m));
    let children = |i: usize| nodes[i].children().map(|c| c.index()).collect();
    let stored = document
        .meshes()
        .map(|m| mesh_elements(&m))
        .fold(0, u64::saturating_add);
    let limit = stored.max(MAX_INSTANCED_ELEMENTS);
    let mut counter = InstanceCounter::new();
    let mut total = 0u64;
    for root in roots {
        total = total.saturating_add(counter.count(root.index(), &own, &children));
        if total > limit {
            return Err(ExportError::malformed(
                path,
                format!("node {}", root.index()),
                format!(
                    "the scene's nodes expand it to more than {limit} vertices and triangles \
                     (the file's meshes store {stored}): refused"
                ),
            ));
        }
    }
    Ok(())
}
