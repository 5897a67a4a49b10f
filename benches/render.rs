//! Benchmark: a 1024x768 preview (default style: marble, three lights, glossy floor,
//! shadows, 4x MSAA) of a ~500k-triangle mesh, a tube swept along a (2,3) torus knot
//! standing on the floor, about the size of a motion sculpture (3 m across); and the issue's
//! figure: a 1024x768 preview of the full CMU 01_01 sculpture (default sculpt options, about
//! 470k triangles), when `/usr/share/assimp/models/BVH/01_01.bvh` is installed
//! (`assimp-testmodels`). The sculpture is made once, outside the timing.

use std::f64::consts::TAU;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::mesh::shapes::quad_grid_triangles;
use mosculp::mesh::{Mesh, Part, Scene};
use mosculp::motion::read_bvh;
use mosculp::render::{render_with, RenderOptions, Renderer, Style, View};
use mosculp::sculpt::sculpt;
use nalgebra::{Point3, Vector3};

fn knot(t: f64) -> Point3<f64> {
    let (p, q) = (2.0, 3.0);
    let r = 1.0 + 0.45 * (q * t).cos();
    Point3::new(
        r * (p * t).cos(),
        r * (p * t).sin(),
        1.0 + 0.45 * (q * t).sin(),
    )
}

/// A closed tube of `segments x sides x 2` triangles along the knot.
fn knot_tube(segments: u32, sides: u32, radius: f64) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..segments {
        let t = TAU * i as f64 / segments as f64;
        let c = knot(t);
        let d = (knot(t + 1e-4) - knot(t - 1e-4)).normalize();
        let u = d.cross(&Vector3::z()).normalize();
        let v = d.cross(&u);
        for j in 0..sides {
            let a = TAU * j as f64 / sides as f64;
            m.positions.push(c + (u * a.cos() + v * a.sin()) * radius);
        }
    }
    m.triangles = quad_grid_triangles(segments, sides, |i, j| (i % segments) * sides + (j % sides));
    m
}

fn bench(c: &mut Criterion) {
    let mesh = knot_tube(2000, 125, 0.18);
    eprintln!("{} triangles", mesh.triangles.len());
    let scene = Scene {
        parts: vec![Part {
            name: "knot".into(),
            mesh,
            colour: [0.8, 0.8, 0.8, 1.0],
            role: Default::default(),
        }],
    };
    let renderer = match Renderer::shared() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("skipping the render benchmark: {e}");
            return;
        }
    };
    eprintln!("adapter: {}", renderer.adapter());
    let options = RenderOptions::default();
    let (view, style) = (View::default(), Style::default());
    // Warm up (pipelines are built on first use).
    render_with(&scene, &view, &style, &options).expect("render");
    let mut g = c.benchmark_group("render");
    g.sample_size(10);
    g.bench_function("preview_1024x768_500k_triangles", |b| {
        b.iter(|| render_with(&scene, &view, &style, &options).expect("render"))
    });
    let clip = std::path::Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if clip.exists() {
        let motion = read_bvh(clip).expect("01_01 reads");
        let sculpture = sculpt(&motion).expect("01_01 sculpts");
        let triangles: usize = sculpture
            .scene
            .parts
            .iter()
            .map(|p| p.mesh.triangles.len())
            .sum();
        eprintln!("01_01 sculpture: {triangles} triangles");
        render_with(&sculpture.scene, &view, &style, &options).expect("render");
        g.bench_function("preview_1024x768_01_01_sculpture", |b| {
            b.iter(|| render_with(&sculpture.scene, &view, &style, &options).expect("render"))
        });
    } else {
        eprintln!(
            "skipping the 01_01 preview: {} is not installed",
            clip.display()
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
