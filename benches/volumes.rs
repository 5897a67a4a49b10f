//! Benchmarks of the volumes stage: 8 takes x 7 parts at 0.05 m voxels (the paper reports
//! 0.16 s for 8 motions on an i7-8700; the target here is 16 ms). Input: the first 8 jumps of
//! CMU 01_01 found by `segment_repeats` when the Debian package assimp-testmodels is
//! installed, else 8 copies of the bundled jump, each shifted a few centimetres.
//!
//! - `spatial_volumes_8x7`: the 7 spatial volumes (capsule field, marching cubes, Taubin)
//!   from ready trajectories;
//! - `step_capsule_field_8x7`, `step_marching_cubes_8x7`, `step_smoothing_8x7`: its three
//!   steps alone;
//! - `motion_volumes_8x7_volumes_hulls`: the whole analysis (forward kinematics, key
//!   detection, keyposes, spatial volumes, centre trajectories, arrows and orientational
//!   hulls), without the printable stick figures and tubes;
//! - `motion_volumes_8x7_full_scene`: the same plus the stick figures and tubes as solids;
//! - `segment_and_keys_30s`: repeat segmentation and key timings of any form (issue 18:
//!   target under 50 ms) of a 30 s take: Boxing_Toes (30.7 s of punches at 100 fps) when
//!   installed, else the bundled jump repeated for 30 s.

use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::mesh::marching_cubes;
use mosculp::motion::{default_motion, read_bvh, Motion};
use mosculp::pipeline::{cut_takes, resolve_keys, KeyChoice, TakeCuts};
use mosculp::volumes::capsule_field::simplify_polyline;
use mosculp::volumes::{
    capsule_field, motion_volumes, segment_repeats, spatial_volume, takes_from_ranges, Capsule,
    Outputs, SegmentOptions, VolumeOptions, SIMPLIFY_TOLERANCE,
};
use rayon::prelude::*;

fn eight_takes() -> Vec<Motion> {
    let full = Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if let Ok(long) = read_bvh(full) {
        if let Ok(ranges) = segment_repeats(&long, &SegmentOptions::default()) {
            if ranges.len() >= 8 {
                if let Ok(takes) = takes_from_ranges(&long, &ranges[..8]) {
                    return takes;
                }
            }
        }
    }
    eprintln!(
        "note: {} not usable; benchmarking 8 shifted copies of the bundled jump",
        full.display()
    );
    let base = default_motion();
    let s = 1.0 / base.metres_per_unit();
    (0..8)
        .map(|i| {
            base.map_rows(|row| row[0] += 0.02 * i as f64 * s)
                .expect("shifted copies stay finite")
        })
        .collect()
}

/// 30 s of repeated action (see the module docs).
fn thirty_seconds() -> Motion {
    let boxing = Path::new("/usr/share/assimp/models/BVH/Boxing_Toes.bvh");
    if let Ok(m) = read_bvh(boxing) {
        return m;
    }
    eprintln!(
        "note: {} not usable; benchmarking the bundled jump repeated for 30 s",
        boxing.display()
    );
    let one = default_motion();
    let frames = (30.0 * one.frame_rate()).round() as usize;
    one.with_frames(one.frames().iter().cycle().take(frames).cloned().collect())
        .expect("repeated frames stay valid")
}

fn bench_forms(c: &mut Criterion) {
    let long = thirty_seconds();
    let mut g = c.benchmark_group("volumes");
    g.sample_size(20).measurement_time(Duration::from_secs(6));
    g.bench_function("segment_and_keys_30s", |b| {
        b.iter(|| {
            let cut = cut_takes(black_box(&long), &TakeCuts::Segmented).expect("takes");
            let carrier = cut.segmentation.as_ref().map(|s| s.carrier);
            resolve_keys(&cut.takes, carrier, &KeyChoice::Auto).map(|k| k.carrier)
        })
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let takes = eight_takes();
    let mut g = c.benchmark_group("volumes");
    g.sample_size(20).measurement_time(Duration::from_secs(6));

    let analysis = VolumeOptions {
        outputs: Outputs {
            volumes: true,
            keyposes: false,
            tubes: false,
            arrows: true,
            hulls: true,
        },
        ..VolumeOptions::default()
    };
    let ready = motion_volumes(&takes, &analysis).expect("volumes of the bench takes");
    let trajectories: Vec<_> = ready
        .volumes
        .iter()
        .map(|v| v.trajectories.clone())
        .collect();
    let o = VolumeOptions::default();
    g.bench_function("spatial_volumes_8x7", |b| {
        b.iter(|| {
            trajectories
                .par_iter()
                .map(|t| spatial_volume(t, o.radius, o.voxel, &o.smoothing, "bench"))
                .collect::<Result<Vec<_>, _>>()
                .map(|v| v.len())
        })
    });
    // The three steps of a spatial volume, for the profile.
    let capsules: Vec<Vec<Capsule>> = trajectories
        .iter()
        .map(|t| {
            t.iter()
                .map(|line| simplify_polyline(line, SIMPLIFY_TOLERANCE * o.voxel))
                .flat_map(|line| {
                    line.windows(2)
                        .map(|w| Capsule::new(w[0], w[1], o.radius))
                        .collect::<Vec<_>>()
                })
                .collect()
        })
        .collect();
    g.bench_function("step_capsule_field_8x7", |b| {
        b.iter(|| {
            capsules
                .par_iter()
                .map(|c| capsule_field(c, o.voxel, "bench").map(|g| g.values.len()))
                .collect::<Result<Vec<_>, _>>()
        })
    });
    let grids: Vec<_> = capsules
        .iter()
        .map(|c| capsule_field(c, o.voxel, "bench").expect("grid"))
        .collect();
    eprintln!(
        "grids: {:?}",
        grids.iter().map(|g| g.dims).collect::<Vec<_>>()
    );
    g.bench_function("step_marching_cubes_8x7", |b| {
        b.iter(|| {
            grids
                .par_iter()
                .map(|g| marching_cubes(g, 0.0).mesh.triangle_count())
                .sum::<usize>()
        })
    });
    let meshes: Vec<_> = grids.iter().map(|g| marching_cubes(g, 0.0).mesh).collect();
    eprintln!(
        "triangles: {:?}",
        meshes
            .iter()
            .map(|m| m.triangle_count())
            .collect::<Vec<_>>()
    );
    g.bench_function("step_smoothing_8x7", |b| {
        b.iter(|| {
            meshes
                .par_iter()
                .map(|m| {
                    let mut m = m.clone();
                    o.smoothing.apply(&mut m);
                    m.positions.len()
                })
                .sum::<usize>()
        })
    });
    g.bench_function("motion_volumes_8x7_volumes_hulls", |b| {
        b.iter(|| motion_volumes(black_box(&takes), &analysis).map(|v| v.scene.parts.len()))
    });
    g.bench_function("motion_volumes_8x7_full_scene", |b| {
        b.iter(|| motion_volumes(black_box(&takes), &o).map(|v| v.scene.parts.len()))
    });
    g.finish();
}

criterion_group!(benches, bench_forms, bench);
criterion_main!(benches);
