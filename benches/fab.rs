//! fab benchmarks: the boolean union of 200 overlapping spheres (the engine comparison of
//! issue #3), the full print preparation of that union for the J750, and the preparation of
//! the default sculpture (the bundled CMU jump, sculpted with default options).
//!
//! The union's input is written to `target/fab-bench/spheres200.obj` (one `o` object per
//! sphere) so that `benches/compare_union.py` can union the same meshes with Python
//! `manifold3d` on the same machine.

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::fab::{prepare, union_parts, Profile};
use mosculp::mesh::{Mesh, Part, Scene};
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;
use std::fmt::Write as _;

fn sphere(c: Point3<f64>, r: f64, rings: usize, segments: usize) -> Mesh {
    let mut positions = vec![c + Vector3::z() * r];
    for i in 1..rings {
        let th = PI * i as f64 / rings as f64;
        for j in 0..segments {
            let ph = 2.0 * PI * j as f64 / segments as f64;
            positions
                .push(c + Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * r);
        }
    }
    positions.push(c - Vector3::z() * r);
    let s = positions.len() as u32 - 1;
    let ring = |i: usize, j: usize| (1 + (i - 1) * segments + j % segments) as u32;
    let mut triangles = Vec::new();
    for j in 0..segments {
        triangles.push([0, ring(1, j), ring(1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c2, d) = (
                ring(i, j),
                ring(i, j + 1),
                ring(i + 1, j),
                ring(i + 1, j + 1),
            );
            triangles.push([a, c2, d]);
            triangles.push([a, d, b]);
        }
    }
    for j in 0..segments {
        triangles.push([s, ring(rings - 1, j + 1), ring(rings - 1, j)]);
    }
    Mesh {
        positions,
        triangles,
        colors: None,
    }
}

/// 200 unit spheres (960 triangles each) along a random walk of 0.8 steps: each overlaps
/// its neighbours, and the walk crosses itself.
fn spheres200() -> Scene {
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut rnd = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut c = Point3::origin();
    let mut parts = Vec::new();
    for i in 0..200 {
        parts.push(Part {
            name: format!("sphere {i}"),
            mesh: sphere(c, 1.0, 16, 32),
            color: [i as f32 / 200.0, 0.5, 0.5, 1.0],
        });
        let z: f64 = 2.0 * rnd() - 1.0;
        let ph = 2.0 * PI * rnd();
        let s = (1.0 - z * z).sqrt();
        c += Vector3::new(s * ph.cos(), s * ph.sin(), z) * 0.8;
    }
    Scene { parts }
}

fn write_obj(scene: &Scene) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fab-bench");
    if std::fs::create_dir_all(&dir).is_err() {
        return;
    }
    let mut obj = String::new();
    let mut base = 1;
    for p in &scene.parts {
        let _ = writeln!(obj, "o {}", p.name.replace(' ', "_"));
        for v in &p.mesh.positions {
            let _ = writeln!(obj, "v {:.17} {:.17} {:.17}", v.x, v.y, v.z);
        }
        for t in &p.mesh.triangles {
            let _ = writeln!(obj, "f {} {} {}", t[0] + base, t[1] + base, t[2] + base);
        }
        base += p.mesh.positions.len() as u32;
    }
    let _ = std::fs::write(dir.join("spheres200.obj"), obj);
}

fn bench(c: &mut Criterion) {
    let scene = spheres200();
    write_obj(&scene);
    let mut g = c.benchmark_group("fab");
    g.sample_size(10);
    g.bench_function("union_200_spheres", |b| {
        b.iter(|| union_parts(&scene.parts).expect("union"))
    });
    // The walk is about 20 units across; as metres that is a 20 m sculpture printed at
    // 150 mm: prepare scales, thickens, joins and checks.
    let j750 = Profile::load("j750").expect("profile");
    g.bench_function("prepare_200_spheres_j750", |b| {
        b.iter(|| prepare(&scene, &j750).expect("prepare"))
    });
    g.finish();
    // About half a million triangles: thickness rays, thickening rounds, struts and checks.
    let sculpture = mosculp::sculpt::sculpt(&mosculp::motion::default_motion())
        .expect("sculpt")
        .scene;
    let mut g = c.benchmark_group("fab_sculpture");
    g.sample_size(10);
    g.bench_function("prepare_jump_sculpture_j750", |b| {
        b.iter(|| prepare(&sculpture, &j750).expect("prepare"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
