//! Geometric measures of a mesh (signed volume, area, degenerate triangles) and the
//! [`MeshReport`] that gathers every check in one pass.
//!
//! Sums are taken in `f64` with Neumaier compensation over fixed chunks of triangles, so the
//! result does not depend on the number of threads; coordinates are taken relative to the
//! bounding-box centre, which keeps the volume exact to rounding even far from the origin.

use rayon::prelude::*;
use serde::Serialize;

use super::topology::{non_manifold_vertices, Components};
use super::Mesh;
use nalgebra::Point3;

/// Compensated (Neumaier) running sum.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Neumaier {
    sum: f64,
    c: f64,
}

impl Neumaier {
    pub(crate) fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if self.sum.abs() >= x.abs() {
            self.c += (self.sum - t) + x;
        } else {
            self.c += (x - t) + self.sum;
        }
        self.sum = t;
    }

    pub(crate) fn sum(&self) -> f64 {
        self.sum + self.c
    }
}

const CHUNK: usize = 1 << 14;

/// Sums `f(t)` over all triangles with valid indices, deterministically.
fn sum_triangles(mesh: &Mesh, f: impl Fn([Point3<f64>; 3]) -> f64 + Sync) -> f64 {
    let n = mesh.triangles.len();
    let partial: Vec<f64> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut s = Neumaier::default();
            for t in c * CHUNK..((c + 1) * CHUNK).min(n) {
                if let Some(p) = mesh.triangle_points(t) {
                    s.add(f(p));
                }
            }
            s.sum()
        })
        .collect();
    let mut s = Neumaier::default();
    for p in partial {
        s.add(p);
    }
    s.sum()
}

/// Triangle area from its corners.
pub(crate) fn triangle_area(p: &[Point3<f64>; 3]) -> f64 {
    0.5 * (p[1] - p[0]).cross(&(p[2] - p[0])).norm()
}

impl Mesh {
    /// Signed enclosed volume (cubic units of the positions), by the divergence theorem: the
    /// sum over triangles of the signed tetrahedron volumes to a reference point (the
    /// bounding-box centre). Positive for a closed mesh wound outward; meaningful only for a
    /// closed mesh. Triangles with out-of-range indices are skipped.
    pub fn signed_volume(&self) -> f64 {
        let Some(b) = self.bounding_box() else {
            return 0.0;
        };
        let c = b.center();
        sum_triangles(self, |[a, b, d]| {
            (a - c).dot(&(b - c).cross(&(d - c))) / 6.0
        })
    }

    /// Total surface area (square units), the sum of the triangle areas.
    pub fn area(&self) -> f64 {
        sum_triangles(self, |p| triangle_area(&p))
    }

    /// The box around the vertices used by triangles, or `None` when there are no triangles.
    pub fn bounding_box(&self) -> Option<super::Aabb> {
        let mut b: Option<super::Aabb> = None;
        for &i in self.triangles.iter().flatten() {
            if let Some(p) = self.positions.get(i as usize) {
                match &mut b {
                    Some(b) => b.include(p),
                    None => b = Some(super::Aabb::new(*p, *p)),
                }
            }
        }
        b
    }

    /// Indices of triangles whose area is `<= min_area` (square units) or not a number, and
    /// of triangles with a repeated or out-of-range vertex index. `min_area = 0.0` finds the
    /// exactly degenerate ones.
    pub fn degenerate_triangles(&self, min_area: f64) -> Vec<usize> {
        (0..self.triangles.len())
            .into_par_iter()
            .filter(|&t| {
                let [a, b, c] = self.triangles[t];
                if a == b || b == c || a == c {
                    return true;
                }
                match self.triangle_points(t) {
                    Some(p) => {
                        triangle_area(&p).partial_cmp(&min_area)
                            != Some(std::cmp::Ordering::Greater)
                    }
                    None => true,
                }
            })
            .collect()
    }

    /// All metrics and checks at once, sharing one edge map and one component labelling.
    pub fn report(&self) -> MeshReport {
        let topo = self.topology();
        let comps = Components::new(self, topo.vertex_slots);
        let bbox = self.bounding_box();
        let arr = |p: Point3<f64>| [p.x, p.y, p.z];
        MeshReport {
            vertices: self.positions.len(),
            referenced_vertices: topo.referenced_vertices,
            triangles: self.triangles.len(),
            edges: topo.edge_count(),
            volume: self.signed_volume(),
            area: self.area(),
            euler: topo.euler_characteristic(),
            genus: comps.genus(self, &topo),
            components: comps.count(),
            watertight: topo.is_watertight(),
            edge_manifold: topo.is_edge_manifold(),
            consistently_oriented: topo.is_consistently_oriented(),
            outward: comps.outward(self, &topo),
            boundary_edges: topo.boundary_edges,
            non_manifold_edges: topo.non_manifold_edges,
            misoriented_edges: topo.misoriented_edges,
            non_manifold_vertices: non_manifold_vertices(self, &topo).len(),
            bbox_min: bbox.map(|b| arr(b.min)),
            bbox_max: bbox.map(|b| arr(b.max)),
            bbox_size: bbox.map(|b| {
                let s = b.size();
                [s.x, s.y, s.z]
            }),
            degenerate: self.degenerate_triangles(0.0).len(),
        }
    }
}

/// Every metric and check of a mesh, for reports and `--json` output. Lengths are in the
/// mesh's units (metres, or millimetres for a print job).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MeshReport {
    /// Number of vertex positions.
    pub vertices: usize,
    /// Number of vertices used by at least one triangle.
    pub referenced_vertices: usize,
    /// Number of triangles.
    pub triangles: usize,
    /// Number of unique undirected edges.
    pub edges: usize,
    /// Signed enclosed volume ([`Mesh::signed_volume`]).
    pub volume: f64,
    /// Surface area.
    pub area: f64,
    /// Euler characteristic over referenced vertices.
    pub euler: i64,
    /// Total genus ([`Mesh::genus`]), `null` when undefined.
    pub genus: Option<i64>,
    /// Number of connected components (through shared vertices).
    pub components: usize,
    /// Every edge has exactly two triangles.
    pub watertight: bool,
    /// No edge has more than two triangles.
    pub edge_manifold: bool,
    /// Every shared edge is traversed once each way.
    pub consistently_oriented: bool,
    /// Closed and wound outward ([`Mesh::is_outward`]).
    pub outward: bool,
    /// Edges with one triangle.
    pub boundary_edges: usize,
    /// Edges with more than two triangles.
    pub non_manifold_edges: usize,
    /// Shared edges traversed the same way by both triangles.
    pub misoriented_edges: usize,
    /// Vertices that are not a single fan ([`Mesh::non_manifold_vertices`]).
    pub non_manifold_vertices: usize,
    /// Minimum corner of the bounding box of the referenced vertices.
    pub bbox_min: Option<[f64; 3]>,
    /// Maximum corner of the bounding box.
    pub bbox_max: Option<[f64; 3]>,
    /// Size of the bounding box.
    pub bbox_size: Option<[f64; 3]>,
    /// Triangles of exactly zero area or with a repeated index.
    pub degenerate: usize,
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn cube_volume_and_area_far_from_origin() {
        // Exactly representable coordinates: the closed form is exact.
        let m = cube([1.0e6, -2.0e6, 3.0e6], 0.125);
        assert_eq!(m.signed_volume(), 0.125f64.powi(3));
        assert_eq!(m.area(), 6.0 * 0.125 * 0.125);
        let mut f = m.clone();
        f.flip_winding();
        assert_eq!(f.signed_volume(), -(0.125f64.powi(3)));
    }

    #[test]
    fn tetrahedron_closed_form() {
        let m = Mesh::new(
            vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(0.0, 3.0, 0.0),
                Point3::new(0.0, 0.0, 4.0),
            ],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        );
        assert!((m.signed_volume() - 4.0).abs() < 1e-12);
        let slanted: f64 = 0.5
            * Vector3::new(-2.0, 3.0, 0.0)
                .cross(&Vector3::new(-2.0, 0.0, 4.0))
                .norm();
        assert!((m.area() - (3.0 + 4.0 + 6.0 + slanted)).abs() < 1e-12);
        let r = m.report();
        assert!(r.watertight && r.outward && r.genus == Some(0) && r.degenerate == 0);
        assert_eq!(r.bbox_size, Some([2.0, 3.0, 4.0]));
        let json = serde_json::to_string(&r).unwrap();
        assert!(json.contains("\"genus\":0"));
    }

    #[test]
    fn degenerate_and_invalid_triangles() {
        let mut m = cube([0.0; 3], 1.0);
        m.positions.push(Point3::new(0.5, 0.0, 0.0));
        m.triangles.push([0, 1, 8]); // collinear: zero area
        m.triangles.push([0, 0, 1]); // repeated index
        m.triangles.push([0, 1, 99]); // out of range
        assert_eq!(m.degenerate_triangles(0.0), vec![12, 13, 14]);
        assert_eq!(m.degenerate_triangles(0.6), (0..15).collect::<Vec<_>>());
        assert!(m.validate().is_err());
        // The metrics skip the invalid triangle instead of panicking.
        assert!((m.area() - 6.0).abs() < 1e-12);
        let _ = m.report();
    }
}
