//! Benchmarks of the human body: parsing the bundled asset, shaping the rest body, skinning one
//! pose (13380 vertices, rayon) and fitting the shape to the bundled jump's skeleton.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::body::human::{fit_to_motion, HumanModel, HumanShape, BUNDLED_ASSET};
use mosculp::motion::default_motion;

fn bench_human(c: &mut Criterion) {
    c.bench_function("human/parse_asset", |b| {
        b.iter(|| HumanModel::parse(black_box(BUNDLED_ASSET), "bench"))
    });
    let model = HumanModel::bundled();
    let shape = HumanShape::from_values([0.7, 0.4, 0.6, 0.8, 0.3]);
    c.bench_function("human/shaped", |b| {
        b.iter(|| model.shaped(black_box(&shape)))
    });
    let body = model.shaped(&shape).unwrap();
    let rest = body.rest_motion().unwrap();
    let row: Vec<f64> = (0..rest.skeleton().channel_count())
        .map(|i| (i as f64 * 0.7).sin() * 30.0)
        .collect();
    let pose = rest.with_frames(vec![row]).unwrap().joint_transforms(0);
    let mut out = Vec::new();
    c.bench_function("human/skin_into_one_pose", |b| {
        b.iter(|| body.skin_into(black_box(&pose), &mut out))
    });
    let jump = default_motion();
    c.bench_function("human/fit_to_motion_jump", |b| {
        b.iter(|| fit_to_motion(model, black_box(&jump)))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench_human
}
criterion_main!(benches);
