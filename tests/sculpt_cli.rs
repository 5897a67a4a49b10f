//! `mosculp sculpt` end to end (issue 2's acceptance): the bundled default and the full CMU
//! clips sculpted, the files read back by independent readers (the Khronos validator,
//! trimesh, admesh, stl_io), bad input refused with a message naming the file or argument.

mod common;

use common::bvh::cmu_path;
use common::cli::TestDir;
use common::clients::{admesh_number, admesh_output, gltf_validator_report, trimesh_facts};
use common::facts::assert_solid;
use mosculp::export::read_glb;

#[test]
fn default_sculpt_writes_a_valid_watertight_glb() {
    let dir = TestDir::new();
    let run = dir.run(&["sculpt", "--json"]);
    run.assert_success();
    let summary: serde_json::Value = serde_json::from_str(&run.stdout).expect("--json prints JSON");
    assert_eq!(summary["frames"], 360, "{summary}");
    assert_eq!(summary["watertight"], true);
    let glb = dir.join("01_01_jump.glb");
    assert!(glb.exists(), "output named after the input motion");

    // Read back by the crate's reader: one closed, outward solid per part.
    let scene = read_glb(&glb).expect("GLB reads back");
    assert_eq!(scene.parts.len(), 1);
    let mesh = &scene.parts[0].mesh;
    assert_solid(mesh, "default sculpture");
    assert!(mesh.colours.is_some(), "coloured by time");
    let volume_l = mesh.signed_volume() * 1000.0;
    assert!(
        (volume_l - summary["volume_l"].as_f64().unwrap()).abs() < 0.01 * volume_l,
        "{volume_l} vs {summary}"
    );
    // A human body is about 70 litres; a second of sweep is several times that.
    assert!(volume_l > 70.0 && volume_l < 3000.0, "{volume_l}");

    if let Some(report) = gltf_validator_report(&glb) {
        assert_eq!(report["issues"]["numErrors"], 0, "{report}");
    }
    if let Some(facts) = trimesh_facts(&glb) {
        for m in facts["meshes"].as_array().unwrap() {
            assert_eq!(m["watertight"], true, "{facts}");
            assert_eq!(m["winding_consistent"], true, "{facts}");
            assert!(m["volume"].as_f64().unwrap() > 0.0, "{facts}");
        }
    }
}

#[test]
fn stl_output_is_watertight_for_admesh_and_trimesh() {
    let dir = TestDir::new();
    dir.run(&["sculpt", "--parts", "arms", "-o", "arms.stl"])
        .assert_success();
    let stl = dir.join("arms.stl");
    // stl_io as an independent reader: a soup of triangles with unit normals.
    let mut file = std::fs::File::open(&stl).unwrap();
    let indexed = stl_io::read_stl(&mut file).expect("stl_io reads it");
    assert!(indexed.faces.len() > 1000);
    if let Some(out) = admesh_output(&stl) {
        assert_eq!(admesh_number(&out, "Edges fixed"), 0.0, "{out}");
        assert_eq!(admesh_number(&out, "Facets removed"), 0.0, "{out}");
        assert_eq!(admesh_number(&out, "Facets added"), 0.0, "{out}");
        assert_eq!(admesh_number(&out, "Backwards edges"), 0.0, "{out}");
        assert!(admesh_number(&out, "Volume") > 0.0, "{out}");
    }
    if let Some(facts) = trimesh_facts(&stl) {
        let m = &facts["meshes"][0];
        assert_eq!(m["watertight"], true, "{facts}");
        assert!(m["volume"].as_f64().unwrap() > 0.0, "{facts}");
    }
}

#[test]
fn ribbon_style_with_figures_gives_closed_parts() {
    let dir = TestDir::new();
    dir.run(&[
        "sculpt",
        "--style",
        "ribbon",
        "--figures",
        "3",
        "--frames",
        "0..240",
        "--color",
        "part",
        "-o",
        "ribbon.glb",
    ])
    .assert_success();
    let scene = read_glb(&dir.join("ribbon.glb")).unwrap();
    assert_eq!(scene.parts.len(), 4, "sculpture + 3 figures");
    for part in &scene.parts {
        assert_solid(&part.mesh, &part.name);
    }
    // A ribbon is a thin shell: far less volume than the swept body over the same frames.
    dir.run(&["sculpt", "--frames", "0..240", "-o", "swept.glb"])
        .assert_success();
    let swept = read_glb(&dir.join("swept.glb")).unwrap();
    let ribbon_volume = scene.parts[0].mesh.signed_volume();
    assert!(
        ribbon_volume < 0.5 * swept.parts[0].mesh.signed_volume(),
        "{ribbon_volume}"
    );
}

#[test]
fn full_cmu_clips_sculpt_whole_body_and_every_part() {
    for clip in ["01_01.bvh", "01_03.bvh"] {
        let Some(path) = cmu_path(clip) else { return };
        let dir = TestDir::new();
        let path = path.to_str().unwrap();
        let mut parts = vec!["all".to_owned()];
        parts.extend(
            mosculp::motion::BodyPart::ALL
                .iter()
                .map(|p| p.slug().to_owned()),
        );
        for part in &parts {
            let run = dir.run(&[
                "sculpt", path, "--parts", part, "--smooth", "2", "--json", "-o", "out.glb",
            ]);
            run.assert_success();
            let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
            assert_eq!(summary["watertight"], true, "{clip} {part}: {summary}");
            let scene = read_glb(&dir.join("out.glb")).unwrap();
            for p in &scene.parts {
                assert!(
                    p.mesh.is_watertight() && p.mesh.is_edge_manifold(),
                    "{clip} {part}"
                );
                assert!(p.mesh.signed_volume() > 0.0, "{clip} {part}");
            }
        }
    }
}

#[test]
fn bad_input_is_refused_with_a_message_and_no_output() {
    let dir = TestDir::new();
    std::fs::write(
        dir.join("truncated.bvh"),
        &mosculp::motion::DEFAULT_MOTION_BVH[..2000],
    )
    .unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["sculpt", "truncated.bvh", "-o", "a.glb"],
            "truncated.bvh",
        ),
        (vec!["sculpt", "missing.bvh", "-o", "a.glb"], "missing.bvh"),
        (vec!["sculpt", "--parts", "tail", "-o", "a.glb"], "tail"),
        (
            vec!["sculpt", "--frames", "100..5000", "-o", "a.glb"],
            "--frames",
        ),
        (vec!["sculpt", "--time", "9s..12s", "-o", "a.glb"], "--time"),
        (vec!["sculpt", "--voxel=-3", "-o", "a.glb"], "--voxel"),
        (vec!["sculpt", "-o", "a.obj"], "a.obj"),
        (
            vec!["sculpt", "truncated.bvh", "-o", "truncated.bvh"],
            "truncated.bvh",
        ),
    ];
    for (args, named) in cases {
        let run = dir.run(&args);
        assert_eq!(run.code, Some(1), "{args:?}: {}", run.stderr);
        assert!(
            run.stderr.contains(named),
            "{args:?} should name {named}: {}",
            run.stderr
        );
        assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
        assert!(
            !dir.join("a.glb").exists(),
            "{args:?} left an output behind"
        );
    }
    // The input given as output is untouched.
    assert_eq!(
        std::fs::read(dir.join("truncated.bvh")).unwrap().len(),
        2000
    );
    assert_eq!(dir.run(&["sculpt", "--no-such-flag"]).code, Some(2));
}
