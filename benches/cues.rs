//! Benchmark of the cue analysis (no drawing): hierarchy, motion curves, arrows, rolls,
//! noise waves, ghosts, key poses and footsteps of a whole clip. Inputs: the bundled jump,
//! and the full CMU 01_01 clip when the Debian package assimp-testmodels is installed
//! (target: under 100 ms for 01_01, issue #14).

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::cues::{analyse, CueOptions};
use mosculp::motion::{default_motion, read_bvh, Motion};

fn clips() -> Vec<(&'static str, Motion)> {
    let mut out = vec![("jump-360", default_motion())];
    let full = Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    match read_bvh(full) {
        Ok(m) => out.push(("cmu-01_01", m)),
        Err(_) => eprintln!(
            "note: {} not found; benchmarking the bundled clip only",
            full.display()
        ),
    }
    out
}

fn bench_cues(c: &mut Criterion) {
    for (name, m) in clips() {
        for level in [3, 4] {
            let options = CueOptions {
                level,
                ..CueOptions::default()
            };
            c.bench_function(&format!("analyse/level-{level}/{name}"), |b| {
                b.iter(|| analyse(black_box(&m), &options).expect("cues"))
            });
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench_cues
}
criterion_main!(benches);
