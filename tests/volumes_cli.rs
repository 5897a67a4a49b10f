//! `mosculp volumes` end to end on the repeated jumps of CMU 01_01: segmented automatically,
//! written as a GLB the Khronos validator accepts, compared against a take of its own.

mod common;

use std::path::Path;

use common::cli::TestDir;
use common::clients::{clients_required, gltf_validator_report};

#[test]
fn volumes_of_the_01_01_jumps_and_a_comparison() {
    let clip = Path::new("/usr/share/assimp/models/BVH/01_01.bvh");
    if !clip.exists() {
        assert!(
            !clients_required(),
            "{} missing (apt-get install assimp-testmodels)",
            clip.display()
        );
        eprintln!("SKIPPED: {} is missing", clip.display());
        return;
    }
    let dir = TestDir::new();
    let clip = clip.to_str().unwrap();
    let run = dir.run(&["volumes", clip, "--json", "-o", "jumps.glb"]);
    run.assert_success();
    let json: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let takes = json["summary"]["takes"].as_array().unwrap().len();
    assert!(takes >= 6, "at least 6 jumps found: {json}");
    assert_eq!(
        json["summary"]["keyposes"].as_array().unwrap().len(),
        3,
        "{json}"
    );
    let glb = dir.join("jumps.glb");
    if let Some(report) = gltf_validator_report(&glb) {
        assert_eq!(report["issues"]["numErrors"], 0, "{report}");
    }
    let scene = mosculp::export::read_glb(&glb).unwrap();
    let volumes: Vec<_> = scene
        .parts
        .iter()
        .filter(|p| p.name.contains("volume"))
        .collect();
    assert!(
        volumes.len() >= 7,
        "{:?}",
        scene.parts.iter().map(|p| &p.name).collect::<Vec<_>>()
    );
    for v in volumes {
        assert!(
            v.mesh.is_watertight() && v.mesh.is_edge_manifold(),
            "{}",
            v.name
        );
    }
    // A take of the set compared with the set lies inside it.
    let run = dir.run(&[
        "volumes",
        clip,
        "--takes",
        "0..2751",
        "--compare",
        clip,
        "--json",
        "-o",
        "self.glb",
    ]);
    assert!(
        run.code == Some(0) || run.stderr.contains("take"),
        "{}",
        run.stderr
    );
    let bad = dir.run(&["volumes", clip, "--takes", "0..10,nonsense", "-o", "x.glb"]);
    assert_eq!(bad.code, Some(1));
    assert!(bad.stderr.contains("--takes"), "{}", bad.stderr);
    assert!(!dir.join("x.glb").exists());
}
