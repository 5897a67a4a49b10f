//! Motion volumes of the repeated forward jumps of CMU 01_01 (Debian `assimp-testmodels`):
//! automatic segmentation, keyposes, watertight volumes holding every sample, orientational
//! hulls holding every arrow corner, and the comparison with a copy whose right hand is
//! moved 10 cm. Mesh facts come from `tests/common/facts.rs` (computed independently of the
//! crate). Without the file the tests print a notice and pass, unless
//! `MOSCULP_REQUIRE_CLIENTS=1`.

mod common;

use std::sync::OnceLock;

use common::bvh::cmu_motion;
use common::facts;
use mosculp::motion::{BodyPart, Motion};
use mosculp::volumes::{
    compare, convex_contains, motion_volumes, segment_repeats, takes_from_ranges, MotionVolumes,
    Outputs, SegmentOptions, Smoothing, VolumeOptions, DEFAULT_PARTS, LAPLACIAN_TOLERANCE,
    SMOOTHED_TOLERANCE,
};
use nalgebra::Point3;
use rayon::prelude::*;

/// The takes of 01_01 and their motion volumes, built once for all tests of this file.
fn jumps() -> Option<&'static (Vec<Motion>, MotionVolumes)> {
    static CELL: OnceLock<Option<(Vec<Motion>, MotionVolumes)>> = OnceLock::new();
    CELL.get_or_init(|| {
        let long = cmu_motion("01_01.bvh")?;
        let ranges = segment_repeats(&long, &SegmentOptions::default()).unwrap();
        let takes = takes_from_ranges(&long, &ranges).unwrap();
        let v = motion_volumes(&takes, &VolumeOptions::default()).unwrap();
        Some((takes, v))
    })
    .as_ref()
}

fn assert_solid(what: &str, mesh: &mosculp::mesh::Mesh) {
    assert!(!mesh.triangles.is_empty(), "{what}: empty");
    let c = facts::edge_census(mesh);
    assert_eq!(
        (c.boundary, c.nonmanifold, c.misoriented),
        (0, 0, 0),
        "{what}: {c:?}"
    );
    assert!(facts::signed_volume(mesh) > 0.0, "{what}: inward");
}

#[test]
fn segmentation_finds_the_jumps() {
    let Some(long) = cmu_motion("01_01.bvh") else {
        return;
    };
    let ranges = segment_repeats(&long, &SegmentOptions::default()).unwrap();
    eprintln!("takes: {ranges:?}");
    assert!(ranges.len() >= 6, "{ranges:?}");
    // Takes do not overlap, and each one holds a flight: its pelvis rises at least 15 cm
    // above its own first frame's height.
    for w in ranges.windows(2) {
        assert!(w[0].end <= w[1].start, "{ranges:?}");
    }
    let pelvis = long.skeleton().bone(BodyPart::Pelvis).unwrap();
    let all = long.all_joint_positions();
    let z = |f: usize| 0.5 * (all[f][pelvis.start].z + all[f][pelvis.end].z);
    for r in &ranges {
        let top = r.clone().map(z).fold(f64::MIN, f64::max);
        let low = r.clone().map(z).fold(f64::MAX, f64::min);
        assert!(top - low > 0.25, "{r:?}: {low} .. {top}");
    }
}

#[test]
fn keyposes_volumes_and_hulls() {
    let Some((takes, v)) = jumps() else { return };
    assert!(takes.len() >= 6);
    assert_eq!(v.keyposes.len(), 3);
    for (k, c) in v.keyposes.iter().enumerate() {
        assert_eq!(c.secondary.len(), 2, "key {k}");
        assert!(!c.secondary.contains(&c.primary));
        assert!(c.exact);
        // The primary has the least summed distance (eq. 1), recomputed here.
        let d = &v.pose_distances[k];
        let sums: Vec<f64> = d.iter().map(|r| r.iter().sum()).collect();
        assert!(sums.iter().all(|&s| s >= sums[c.primary]));
    }
    // The keys are a crouch, an apex and a landing: the apex pelvis is highest.
    let pelvis = v.part(BodyPart::Pelvis).unwrap();
    for (t, keys) in v.keys.iter().enumerate() {
        let z: Vec<f64> = keys.iter().map(|&f| pelvis.trajectories[t][f].z).collect();
        assert!(z[1] > z[0] + 0.15 && z[1] > z[2] + 0.15, "take {t}: {z:?}");
    }
    assert_eq!(v.volumes.len(), 7);
    for pv in &v.volumes {
        assert_solid(&format!("{} volume", pv.part), &pv.mesh);
        assert_solid(&format!("{} raw volume", pv.part), &pv.raw_mesh);
        assert_eq!(pv.hulls.len(), 7, "3 keys + 4 between");
        for (s, h) in pv.hulls.iter().enumerate() {
            assert_solid(&format!("{} hull {s}", pv.part), &h.mesh);
            assert_eq!(h.corners.len(), takes.len());
            for c in h.corners.iter().flatten() {
                assert!(
                    convex_contains(&h.mesh, c, 1e-9),
                    "{} hull {s}: {c}",
                    pv.part
                );
            }
        }
    }
    // Scene: 7 volumes, 3 x 3 keyposes, 7 tubes, 7 arrow sets, 7 hull sets; all solids.
    assert_eq!(v.scene.parts.len(), 7 + 9 + 7 + 7 + 7);
    for p in &v.scene.parts {
        assert_solid(&p.name, &p.mesh);
    }
    assert_eq!(
        v.scene
            .parts
            .iter()
            .filter(|p| p.name.starts_with("key "))
            .count(),
        9
    );
}

/// Every frame's part point lies inside its raw volume (generalised winding number above
/// 1/2), and inside the smoothed one or within `SMOOTHED_TOLERANCE` voxels of its surface.
#[test]
fn every_sample_is_inside_its_volume() {
    let Some((_, v)) = jumps() else { return };
    let voxel = v.options.voxel;
    for pv in &v.volumes {
        let samples: Vec<Point3<f64>> = pv.trajectories.iter().flatten().copied().collect();
        let raw_out: Vec<&Point3<f64>> = samples
            .par_iter()
            .filter(|p| facts::winding_number(&pv.raw_mesh, p) <= 0.5)
            .collect();
        assert!(
            raw_out.is_empty(),
            "{}: {} samples outside the raw volume",
            pv.part,
            raw_out.len()
        );
        let tm = facts::parry_trimesh(&pv.mesh);
        let worst = samples
            .par_iter()
            .filter(|p| facts::winding_number(&pv.mesh, p) <= 0.5)
            .map(|p| facts::unsigned_distance(&tm, p))
            .reduce(|| 0.0, f64::max);
        assert!(
            worst <= SMOOTHED_TOLERANCE * voxel,
            "{}: {worst} m outside",
            pv.part
        );
    }
}

/// Plain Laplacian smoothing (the paper's) shrinks thin volumes: samples may end up outside,
/// but by no more than `LAPLACIAN_TOLERANCE` voxels.
#[test]
fn laplacian_smoothing_keeps_samples_inside() {
    let Some((takes, _)) = jumps() else { return };
    let o = VolumeOptions {
        smoothing: Smoothing::Laplacian {
            iterations: 10,
            lambda: 0.5,
        },
        outputs: Outputs::volumes_only(),
        ..VolumeOptions::default()
    };
    let v = motion_volumes(takes, &o).unwrap();
    for pv in &v.volumes {
        assert_solid(&pv.part.to_string(), &pv.mesh);
        let tm = facts::parry_trimesh(&pv.mesh);
        let worst = pv
            .trajectories
            .iter()
            .flatten()
            .filter(|p| facts::winding_number(&pv.mesh, p) <= 0.5)
            .map(|p| facts::unsigned_distance(&tm, p))
            .fold(0.0, f64::max);
        assert!(
            worst <= LAPLACIAN_TOLERANCE * o.voxel,
            "{}: {worst}",
            pv.part
        );
    }
}

/// A copy of the set in which one take's right hand is 10 cm further along the forearm
/// (the wrist's offset from the elbow lengthened by 0.10 m, so the wrist moves exactly
/// 10 cm at every frame): the right hand is reported about 10 cm from the reference
/// trajectories (within one voxel), i.e. `10 cm - radius` outside the reference volume, and
/// every other part is inside.
#[test]
fn moved_right_hand_is_reported_outside() {
    let Some((takes, v)) = jumps() else { return };
    let moved = 2usize;
    let mut copy = takes.clone();
    let m = &copy[moved];
    let wrist = m.skeleton().bone(BodyPart::RightHand).unwrap().start;
    let mut skeleton = m.skeleton().clone();
    let off = skeleton.joints[wrist].offset;
    let len_m = off.norm() * m.metres_per_unit();
    skeleton.joints[wrist].offset = off * ((len_m + 0.10) / len_m);
    copy[moved] = m.with_skeleton(skeleton).unwrap();
    let options = VolumeOptions {
        outputs: Outputs {
            tubes: false,
            keyposes: false,
            ..Outputs::default()
        },
        ..VolumeOptions::default()
    };
    let c = compare(v, &copy, &options).unwrap();
    eprintln!("{}", c.report);
    let voxel = v.options.voxel;
    let radius = v.options.radius;
    for p in &c.report.parts {
        if p.part == "right-hand" {
            let d = &p.overall;
            assert!(d.max_distance <= 0.10 + 1e-9, "{d:?}");
            assert!((d.max_distance - 0.10).abs() <= voxel, "{d:?}");
            assert!((d.max_outside - (d.max_distance - radius)).abs() < 1e-12);
            assert!(d.max_outside > 0.0);
            assert_eq!(d.worst_take, moved);
            // The worst key timing carries the overall maximum.
            let top = p.keys.iter().map(|k| k.max_distance).fold(0.0, f64::max);
            assert_eq!(top, d.max_distance);
            // Only the moved take leaves the volume.
            for (t, dist) in c.distances[3].iter().enumerate() {
                if t != moved {
                    assert!(dist.iter().all(|&x| x < 1e-6), "take {t}");
                }
            }
        } else {
            assert!(p.overall.max_distance < 1e-6, "{}: {:?}", p.part, p.overall);
        }
    }
    assert_eq!(DEFAULT_PARTS[3], BodyPart::RightHand);
    let text = c.report.to_string();
    assert!(
        text.contains("right hand") && text.contains("outside at key"),
        "{text}"
    );
    assert!(
        text.contains("pelvis inside the reference volume"),
        "{text}"
    );

    // A single moved take with tubes: the tubes are solids, and the right hand's tube is
    // coloured by deviation (some vertices red-shifted, away from the inside grey).
    let single = compare(v, &copy[moved..moved + 1], &VolumeOptions::default()).unwrap();
    assert_eq!(single.scene.parts.len(), 7 + 3);
    for p in &single.scene.parts {
        assert_solid(&p.name, &p.mesh);
    }
    let hand = single
        .scene
        .parts
        .iter()
        .find(|p| p.name.contains("right hand"))
        .unwrap();
    let colours = hand.mesh.colours.as_ref().unwrap();
    assert!(colours.iter().any(|c| c[1] < 0.8 && c[0] > 0.9));
    let json = serde_json::to_string(&single.report).unwrap();
    assert!(json.contains("\"max_outside\""));
}
