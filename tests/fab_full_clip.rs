//! Whole-body prints end to end through `mosculp print`, checked by measures of the tests' own: the
//! full CMU clip 01_01 (2752 frames in the file, 2751 without its leading reference pose; skipped
//! with a notice when Debian's `assimp-testmodels` is not installed) for every bundled profile, and
//! the bundled jump for the FDM profile. Each print must pass every check of its report, and the
//! 3MF read back must be one closed, consistently wound body with no degenerate triangle whose
//! walls, measured here by parry ray casts from every triangle, are at least the printer's minimum.

mod common;

use common::cli::TestDir;
use common::facts::{components, edge_census, parry_trimesh, signed_volume};
use mosculp::export::read_3mf;
use mosculp::mesh::Mesh;
use nalgebra::{Point3, Vector3};
use parry3d_f64::query::{Ray, RayCast};
use parry3d_f64::shape::FeatureId;
use serde_json::Value;
use std::io::Write;
use std::path::Path;

const CLIP: &str = "/usr/share/assimp/models/BVH/01_01.bvh";

/// The clip, or `None` with a notice.
fn clip() -> Option<&'static Path> {
    let p = Path::new(CLIP);
    if p.exists() {
        Some(p)
    } else {
        let _ = writeln!(
            std::io::stderr(),
            "skipping: {CLIP} not found (install the Debian package assimp-testmodels)"
        );
        None
    }
}

/// The thinnest wall, mm: from every triangle's centroid along its inward normal, the
/// distance to the first surface the ray leaves through (triangles facing along the ray).
/// Vertices are not sampled here: where the two sides of a narrow crevice meet at a vertex,
/// any averaged normal there points along the crevice, into air, and measures the crevice,
/// not a wall.
fn thinnest_wall(m: &Mesh) -> (f64, Point3<f64>) {
    let tm = parry_trimesh(m);
    let n = m.triangles.len() as u32;
    let face_normals: Vec<Option<Vector3<f64>>> = m
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            (b - a).cross(&(c - a)).try_normalize(1e-300)
        })
        .collect();
    let exit = |from: Point3<f64>, dir: Vector3<f64>| -> f64 {
        let mut start = from;
        let mut total = 0.0;
        for _ in 0..8 {
            let ray = Ray::new(start, dir);
            let Some(hit) = tm.cast_local_ray_and_get_normal(&ray, 1e4, false) else {
                return f64::INFINITY;
            };
            let face = match hit.feature {
                FeatureId::Face(f) => f % n,
                _ => u32::MAX,
            };
            total += hit.time_of_impact;
            // Leaving means the hit triangle faces along the ray; entering hits (grazing a
            // neighbour) are passed through.
            let leaving = face_normals
                .get(face as usize)
                .copied()
                .flatten()
                .is_some_and(|fnrm| fnrm.dot(&dir) > 0.0);
            if leaving {
                return total;
            }
            start = ray.point_at(hit.time_of_impact + 1e-9);
            total += 1e-9;
        }
        f64::INFINITY
    };
    let mut worst = (f64::INFINITY, Point3::origin());
    for (t, tri) in m.triangles.iter().enumerate() {
        let Some(nrm) = face_normals[t] else { continue };
        let [a, b, c] = tri.map(|i| m.positions[i as usize].coords);
        let centroid = Point3::from((a + b + c) / 3.0);
        let d = exit(centroid - nrm * 1e-9, -nrm) + 1e-9;
        if d < worst.0 {
            worst = (d, centroid);
        }
    }
    worst
}

/// Prints `args` (plus `--json -o out.3mf`) and checks the report and the file.
fn print_and_check(dir: &TestDir, args: &[&str], out: &str, min_wall_mm: f64) {
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--json", "-o", out]);
    let run = dir.run(&all);
    run.assert_success();
    let summary: Value = serde_json::from_str(&run.stdout).unwrap();
    let report = &summary["report"];
    for check in report["checks"].as_array().unwrap() {
        assert_eq!(check["pass"], true, "{args:?}: {check}\n{report}");
    }
    let m = read_3mf(&dir.join(out)).unwrap();
    let census = edge_census(&m);
    assert_eq!(census.boundary, 0, "{args:?}: open edges");
    assert_eq!(census.nonmanifold, 0, "{args:?}: non-manifold edges");
    assert_eq!(census.misoriented, 0, "{args:?}: misoriented edges");
    assert!(signed_volume(&m) > 0.0, "{args:?}: inside out");
    assert_eq!(components(&m), 1, "{args:?}: one body");
    let degenerate = m
        .triangles
        .iter()
        .filter(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            0.5 * (b - a).cross(&(c - a)).norm() < 1e-8
        })
        .count();
    assert_eq!(degenerate, 0, "{args:?}: degenerate triangles");
    let (thinnest, at) = thinnest_wall(&m);
    assert!(
        thinnest >= min_wall_mm - 1e-6,
        "{args:?}: a wall of {thinnest} mm at {at} (minimum {min_wall_mm} mm)"
    );
}

fn full_clip_print(profile: &str, min_wall_mm: f64) {
    let Some(clip) = clip() else { return };
    let dir = TestDir::new();
    print_and_check(
        &dir,
        &["print", clip.to_str().unwrap(), "--profile", profile],
        &format!("{profile}.3mf"),
        min_wall_mm,
    );
}

#[test]
fn the_full_01_01_clip_prints_for_the_j750_passing_every_check() {
    full_clip_print("j750", 1.0);
}

#[test]
fn the_full_01_01_clip_prints_for_the_prusa_mk4_passing_every_check() {
    full_clip_print("prusa_mk4", 0.9);
}

#[test]
fn the_full_01_01_clip_prints_for_the_form3_passing_every_check() {
    full_clip_print("form3", 0.6);
}

#[test]
fn the_bundled_jump_meets_the_fdm_minimum_wall() {
    let dir = TestDir::new();
    print_and_check(&dir, &["print", "--profile", "prusa_mk4"], "mk4.3mf", 0.9);
}
