//! fab benchmarks: the boolean union of 200 overlapping spheres (the engine comparison of
//! issue #3), the full print preparation of that union for the J750, the preparation of the
//! default sculpture (the bundled CMU jump), and the whole-body print of the full CMU clip
//! 01_01 end to end (read, sculpt, prepare, write the 3MF), as `mosculp print` does it.
//!
//! The union's input is written to `target/fab-bench/spheres200.obj` (one `o` object per
//! sphere) and, when a Python with `manifold3d` is found (`MOSCULP_REFERENCE_PYTHON`, else
//! `reference/.venv/bin/python`), `benches/compare_union.py` unions the same meshes with it in
//! the same run; the bench prints both medians and their ratio. The full clip comes from
//! Debian's `assimp-testmodels` (`/usr/share/assimp/models/BVH/01_01.bvh`); without it that
//! bench is skipped with a notice.

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::export::{write_3mf, ThreeMfMetadata};
use mosculp::fab::{prepare, union_parts, Profile};
use mosculp::mesh::{shapes, Part, Scene};
use mosculp::pipeline::{print_motion, PrintOptions};
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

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
        parts.push(Part::new(
            format!("sphere {i}"),
            shapes::uv_sphere(c.into(), 1.0, 16, 32),
            [i as f32 / 200.0, 0.5, 0.5, 1.0],
        ));
        let z: f64 = 2.0 * rnd() - 1.0;
        let ph = 2.0 * PI * rnd();
        let s = (1.0 - z * z).sqrt();
        c += Vector3::new(s * ph.cos(), s * ph.sin(), z) * 0.8;
    }
    Scene { parts }
}

fn bench_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fab-bench")
}

fn write_obj(scene: &Scene) {
    let dir = bench_dir();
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

/// Median of `runs` timed calls of `f`.
fn median_of(runs: usize, mut f: impl FnMut()) -> Duration {
    let mut t: Vec<Duration> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    t.sort();
    t[t.len() / 2]
}

/// The Python that has `manifold3d`, if any.
fn reference_python() -> Option<PathBuf> {
    let p = std::env::var_os("MOSCULP_REFERENCE_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/.venv/bin/python")
        });
    p.exists().then_some(p)
}

/// Unions the same 200 spheres with manifold3d and prints both medians and the ratio.
fn compare_with_manifold3d(scene: &Scene) {
    let ours = median_of(5, || {
        union_parts(&scene.parts).expect("union");
    });
    let Some(python) = reference_python() else {
        eprintln!(
            "union_200_spheres: mosculp median {:.3} s; no Python with manifold3d (set MOSCULP_REFERENCE_PYTHON) to compare",
            ours.as_secs_f64()
        );
        return;
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/compare_union.py");
    let obj = bench_dir().join("spheres200.obj");
    let out = std::process::Command::new(&python)
        .arg(&script)
        .arg(&obj)
        .arg("5")
        .output();
    let text = match out {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).into_owned(),
        Ok(o) => {
            eprintln!(
                "compare_union.py failed: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            return;
        }
        Err(e) => {
            eprintln!("cannot run {}: {e}", python.display());
            return;
        }
    };
    // "... median 0.123 s, ..."
    let theirs = text
        .split("median ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse::<f64>().ok());
    match theirs {
        Some(m3d) => eprintln!(
            "union_200_spheres: mosculp median {:.3} s, manifold3d median {m3d:.3} s: ratio {:.2}x ({})",
            ours.as_secs_f64(),
            ours.as_secs_f64() / m3d,
            text.trim()
        ),
        None => eprintln!("compare_union.py said: {text}"),
    }
}

/// `mosculp print CLIP --profile PROFILE` as library calls: read, the pipeline's print of a
/// motion (the sculpture made for the printer, then prepared), write the 3MF.
fn print_clip(clip: &Path, profile: &Profile, out: &Path) -> mosculp::fab::PrintJob {
    let motion = mosculp::motion::read_bvh(clip).expect("BVH");
    let job = print_motion(&motion, profile, &PrintOptions::default()).expect("print");
    let meta = ThreeMfMetadata {
        title: "01_01".into(),
        source: clip.display().to_string(),
        description: "bench".into(),
    };
    write_3mf(&job.solid_mm, out, &meta).expect("3MF");
    job
}

fn bench(c: &mut Criterion) {
    let scene = spheres200();
    write_obj(&scene);
    compare_with_manifold3d(&scene);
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
    // The full clip: tens of seconds a run, so the fewest samples criterion takes.
    let clip = Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if !clip.exists() {
        eprintln!(
            "skipping print_01_01_full_j750: {} not found (install assimp-testmodels)",
            clip.display()
        );
        return;
    }
    let out = bench_dir().join("01_01_full_j750.3mf");
    let job = print_clip(clip, &j750, &out);
    eprintln!("print_01_01_full_j750 steps (s): {:?}", job.report.timings);
    let mut g = c.benchmark_group("fab_full_clip");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(1));
    g.warm_up_time(Duration::from_millis(1));
    g.bench_function("print_01_01_full_j750", |b| {
        b.iter(|| print_clip(clip, &j750, &out))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
