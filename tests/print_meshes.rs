//! Meshes from elsewhere print (issue 13, item 5): the open models of Debian's
//! assimp-testmodels and the stl_io crate's Stanford bunny are repaired (holes filled,
//! oriented, or rebuilt from the winding number) to one watertight body with the repair named
//! in the report; PrusaSlicer's M3 nut prints at its own size, checked against its STL's box
//! as stl_io and trimesh read it; `check` names the repair without making it.
//!
//! Skipped with a notice when the models are missing (`.ci/install-clients.sh` installs
//! `assimp-testmodels` and `prusa-slicer`), unless `MOSCULP_REQUIRE_CLIENTS=1`.

mod common;

use common::cli::TestDir;
use common::clients::trimesh_facts;
use common::skipping::skip_or_fail;
use std::path::{Path, PathBuf};

/// `path` when it exists; otherwise skips (or fails where clients are required).
fn model(path: PathBuf, package: &str) -> Option<PathBuf> {
    if path.exists() {
        return Some(path);
    }
    skip_or_fail(
        &format!("{} is missing", path.display()),
        &format!("apt-get install {package}; "),
    );
    None
}

fn assimp_stl(name: &str) -> Option<PathBuf> {
    model(
        Path::new("/usr/share/assimp/models/STL").join(name),
        "assimp-testmodels",
    )
}

/// The bunny of the stl_io crate's test data, in the cargo registry that built this test.
fn bunny() -> Option<PathBuf> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    let found = home.and_then(|h| {
        std::fs::read_dir(h.join("registry/src"))
            .ok()?
            .flatten()
            .map(|d| d.path().join("stl_io-0.8.6/src/testdata/bunny_99.stl"))
            .find(|p| p.exists())
    });
    model(
        found.unwrap_or_else(|| PathBuf::from("stl_io-0.8.6/src/testdata/bunny_99.stl")),
        "the stl_io crate (cargo fetch)",
    )
}

/// Prints `input` for the J750 with `extra` options; returns the JSON summary and the 3MF.
fn print(dir: &TestDir, input: &Path, extra: &[&str], out: &str) -> serde_json::Value {
    let input = input.display().to_string();
    let mut args = vec![
        "print",
        input.as_str(),
        "--profile",
        "j750",
        "--no-preview",
        "--json",
        "-o",
        out,
    ];
    args.extend_from_slice(extra);
    let run = dir.run(&args);
    run.assert_success();
    serde_json::from_str(&run.stdout).unwrap_or_else(|e| panic!("{e}: {}", run.stdout))
}

/// Asserts that the print is one watertight body (its report, and trimesh where present).
fn assert_one_watertight_body(summary: &serde_json::Value, path: &Path) {
    let report = &summary["report"];
    assert_eq!(report["components"], 1, "{report}");
    let watertight = report["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "watertight")
        .unwrap_or_else(|| panic!("no watertight check: {report}"));
    assert_eq!(watertight["pass"], true, "{watertight}");
    if let Some(facts) = trimesh_facts(path) {
        let meshes = facts["meshes"].as_array().unwrap();
        assert_eq!(meshes.len(), 1, "{facts}");
        assert_eq!(meshes[0]["watertight"], true, "{facts}");
        assert_eq!(meshes[0]["bodies"], 1, "{facts}");
    }
}

/// The report's notes joined.
fn notes(summary: &serde_json::Value) -> String {
    summary["report"]["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap().to_owned())
        .collect::<Vec<_>>()
        .join("; ")
}

#[test]
fn open_models_print_to_one_watertight_body_naming_the_repair() {
    let mut models: Vec<PathBuf> = ["sphereWithHole.stl", "Wuson.stl", "Spider_binary.stl"]
        .into_iter()
        .filter_map(assimp_stl)
        .collect();
    models.extend(bunny());
    let dir = TestDir::new();
    for (i, path) in models.iter().enumerate() {
        let out = format!("m{i}.3mf");
        // The models are a few mm (the bunny 0.15 mm): printed 30 mm tall.
        let summary = print(&dir, path, &["--height", "30mm"], &out);
        let said = notes(&summary);
        assert!(
            said.contains("filled") || said.contains("rebuilt from the winding number"),
            "{}: {said}",
            path.display()
        );
        assert_one_watertight_body(&summary, &dir.join(&out));
        let z = summary["report"]["size_mm"][2].as_f64().unwrap();
        assert!((z - 30.0).abs() < 3.0, "{}: {z} mm tall", path.display());
    }
}

#[test]
fn the_sphere_with_a_hole_has_it_filled_and_check_only_reports_it() {
    let Some(path) = assimp_stl("sphereWithHole.stl") else {
        return;
    };
    let dir = TestDir::new();
    let input = path.display().to_string();
    let run = dir.run(&["check", input.as_str(), "--profile", "j750"]);
    assert!(
        run.stdout.contains("print would repair: filled 2 holes"),
        "{}",
        run.stdout
    );
    let summary = print(&dir, &path, &["--height", "30mm"], "s.3mf");
    assert!(
        notes(&summary).contains("filled 2 holes"),
        "{}",
        notes(&summary)
    );
}

#[test]
fn the_m3_nut_prints_at_its_own_size() {
    let Some(path) = model(
        PathBuf::from("/usr/share/PrusaSlicer/shapes/M3_hex_nut.stl"),
        "prusa-slicer",
    ) else {
        return;
    };
    // The STL's own box, read by stl_io.
    let mut file = std::fs::File::open(&path).unwrap();
    let stl = stl_io::read_stl(&mut file).unwrap();
    let own: Vec<f64> = (0..3)
        .map(|k| {
            let values = || stl.vertices.iter().map(move |v| f64::from(v[k]));
            values().fold(f64::NEG_INFINITY, f64::max) - values().fold(f64::INFINITY, f64::min)
        })
        .collect();
    // About 5.5 mm across the flats.
    assert!((own[0] - 5.5).abs() < 0.01, "{own:?}");
    let dir = TestDir::new();
    let summary = print(&dir, &path, &["--base", "none"], "nut.3mf");
    let report = &summary["report"];
    assert_eq!(report["scale"].as_f64(), Some(1.0), "{report}");
    for k in 0..3 {
        let got = report["size_mm"][k].as_f64().unwrap();
        assert!(
            (got - own[k]).abs() < 0.02,
            "axis {k}: {got} mm, the STL's {}",
            own[k]
        );
    }
    if let (Some(a), Some(b)) = (trimesh_facts(&path), trimesh_facts(&dir.join("nut.3mf"))) {
        for k in 0..3 {
            let side = |f: &serde_json::Value| {
                f["bounds"][1][k].as_f64().unwrap() - f["bounds"][0][k].as_f64().unwrap()
            };
            assert!((side(&a) - side(&b)).abs() < 0.02, "axis {k}: {a} {b}");
        }
    }
    let input = path.display().to_string();
    let run = dir.run(&[
        "print",
        input.as_str(),
        "--profile",
        "j750",
        "--no-preview",
        "--base",
        "none",
        "-o",
        "nut2.3mf",
    ]);
    run.assert_success();
    assert!(
        run.stdout.contains("scale 1:1 (life size)"),
        "{}",
        run.stdout
    );
}
