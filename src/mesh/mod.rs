//! Indexed triangle meshes and scenes; metrics, marching cubes over sampled distance fields,
//! smoothing.
//!
//! Conventions: metres (or millimetres once a mesh is a print job's), counter-clockwise
//! winding seen from outside, distance fields negative inside. This module imports no other
//! module of the crate.
//!
//! Files, one concept each:
//! - [`metrics`](Mesh::signed_volume): volume, area, degenerate triangles, the [`MeshReport`];
//! - `topology`: the shared edge map ([`EdgeTopology`]), Euler characteristic, genus,
//!   connected components, watertight / manifold / orientation checks;
//! - `winding`: generalized winding numbers, used to tell cavities from inverted shells;
//! - `aabb`: [`Aabb`]; `solid`: the checked [`Solid`] and [`SolidMm`]; `invariants`: the
//!   one check of a solid's invariants ([`check_solid_invariants`]); `grid`: [`ScalarGrid`];
//! - `marching_cubes` and `marching_cubes_table`: [`marching_cubes`];
//! - `smooth`: [`Smoothing`], [`laplacian_smooth`], [`taubin_smooth`];
//! - `weld`: vertex welding and compaction; `transform`: rigid and affine maps, `append`;
//! - `repair`: repairs of meshes from elsewhere (duplicates, orientation, holes, a solid from
//!   the winding number), each saying what it did ([`repair::repair_for_print`]);
//! - `part_role`: what a scene's [`Part`] shows ([`PartRole`], [`PartKind`], [`PartSet`]);
//! - `error`: [`MeshError`].
//!
//! Invariant of a well-formed [`Mesh`]: every triangle index is `< positions.len()`, and
//! `colours`, when present, has one entry per position ([`Mesh::validate`] checks it). The
//! metrics never panic on a malformed mesh: triangles with out-of-range indices are skipped.

mod normals;

use nalgebra::Point3;

mod aabb;
mod canonical_order;
mod error;
mod grid;
mod grid_closing;
mod invariants;
mod marching_cubes;
mod marching_cubes_table;
mod metrics;
mod part_role;
pub mod repair;
pub mod shapes;
mod smooth;
mod solid;
mod topology;
mod transform;
mod weld;
mod winding;

pub use aabb::Aabb;
pub use error::MeshError;
pub use grid::ScalarGrid;
pub use invariants::check_solid_invariants;
pub(crate) use invariants::debug_assert_solid;
pub use marching_cubes::{marching_cubes, EdgeSample, IsoSurface};
pub use metrics::MeshReport;
pub use part_role::{PartKind, PartRole, PartSet};
pub use smooth::{laplacian_smooth, taubin_smooth, Smoothing};
pub use solid::{Solid, SolidMm};
pub use topology::EdgeTopology;
pub use winding::winding_number;

/// A linear RGBA colour, each channel in `[0, 1]`.
pub type Rgba = [f32; 4];

/// Opaque white, the colour given to vertices that had none when meshes with and without
/// colours are joined.
pub const WHITE: Rgba = [1.0, 1.0, 1.0, 1.0];

/// An indexed triangle mesh with optional per-vertex colours.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<Point3<f64>>,
    /// Triangles as indices into `positions`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// Per-vertex colours (same length as `positions`), or `None`.
    pub colours: Option<Vec<Rgba>>,
}

impl Mesh {
    /// A mesh without colours.
    pub fn new(positions: Vec<Point3<f64>>, triangles: Vec<[u32; 3]>) -> Self {
        Mesh {
            positions,
            triangles,
            colours: None,
        }
    }

    /// Number of vertex positions (referenced or not).
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Whether the mesh has no triangles.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The three corner positions of triangle `t`, or `None` when `t` or one of its indices is
    /// out of range.
    pub fn triangle_points(&self, t: usize) -> Option<[Point3<f64>; 3]> {
        let tri = self.triangles.get(t)?;
        Some([
            *self.positions.get(tri[0] as usize)?,
            *self.positions.get(tri[1] as usize)?,
            *self.positions.get(tri[2] as usize)?,
        ])
    }

    /// Checks the structural invariant: indices in range, finite coordinates, one colour per
    /// vertex.
    ///
    /// # Errors
    /// [`MeshError::IndexOutOfRange`] for the first bad index, [`MeshError::NonFinite`] when a
    /// coordinate is NaN or infinite, [`MeshError::ColourCount`] for a colour list of the wrong
    /// length.
    pub fn validate(&self) -> Result<(), MeshError> {
        let n = self.positions.len();
        for (t, tri) in self.triangles.iter().enumerate() {
            if let Some(&index) = tri.iter().find(|&&i| i as usize >= n) {
                return Err(MeshError::IndexOutOfRange {
                    triangle: t,
                    index,
                    vertex_count: n,
                });
            }
        }
        let mut bad = self
            .positions
            .iter()
            .enumerate()
            .filter(|(_, p)| !p.coords.iter().all(|c| c.is_finite()));
        if let Some((first, _)) = bad.next() {
            return Err(MeshError::NonFinite {
                count: 1 + bad.count(),
                first,
            });
        }
        if let Some(c) = &self.colours {
            if c.len() != n {
                return Err(MeshError::ColourCount {
                    colours: c.len(),
                    vertices: n,
                });
            }
        }
        Ok(())
    }
}

/// A named, coloured piece of a scene (one body part's sweep, a keypose, a volume...).
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Name shown in viewers and reports (`"left hand"`, `"figure 3"`).
    pub name: String,
    /// The geometry.
    pub mesh: Mesh,
    /// The part's base colour, used where the mesh has no vertex colours, and as its material.
    pub colour: Rgba,
    /// What the part shows, for readers that group and key parts (never parsed from `name`).
    pub role: PartRole,
}

impl Part {
    /// A part from its name, mesh and base colour, of unknown role ([`PartKind::Other`]).
    pub fn new(name: impl Into<String>, mesh: Mesh, colour: Rgba) -> Self {
        Part {
            name: name.into(),
            mesh,
            colour,
            role: PartRole::default(),
        }
    }

    /// The same part with `role`.
    pub fn with_role(self, role: PartRole) -> Self {
        Part { role, ..self }
    }
}

/// Everything one command produces: the parts, in the order they were made.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// The parts.
    pub parts: Vec<Part>,
}

impl Scene {
    /// The box around all parts, or `None` when no part has triangles.
    pub fn bounding_box(&self) -> Option<Aabb> {
        self.parts
            .iter()
            .filter_map(|p| p.mesh.bounding_box())
            .reduce(|a, b| a.union(&b))
    }

    /// All parts joined into one mesh with vertex colours; a part without vertex colours
    /// gives its vertices the part's base colour.
    pub fn merged(&self) -> Mesh {
        let mut out = Mesh {
            colours: Some(Vec::new()),
            ..Mesh::default()
        };
        for p in &self.parts {
            let mut m = p.mesh.clone();
            if m.colours.is_none() {
                m.colours = Some(vec![p.colour; m.positions.len()]);
            }
            out.append(&m);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::topology::tests::cube;
    use super::*;

    #[test]
    fn scene_merges_parts_with_colours() {
        let red = [1.0, 0.0, 0.0, 1.0];
        let mut coloured = cube([2.0, 0.0, 0.0], 1.0);
        coloured.colours = Some(vec![[0.0, 0.0, 1.0, 1.0]; 8]);
        let scene = Scene {
            parts: vec![
                Part::new("a", cube([0.0; 3], 1.0), red),
                Part::new("b", coloured, WHITE),
            ],
        };
        let m = scene.merged();
        assert_eq!(m.positions.len(), 16);
        let c = m.colours.as_ref().unwrap();
        assert_eq!(c[0], red);
        assert_eq!(c[15], [0.0, 0.0, 1.0, 1.0]);
        assert!(m.validate().is_ok());
        let b = scene.bounding_box().unwrap();
        assert_eq!(b.max, Point3::new(3.0, 1.0, 1.0));
        assert!(Scene::default().bounding_box().is_none());
    }
}
