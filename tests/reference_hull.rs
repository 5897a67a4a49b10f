//! Convex hull volumes: parry3d-f64's hull (the crate's hull engine) against scipy's qhull,
//! on every mesh of the corpus.

mod common;

use std::collections::BTreeSet;

use common::corpus::{self, assert_close, Tol};
use common::facts;
use mosculp::mesh::Mesh;
use parry3d_f64::transformation::try_convex_hull;

/// Both hulls are the same polytope (all the points given are exact, and the hull's
/// vertices are input points), so the volumes differ only by the rounding of two different
/// tetrahedron sums: ~1e-15 relative. 1e-9 leaves room; an absolute part covers nothing
/// here (no hull is flat).
const HULL: Tol = Tol {
    rel: 1e-9,
    abs: 0.0,
    why: "same polytope, different triangulation and summation",
};

#[test]
fn convex_hull_volume_matches_qhull() {
    for (c, m) in corpus::meshes_at_least(25) {
        let used: BTreeSet<u32> = m.triangles.iter().flatten().copied().collect();
        let points: Vec<_> = used.iter().map(|&i| m.positions[i as usize]).collect();
        let (vertices, triangles) = try_convex_hull(&points)
            .unwrap_or_else(|e| panic!("{}: parry hull failed: {e:?}", c.name));
        let hull = Mesh {
            positions: vertices,
            triangles,
            colours: None,
        };
        facts::assert_solid(&hull, &format!("{}: hull", c.name));
        assert_close(
            &format!("{}: hull volume", c.name),
            facts::signed_volume(&hull),
            c.f64("/convex_hull_volume"),
            HULL,
        );
    }
}
