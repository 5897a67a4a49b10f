//! `mosculp print`, `check` and `profiles` end to end (issue 3's acceptance): the default
//! print read by lib3mf and trimesh, every profile as 3MF and STL, admesh and PrusaSlicer on
//! the STL, and bad input refused.

mod common;

use common::cli::TestDir;
use common::clients::{
    admesh_number, admesh_output, lib3mf_report, prusa_slicer_slices, trimesh_facts,
};

/// Asserts trimesh sees one watertight body inside `tray` mm, resting on z = 0.
fn assert_printable(path: &std::path::Path, tray: [f64; 3]) {
    let Some(facts) = trimesh_facts(path) else {
        return;
    };
    let meshes = facts["meshes"].as_array().unwrap();
    assert_eq!(meshes.len(), 1, "{facts}");
    let m = &meshes[0];
    assert_eq!(m["watertight"], true, "{facts}");
    assert_eq!(m["bodies"], 1, "one body: {facts}");
    let b = &facts["bounds"];
    for axis in 0..3 {
        let lo = b[0][axis].as_f64().unwrap();
        let hi = b[1][axis].as_f64().unwrap();
        assert!(
            lo >= -1e-6 && hi <= tray[axis] + 1e-6,
            "axis {axis}: [{lo}, {hi}] outside tray {tray:?}"
        );
    }
    assert!(b[0][2].as_f64().unwrap().abs() < 1e-4, "on z = 0: {b}");
}

#[test]
fn default_print_is_a_clean_colour_3mf_for_the_j750() {
    let dir = TestDir::new();
    let run = dir.run(&["print", "--profile", "j750"]);
    run.assert_success();
    assert!(run.stdout.contains("Print report"), "{}", run.stdout);
    let path = dir.join("01_01_jump.3mf");
    assert!(path.exists());
    if let Some((code, report)) = lib3mf_report(&path) {
        assert_eq!(code, 0, "{report}");
        assert_eq!(report["warnings"], 0, "{report}");
        assert_eq!(report["objects"].as_array().unwrap().len(), 1, "{report}");
        assert_eq!(report["build_items"], 1, "{report}");
        assert!(report["color_groups"].as_u64().unwrap() >= 1, "{report}");
        assert!(
            report["color_group_sizes"][0].as_u64().unwrap() > 10,
            "coloured by time: {report}"
        );
    }
    assert_printable(&path, [490.0, 390.0, 200.0]);
}

#[test]
fn every_profile_prints_as_3mf_and_stl() {
    let dir = TestDir::new();
    for (profile, tray) in [
        ("j750", [490.0, 390.0, 200.0]),
        ("prusa_mk4", [250.0, 210.0, 220.0]),
        ("form3", [145.0, 145.0, 185.0]),
    ] {
        for stl in [false, true] {
            let out = format!("{profile}.{}", if stl { "stl" } else { "3mf" });
            let mut args = vec![
                "print",
                "--profile",
                profile,
                "--frames",
                "0..180",
                "--json",
                "-o",
                &out,
            ];
            if stl {
                args.push("--stl");
            }
            let run = dir.run(&args);
            run.assert_success();
            let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
            let report = &summary["report"];
            for check in report["checks"].as_array().unwrap() {
                let name = check["name"].as_str().unwrap();
                if [
                    "watertight",
                    "edge_manifold",
                    "outward",
                    "fits_tray",
                    "components",
                    "degenerate_triangles",
                ]
                .contains(&name)
                {
                    assert_eq!(check["pass"], true, "{profile} {name}: {check}");
                }
            }
            let path = dir.join(&out);
            assert_printable(&path, tray);
            if stl {
                if let Some(log) = admesh_output(&path) {
                    for label in [
                        "Edges fixed",
                        "Facets removed",
                        "Facets added",
                        "Facets reversed",
                        "Backwards edges",
                    ] {
                        assert_eq!(admesh_number(&log, label), 0.0, "{profile} {label}: {log}");
                    }
                    assert_eq!(admesh_number(&log, "Number of parts"), 1.0, "{log}");
                }
                if profile == "prusa_mk4" {
                    if let Some((ok, log)) = prusa_slicer_slices(&path) {
                        assert!(ok, "PrusaSlicer failed: {log}");
                    }
                }
            }
        }
    }
}

#[test]
fn two_hands_come_out_as_one_piece() {
    let dir = TestDir::new();
    let run = dir.run(&[
        "print",
        "--parts",
        "hands",
        "--frames",
        "0..120",
        "--json",
        "-o",
        "hands.3mf",
    ]);
    run.assert_success();
    let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(summary["report"]["components"], 1, "{summary}");
    assert_printable(&dir.join("hands.3mf"), [490.0, 390.0, 200.0]);
}

#[test]
fn a_sculpture_is_closed_for_the_printer_unless_its_gaps_are_kept() {
    let dir = TestDir::new();
    let print = |extra: &[&str], out: &str| {
        let mut args = vec!["print", "--parts", "hands", "--frames", "0..120", "--json"];
        args.extend(extra);
        args.extend(["-o", out]);
        let run = dir.run(&args);
        run.assert_success();
        let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        for check in summary["report"]["checks"].as_array().unwrap() {
            assert_eq!(check["pass"], true, "{extra:?}: {check}");
        }
        summary["report"]["notes"].clone()
    };
    let closed = print(&[], "closed.3mf");
    assert!(
        closed[0]
            .as_str()
            .unwrap()
            .contains("gaps and necks under 2.2 mm closed"),
        "{closed}"
    );
    let kept = print(&["--keep-gaps"], "kept.3mf");
    assert!(
        !kept
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n.as_str().unwrap().contains("closed")),
        "{kept}"
    );
}

#[test]
fn check_and_profiles_report() {
    let dir = TestDir::new();
    dir.run(&["print", "--frames", "0..60", "--stl", "-o", "p.stl"])
        .assert_success();
    let run = dir.run(&["check", "p.stl", "--profile", "j750", "--json"]);
    assert_eq!(run.code, Some(0), "{}{}", run.stdout, run.stderr);
    let report: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(report["components"], 1);
    let run = dir.run(&["profiles"]);
    run.assert_success();
    for name in ["j750", "prusa_mk4", "form3"] {
        assert!(run.stdout.contains(name), "{}", run.stdout);
    }
}

#[test]
fn bad_print_requests_are_refused() {
    let dir = TestDir::new();
    std::fs::write(dir.join("bad.toml"), "name = \"x\"\nunknown_key = 3\n").unwrap();
    std::fs::write(dir.join("open.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["print", "--profile", "bad.toml", "-o", "a.3mf"],
            "unknown_key",
        ),
        (
            vec!["print", "--profile", "no_such_printer", "-o", "a.3mf"],
            "no_such_printer",
        ),
        (vec!["print", "--height", "900mm", "-o", "a.3mf"], "tray"),
        (vec!["print", "open.obj", "-o", "a.3mf"], "open.obj"),
        (vec!["print", "-o", "a.png"], "a.png"),
    ];
    for (args, named) in cases {
        let run = dir.run(&args);
        assert_eq!(run.code, Some(1), "{args:?}: {}{}", run.stdout, run.stderr);
        assert!(
            run.stderr.contains(named),
            "{args:?} should mention {named}: {}",
            run.stderr
        );
        assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
        assert!(!dir.join("a.3mf").exists());
    }
}
