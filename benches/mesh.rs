//! Benchmarks of the mesh stage: marching cubes of a sphere distance field at 256^3 and
//! 300x150x150, and the topology checks on its output.

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::mesh::{marching_cubes, Mesh, ScalarGrid};
use nalgebra::Point3;
use std::hint::black_box;
use std::time::Duration;

fn sphere_grid(dims: [usize; 3]) -> ScalarGrid {
    let n = dims.iter().copied().max().unwrap_or(1) as f64;
    let h = 2.0 / n;
    let c = Point3::new(
        0.5 * h * dims[0] as f64,
        0.5 * h * dims[1] as f64,
        0.5 * h * dims[2] as f64,
    );
    let r = 0.45 * h * *dims.iter().min().unwrap_or(&1) as f64;
    ScalarGrid::sample(Point3::origin(), h, dims, move |p| (p - c).norm() - r)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("mesh");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    let big = sphere_grid([256, 256, 256]);
    g.bench_function("marching_cubes_sphere_256", |b| {
        b.iter(|| black_box(marching_cubes(black_box(&big), 0.0)))
    });
    let slab = sphere_grid([300, 150, 150]);
    g.bench_function("marching_cubes_sphere_300x150x150", |b| {
        b.iter(|| black_box(marching_cubes(black_box(&slab), 0.0)))
    });
    let mesh: Mesh = marching_cubes(&big, 0.0).mesh;
    eprintln!(
        "sphere 256^3: {} vertices, {} triangles",
        mesh.vertex_count(),
        mesh.triangle_count()
    );
    g.bench_function("topology_sphere_256", |b| {
        b.iter(|| black_box(black_box(&mesh).topology()))
    });
    g.bench_function("watertight_manifold_oriented_256", |b| {
        b.iter(|| {
            let t = black_box(&mesh).topology();
            black_box((
                t.is_watertight(),
                t.is_edge_manifold(),
                t.is_consistently_oriented(),
            ))
        })
    });
    g.bench_function("report_sphere_256", |b| {
        b.iter(|| black_box(black_box(&mesh).report()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
