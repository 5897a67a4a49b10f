//! Export round trips and malformed inputs, through the public API and the files on disk.
//!
//! Expected values are closed forms (a cube's volume and face normals, the axis change, sRGB
//! codes) or come from independent readers (`stl_io`, the `zip` crate, raw GLB JSON).

mod common;

use common::facts::signed_volume as volume;
use common::temp;
use mosculp::mesh::shapes::{coloured_cube, cuboid, tetra};
use std::fs;
use std::io::Write;
use std::path::Path;

use mosculp::export::{
    ensure_not_input, read_3mf, read_glb, read_mesh_file, read_obj, read_stl, write_3mf,
    write_atomic, write_glb, write_obj, write_stl, ExportError, GlbMetadata, ThreeMfMetadata,
};
use mosculp::mesh::{Mesh, MeshError, Part, Rgba, Scene, Solid, SolidMm};
use nalgebra::Point3;

/// `m` (millimetres) as the checked solid the 3MF writer takes.
fn solid_mm(m: &Mesh) -> SolidMm {
    SolidMm::new(Solid::new(m.clone()).unwrap(), 1.0).unwrap()
}

/// Triangles as corner positions, for comparisons that do not depend on vertex numbering.
fn corners(m: &Mesh) -> Vec<[[f64; 3]; 3]> {
    m.triangles
        .iter()
        .map(|t| t.map(|i| m.positions[i as usize].coords.into()))
        .collect()
}

fn close(a: Rgba, b: Rgba, tol: f32) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

fn names_file(e: &ExportError, file: &Path) -> bool {
    e.to_string()
        .contains(&file.file_name().unwrap().to_string_lossy().to_string())
}

// ---------------------------------------------------------------------------------- STL

#[test]
fn stl_binary_round_trip_keeps_topology_and_volume() {
    let (_dir, path) = temp::file("box.stl");
    let m = cuboid(1.0, 2.0, 3.0);
    write_stl(&m, &path).unwrap();
    assert_eq!(fs::metadata(&path).unwrap().len(), 84 + 12 * 50);

    let back = read_stl(&path).unwrap();
    assert_eq!(
        back.positions.len(),
        8,
        "welding restores the shared corners"
    );
    assert_eq!(corners(&back), corners(&m));
    assert!((volume(&back) - 6.0).abs() < 1e-12);

    // Independent reader: stl_io sees the same facets, with normals along the axes.
    let mut f = fs::File::open(&path).unwrap();
    let indexed = stl_io::read_stl(&mut f).unwrap();
    assert_eq!(indexed.faces.len(), 12);
    assert_eq!(indexed.vertices.len(), 8);
    indexed.validate().unwrap();
    let expected = [
        [0.0, 0.0, -1.0],
        [0.0, 0.0, 1.0],
        [0.0, -1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    for (t, face) in indexed.faces.iter().enumerate().take(8) {
        assert_eq!(face.normal.0, expected[t / 2], "facet {t}");
    }
}

#[test]
fn stl_ascii_is_read_with_welding() {
    let (_dir, path) = temp::file("tetra.stl");
    let m = tetra();
    let mut text = String::from("solid tetra\n");
    for t in &m.triangles {
        text.push_str("  facet normal 0 0 0\n    outer loop\n");
        for &i in t {
            let p = m.positions[i as usize];
            text.push_str(&format!("      vertex {:e} {:e} {:e}\n", p.x, p.y, p.z));
        }
        text.push_str("    endloop\n  endfacet\n");
    }
    text.push_str("endsolid tetra\n");
    fs::write(&path, text).unwrap();
    let back = read_stl(&path).unwrap();
    assert_eq!(back.positions.len(), 4);
    assert_eq!(corners(&back), corners(&m));
    assert!((volume(&back) - 1.0 / 6.0).abs() < 1e-12);
}

#[test]
fn truncated_binary_stl_names_the_file() {
    let (_dir, path) = temp::file("cut.stl");
    write_stl(&tetra(), &path).unwrap();
    let bytes = fs::read(&path).unwrap();
    fs::write(&path, &bytes[..bytes.len() - 20]).unwrap();
    let e = read_stl(&path).unwrap_err();
    assert!(matches!(e, ExportError::Malformed { .. }), "{e}");
    assert!(
        names_file(&e, &path) && e.to_string().contains("truncated"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------- GLB

fn scene() -> Scene {
    Scene {
        parts: vec![
            Part::new("left hand", coloured_cube(0.1), [0.2, 0.4, 0.6, 1.0]),
            Part::new("nothing", Mesh::default(), [1.0; 4]),
            Part::new("ghost", tetra(), [0.9, 0.5, 0.1, 0.5]),
        ],
    }
}

/// The JSON chunk of a GLB file.
fn glb_json(bytes: &[u8]) -> serde_json::Value {
    assert_eq!(&bytes[..4], b"glTF");
    assert_eq!(u32::from_le_bytes(bytes[4..8].try_into().unwrap()), 2);
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize,
        bytes.len()
    );
    let len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    assert_eq!(&bytes[16..20], b"JSON");
    serde_json::from_slice(&bytes[20..20 + len]).unwrap()
}

#[test]
fn glb_round_trip_keeps_parts_geometry_and_colours() {
    let (_dir, path) = temp::file("scene.glb");
    let meta = GlbMetadata {
        title: "test".into(),
        source: "01_01.bvh".into(),
        description: "two parts".into(),
    };
    let s = scene();
    write_glb(&s, &path, &meta).unwrap();
    let back = read_glb(&path).unwrap();

    assert_eq!(back.parts.len(), 2, "the empty part is skipped");
    for (got, want) in back.parts.iter().zip([&s.parts[0], &s.parts[2]]) {
        assert_eq!(got.name, want.name);
        assert_eq!(got.mesh.triangles, want.mesh.triangles);
        assert_eq!(got.mesh.positions.len(), want.mesh.positions.len());
        for (p, q) in got.mesh.positions.iter().zip(&want.mesh.positions) {
            // f32 storage: relative rounding below 1e-7.
            assert!((p - q).norm() < 1e-7, "{p} vs {q}");
        }
        assert_eq!(got.colour, want.colour);
        assert!((volume(&got.mesh) - volume(&want.mesh)).abs() < 1e-9);
    }
    assert_eq!(back.parts[0].mesh.colours, s.parts[0].mesh.colours);
    assert!(back.parts[1].mesh.colours.is_none());
}

#[test]
fn glb_json_follows_the_spec_and_the_axis_convention() {
    let (_dir, path) = temp::file("box.glb");
    let s = Scene {
        parts: vec![Part::new("box", coloured_cube(1.0), [1.0; 4])],
    };
    let mut box_scene = s.clone();
    box_scene.parts[0].mesh.positions = cuboid(1.0, 2.0, 3.0).positions;
    let meta = GlbMetadata {
        source: "take 3".into(),
        ..Default::default()
    };
    write_glb(&box_scene, &path, &meta).unwrap();
    let bytes = fs::read(&path).unwrap();
    let j = glb_json(&bytes);

    assert_eq!(j["asset"]["version"], "2.0");
    assert_eq!(
        j["asset"]["generator"],
        format!("mosculp {}", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(j["nodes"][0]["name"], "box");
    assert_eq!(j["scenes"][0]["extras"]["mosculp"]["source"], "take 3");
    let prim = &j["meshes"][0]["primitives"][0];
    assert_eq!(prim["mode"].as_u64().unwrap_or(4), 4);
    let acc = |k: &str| &j["accessors"][prim["attributes"][k].as_u64().unwrap() as usize];
    // World box [0,1]x[0,2]x[0,3], Z up, becomes glTF x in [0,1], y (up) in [0,3], z in [-2,0].
    assert_eq!(acc("POSITION")["min"], serde_json::json!([0.0, 0.0, -2.0]));
    assert_eq!(acc("POSITION")["max"], serde_json::json!([1.0, 3.0, 0.0]));
    assert_eq!(acc("COLOR_0")["type"], "VEC4");
    assert_eq!(acc("COLOR_0")["componentType"], 5126);
    assert_eq!(acc("NORMAL")["type"], "VEC3");
    let material = &j["materials"][prim["material"].as_u64().unwrap() as usize];
    assert_eq!(
        material["pbrMetallicRoughness"]["baseColorFactor"],
        serde_json::json!([1.0, 1.0, 1.0, 1.0]),
        "white base so that COLOR_0 shows true"
    );
    for v in j["bufferViews"].as_array().unwrap() {
        assert_eq!(v["byteOffset"].as_u64().unwrap_or(0) % 4, 0);
    }
}

#[test]
fn glb_refuses_an_empty_scene() {
    let (_dir, path) = temp::file("empty.glb");
    let s = Scene {
        parts: vec![Part::new("x", Mesh::default(), [1.0; 4])],
    };
    let e = write_glb(&s, &path, &GlbMetadata::default()).unwrap_err();
    assert!(matches!(e, ExportError::InvalidInput { .. }), "{e}");
    assert!(!path.exists());
}

/// Standard base64 with padding (the tests' own, to build data URIs).
fn base64(data: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for chunk in data.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// A hand-written .gltf: one triangle (glTF coordinates (0,0,0), (1,0,0), (0,1,0)), u8
/// normalised RGB colours, under a node that mirrors x and moves by (0, 2, 0) in glTF axes;
/// `mode` is the primitive's mode.
fn hand_gltf(mode: u32) -> String {
    let mut bin = Vec::new();
    for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    // Three RGB u8 colours, padded to 4 bytes each (byteStride 4).
    bin.extend_from_slice(&[255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0]);
    format!(
        r#"{{
  "asset": {{"version": "2.0"}},
  "scene": 0,
  "scenes": [{{"nodes": [0]}}],
  "nodes": [{{"name": "mirror", "children": [1], "scale": [-1, 1, 1]}},
            {{"name": "tri", "mesh": 0, "translation": [0, 2, 0]}}],
  "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0, "COLOR_0": 1}}, "mode": {mode}}}]}}],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
      "min": [0, 0, 0], "max": [1, 1, 0]}},
    {{"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC3"}}
  ],
  "bufferViews": [{{"buffer": 0, "byteOffset": 0, "byteLength": 36}},
                  {{"buffer": 0, "byteOffset": 36, "byteLength": 12, "byteStride": 4}}],
  "buffers": [{{"byteLength": {len}, "uri": "data:application/octet-stream;base64,{data}"}}]
}}"#,
        len = bin.len(),
        data = base64(&bin)
    )
}

#[test]
fn gltf_json_with_data_uri_applies_transforms_and_reads_u8_colours() {
    let (_dir, path) = temp::file("tri.gltf");
    fs::write(&path, hand_gltf(4)).unwrap();
    let s = read_glb(&path).unwrap();
    assert_eq!(s.parts.len(), 1);
    let m = &s.parts[0].mesh;
    assert_eq!(s.parts[0].name, "tri");
    // glTF point p goes to S (T p) with S = diag(-1,1,1) and T = +2 in y, then to world
    // (x, -z, y). Corner 1: glTF (1,0,0) -> (1,2,0) -> (-1,2,0) -> world (-1, 0, 2).
    assert_eq!(m.positions[1], Point3::new(-1.0, 0.0, 2.0));
    assert_eq!(m.positions[2], Point3::new(0.0, 0.0, 3.0));
    // The mirror reverses the winding, and the reader reverses it back.
    assert_eq!(m.triangles, vec![[0, 2, 1]]);
    let c = m.colours.as_ref().unwrap();
    assert_eq!(c[0], [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(c[2], [0.0, 0.0, 1.0, 1.0]);
}

#[test]
fn gltf_line_primitive_is_refused_by_name() {
    let (_dir, path) = temp::file("lines.gltf");
    fs::write(&path, hand_gltf(1)).unwrap();
    let e = read_glb(&path).unwrap_err().to_string();
    assert!(
        e.contains("lines.gltf") && e.contains("mesh 0 primitive 0"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------- 3MF

#[test]
fn threemf_round_trip_keeps_geometry_exactly_and_colours_to_8_bits() {
    let (_dir, path) = temp::file("cube.3mf");
    let mut m = coloured_cube(10.0);
    m.positions[7].x = 10.000_000_000_000_002; // exact decimal round trip, not f32
    m.colours.as_mut().unwrap()[5] = [0.5, 0.25, 0.125, 1.0];
    let meta = ThreeMfMetadata {
        title: "cube & co".into(),
        source: "01_01.bvh".into(),
        description: "a <test>".into(),
    };
    write_3mf(&solid_mm(&m), &path, &meta).unwrap();
    let back = read_3mf(&path).unwrap();
    assert_eq!(back.positions, m.positions);
    assert_eq!(back.triangles, m.triangles);
    for (a, b) in back
        .colours
        .unwrap()
        .iter()
        .zip(m.colours.as_ref().unwrap())
    {
        // 8-bit sRGB: the step near linear 0.125..0.5 is below 0.005.
        assert!(close(*a, *b, 0.005), "{a:?} vs {b:?}");
    }

    // The package, read with the zip crate: the parts the core specification asks for.
    let mut zip = zip::ZipArchive::new(fs::File::open(&path).unwrap()).unwrap();
    let mut names: Vec<String> = zip.file_names().map(str::to_owned).collect();
    names.sort();
    assert_eq!(
        names,
        ["3D/3dmodel.model", "[Content_Types].xml", "_rels/.rels"]
    );
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("3D/3dmodel.model").unwrap(), &mut xml).unwrap();
    for needle in [
        r#"unit="millimeter""#,
        r#"xml:lang="en-US""#,
        r#"<metadata name="Title">cube &amp; co</metadata>"#,
        r#"<metadata name="Description">a &lt;test&gt;</metadata>"#,
        r#"<metadata name="mosculp:source">01_01.bvh</metadata>"#,
        r##"<m:color color="#FF0000"/>"##,
        r##"<m:color color="#0000FF"/>"##,
        // Linear (0.5, 0.25, 0.125) in sRGB: 188, 137, 99.
        r##"<m:color color="#BC8963"/>"##,
        r#"<item objectid="2"/>"#,
    ] {
        assert!(xml.contains(needle), "missing {needle}");
    }
}

#[test]
fn threemf_takes_only_a_solid_and_an_open_mesh_is_none() {
    // The writer takes a `SolidMm`, made only from a checked `Solid`: an open mesh is
    // refused there, with the count of its open edges, before any file exists.
    let mut m = cuboid(1.0, 1.0, 1.0);
    m.triangles.pop();
    assert_eq!(
        Solid::new(m),
        Err(MeshError::NotWatertight { boundary_edges: 3 })
    );
}

#[test]
fn zip_without_model_names_the_file() {
    let (_dir, path) = temp::file("hollow.3mf");
    let mut zip = zip::ZipWriter::new(fs::File::create(&path).unwrap());
    zip.start_file(
        "[Content_Types].xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    zip.write_all(b"<Types/>").unwrap();
    zip.finish().unwrap();
    let e = read_3mf(&path).unwrap_err();
    assert!(matches!(e, ExportError::Malformed { .. }), "{e}");
    assert!(
        names_file(&e, &path) && e.to_string().contains("no 3D model"),
        "{e}"
    );

    fs::write(&path, b"not a zip").unwrap();
    assert!(names_file(&read_3mf(&path).unwrap_err(), &path));
}

// ---------------------------------------------------------------------------------- OBJ

#[test]
fn obj_round_trip_and_bad_index() {
    let (dir, path) = temp::file("cube.obj");
    let m = coloured_cube(2.5);
    write_obj(&m, &path).unwrap();
    let back = read_obj(&path).unwrap();
    assert_eq!(back.positions, m.positions);
    assert_eq!(back.triangles, m.triangles);
    for (a, b) in back
        .colours
        .unwrap()
        .iter()
        .zip(m.colours.as_ref().unwrap())
    {
        assert!(close(*a, *b, 1e-5));
    }

    let bad = dir.path().join("bad.obj");
    fs::write(
        &bad,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n# comment\nf 1 2 3\nf 1 2 9\n",
    )
    .unwrap();
    let e = read_obj(&bad).unwrap_err();
    assert!(matches!(e, ExportError::Parse { line: 6, .. }), "{e}");
    assert!(names_file(&e, &bad), "{e}");
}

// ------------------------------------------------------------------ atomic writes, guards

#[test]
fn failed_write_leaves_no_file() {
    let (dir, path) = temp::file("half.stl");
    let r = write_atomic(&path, |w| {
        w.write_all(&[0u8; 4096])?;
        Err(std::io::Error::other("interrupted"))
    });
    assert!(r.is_err());
    assert_eq!(
        fs::read_dir(dir.path()).unwrap().count(),
        0,
        "no file, no temp file"
    );
}

#[test]
fn an_input_is_never_overwritten() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in.stl");
    write_stl(&tetra(), &input).unwrap();
    let same = dir.path().join(".").join("in.stl");
    let e = ensure_not_input(&same, &[Path::new("motion.bvh"), &input]).unwrap_err();
    assert!(matches!(e, ExportError::WouldOverwriteInput { .. }), "{e}");
    ensure_not_input(&dir.path().join("out.stl"), &[&input]).unwrap();
}

// ---------------------------------------------------------------------- any format in

#[test]
fn read_mesh_file_dispatches_and_converts_to_metres() {
    let dir = tempfile::tempdir().unwrap();
    let mm = coloured_cube(10.0);
    let files = ["c.stl", "c.OBJ", "c.3mf"];
    write_stl(&mm, &dir.path().join(files[0])).unwrap();
    write_obj(&mm, &dir.path().join(files[1])).unwrap();
    write_3mf(
        &solid_mm(&mm),
        &dir.path().join(files[2]),
        &ThreeMfMetadata::default(),
    )
    .unwrap();
    for f in files {
        let s = read_mesh_file(&dir.path().join(f)).unwrap();
        assert_eq!(s.parts.len(), 1, "{f}");
        assert_eq!(s.parts[0].name, "c");
        let v = volume(&s.parts[0].mesh);
        assert!(
            (v - 1e-6).abs() < 1e-15,
            "{f}: 10 mm cube is 1e-6 m^3, got {v}"
        );
    }
    let glb = dir.path().join("s.glb");
    write_glb(&scene(), &glb, &GlbMetadata::default()).unwrap();
    assert_eq!(read_mesh_file(&glb).unwrap().parts.len(), 2);
    let e = read_mesh_file(&dir.path().join("c.ply")).unwrap_err();
    assert!(matches!(e, ExportError::UnsupportedFormat { .. }), "{e}");
}
