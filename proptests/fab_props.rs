//! Print preparation of random small scenes: for every built-in printer profile,
//! `fab::prepare_with` gives one closed, outward, edge-manifold solid, inside the tray and
//! standing on it, whose walls are at least the profile's minimum, measured here by
//! brute-force ray casts of the tests' own (not `fab`'s ray casts).

use mosculp::fab::{prepare_with, PrepareOptions, Profile};
use mosculp::mesh::{Mesh, Scene};
use nalgebra::{Point3, Vector3};
use parry3d_f64::query::{Ray, RayCast};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use rayon::prelude::*;

use crate::common::facts;
use crate::generators::{random_print_scene, PrintScene};

/// Walls thinner than this fraction of the minimum are failures. `fab` grows thin walls to
/// 1.1 x the minimum and re-measures (its own samples: every vertex and triangle centroid);
/// the samples here also lie between those, where a faceted dilation may dip a little below
/// what the samples saw. 2% of a 0.6-1.0 mm wall is 12-20 um: at or under one J750 layer
/// (14-27 um) and a tenth of the printers' +-0.1 mm tolerance.
const WALL_SLACK: f64 = 0.98;

/// Triangles whose smallest height (twice the area over the longest edge) is under this
/// many mm are not sampled: a tenth of a micrometre, 1/6000 of the smallest minimum wall.
const SLIVER_MM: f64 = 1e-4;

/// Surface points sampled per triangle: the centroid and two fixed interior points.
const BARYCENTRIC: [[f64; 3]; 3] = [
    [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0],
    [0.6, 0.2, 0.2],
    [0.15, 0.25, 0.6],
];

/// The thinnest wall of a closed outward mesh: at every sample point, the distance along the
/// inward face normal to the first surface the ray meets (the exit), by parry's ray cast on
/// a BVH of the mesh (`fab` casts its own rays along vertex and face normals with its own
/// start offsets; the points between its samples are only seen here). Returns the thinnest
/// and where it was measured.
fn thinnest_wall(mesh: &Mesh) -> (f64, Point3<f64>, usize) {
    let tm = facts::parry_trimesh(mesh);
    let scale = mesh
        .positions
        .iter()
        .fold(1.0f64, |m, p| m.max(p.coords.amax()));
    // Rays start just inside their own triangle, so that it is not the hit.
    let start = 1e-9 * scale;
    (0..mesh.triangles.len())
        .into_par_iter()
        .flat_map_iter(|t| {
            let [a, b, c] = mesh.triangles[t].map(|i| mesh.positions[i as usize]);
            let n = (b - a).cross(&(c - a));
            let longest = (b - a).norm().max((c - b).norm()).max((a - c).norm());
            // A sliver narrower than SLIVER_MM has no meaningful inward direction (seen: a
            // 7e-10 mm^2 sliver in a crease whose ray grazes its neighbour at once); the
            // triangles around it are sampled.
            let inward = (n.norm() / longest.max(1e-300) >= SLIVER_MM)
                .then(|| n.try_normalize(1e-300).map(|n| -n))
                .flatten();
            let tm = &tm;
            BARYCENTRIC.iter().filter_map(move |w| {
                let inward = inward?;
                let p = Point3::from(a.coords * w[0] + b.coords * w[1] + c.coords * w[2]);
                let ray = Ray::new(p + inward * start, inward);
                let d = tm
                    .cast_local_ray(&ray, f64::MAX, false)
                    .map_or(f64::INFINITY, |toi| toi + start);
                Some((d, p, t))
            })
        })
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .unwrap_or((f64::INFINITY, Point3::origin(), 0))
}

fn options(s: &PrintScene) -> PrepareOptions {
    PrepareOptions {
        scale: s.scale,
        ..PrepareOptions::default()
    }
}

/// `MOSCULP_FAB_STRICT=1` turns the known `fab` bug below (thin walls left after
/// thickening, reported) into a failure.
fn strict() -> bool {
    std::env::var("MOSCULP_FAB_STRICT").as_deref() == Ok("1")
}

/// What one check found, when it passed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    /// Every invariant holds.
    Good,
    /// Known bug: a wall under the minimum, and the report says so.
    ThinAndReported,
}

/// Checks one scene on one profile.
fn check_print(s: &PrintScene, scene: &Scene, profile: &Profile) -> Result<Outcome, TestCaseError> {
    let name = &profile.name;
    let job = match prepare_with(scene, profile, &options(s)) {
        Ok(job) => job,
        Err(e) => return Err(TestCaseError::fail(format!("{name}: prepare failed: {e}"))),
    };
    let m = job.solid_mm.mesh();
    let census = facts::edge_census(m);
    prop_assert_eq!(census.boundary, 0, "{}: open edges", name);
    prop_assert_eq!(census.nonmanifold, 0, "{}: non-manifold edges", name);
    prop_assert_eq!(census.misoriented, 0, "{}: misoriented edges", name);
    prop_assert!(facts::signed_volume(m) > 0.0, "{}: not outward", name);
    prop_assert_eq!(facts::components(m), 1, "{}: pieces\n{}", name, job.report);
    // In the tray, standing on it.
    let (mut lo, mut hi) = (
        Vector3::repeat(f64::INFINITY),
        Vector3::repeat(f64::NEG_INFINITY),
    );
    for p in &m.positions {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    prop_assert!(lo.z.abs() <= 1e-9, "{}: min z {}", name, lo.z);
    for k in 0..3 {
        prop_assert!(
            lo[k] >= -1e-9 && hi[k] <= profile.tray_mm[k] + 1e-9,
            "{}: axis {} spans {}..{} of {}",
            name,
            k,
            lo[k],
            hi[k],
            profile.tray_mm[k]
        );
    }
    // The minimum wall, measured independently.
    let (wall, at, tri) = thinnest_wall(m);
    let area = m
        .triangle_points(tri)
        .map_or(0.0, |[a, b, c]| (b - a).cross(&(c - a)).norm() / 2.0);
    let thin = wall < WALL_SLACK * profile.min_wall_mm;
    let fab_says = job.report.check("min_wall").expect("a min_wall check");
    // Known bug (rare since issue 3): a wall left a little under the minimum, seen where a
    // plate base, added after thickening, meets a thickened sheet at a shallow angle. The
    // report then says so (min_wall fails), which is required here.
    let reported = !fab_says.pass && fab_says.measured < profile.min_wall_mm;
    prop_assert!(
        !thin || (reported && !strict()),
        "{}: wall {:.4} mm at ({:.2}, {:.2}, {:.2}) on triangle {} ({:e} mm^2) under the minimum {} mm\n{}",
        name,
        wall,
        at.x,
        at.y,
        at.z,
        tri,
        area,
        profile.min_wall_mm,
        job.report
    );
    Ok(if thin {
        Outcome::ThinAndReported
    } else {
        Outcome::Good
    })
}

/// The share of (scene, profile) runs in which the known bug (thin walls left after
/// thickening, reported) may show. Measured on 260 scenes x 3 profiles (780 runs): 15 thin
/// before issue 3's fix (coplanar pieces, coarse triangles sampled at vertices and centroids
/// only), 2 after (0.26%; the one shrunk was a plate base meeting a thickened sheet at a
/// shallow angle, 2% under the minimum); with thickening off, 40% are thin. The bound, 1%
/// (8 runs of 780), is 4 standard deviations above the measured share, and the unfixed
/// thickening (15 runs) or none at all fails it.
const KNOWN_BUG_SHARE: f64 = 0.01;

#[test]
fn prepared_print_is_one_solid_in_the_tray_with_the_minimum_wall() {
    let counts = std::sync::Mutex::new([0usize; 2]);
    let mut runner = proptest::test_runner::TestRunner::new(crate::config());
    let result = runner.run(&random_print_scene(), |s| {
        let scene = s.scene();
        for name in Profile::builtin_names() {
            let outcome = check_print(&s, &scene, &Profile::builtin(name).unwrap())?;
            counts.lock().unwrap()[outcome as usize] += 1;
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let [good, thin] = *counts.lock().unwrap();
    let runs = good + thin;
    eprintln!("fab_props: {runs} runs: {good} good, {thin} thin walls reported (known bug)");
    assert!(
        thin as f64 <= KNOWN_BUG_SHARE * runs as f64,
        "the known fab bug showed in {thin} of {runs} runs, more than {KNOWN_BUG_SHARE}"
    );
}

/// The smallest inputs proptest found for `fab` bugs, now fixed: a size scaled to fill the
/// tray refused for one ulp, a coarse sheet left thin at its rim, and (issue 3) coarse sheets
/// whose coplanar thickening pieces left crossing slivers and micrometre walls where they met.
mod fab_regressions {
    use super::*;
    use crate::generators::Prim;

    /// A print scene of one box (centre, extents and turn angles as in [`Prim::Box`]) at
    /// `scale`.
    fn one_box(
        centre: [f64; 3],
        extents: [f64; 3],
        angles: [f64; 3],
        scale: Option<f64>,
    ) -> PrintScene {
        PrintScene {
            prims: vec![Prim::Box(centre, extents, angles)],
            scale,
        }
    }

    /// A box at the origin, not turned (the axis-aligned sheets proptest found), at `scale`.
    fn flat_sheet(extents: [f64; 3], scale: f64) -> PrintScene {
        one_box([0.0; 3], extents, [0.0; 3], Some(scale))
    }

    #[test]
    fn default_size_of_a_turned_sheet_fits_the_form3_tray() {
        let s = one_box(
            [0.0; 3],
            [5.000010422861203, 7.9633132734558245, 0.469648521187084],
            [3.685342008996484, 1.3205205650094087, 4.110533073314868],
            None,
        );
        let form3 = Profile::builtin("form3").unwrap();
        prepare_with(&s.scene(), &form3, &options(&s)).expect("fits at the default size");
    }

    #[test]
    fn a_coarse_thin_sheet_is_thickened_to_the_form3_minimum() {
        let s = flat_sheet([4.0, 4.0, 0.39053338603606236], 1.0064480726441682);
        let form3 = Profile::builtin("form3").unwrap();
        let job = prepare_with(&s.scene(), &form3, &options(&s)).unwrap();
        let (wall, _, _) = thinnest_wall(job.solid_mm.mesh());
        assert!(
            wall >= WALL_SLACK * 0.6,
            "thinnest wall {wall} mm\n{}",
            job.report
        );
    }

    /// Issue 3: the 12 slab pieces of an axis-aligned sheet of 12 triangles had faces in one
    /// plane; their union left crossing triangles and a 0.001 mm wall (0.378 mm measured
    /// here) on the J750.
    #[test]
    fn a_coarse_sheet_is_thickened_for_the_j750_without_slivers() {
        let s = flat_sheet(
            [13.676633750857887, 7.166324281377552, 0.42669961604550344],
            1.1174879936473436,
        );
        let j750 = Profile::builtin("j750").unwrap();
        assert_eq!(check_print(&s, &s.scene(), &j750).unwrap(), Outcome::Good);
    }

    /// Issue 3: a turned sheet 0.15 mm thick, scaled down, on every profile.
    #[test]
    fn a_turned_very_thin_sheet_is_thickened_on_every_profile() {
        let s = one_box(
            [3.0848273968879814, -11.762902015824361, -2.616659731564042],
            [4.0, 13.652689619308935, 0.15],
            [2.7985415627924186, 2.7593347068655913, 4.0444231983494525],
            Some(0.7706917305054123),
        );
        for name in Profile::builtin_names() {
            let profile = Profile::builtin(name).unwrap();
            assert_eq!(
                check_print(&s, &s.scene(), &profile).unwrap(),
                Outcome::Good,
                "{name}"
            );
        }
    }

    /// The smallest run that was still thin after issue 3's first fix: thickening left the
    /// sheet just above the minimum, then the MK4's plate base, added after, met it at a
    /// shallow angle and left 0.880 mm of a 0.9 mm minimum. Passes since thickening grows
    /// pieces 1.5x the target wall and walls within 2 % of the minimum: the base now meets a
    /// sheet with room to spare (a base that cuts a wall thin is not thickened again).
    #[test]
    fn a_sheet_over_a_plate_base_keeps_the_mk4_minimum() {
        let s = PrintScene {
            prims: vec![
                Prim::Capsule(
                    [0.0, 0.0, 3.803721300744839],
                    [-6.031748857029443, 0.0, 3.803721300744839],
                    0.44309859204453245,
                ),
                Prim::Box(
                    [0.0, 0.0, 5.51712614808957],
                    [13.676633750857887, 7.166324281377552, 0.42669961604550344],
                    [3.535463567531548, 0.10743906485160738, 0.0],
                ),
            ],
            scale: Some(1.1174879936473436),
        };
        let mk4 = Profile::builtin("prusa_mk4").unwrap();
        assert_eq!(check_print(&s, &s.scene(), &mk4).unwrap(), Outcome::Good);
    }
}
