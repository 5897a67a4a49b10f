//! Outside programs that check the files mosculp writes: lib3mf and trimesh (Python), the
//! Khronos glTF-Validator (node) and admesh. A missing client skips the check with a notice
//! on stderr; with `MOSCULP_REQUIRE_CLIENTS=1` (as CI sets it) it fails the test instead.
//!
//! Found through `MOSCULP_PYTHON` (a Python with lib3mf and trimesh; default `python3`),
//! `GLTF_VALIDATOR_DIR` (the `npm install --prefix` folder of gltf-validator), and `admesh`
//! on the PATH.

use std::path::{Path, PathBuf};
use std::process::Command;

pub use super::skipping::clients_required;
use super::skipping::skip_or_fail;

/// The folder of the client scripts (`tests/clients`).
pub fn clients_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/clients")
}

/// Skips (returns false) with a notice, or panics when clients are required.
pub fn available(name: &str, probe: &mut Command) -> bool {
    let ok = probe.output().map(|o| o.status.success()).unwrap_or(false);
    if !ok {
        skip_or_fail(&format!("{name} is not installed"), "");
    }
    ok
}

/// The Python that has the clients.
/// `MOSCULP_PYTHON`, else the reference venv's Python when `.ci/install-python.sh` made it,
/// else `python3`.
pub fn python() -> String {
    let venv = Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/.venv/bin/python");
    std::env::var("MOSCULP_PYTHON").unwrap_or_else(|_| {
        if venv.exists() {
            venv.display().to_string()
        } else {
            "python3".to_owned()
        }
    })
}

/// `node` with `GLTF_VALIDATOR_DIR` defaulting to `.ci/node` when `.ci/install-clients.sh`
/// filled it.
fn node() -> Command {
    let mut cmd = Command::new("node");
    let local = Path::new(env!("CARGO_MANIFEST_DIR")).join(".ci/node");
    if std::env::var_os("GLTF_VALIDATOR_DIR").is_none() && local.exists() {
        cmd.env("GLTF_VALIDATOR_DIR", local);
    }
    cmd
}

/// Runs `cmd` and parses what it printed as JSON; returns the exit code too.
pub fn run_json(cmd: &mut Command) -> (i32, serde_json::Value) {
    let out = cmd.output().expect("client runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let json = serde_json::from_str(&stdout).unwrap_or_else(|e| {
        panic!(
            "client printed no JSON ({e}): {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (out.status.code().unwrap_or(-1), json)
}

/// trimesh's facts of a mesh file (`tests/clients/mesh_facts.py`), or `None` when trimesh is
/// missing (and not required).
pub fn trimesh_facts(path: &Path) -> Option<serde_json::Value> {
    let script = clients_dir().join("mesh_facts.py");
    if !available(
        "python trimesh",
        Command::new(python()).arg(&script).arg("--probe"),
    ) {
        return None;
    }
    let (code, json) = run_json(Command::new(python()).arg(&script).arg(path));
    assert_eq!(
        code,
        0,
        "mesh_facts.py failed on {}: {json}",
        path.display()
    );
    Some(json)
}

/// The Khronos validator's report of a GLB, or `None` when it is missing.
pub fn gltf_validator_report(path: &Path) -> Option<serde_json::Value> {
    let script = clients_dir().join("validate_gltf.mjs");
    if !available(
        "node gltf-validator",
        Command::new("node").arg(&script).arg("--probe"),
    ) {
        return None;
    }
    let (_, json) = run_json(Command::new("node").arg(&script).arg(path));
    Some(json)
}

/// lib3mf's reading of a 3MF (`tests/clients/check_3mf.py`), or `None` when it is missing.
pub fn lib3mf_report(path: &Path) -> Option<(i32, serde_json::Value)> {
    let script = clients_dir().join("check_3mf.py");
    if !available(
        "python lib3mf",
        Command::new(python()).args(["-c", "import lib3mf"]),
    ) {
        return None;
    }
    Some(run_json(Command::new(python()).arg(&script).arg(path)))
}

/// admesh's output for an STL (it checks and reports; `--no-write`-style run), or `None`.
pub fn admesh_output(path: &Path) -> Option<String> {
    if !available("admesh", Command::new("admesh").arg("--version")) {
        return None;
    }
    let out = Command::new("admesh")
        .arg(path)
        .output()
        .expect("admesh runs");
    assert!(
        out.status.success(),
        "admesh failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A number admesh printed after `label` (e.g. "Number of parts"), parsed.
pub fn admesh_number(output: &str, label: &str) -> f64 {
    let line = output
        .lines()
        .find(|l| l.contains(label))
        .unwrap_or_else(|| panic!("admesh printed no '{label}':\n{output}"));
    let after = &line[line.find(label).expect("label") + label.len()..];
    after
        .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e' || c == '+'))
        .find(|s| !s.is_empty() && s.parse::<f64>().is_ok())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no number after '{label}' in: {line}"))
}

/// Whether PrusaSlicer slices `stl` into G-code without errors (`None` when it is missing).
pub fn prusa_slicer_slices(stl: &Path) -> Option<(bool, String)> {
    if !available("prusa-slicer", Command::new("prusa-slicer").arg("--help")) {
        return None;
    }
    let gcode = stl.with_extension("gcode");
    let out = Command::new("prusa-slicer")
        .arg("--export-gcode")
        .arg(stl)
        .arg("--output")
        .arg(&gcode)
        .output()
        .expect("prusa-slicer runs");
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    Some((
        out.status.success()
            && gcode.exists()
            && std::fs::metadata(&gcode)
                .map(|m| m.len() > 1000)
                .unwrap_or(false),
        log,
    ))
}

/// Whether the offscreen renderer finds a GPU or Mesa's software driver; otherwise skips
/// with the renderer's own message (which names the packages), or panics when clients are
/// required. Opened once per test binary.
#[cfg(feature = "render")]
pub fn renderer_available() -> bool {
    static OPENED: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    match OPENED.get_or_init(|| {
        mosculp::render::Renderer::new()
            .map(drop)
            .map_err(|e| e.to_string())
    }) {
        Ok(()) => true,
        Err(e) => {
            skip_or_fail(e, "");
            false
        }
    }
}
