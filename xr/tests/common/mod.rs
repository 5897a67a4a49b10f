//! The harness for running `mosculp-xr` against the scripted test runtime through the real
//! Khronos loader with the core validation layer on.
//!
//! Needs the layer (Debian `openxr-layer-corevalidation`; `.ci/install-xr.sh`) and the test
//! runtime cdylib (built with the workspace). Without the layer a test skips with a notice,
//! unless `MOSCULP_REQUIRE_CLIENTS=1` (as CI sets it), where it fails.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

use mosculp::mesh::{Mesh, Part, PartKind, PartRole, Scene};
use nalgebra::Point3;

/// Name of the Khronos validation layer.
pub const LAYER: &str = "XR_APILAYER_LUNARG_core_validation";

/// Where Debian installs the layer's manifest (override with `MOSCULP_XR_LAYER_PATH`).
pub const DEBIAN_LAYER_DIR: &str = "/usr/share/openxr/1/api_layers/explicit.d";

/// The skip-or-fail rule of the crate's integration tests, the same file.
#[path = "../../../tests/common/skipping.rs"]
mod skipping;

/// What a run needs: the layer manifest folder and the runtime library.
pub struct Harness {
    /// Folder with the layer's manifest JSON.
    pub layer_dir: PathBuf,
    /// The test runtime cdylib.
    pub runtime: PathBuf,
}

fn skip(what: &str) -> Option<Harness> {
    skipping::skip_or_fail(what, "run .ci/install-xr.sh; ");
    None
}

/// Whether the Khronos loader library opens; `false` after a skip notice.
pub fn loader_present() -> bool {
    match mosculp_xr::session::load_entry() {
        Ok(_) => true,
        Err(e) => skip(&e.to_string()).is_some(),
    }
}

/// The harness, or `None` (after a notice) when the loader, a renderer or the layer is
/// missing.
pub fn harness() -> Option<Harness> {
    if !loader_present() {
        return None;
    }
    // The viewer draws every eye through the offscreen renderer (a GPU or Mesa's lavapipe).
    if let Err(e) = mosculp::render::Renderer::new() {
        return skip(&e.to_string());
    }
    let layer_dir = std::env::var_os("MOSCULP_XR_LAYER_PATH")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(DEBIAN_LAYER_DIR));
    let has_layer = std::fs::read_dir(&layer_dir)
        .map(|d| {
            d.flatten()
                .any(|e| std::fs::read_to_string(e.path()).is_ok_and(|t| t.contains(LAYER)))
        })
        .unwrap_or(false);
    if !has_layer {
        return skip(&format!(
            "the OpenXR validation layer {LAYER} is not installed in {}",
            layer_dir.display()
        ));
    }
    Some(Harness {
        layer_dir,
        runtime: runtime_library(),
    })
}

/// The test runtime cdylib beside the test binary (its `deps/`, where `cargo test` has just
/// built it, else `target/<profile>/`, where `cargo build -p mosculp-xr-test-runtime` puts
/// it), built with cargo if it is not there yet. `deps/` first: the copy in
/// `target/<profile>/` is only refreshed by a build of the runtime package itself, so it
/// can be older than the runtime's sources.
pub fn runtime_library() -> PathBuf {
    let name = "libmosculp_xr_test_runtime.so";
    let exe = std::env::current_exe().expect("test binary path");
    let deps = exe.parent().expect("deps folder").to_path_buf();
    let profile = deps.parent().expect("profile folder").to_path_buf();
    let find = || {
        [deps.join(name), profile.join(name)]
            .into_iter()
            .find(|p| p.exists())
    };
    if let Some(p) = find() {
        return p;
    }
    let mut cmd = Command::new(env!("CARGO"));
    cmd.args(["build", "-p", "mosculp-xr-test-runtime"]);
    if !cfg!(debug_assertions) {
        cmd.arg("--release");
    }
    let ok = cmd.status().map(|s| s.success()).unwrap_or(false);
    assert!(ok, "building the test runtime failed");
    find().unwrap_or_else(|| panic!("{name} not found in {}", profile.display()))
}

/// What one viewer run gave.
pub struct Outcome {
    /// Exit code.
    pub code: i32,
    /// Standard error.
    pub stderr: String,
    /// Standard output (the loader's `XR_LOADER_DEBUG` messages go there).
    pub stdout: String,
    /// Lines the validation layer wrote.
    pub validation: String,
    /// The runtime's log.
    pub runtime_log: String,
    /// The summary JSON, when written.
    pub summary: Option<serde_json::Value>,
}

impl Outcome {
    /// Validation messages of severity error.
    pub fn validation_errors(&self) -> Vec<&str> {
        self.validation
            .lines()
            .filter(|l| l.contains("VALID_ERROR"))
            .collect()
    }

    /// Fails with the validation layer's log when it reported an error.
    pub fn assert_no_validation_errors(&self) {
        assert_eq!(
            self.validation_errors(),
            Vec::<&str>::new(),
            "{}",
            self.validation
        );
    }
}

impl Harness {
    /// Writes the runtime manifest into `dir` and returns the environment for a run.
    pub fn env(&self, dir: &Path, script: &str) -> Vec<(String, PathBuf)> {
        let manifest = dir.join("runtime.json");
        let json = serde_json::json!({
            "file_format_version": "1.0.0",
            "runtime": {
                "name": "mosculp test runtime",
                "library_path": self.runtime,
            }
        });
        std::fs::write(&manifest, json.to_string()).unwrap();
        let script_path = dir.join("script.txt");
        std::fs::write(&script_path, script).unwrap();
        let captured = dir.join("captured");
        std::fs::create_dir_all(&captured).unwrap();
        vec![
            ("XR_RUNTIME_JSON".into(), manifest),
            ("XR_ENABLE_API_LAYERS".into(), LAYER.into()),
            ("XR_API_LAYER_PATH".into(), self.layer_dir.clone()),
            ("XR_CORE_VALIDATION_EXPORT_TYPE".into(), "text".into()),
            (
                "XR_CORE_VALIDATION_FILE_NAME".into(),
                dir.join("validation.txt"),
            ),
            ("MOSCULP_XR_TEST_SCRIPT".into(), script_path),
            ("MOSCULP_XR_TEST_LOG".into(), dir.join("runtime.log")),
            ("MOSCULP_XR_TEST_CAPTURE_DIR".into(), captured),
            ("XR_LOADER_DEBUG".into(), "info".into()),
        ]
    }

    /// Runs `mosculp-xr` in `dir` with `args` (a `--summary` is added) under `script`.
    pub fn run(&self, dir: &Path, script: &str, args: &[&str]) -> Outcome {
        self.run_with(dir, script, args, true)
    }

    /// [`Harness::run`], with or without the validation layer (a runtime must work without
    /// it: the layer answers some calls itself).
    pub fn run_with(&self, dir: &Path, script: &str, args: &[&str], layer: bool) -> Outcome {
        let summary = dir.join("summary.json");
        let env = self
            .env(dir, script)
            .into_iter()
            .filter(|(k, _)| layer || k != "XR_ENABLE_API_LAYERS");
        let out = Command::new(env!("CARGO_BIN_EXE_mosculp-xr"))
            .current_dir(dir)
            .env_remove("XR_ENABLE_API_LAYERS")
            .envs(env)
            .env_remove("XR_RUNTIME_JSON_OVERRIDE")
            .args(args)
            .arg("--summary")
            .arg(&summary)
            .output()
            .expect("mosculp-xr runs");
        let read = |p: PathBuf| std::fs::read_to_string(p).unwrap_or_default();
        Outcome {
            code: out.status.code().unwrap_or(-1),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            validation: read(dir.join("validation.txt")),
            runtime_log: read(dir.join("runtime.log")),
            summary: std::fs::read_to_string(&summary)
                .ok()
                .map(|t| serde_json::from_str(&t).expect("summary is JSON")),
        }
    }
}

/// An axis-aligned box from `lo` to `hi` (12 triangles, outward).
pub fn cuboid(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let p = |i: usize| {
        Point3::new(
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        )
    };
    let faces: [[u32; 4]; 6] = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let triangles = faces
        .iter()
        .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
        .collect();
    Mesh::new((0..8).map(p).collect(), triangles)
}

/// A small comparison scene named like `mosculp volumes` names its parts, with the roles it
/// gives them.
pub fn volumes_scene() -> Scene {
    let keypose = |key: usize| PartKind::Keypose {
        key,
        primary: true,
        take: 0,
    };
    Scene {
        parts: vec![
            Part::new(
                "volume right hand",
                cuboid([0.0, 0.0, 0.0], [0.6, 0.4, 1.0]),
                [0.9, 0.3, 0.2, 0.45],
            )
            .with_role(PartRole::new(PartKind::Volume {
                part: "right-hand".into(),
            })),
            Part::new(
                "key 1 primary take 1",
                cuboid([0.1, 0.1, 0.0], [0.2, 0.2, 1.6]),
                [0.2, 0.4, 0.9, 1.0],
            )
            .with_role(PartRole::new(keypose(0))),
            Part::new(
                "key 2 primary take 1",
                cuboid([0.4, 0.1, 0.0], [0.5, 0.2, 1.6]),
                [0.2, 0.4, 0.9, 1.0],
            )
            .with_role(PartRole::new(keypose(1))),
            Part::new(
                "compared key 1 primary take 1",
                cuboid([0.12, 0.25, 0.0], [0.22, 0.35, 1.5]),
                [0.9, 0.8, 0.2, 1.0],
            )
            .with_role(PartRole::compared(keypose(0))),
        ],
    }
}

/// A test-runtime script: Oculus Touch controllers, `frames` frames, the head looking 40
/// degrees down at the table and both hands held in front of it at frame 0, then `lines`.
pub fn script(frames: u32, lines: &str) -> String {
    format!(
        "profile /interaction_profiles/oculus/touch_controller\n\
         frames {frames}\n\
         at 0 /user/head 0 1.6 0  -0.34202014 0 0 0.93969262\n\
         at 0 /user/hand/right/input/grip/pose 0.2 1.0 -0.4  0 0 0 1\n\
         at 0 /user/hand/left/input/grip/pose -0.2 1.0 -0.4  0 0 0 1\n\
         {lines}"
    )
}

/// Asserts that a viewer run failed with exit code 3 and a message naming every one of
/// `words`, without a panic.
pub fn assert_clear_error(out: &std::process::Output, words: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    for word in words {
        assert!(err.contains(word), "{word:?} missing from {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

/// The largest difference of one channel between two pictures of the same size.
pub fn max_channel_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> i32 {
    a.pixels()
        .zip(b.pixels())
        .map(|(a, b)| {
            a.0.iter()
                .zip(b.0.iter())
                .map(|(x, y)| (*x as i32 - *y as i32).abs())
                .max()
                .unwrap_or(0)
        })
        .max()
        .unwrap_or(0)
}
