//! The error type of the `mesh` module.

use thiserror::Error;

/// What a mesh check or a checking constructor ([`Solid::new`](super::Solid::new)) found wrong.
///
/// Every variant names the check that failed and how many elements broke it, so a report can
/// say what to repair.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum MeshError {
    /// The mesh has no triangles.
    #[error("mesh::solid: the mesh has no triangles")]
    Empty,
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "mesh: triangle {triangle} refers to vertex {index}, but the mesh has {vertex_count} vertices"
    )]
    IndexOutOfRange {
        /// Index of the offending triangle.
        triangle: usize,
        /// The vertex index it holds.
        index: u32,
        /// Number of vertices in the mesh.
        vertex_count: usize,
    },
    /// Some vertex coordinates are NaN or infinite.
    #[error("mesh: {count} vertices have non-finite coordinates (first: vertex {first})")]
    NonFinite {
        /// Number of vertices with a non-finite coordinate.
        count: usize,
        /// Index of the first such vertex.
        first: usize,
    },
    /// The colour list does not have one colour per vertex.
    #[error("mesh: {colours} vertex colours for {vertices} vertices")]
    ColourCount {
        /// Length of the colour list.
        colours: usize,
        /// Number of vertices.
        vertices: usize,
    },
    /// A solid's scale to millimetres is not a positive, finite number.
    #[error(
        "mesh::solid: the scale to millimetres must be positive and finite, not {mm_per_unit}"
    )]
    InvalidScale {
        /// The scale given, millimetres per unit of the solid.
        mm_per_unit: f64,
    },
    /// Some triangles repeat a vertex index: they have no area and no orientation.
    #[error("mesh::solid: {count} degenerate triangles repeat a vertex (first: triangle {first})")]
    DegenerateTriangles {
        /// Number of triangles that repeat a vertex.
        count: usize,
        /// Index of the first one.
        first: usize,
    },
    /// Some edges belong to only one triangle: the surface has holes.
    #[error("mesh::solid: not watertight, {boundary_edges} boundary edges")]
    NotWatertight {
        /// Number of edges used by exactly one triangle.
        boundary_edges: usize,
    },
    /// Some edges are shared by more than two triangles.
    #[error(
        "mesh::solid: not edge-manifold, {non_manifold_edges} edges have more than two triangles"
    )]
    NotEdgeManifold {
        /// Number of edges used by three or more triangles.
        non_manifold_edges: usize,
    },
    /// Neighbouring triangles disagree on the winding.
    #[error(
        "mesh::solid: not consistently oriented, {misoriented_edges} edges are traversed twice in the same direction"
    )]
    NotConsistentlyOriented {
        /// Number of shared edges whose two triangles traverse them the same way.
        misoriented_edges: usize,
    },
    /// Some closed components are wound inside out.
    #[error(
        "mesh::solid: not outward, {inward_components} of {components} components are wound inside out"
    )]
    NotOutward {
        /// Number of components whose winding makes the enclosed region negative.
        inward_components: usize,
        /// Number of components.
        components: usize,
    },
}
