//! Signed distance and generalised winding number at fixed points, against libigl.
//!
//! The crate has no mesh distance query of its own yet: these check parry3d-f64's point
//! projection (the engine the crate uses for distance queries) and the tests' own winding
//! number (tests/common/facts.rs), which the other tests use as an oracle. The crate's
//! `mesh::winding_number` is compared in tests/reference_mesh.rs; a crate distance function,
//! once there is one, is compared here the same way.

mod common;

use common::corpus::{self, Tol, WINDING};
use common::facts;

/// libigl and parry both find the closest point on the nearest triangle, each with its own
/// formula: the distances agree to rounding (1e-15 of the mesh size); 1e-9 leaves room.
const DISTANCE: Tol = Tol {
    rel: 1e-9,
    abs: 1e-12,
    why: "closest point on a triangle by two formulas",
};

#[test]
fn unsigned_distance_matches_libigl() {
    for (c, m) in corpus::meshes_at_least(25) {
        let tm = facts::parry_trimesh(&m);
        corpus::assert_at_samples(&c, "unsigned_distance", "distance", DISTANCE, |p| {
            facts::unsigned_distance(&tm, p)
        });
    }
}

#[test]
fn winding_number_matches_libigl() {
    for (c, m) in corpus::meshes_at_least(25) {
        corpus::assert_at_samples(&c, "winding_number", "winding number", WINDING, |p| {
            facts::winding_number(&m, p)
        });
    }
}

#[test]
fn signed_distance_matches_libigl() {
    let mut negative = 0;
    for (c, m) in corpus::meshes_at_least(25) {
        let tm = facts::parry_trimesh(&m);
        corpus::assert_at_samples(&c, "signed_distance", "signed distance", DISTANCE, |p| {
            let d = facts::signed_distance(&m, &tm, p);
            negative += usize::from(d < 0.0);
            d
        });
    }
    assert!(
        negative > 50,
        "too few inside points ({negative}) to test the sign"
    );
}
