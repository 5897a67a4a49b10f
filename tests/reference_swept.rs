//! Swept volumes of a moving capsule (reference/corpus/swept): the union of the capsules at
//! the given frames, and the continuous sweep (closed form by Steiner's formula where the
//! swept segment set is convex, else dense sampling).
//!
//! Until `sculpt` has a capsule sweep of its own, this meshes the union of capsules with
//! the crate's marching cubes, which is the sculpture's path (distance field, then
//! `marching_cubes`), and checks the volume against the reference.

mod common;

use common::corpus::{self, assert_close, Case, Tol};
use mosculp::mesh::{marching_cubes, ScalarGrid};
use nalgebra::Point3;

/// A capsule's segment at one frame.
type Segment = (Point3<f64>, Point3<f64>);

fn frames(c: &Case) -> (f64, Vec<Segment>) {
    let r = c.input["radius"].as_f64().expect("radius");
    let f = c.input["frames"]
        .as_array()
        .expect("frames")
        .iter()
        .map(|f| {
            let p = |k: &str| {
                let v = corpus::f64s_of(&f[k]);
                Point3::new(v[0], v[1], v[2])
            };
            (p("a"), p("b"))
        })
        .collect();
    (r, f)
}

fn segment_distance(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + t * ab)).norm()
}

fn union_distance(p: &Point3<f64>, r: f64, frames: &[Segment]) -> f64 {
    frames
        .iter()
        .map(|(a, b)| segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min)
        - r
}

/// Distance to a segment by two formulas: rounding of a few products.
const DISTANCE: Tol = Tol {
    rel: 0.0,
    abs: 1e-12,
    why: "point-segment distance, rounding only",
};

#[test]
fn union_of_frames_distance_matches_and_bounds_the_continuous_sweep() {
    let cases = corpus::cases_at_least("swept", 3);
    for c in &cases {
        let (r, fr) = frames(c);
        let pts = corpus::points_of(&c.input["sample_points"]);
        let disc = c.f64s("/union_of_frames_signed_distance");
        let cont = c.f64s("/continuous_signed_distance");
        for (i, p) in pts.iter().enumerate() {
            let d = union_distance(p, r, &fr);
            assert_close(&format!("{}: point {i}", c.name), d, disc[i], DISTANCE);
            // the continuous sweep contains every frame's capsule
            assert!(cont[i] <= d + 1e-12, "{}: point {i}", c.name);
        }
        if let Some(exact) = c
            .get("/continuous_volume_analytic")
            .and_then(|v| v.as_f64())
        {
            // the dense-sampling reference itself was checked against the closed form
            assert!((c.f64("/continuous_volume_dense") - exact).abs() < 1e-4 * exact);
        }
    }
}

/// The union of the frames' capsules meshed by the crate's marching cubes at spacings r/4
/// and r/6, Richardson-extrapolated (the error of marching cubes on a distance field is
/// c h^2 + o(h^2)), against the reference's dense-sampling volume (libigl's marching cubes,
/// extrapolated the same way). The reference is within 3e-5 of Steiner's closed form on the
/// two convex sweeps; the crate's triangulation differs from libigl's (see
/// reference_marching_cubes.rs) by up to ~1e-3 of the volume at one spacing, mostly in the
/// h^2 term that extrapolation removes (seen: at most 1.3e-4): 5e-4 relative is allowed.
const SWEPT_VOLUME: Tol = Tol {
    rel: 5e-4,
    abs: 0.0,
    why: "two marching-cubes tables, each extrapolated to h = 0",
};

#[test]
fn marching_cubes_of_the_capsule_union_has_the_reference_volume() {
    for c in corpus::cases(Some("swept")) {
        let (r, fr) = frames(&c);
        let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
        let mut hi = -lo;
        for (a, b) in &fr {
            for p in [a, b] {
                lo = lo.inf(p);
                hi = hi.sup(p);
            }
        }
        let pad = 1.5 * r;
        let mut vols = Vec::new();
        for k in [4.0, 6.0] {
            let h = r / k;
            let origin = lo - nalgebra::Vector3::repeat(pad);
            let ext = (hi - lo).add_scalar(2.0 * pad);
            let dims = [0, 1, 2].map(|i| (ext[i] / h).ceil() as usize + 1);
            let g = ScalarGrid::sample(origin, h, dims, |p| union_distance(&p, r, &fr));
            let s = marching_cubes(&g, 0.0);
            common::facts::assert_solid(&s.mesh, &c.name);
            vols.push(s.mesh.signed_volume());
        }
        let (h4, h6) = ((r / 4.0).powi(2), (r / 6.0).powi(2));
        let extrapolated = (vols[1] * h4 - vols[0] * h6) / (h4 - h6);
        let reference = c.f64("/union_of_frames_volume_dense");
        eprintln!(
            "{}: crate r/4 {:.6e} r/6 {:.6e} extrapolated {extrapolated:.9e}, reference \
             {reference:.9e} (rel {:.2e})",
            c.name,
            vols[0],
            vols[1],
            (extrapolated - reference).abs() / reference
        );
        assert_close(
            &format!("{}: union volume", c.name),
            extrapolated,
            reference,
            SWEPT_VOLUME,
        );
    }
}
