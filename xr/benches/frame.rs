//! Benchmark: CPU time per frame of the viewer for a 500k-triangle scene (ten parts of 50k
//! triangles named like `mosculp volumes` names them), against the offscreen render of the
//! same two eye views through `mosculp::render` as the same-session reference.
//!
//! - `viewer_update_500k`: one frame of the pure frame work: input -> grab transform, shown
//!   parts, both eye cameras, the panel;
//! - `panel_text_image`: the panel's picture of its lines, made on the frames where they
//!   change (not per frame);
//! - `session_frame_500k`: one frame of the whole OpenXR loop through the real loader and
//!   the scripted test runtime (`xrWaitFrame` returns at once there), eyes not drawn;
//! - `eyes_render_500k`: drawing both eyes at 256x256 (on this machine's adapter; on a CPU
//!   machine that is Mesa's software rasteriser, so this is rasterising time, not the
//!   driver overhead a GPU would leave on the CPU);
//! - `eyes_render_500k_panel`: the same with the panel drawn over the scene (its picture
//!   made once, before).

use std::f64::consts::{PI, TAU};
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use mosculp::mesh::shapes::quad_grid_triangles;
use mosculp::mesh::{Mesh, Part, Scene};
use mosculp::render::Style;
use mosculp_xr::eyes::{eye_camera, EyeRenderer, EyeView};
use mosculp_xr::panel::panel_lines;
use mosculp_xr::scene::group_scene;
use mosculp_xr::{FrameInput, HandInput, RunOptions, ScaleMode, Viewer};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// A UV sphere of `rings x segments x 2` triangles.
fn sphere(centre: Point3<f64>, radius: f64, rings: u32, segments: u32) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=rings {
        let theta = PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = TAU * j as f64 / segments as f64;
            m.positions.push(
                centre
                    + radius
                        * Vector3::new(
                            theta.sin() * phi.cos(),
                            theta.sin() * phi.sin(),
                            theta.cos(),
                        ),
            );
        }
    }
    m.triangles = quad_grid_triangles(rings, segments, |i, j| i * segments + j % segments);
    m
}

fn scene_500k() -> Scene {
    let names = [
        "volume right hand",
        "volume left hand",
        "volume right foot",
        "volume left foot",
        "key 1 primary take 1",
        "key 2 primary take 1",
        "key 3 primary take 1",
        "tube right hand take 1",
        "arrows right hand",
        "compared key 1 primary take 1",
    ];
    Scene {
        parts: names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                let c = Point3::new((i % 5) as f64 * 0.5, (i / 5) as f64 * 0.5, 0.3);
                Part::new(
                    *n,
                    sphere(c, 0.25, 125, 200),
                    [0.3 + 0.07 * i as f32, 0.5, 0.8, 1.0],
                )
            })
            .collect(),
    }
}

fn hand(x: f64, grab: bool) -> HandInput {
    HandInput {
        pose: Some(Isometry3::from_parts(
            Translation3::new(x, 0.5, 1.0),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), x),
        )),
        grab,
        thumbstick: Default::default(),
    }
}

fn eyes() -> [EyeView; 2] {
    let look_down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -0.7);
    [-0.032, 0.032].map(|x| EyeView {
        pose: Isometry3::from_parts(Translation3::new(x, 0.0, 1.6), look_down),
        fov: [-0.8, 0.8, 0.8, -0.8],
    })
}

fn bench(c: &mut Criterion) {
    let scene = group_scene(scene_500k(), "bench".into()).unwrap();
    assert_eq!(scene.triangles, 500_000);
    let eye_views = eyes();

    let mut viewer = Viewer::new(&scene, ScaleMode::TABLETOP);
    let mut t: f64 = 0.0;
    c.bench_function("viewer_update_500k", |b| {
        b.iter(|| {
            t += 1e-3;
            let mut input = FrameInput::default();
            input.hands[1] = hand(t.sin() * 0.1, true);
            viewer.update(&input);
            let shown = viewer.visible_parts(&scene);
            let cams: Vec<_> = eye_views
                .iter()
                .map(|e| eye_camera(e, &viewer.model, 1.0))
                .collect();
            let panel = panel_lines(&scene, &viewer, &[]);
            std::hint::black_box((shown, cams, panel));
        })
    });

    let lines = panel_lines(&scene, &viewer, &[]);
    c.bench_function("panel_text_image", |b| {
        b.iter(|| std::hint::black_box(mosculp::render::text_image(&lines)))
    });

    if let Some(env) = session_env() {
        for (k, v) in &env.0 {
            std::env::set_var(k, v);
        }
        c.bench_function("session_frame_500k", |b| {
            b.iter_custom(|iters| {
                let options = RunOptions {
                    max_frames: Some(iters.max(1)),
                    render_every: 0,
                    graphics: mosculp_xr::session::GraphicsChoice::Headless,
                    ..RunOptions::default()
                };
                let s = mosculp_xr::run(&scene, &options).expect("session runs");
                Duration::from_secs_f64(s.frame_ms / 1000.0 * iters as f64)
            })
        });
    }

    match EyeRenderer::new(256, 256, Style::default()) {
        Ok(mut eyes) => {
            let shown = viewer.visible_parts(&scene);
            let mut group = c.benchmark_group("eyes");
            group.sample_size(10);
            group.bench_function("eyes_render_500k", |b| {
                b.iter(|| {
                    let images = eyes
                        .render(&scene, &shown, &viewer.model, &eye_views)
                        .unwrap();
                    std::hint::black_box(images)
                })
            });
            let lines = panel_lines(&scene, &viewer, &[]);
            let size = eyes.panel_picture(&lines);
            let head = Point3::new(0.0, 0.0, 1.6);
            let grip = Isometry3::translation(-0.2, 0.4, 1.0);
            let quad = mosculp_xr::panel::panel_quad(Some(&grip), &head, &Vector3::y(), size);
            group.bench_function("eyes_render_500k_panel", |b| {
                b.iter(|| {
                    let images = eyes
                        .render_with_panel(&scene, &shown, &viewer.model, &eye_views, Some(&quad))
                        .unwrap();
                    std::hint::black_box(images)
                })
            });
            group.finish();
        }
        Err(e) => eprintln!("SKIPPED eyes_render_500k: {e}"),
    }
}

/// Environment pointing the loader at the test runtime beside this bench binary, with a
/// script that never ends the session by itself.
fn session_env() -> Option<(Vec<(String, String)>, tempfile::TempDir)> {
    let exe = std::env::current_exe().ok()?;
    let deps = exe.parent()?;
    let name = "libmosculp_xr_test_runtime.so";
    let lib = [deps.join(name), deps.parent()?.join(name)]
        .into_iter()
        .find(|p| p.exists());
    let Some(lib) = lib else {
        eprintln!("SKIPPED session_frame_500k: {name} not built");
        return None;
    };
    let dir = tempfile::tempdir().ok()?;
    let manifest = dir.path().join("runtime.json");
    let json = format!(
        r#"{{"file_format_version": "1.0.0", "runtime": {{"name": "test", "library_path": "{}"}}}}"#,
        lib.display()
    );
    std::fs::write(&manifest, json).ok()?;
    let script = dir.path().join("script.txt");
    std::fs::write(
        &script,
        "frames 100000000\nat 0 /user/hand/right/input/grip/pose 0.2 1.0 -0.4 0 0 0 1\n\
         at 0 /user/hand/right/input/squeeze/value 1\n",
    )
    .ok()?;
    Some((
        vec![
            ("XR_RUNTIME_JSON".into(), manifest.display().to_string()),
            (
                "MOSCULP_XR_TEST_SCRIPT".into(),
                script.display().to_string(),
            ),
        ],
        dir,
    ))
}

criterion_group!(benches, bench);
criterion_main!(benches);
