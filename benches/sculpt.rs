//! Whole-body swept sculpture of the full CMU 01_01 clip (2752 frames) at the default voxel,
//! and of the bundled 3-second jump. The full clip needs Debian's assimp-testmodels; without
//! it only the bundled clip is measured.

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::motion::{default_motion, read_bvh};
use mosculp::sculpt::sculpt;

fn bench_sculpt(c: &mut Criterion) {
    let mut group = c.benchmark_group("sculpt");
    group.sample_size(10);
    let bundled = default_motion();
    group.bench_function("bundled_jump_whole_body", |b| {
        b.iter(|| sculpt(&bundled).unwrap())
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
    }
    group.finish();
}

criterion_group!(benches, bench_sculpt);
criterion_main!(benches);
