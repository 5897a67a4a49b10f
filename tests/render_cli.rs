#![cfg(feature = "render")]
//! `mosculp render` end to end (issue 6), and the previews `sculpt`, `volumes` and `print`
//! write beside their outputs. Pictures are small (256x192) because CI renders on two cores
//! with Mesa's software rasteriser.

mod common;

use std::path::{Path, PathBuf};

use common::cli::{Run, TestDir};

/// The bundled default motion (a forward jump, 360 frames).
fn bundled_bvh() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/01_01_jump.bvh")
}

fn json(run: &Run) -> serde_json::Value {
    run.assert_success();
    serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stdout))
}

/// Reads a PNG back with the `image` crate.
fn png(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// Share of pixels that are not transparent (with `--background transparent --floor none`,
/// the share the object covers).
fn coverage(img: &image::RgbaImage) -> f64 {
    let covered = img.pixels().filter(|p| p.0[3] > 0).count();
    covered as f64 / (img.width() * img.height()) as f64
}

/// Sculpts a short span of the bundled motion into `name` (no preview) in `dir`.
fn sculpt_glb(dir: &TestDir, name: &str) -> PathBuf {
    dir.run(&["sculpt", "--frames", "0..60", "--no-preview", "-o", name])
        .assert_success();
    dir.join(name)
}

/// A fresh folder to run in, or `None` where no renderer is available (the test is then
/// skipped).
fn render_dir() -> Option<TestDir> {
    common::clients::renderer_available().then(TestDir::new)
}

/// Runs `cmd --frames 0..60 --preview-size 256x192 -o out --json` in `dir` and checks that
/// its summary names the preview `preview` and that the preview is 256x192.
fn assert_preview_beside(dir: &TestDir, cmd: &str, out: &str, preview: &str) {
    let summary = json(&dir.run(&[
        cmd,
        "--frames",
        "0..60",
        "--preview-size",
        "256x192",
        "-o",
        out,
        "--json",
    ]));
    assert_eq!(summary["preview"], preview, "{summary}");
    assert_eq!(png(&dir.join(preview)).dimensions(), (256, 192));
}

/// Runs `mosculp render <args> --json` in `dir`, checks that the summary's `fields` have
/// the values given, and returns the summary.
fn render_json(dir: &TestDir, args: &[&str], fields: &[(&str, &str)]) -> serde_json::Value {
    let mut all = vec!["render"];
    all.extend_from_slice(args);
    all.push("--json");
    let summary = json(&dir.run(&all));
    for (key, value) in fields {
        assert_eq!(summary[key], *value, "{summary}");
    }
    summary
}

fn assert_no_panic(run: &Run) {
    assert!(
        !run.stderr.contains("panicked"),
        "mosculp panicked:\n{}",
        run.stderr
    );
}

#[test]
fn render_of_a_sculpted_glb_has_the_size_asked_and_a_plausible_object() {
    let Some(dir) = render_dir() else {
        return;
    };
    sculpt_glb(&dir, "s.glb");
    let summary = render_json(
        &dir,
        &[
            "s.glb",
            "--size",
            "256x192",
            "--material",
            "wood",
            "--view",
            "three-quarter",
            "--floor",
            "none",
            "--background",
            "transparent",
            "-o",
            "s_wood.png",
        ],
        &[
            ("kind", "scene"),
            ("output", "s_wood.png"),
            ("material", "wood"),
        ],
    );
    assert!(summary["triangles"].as_u64().unwrap() > 1000, "{summary}");
    let img = png(&dir.join("s_wood.png"));
    assert_eq!(img.dimensions(), (256, 192));
    let share = coverage(&img);
    assert!(
        (0.05..0.9).contains(&share),
        "object covers {share:.3} of the frame"
    );

    // The default: named after the input, in the current folder, on the glossy floor, with
    // an opaque studio background; the input is untouched.
    let before = std::fs::read(dir.join("s.glb")).unwrap();
    let run = dir.run(&["render", "s.glb", "--size", "256x192", "--ortho"]);
    run.assert_success();
    assert!(run.stdout.contains("s.png"), "{}", run.stdout);
    let img = png(&dir.join("s.png"));
    assert_eq!(img.dimensions(), (256, 192));
    assert!(img.pixels().all(|p| p.0[3] == 255));
    assert_eq!(std::fs::read(dir.join("s.glb")).unwrap(), before);
}

#[test]
fn render_of_a_motion_draws_stick_figures_at_keyframes() {
    let Some(dir) = render_dir() else {
        return;
    };
    let bvh = bundled_bvh();
    let summary = render_json(
        &dir,
        &[
            bvh.to_str().unwrap(),
            "--frames",
            "0..240",
            "--figures",
            "5",
            "--size",
            "256x192",
            "--floor",
            "none",
            "--background",
            "transparent",
        ],
        &[("kind", "motion")],
    );
    assert_eq!(
        summary["keyframes"],
        serde_json::json!([0, 60, 120, 179, 239])
    );
    assert_eq!(summary["parts"], 5, "{summary}");
    let img = png(&dir.join("01_01_jump.png"));
    assert_eq!(img.dimensions(), (256, 192));
    let share = coverage(&img);
    // Thin bones: a small but clear share of the frame.
    assert!((0.005..0.6).contains(&share), "figures cover {share:.4}");
}

#[test]
fn a_mesh_and_a_turntable() {
    let Some(dir) = render_dir() else {
        return;
    };
    // A print of a short span as STL, then that STL rendered as a turntable.
    dir.run(&[
        "print",
        "--frames",
        "0..60",
        "--stl",
        "--no-preview",
        "-o",
        "p.stl",
    ])
    .assert_success();
    let summary = render_json(
        &dir,
        &[
            "p.stl",
            "--turntable",
            "3",
            "--size",
            "128x96",
            "--lights",
            "left,top",
            "-o",
            "turn.png",
        ],
        &[("kind", "mesh"), ("lights", "left,top")],
    );
    assert_eq!(
        summary["frames"],
        serde_json::json!(["./turn_0000.png", "./turn_0001.png", "./turn_0002.png"])
    );
    for k in 0..3 {
        let img = png(&dir.join(&format!("turn_000{k}.png")));
        assert_eq!(img.dimensions(), (128, 96));
    }
    let gif = std::fs::read(dir.join("turn.gif")).unwrap();
    assert!(gif.starts_with(b"GIF89a"));
    assert!(!dir.join("turn.png").exists());
}

#[test]
fn unknown_material_view_or_lights_is_a_usage_error_naming_the_valid_values() {
    let Some(dir) = render_dir() else {
        return;
    };
    let run = dir.run(&["render", "x.glb", "--material", "plasticine"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    for name in ["leather", "marble", "metal", "tarp", "tiles", "wood"] {
        assert!(run.stderr.contains(name), "{}", run.stderr);
    }
    let run = dir.run(&["render", "x.glb", "--view", "sideways"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    for name in ["front", "side", "top", "three-quarter", "AZIMUTH,ELEVATION"] {
        assert!(run.stderr.contains(name), "{}", run.stderr);
    }
    let run = dir.run(&["render", "x.glb", "--view", "30,95"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    let run = dir.run(&["render", "x.glb", "--lights", "left,bottom"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("left, right, top"), "{}", run.stderr);
    let run = dir.run(&["render", "x.glb", "--floor", "carpet"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("glossy"), "{}", run.stderr);
    let run = dir.run(&["render", "x.glb", "--size", "big"]);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(run.stderr.contains("WIDTHxHEIGHT"), "{}", run.stderr);
    assert!(!dir.join("x.png").exists());
}

#[test]
fn truncated_or_empty_glb_fails_naming_the_file() {
    let Some(dir) = render_dir() else {
        return;
    };
    let glb = sculpt_glb(&dir, "s.glb");
    let bytes = std::fs::read(&glb).unwrap();
    std::fs::write(dir.join("cut.glb"), &bytes[..bytes.len() / 2]).unwrap();
    let run = dir.run(&["render", "cut.glb", "--size", "64x48"]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(run.stderr.contains("cut.glb"), "{}", run.stderr);
    assert_no_panic(&run);
    assert!(!dir.join("cut.png").exists());

    // A valid GLB whose scene has no meshes: a JSON chunk only.
    let mut doc = br#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"empty"}]}"#.to_vec();
    while doc.len() % 4 != 0 {
        doc.push(b' ');
    }
    let mut file = Vec::new();
    file.extend_from_slice(b"glTF");
    file.extend_from_slice(&2u32.to_le_bytes());
    file.extend_from_slice(&(12 + 8 + doc.len() as u32).to_le_bytes());
    file.extend_from_slice(&(doc.len() as u32).to_le_bytes());
    file.extend_from_slice(b"JSON");
    file.extend_from_slice(&doc);
    std::fs::write(dir.join("empty.glb"), &file).unwrap();
    let run = dir.run(&["render", "empty.glb", "--size", "64x48"]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(run.stderr.contains("empty.glb"), "{}", run.stderr);
    assert!(run.stderr.contains("no meshes"), "{}", run.stderr);
    assert_no_panic(&run);

    // Not a scene, a mesh or a motion; and an output that is the input.
    std::fs::write(dir.join("notes.txt"), "hello").unwrap();
    let run = dir.run(&["render", "notes.txt"]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(run.stderr.contains("notes.txt"), "{}", run.stderr);
    let run = dir.run(&["render", "s.glb", "-o", "s.glb"]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert_eq!(std::fs::read(&glb).unwrap(), bytes);
}

#[test]
fn sculpt_writes_a_preview_beside_its_output_unless_told_not_to() {
    let Some(dir) = render_dir() else {
        return;
    };
    assert_preview_beside(&dir, "sculpt", "a.glb", "a.png");
    #[cfg(unix)]
    {
        // An ordinary new file (like the GLB beside it), not a private temporary one.
        use std::os::unix::fs::PermissionsExt;
        let mode = |name| {
            std::fs::metadata(dir.join(name))
                .unwrap()
                .permissions()
                .mode()
        };
        assert_eq!(mode("a.png") & 0o777, mode("a.glb") & 0o777);
    }

    let run = dir.run(&["sculpt", "--frames", "0..60", "--no-preview", "-o", "b.stl"]);
    run.assert_success();
    assert!(!run.stdout.contains("preview"), "{}", run.stdout);
    assert!(dir.join("b.stl").exists() && !dir.join("b.png").exists());
}

#[test]
fn print_and_volumes_write_previews_beside_their_outputs() {
    let Some(dir) = render_dir() else {
        return;
    };
    assert_preview_beside(&dir, "print", "p.3mf", "p.png");
    let json_run = dir.run(&[
        "print",
        "--frames",
        "0..60",
        "--no-preview",
        "--json",
        "-o",
        "q.3mf",
    ]);
    assert_eq!(json(&json_run)["preview"], serde_json::Value::Null);
    assert!(!dir.join("q.png").exists());

    let bvh = bundled_bvh();
    let bvh = bvh.to_str().unwrap();
    let run = dir.run(&[
        "volumes",
        bvh,
        "--takes",
        "0..180,180..360",
        "--preview-size",
        "256x192",
        "-o",
        "v.glb",
    ]);
    run.assert_success();
    assert!(run.stdout.contains("preview v.png"), "{}", run.stdout);
    assert_eq!(png(&dir.join("v.png")).dimensions(), (256, 192));
    dir.run(&[
        "volumes",
        bvh,
        "--takes",
        "0..180,180..360",
        "--no-preview",
        "-o",
        "w.glb",
    ])
    .assert_success();
    assert!(dir.join("w.glb").exists() && !dir.join("w.png").exists());
}

/// A preview that cannot be rendered (here: no graphics backend at all) leaves the main job
/// done, with a warning.
#[test]
fn a_failed_preview_is_a_warning_not_a_failure() {
    let Some(dir) = render_dir() else {
        return;
    };
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_mosculp"))
        .args([
            "sculpt",
            "--frames",
            "0..60",
            "--preview-size",
            "64x48",
            "-o",
            "c.glb",
        ])
        .env("WGPU_BACKEND", "none-such")
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(dir.join("c.glb").exists());
    assert!(!dir.join("c.png").exists());
    assert!(stderr.contains("warning: no preview"), "{stderr}");
    assert!(stderr.contains("mesa-vulkan-drivers"), "{stderr}");
}
