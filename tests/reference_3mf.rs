//! 3MF against lib3mf (the 3MF Consortium's reader): the crate reads lib3mf-written files as
//! lib3mf reads them, and lib3mf read every 3MF the crate wrote into reference/corpus/rust
//! without a warning (that reading is committed JSON, so this needs no Python).

mod common;

use common::corpus::{self, assert_close, Case, Tol};
use mosculp::export::read_3mf;

/// 3MF stores decimal text; lib3mf keeps float32 coordinates, the crate parses f64: each
/// coordinate differs by at most 2^-24 relative, a volume by ~3 * 2^-24 (about 2e-7).
const F32_VOLUME: Tol = Tol {
    rel: 1e-6,
    abs: 1e-9,
    why: "lib3mf reads coordinates as float32",
};

fn lib3mf_totals(c: &Case) -> (u64, u64, f64) {
    let objects = c
        .expected
        .pointer("/objects")
        .and_then(|v| v.as_array())
        .expect("objects");
    let mut totals = (0, 0, 0.0);
    for o in objects {
        totals.0 += o["vertex_count"].as_u64().expect("vertex_count");
        totals.1 += o["triangle_count"].as_u64().expect("triangle_count");
        totals.2 += o["volume"].as_f64().expect("volume");
    }
    totals
}

fn unit_to_mm(unit: &str) -> f64 {
    match unit {
        "MicroMeter" => 1e-3,
        "MilliMeter" => 1.0,
        "CentiMeter" => 10.0,
        "Inch" => 25.4,
        "Foot" => 304.8,
        "Meter" => 1000.0,
        other => panic!("unknown 3MF unit {other}"),
    }
}

#[test]
fn read_3mf_sees_what_lib3mf_sees() {
    let cases = corpus::cases_at_least("threemf", 2);
    for c in &cases {
        let m = read_3mf(&c.input_path("3mf")).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let (verts, tris, volume) = lib3mf_totals(c);
        let unit = c.expected["unit"].as_str().expect("unit");
        let mm = unit_to_mm(unit);
        assert_eq!(m.positions.len() as u64, verts, "{}: vertices", c.name);
        assert_eq!(m.triangles.len() as u64, tris, "{}: triangles", c.name);
        assert_close(
            &format!("{}: volume (mm^3)", c.name),
            common::facts::signed_volume(&m),
            volume * mm * mm * mm,
            F32_VOLUME,
        );
        let coloured = c.expected["colour_groups"]
            .as_object()
            .is_some_and(|g| !g.is_empty());
        assert_eq!(m.colours.is_some(), coloured, "{}: colours", c.name);
    }
}

/// Every 3MF the crate wrote into the corpus (reference/corpus/rust) was read by lib3mf
/// with no warning, as closed oriented objects.
#[test]
fn lib3mf_read_every_rust_written_3mf_cleanly() {
    let rust: Vec<Case> = corpus::cases(Some("threemf"))
        .into_iter()
        .filter(|c| c.json.parent().is_some_and(|p| p.ends_with("rust")))
        .collect();
    for c in &rust {
        let warnings = c.expected["warnings"].as_array().expect("warnings");
        assert!(
            warnings.is_empty(),
            "{}: lib3mf warned: {warnings:?}",
            c.name
        );
        for o in c.expected["objects"].as_array().expect("objects") {
            assert_eq!(
                o["is_manifold_and_oriented"].as_bool(),
                Some(true),
                "{}: object {}",
                c.name,
                o["name"]
            );
        }
    }
}
