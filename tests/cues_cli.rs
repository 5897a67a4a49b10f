//! `mosculp cues` end to end on the bundled jump (3 s of CMU 01_01): the SVG is read by a
//! real XML parser (Python's) and rendered non-blank by a real SVG renderer
//! (`rsvg-convert`); the GLB has no errors and no warnings in the Khronos validator; the
//! summary reports the parameters chosen; bad options fail with a message.

mod common;

use std::process::Command;

use common::cli::TestDir;
use common::clients::{available, gltf_validator_report, python};

#[test]
fn the_svg_is_valid_and_renders_non_blank() {
    let dir = TestDir::new();
    let run = dir.run(&["cues", "--figure", "pose", "-o", "jump.svg", "--json"]);
    run.assert_success();
    let summary: serde_json::Value = serde_json::from_str(&run.stdout).expect("JSON summary");
    assert_eq!(summary["format"], "svg");
    assert_eq!(summary["parameters"]["n_s"], 4);
    assert!(summary["parameters"]["th_max_m"].as_f64().unwrap() > 0.0);
    assert!(
        summary["translation_arrows"].as_u64().unwrap() >= 1,
        "{summary}"
    );
    let svg = dir.join("jump.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("class=\"arrow\""));
    let py = python();
    if available("python3", Command::new(&py).arg("--version")) {
        let script = "import sys, xml.etree.ElementTree as E\n\
                      r = E.parse(sys.argv[1]).getroot()\n\
                      ns = '{http://www.w3.org/2000/svg}'\n\
                      assert r.tag == ns + 'svg', r.tag\n\
                      print(len(r.findall('.//' + ns + 'path')))";
        let out = Command::new(&py)
            .args(["-c", script])
            .arg(&svg)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let paths: usize = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap();
        assert!(paths > 10, "{paths} paths");
    }
    if available(
        "rsvg-convert",
        Command::new("rsvg-convert").arg("--version"),
    ) {
        let png = dir.join("jump.png");
        let out = Command::new("rsvg-convert")
            .arg(&svg)
            .arg("-o")
            .arg(&png)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let bytes = std::fs::read(&png).unwrap();
        // Non-blank: a PNG of the picture's size that is far from a flat backdrop (the
        // backdrop alone compresses to well under 10 kB).
        assert!(bytes.starts_with(b"\x89PNG"));
        assert!(bytes.len() > 10_000, "{} bytes", bytes.len());
    }
}

#[test]
fn the_glb_passes_the_khronos_validator() {
    let dir = TestDir::new();
    dir.run(&["cues", "--figure", "all", "--no-preview", "-o", "jump.glb"])
        .assert_success();
    let glb = dir.join("jump.glb");
    let scene = mosculp::export::read_glb(&glb).unwrap();
    let names: Vec<&str> = scene.parts.iter().map(|p| p.name.as_str()).collect();
    assert!(names.contains(&"body"), "{names:?}");
    assert!(names.iter().any(|n| n.starts_with("arrow ")), "{names:?}");
    assert!(names.iter().any(|n| n.starts_with("ghost ")), "{names:?}");
    if let Some(report) = gltf_validator_report(&glb) {
        assert_eq!(report["issues"]["numErrors"], 0, "{report}");
        assert_eq!(report["issues"]["numWarnings"], 0, "{report}");
    }
}

#[test]
fn bad_options_fail_with_a_message() {
    let dir = TestDir::new();
    let run = dir.run(&["cues", "--gamma", "2", "-o", "x.svg"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("gamma"), "{}", run.stderr);
    let run = dir.run(&["cues", "-o", "x.txt"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains(".svg"), "{}", run.stderr);
    let run = dir.run(&["cues", "--view", "sideways", "-o", "x.svg"]);
    assert_eq!(run.code, Some(1));
    assert!(!dir.join("x.svg").exists());
}
