//! Signed distance and generalised winding number at fixed points, against libigl.
//!
//! The crate has no mesh distance query of its own yet: these check parry3d-f64's point
//! projection (the engine the crate uses for distance queries) and the tests' own winding
//! number (tests/common/facts.rs), which the other tests use as an oracle. The crate's
//! `mesh::winding_number` is compared in tests/reference_mesh.rs; a crate distance function,
//! once there is one, is compared here the same way.

mod common;

use common::corpus::{self, assert_close, Tol};
use common::facts;

/// libigl and parry both find the closest point on the nearest triangle, each with its own
/// formula: the distances agree to rounding (1e-15 of the mesh size); 1e-9 leaves room.
const DISTANCE: Tol = Tol {
    rel: 1e-9,
    abs: 1e-12,
    why: "closest point on a triangle by two formulas",
};

/// Both sum the same atan2 terms (Van Oosterom-Strackee) in the same order: rounding only.
/// Absolute, because 0 (outside) is a common value.
const WINDING: Tol = Tol {
    rel: 0.0,
    abs: 1e-10,
    why: "same solid-angle sum, rounding only",
};

#[test]
fn unsigned_distance_matches_libigl() {
    for c in corpus::cases(Some("mesh")) {
        let m = corpus::read_obj_plain(&c.input_path("mesh"));
        let tm = facts::parry_trimesh(&m);
        let expected = c.f64s("/samples/unsigned_distance");
        for (i, p) in c.points("/samples/points").iter().enumerate() {
            assert_close(
                &format!("{}: distance at point {i}", c.name),
                facts::unsigned_distance(&tm, p),
                expected[i],
                DISTANCE,
            );
        }
    }
}

#[test]
fn winding_number_matches_libigl() {
    for c in corpus::cases(Some("mesh")) {
        let m = corpus::read_obj_plain(&c.input_path("mesh"));
        let expected = c.f64s("/samples/winding_number");
        for (i, p) in c.points("/samples/points").iter().enumerate() {
            assert_close(
                &format!("{}: winding number at point {i}", c.name),
                facts::winding_number(&m, p),
                expected[i],
                WINDING,
            );
        }
    }
}

#[test]
fn signed_distance_matches_libigl() {
    let mut negative = 0;
    for c in corpus::cases(Some("mesh")) {
        let m = corpus::read_obj_plain(&c.input_path("mesh"));
        let tm = facts::parry_trimesh(&m);
        let expected = c.f64s("/samples/signed_distance");
        for (i, p) in c.points("/samples/points").iter().enumerate() {
            let d = facts::signed_distance(&m, &tm, p);
            negative += usize::from(d < 0.0);
            assert_close(
                &format!("{}: signed distance at point {i}", c.name),
                d,
                expected[i],
                DISTANCE,
            );
        }
    }
    assert!(
        negative > 50,
        "too few inside points ({negative}) to test the sign"
    );
}
