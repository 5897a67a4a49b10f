//! Benchmarks of the motion stage: BVH parsing and writing, forward kinematics over a whole
//! clip, resampling. Inputs: the bundled default motion, and the full CMU 01_01 clip (2752
//! frames x 38 joints) when the Debian package assimp-testmodels is installed.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::motion::{
    default_motion, parse_bvh, read_bvh, write_bvh, BvhOptions, Motion, DEFAULT_MOTION_BVH,
};

fn clips() -> Vec<(&'static str, Motion)> {
    let mut out = vec![("jump-360", default_motion())];
    let full = Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if let Ok(m) = read_bvh(full) {
        out.push(("cmu-01_01-2752", m));
    } else {
        eprintln!(
            "note: {} not found; benchmarking the bundled clip only",
            full.display()
        );
    }
    out
}

fn bench_motion(c: &mut Criterion) {
    c.bench_function("parse_bvh/jump-360", |b| {
        b.iter(|| {
            parse_bvh(
                black_box(DEFAULT_MOTION_BVH),
                "bench",
                &BvhOptions::default(),
            )
        })
    });
    for (name, m) in clips() {
        c.bench_function(&format!("all_joint_positions/{name}"), |b| {
            b.iter(|| black_box(&m).all_joint_positions())
        });
        c.bench_function(&format!("joint_positions_serial/{name}"), |b| {
            b.iter(|| {
                let plan = m.fk_plan();
                m.frames()
                    .iter()
                    .map(|row| plan.positions(row).len())
                    .sum::<usize>()
            })
        });
        c.bench_function(&format!("resample_50fps/{name}"), |b| {
            b.iter(|| black_box(&m).resample(50.0))
        });
        c.bench_function(&format!("write_bvh/{name}"), |b| {
            b.iter(|| {
                let mut out = Vec::with_capacity(4 << 20);
                write_bvh(black_box(&m), &mut out).map(|_| out.len())
            })
        });
    }
}

criterion_group!(benches, bench_motion);
criterion_main!(benches);
