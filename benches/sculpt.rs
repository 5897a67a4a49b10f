//! Whole-body swept sculpture of the full CMU 01_01 clip (2751 frames) at the default voxel,
//! and of the bundled 3-second jump, each with the mannequin and with the human body in the
//! same run (issue 21's target: the human within 2x of the mannequin). The full clip needs
//! Debian's assimp-testmodels; without it only the bundled clip is measured. Peak memory of
//! the same sculptures comes from `/usr/bin/time -v mosculp sculpt ...` (a fresh process).

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::motion::{default_motion, read_bvh};
use mosculp::sculpt::{sculpt, sculpt_with, SculptOptions, Surface};

fn bench_sculpt(c: &mut Criterion) {
    let mut group = c.benchmark_group("sculpt");
    group.sample_size(10);
    let bundled = default_motion();
    let human = SculptOptions {
        surface: Surface::Human { shape: None },
        ..SculptOptions::default()
    };
    group.bench_function("bundled_jump_whole_body", |b| {
        b.iter(|| sculpt(&bundled).unwrap())
    });
    group.bench_function("bundled_jump_whole_body_human", |b| {
        b.iter(|| sculpt_with(&bundled, &human).unwrap())
    });
    let full = std::path::Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if full.exists() {
        let motion = read_bvh(full).unwrap();
        let s = sculpt(&motion).unwrap();
        eprintln!(
            "01_01 full: {} triangles, voxel {:.1} mm, {} limb poses",
            s.scene.parts[0].mesh.triangles.len(),
            s.voxel * 1e3,
            s.samples
        );
        group.bench_function("cmu_01_01_full_whole_body", |b| {
            b.iter(|| sculpt(&motion).unwrap())
        });
        group.bench_function("cmu_01_01_full_whole_body_human", |b| {
            b.iter(|| sculpt_with(&motion, &human).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_sculpt);
criterion_main!(benches);
