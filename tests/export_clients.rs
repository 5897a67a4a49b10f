//! mosculp's 3MF and GLB output read by the official clients: lib3mf (Python) and the Khronos
//! glTF-Validator (node). Each test skips with a printed notice when its client is not
//! installed; with `MOSCULP_REQUIRE_CLIENTS=1` (as CI sets it) a missing client fails.
//!
//! Clients are found through:
//! - `MOSCULP_PYTHON`: a Python with `lib3mf` installed (default `python3`);
//! - `GLTF_VALIDATOR_DIR`: the folder given to `npm install --prefix` for `gltf-validator`
//!   (default: node's own resolution); `node` on the PATH.

mod common;

use std::process::Command;

use common::clients::{available, clients_dir, python, run_json};
use common::temp;
use mosculp::mesh::shapes::coloured_cube;

use mosculp::export::{write_3mf, write_glb, GlbMetadata, ThreeMfMetadata};
use mosculp::mesh::{Mesh, Part, PartKind, PartRole, Scene, Solid, SolidMm};
use nalgebra::Vector3;

/// The unit tetrahedron at a tenth of its size, moved 0.2 along x.
fn small_tetra() -> Mesh {
    let mut t = mosculp::mesh::shapes::tetra();
    t.scale(0.1);
    t.translate(Vector3::new(0.2, 0.0, 0.0));
    t
}

#[test]
fn lib3mf_reads_the_coloured_cube_without_warnings() {
    let py = python();
    if !available(
        "python lib3mf",
        Command::new(&py).args(["-c", "import lib3mf"]),
    ) {
        return;
    }
    let (_dir, path) = temp::file("cube.3mf");
    let meta = ThreeMfMetadata {
        title: "cube".into(),
        source: "01_01.bvh".into(),
        description: "test cube".into(),
    };
    let cube = SolidMm::new(Solid::new(coloured_cube(10.0)).unwrap(), 1.0).unwrap();
    write_3mf(&cube, &path, &meta).unwrap();
    let (code, r) = run_json(
        Command::new(&py)
            .arg(clients_dir().join("check_3mf.py"))
            .arg(&path),
    );
    assert_eq!(code, 0, "lib3mf warned or failed: {r}");
    assert_eq!(r["warnings"], 0, "{r}");
    assert_eq!(r["unit"], "MilliMeter", "{r}");
    assert_eq!(r["language"], "en-US", "{r}");
    assert_eq!(r["build_items"], 1);
    assert_eq!(r["objects"].as_array().unwrap().len(), 1);
    let o = &r["objects"][0];
    assert_eq!(o["vertices"], 8);
    assert_eq!(o["triangles"], 12);
    // The volume lib3mf's vertices enclose: (10 mm)^3, positive = outward winding.
    assert!((o["volume"].as_f64().unwrap() - 1000.0).abs() < 1e-6, "{r}");
    assert_eq!(r["color_groups"], 1);
    assert_eq!(r["color_group_sizes"], serde_json::json!([2]));
    assert_eq!(
        r["color_group_list"][0]["colors"],
        serde_json::json!(["#FF0000", "#0000FF"])
    );
    // Triangle [0, 2, 1] lies at the bottom: red at every corner.
    assert_eq!(
        o["first_triangle_colors"],
        serde_json::json!(["#FF0000", "#FF0000", "#FF0000"])
    );
    let md = &r["metadata"];
    assert_eq!(md["Title"], "cube");
    assert_eq!(md["Description"], "test cube");
    assert_eq!(
        md["Application"],
        format!("mosculp {}", env!("CARGO_PKG_VERSION"))
    );
    // Vendor metadata is namespace-qualified (lib3mf reports the namespace URI).
    let source = md
        .as_object()
        .unwrap()
        .iter()
        .find(|(k, _)| k.ends_with(":source"))
        .map(|(_, v)| v.clone());
    assert_eq!(source, Some(serde_json::json!("01_01.bvh")), "{md}");
}

#[test]
fn gltf_validator_finds_no_errors_and_no_warnings() {
    let script = clients_dir().join("validate_gltf.mjs");
    if !available(
        "node gltf-validator",
        Command::new("node").arg(&script).arg("--probe"),
    ) {
        return;
    }
    let (_dir, path) = temp::file("scene.glb");
    let scene = Scene {
        parts: vec![
            Part::new("cube", coloured_cube(0.1), [0.2, 0.4, 0.6, 1.0]).with_role(
                PartRole::compared(PartKind::Keypose {
                    key: 0,
                    primary: true,
                    take: 1,
                }),
            ),
            Part::new("empty", Mesh::default(), [1.0; 4]),
            Part::new("tetra", small_tetra(), [0.9, 0.5, 0.1, 0.5]).with_role(PartRole::new(
                PartKind::Figure {
                    index: 0,
                    frame: 3,
                    time_s: 0.025,
                },
            )),
        ],
    };
    let meta = GlbMetadata {
        title: "t".into(),
        source: "01_01.bvh".into(),
        description: "d".into(),
    };
    write_glb(&scene, &path, &meta).unwrap();
    let (code, r) = run_json(Command::new("node").arg(&script).arg(&path));
    assert_eq!(code, 0, "{r}");
    let issues = &r["issues"];
    assert_eq!(issues["numErrors"], 0, "{issues}");
    assert_eq!(issues["numWarnings"], 0, "{issues}");
    let info = &r["info"];
    assert_eq!(
        info["generator"],
        format!("mosculp {}", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(info["drawCallCount"], 2, "{info}");
    assert_eq!(info["totalTriangleCount"], 16, "{info}");
    assert_eq!(info["totalVertexCount"], 12, "{info}");
}
