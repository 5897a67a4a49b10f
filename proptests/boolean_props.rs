//! Boolean identities on random overlapping closed meshes, through the booleans the project
//! uses: the union of `fab::union_parts` (the crate's entry point) and manifold-rust's
//! intersection and difference (the crate's engine; `fab` exposes no intersection or
//! difference of its own). Volumes are the tests' own tetrahedron sums over the output
//! meshes, not the engine's:
//!
//! - vol(A u B) = vol(A) + vol(B) - vol(A n B)
//! - vol(A - B) = vol(A) - vol(A n B)
//! - vol(A u B) = vol(A - B) + vol(B - A) + vol(A n B)

use mosculp::fab::union_parts;
use mosculp::mesh::{Mesh, Part};
use proptest::prelude::*;

use crate::common::engine::{manifold_of, mesh_of};
use crate::common::facts;
use crate::generators::{random_prim, Prim, PrintScene};

/// Tolerance of the identities, relative to vol(A) + vol(B). Manifold's booleans are
/// topologically exact (symbolic perturbation); the only inexact arithmetic is each new
/// vertex where an edge crosses a face, rounded once in f64 (~1e-16 of the coordinates), and
/// both sides of an identity use the same crossings. Edges shorter than the engine's
/// epsilon (~1e-12 of the bounding box here) may be collapsed, moving a vertex by that much,
/// so a volume by at most epsilon x area ~ 1e-12 of vol(A) + vol(B) for these shapes; the
/// sums themselves round at ~1e-15. 1e-9 leaves three orders of magnitude of room and still
/// catches a dropped or doubled triangle (>= 1e-4 of the volume of these meshes).
const IDENTITY_REL: f64 = 1e-9;

/// A closed mesh of one primitive (metres: the scene's units).
fn prim_mesh(p: &Prim) -> Mesh {
    let scene = PrintScene {
        prims: vec![p.clone()],
        scale: None,
    }
    .scene();
    scene.parts.into_iter().next().expect("one part").mesh
}

/// Two primitives, the second moved to within a few mm of the first's centre, so that they
/// overlap in most cases (some are disjoint or nested, where the identities hold too).
fn overlapping_pair() -> impl Strategy<Value = (Prim, Prim)> {
    (
        random_prim(),
        random_prim(),
        [-4.0f64..4.0, -4.0f64..4.0, -4.0f64..4.0],
    )
        .prop_map(|(a, b, off)| {
            let centre = |p: &Prim| match p {
                Prim::Sphere(c, _) | Prim::Box(c, _, _) => *c,
                Prim::Capsule(a, b, _) => [0, 1, 2].map(|k| (a[k] + b[k]) / 2.0),
            };
            let (ca, cb) = (centre(&a), centre(&b));
            let d = [0, 1, 2].map(|k| ca[k] + off[k] - cb[k]);
            let mv = |p: [f64; 3]| [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
            let b = match b {
                Prim::Sphere(c, r) => Prim::Sphere(mv(c), r),
                Prim::Capsule(x, y, r) => Prim::Capsule(mv(x), mv(y), r),
                Prim::Box(c, e, r) => Prim::Box(mv(c), e, r),
            };
            (a, b)
        })
}

fn closed_or_empty(m: &Mesh, what: &str) -> Result<(), TestCaseError> {
    let census = facts::edge_census(m);
    prop_assert!(
        census.boundary == 0 && census.nonmanifold == 0 && census.misoriented == 0,
        "{what}: not a closed oriented 2-manifold: {census:?}"
    );
    Ok(())
}

proptest! {
    #![proptest_config(crate::config())]

    #[test]
    fn boolean_volumes_satisfy_inclusion_exclusion((pa, pb) in overlapping_pair()) {
        let (a, b) = (prim_mesh(&pa), prim_mesh(&pb));
        let (va, vb) = (facts::signed_volume(&a), facts::signed_volume(&b));
        prop_assert!(va > 0.0 && vb > 0.0);
        let tol = IDENTITY_REL * (va + vb);
        let union = union_parts(&[
            Part::new("a", a.clone(), [1.0, 0.0, 0.0, 1.0]),
            Part::new("b", b.clone(), [0.0, 0.0, 1.0, 1.0]),
        ])
        .map_err(|e| TestCaseError::fail(format!("union_parts: {e}")))?
        .into_mesh();
        let (ma, mb) = (manifold_of(&a), manifold_of(&b));
        let inter = mesh_of(&ma.intersection(&mb));
        let a_b = mesh_of(&ma.difference(&mb));
        let b_a = mesh_of(&mb.difference(&ma));
        for (m, what) in [(&union, "A u B"), (&inter, "A n B"), (&a_b, "A - B"), (&b_a, "B - A")] {
            closed_or_empty(m, what)?;
        }
        let (vu, vi, vab, vba) = (
            facts::signed_volume(&union),
            facts::signed_volume(&inter),
            facts::signed_volume(&a_b),
            facts::signed_volume(&b_a),
        );
        prop_assert!(vi >= -tol && vi <= va.min(vb) + tol, "vol(A n B) {vi} outside [0, {}]", va.min(vb));
        prop_assert!((vu - (va + vb - vi)).abs() <= tol,
            "vol(A u B) {vu} != vol(A) + vol(B) - vol(A n B) = {} (|diff| {:.3e} > {tol:.3e})",
            va + vb - vi, (vu - (va + vb - vi)).abs());
        prop_assert!((vab - (va - vi)).abs() <= tol,
            "vol(A - B) {vab} != vol(A) - vol(A n B) = {} (|diff| {:.3e})", va - vi, (vab - (va - vi)).abs());
        prop_assert!((vba - (vb - vi)).abs() <= tol,
            "vol(B - A) {vba} != vol(B) - vol(A n B) = {}", vb - vi);
        prop_assert!((vu - (vab + vba + vi)).abs() <= tol,
            "vol(A u B) {vu} != sum of the three disjoint pieces {}", vab + vba + vi);
    }
}
