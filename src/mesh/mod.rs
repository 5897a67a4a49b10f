//! Indexed triangle meshes and scenes; metrics, marching cubes over sampled distance fields,
//! smoothing.
//!
//! Conventions: metres (or millimetres once a mesh is a print job's), counter-clockwise
//! winding seen from outside, distance fields negative inside. This module imports no other
//! module of the crate.

mod normals;

use nalgebra::Point3;

/// A linear RGBA colour, each channel in `[0, 1]`.
pub type Rgba = [f32; 4];

/// An indexed triangle mesh with optional per-vertex colours.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<Point3<f64>>,
    /// Triangles as indices into `positions`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// Per-vertex colours (same length as `positions`), or `None`.
    pub colors: Option<Vec<Rgba>>,
}

/// A named, coloured piece of a scene (one body part's sweep, a keypose, a volume...).
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Name shown in viewers and reports (`"left hand"`, `"figure 3"`).
    pub name: String,
    /// The geometry.
    pub mesh: Mesh,
    /// The part's base colour, used where the mesh has no vertex colours, and as its material.
    pub color: Rgba,
}

/// Everything one command produces: the parts, in the order they were made.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// The parts.
    pub parts: Vec<Part>,
}
