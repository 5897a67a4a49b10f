//! Print preparation of the smallest scenes that proptest (`proptests/fab_props.rs`) found
//! to break `fab`, replayed as plain tests with their exact inputs and checked by the tests'
//! own measures: edge census, signed volume, components, triangle areas, and crossing
//! triangles by parry's exact-enough triangle-triangle test on every pair that shares no
//! vertex (not `fab`'s separating-axis test).

mod common;

use common::facts::{assert_solid, components};
use mosculp::fab::{prepare_with, PrepareOptions, Profile};
use mosculp::mesh::shapes::{capsule, uv_sphere};
use mosculp::mesh::{Mesh, Part, Scene};
use nalgebra::{Isometry3, Point3};
use parry3d_f64::query::intersection_test;
use parry3d_f64::shape::Triangle;

/// The scene as proptest's generator builds it: primitives in mm, one part each, in metres.
fn scene(meshes: Vec<Mesh>) -> Scene {
    Scene {
        parts: meshes
            .into_iter()
            .enumerate()
            .map(|(i, mut m)| {
                m.scale(1e-3);
                Part::new(format!("prim {i}"), m, [0.7, 0.4, 0.2, 1.0])
            })
            .collect(),
    }
}

/// The pairs of triangles of `m` that share no vertex and still touch or cross (in a closed
/// surface, triangles meet only where they share vertices).
fn crossing_pairs(m: &Mesh) -> Vec<[usize; 2]> {
    let tris: Vec<[Point3<f64>; 3]> = m
        .triangles
        .iter()
        .map(|t| t.map(|i| m.positions[i as usize]))
        .collect();
    let boxes: Vec<(Point3<f64>, Point3<f64>)> = tris
        .iter()
        .map(|t| (t[0].inf(&t[1]).inf(&t[2]), t[0].sup(&t[1]).sup(&t[2])))
        .collect();
    let id = Isometry3::identity();
    let mut pairs = Vec::new();
    for a in 0..tris.len() {
        for b in a + 1..tris.len() {
            let (ta, tb) = (m.triangles[a], m.triangles[b]);
            let apart =
                (0..3).any(|k| boxes[a].1[k] < boxes[b].0[k] || boxes[b].1[k] < boxes[a].0[k]);
            if apart || ta.iter().any(|v| tb.contains(v)) {
                continue;
            }
            let [p, q] = [tris[a], tris[b]].map(|t| Triangle::new(t[0], t[1], t[2]));
            if intersection_test(&id, &p, &id, &q).unwrap_or(false) {
                pairs.push([a, b]);
            }
        }
    }
    pairs
}

/// A sphere and a thin capsule (0.25 mm, under every minimum wall) 8.6 mm apart, at scale
/// 1.13: thickened, then joined by a strut. For the Form 3 the clean-up of the tiny
/// triangles the booleans left moved one end of a 0.2 um edge onto the other and turned a
/// sliver next to it over, so that it crossed a neighbour (one crossing pair in the
/// report). Seed `cc 78647457...` in `proptests/regressions/regressions.txt`.
#[test]
fn a_sphere_strutted_to_a_thin_capsule_has_no_crossing_triangles_on_any_profile() {
    let s = scene(vec![
        uv_sphere(
            [-7.381606447387458, -2.0508956747672156, 9.96200656015723],
            1.5,
            6,
            8,
        ),
        capsule(
            [-1.2607673533033747, -9.771876481202147, 10.920592208514629],
            [-3.7748125938814123, -15.104763684295415, 9.950883564188528],
            0.24632957935858674,
            6,
            8,
        ),
    ]);
    let options = PrepareOptions {
        scale: Some(1.1332931158296677),
        ..PrepareOptions::default()
    };
    for name in Profile::builtin_names() {
        let profile = Profile::builtin(name).unwrap();
        let job = prepare_with(&s, &profile, &options).unwrap();
        let m = job.solid_mm.mesh();
        assert_solid(m, name);
        assert_eq!(components(m), 1, "{name}: pieces\n{}", job.report);
        let pairs = crossing_pairs(m);
        assert!(
            pairs.is_empty(),
            "{name}: crossing triangles {pairs:?}\n{}",
            job.report
        );
        let smallest = m
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                (b - a).cross(&(c - a)).norm() / 2.0
            })
            .fold(f64::INFINITY, f64::min);
        assert!(smallest >= 1e-8, "{name}: a triangle of {smallest:e} mm^2");
        assert!(
            job.report.checks.iter().all(|c| c.pass),
            "{name}: a check fails\n{}",
            job.report
        );
    }
}
