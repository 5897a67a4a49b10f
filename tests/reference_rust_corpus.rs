//! The Rust-written part of the reference corpus (`reference/corpus/rust`): meshes that
//! `examples/write_reference_corpus.rs` makes (sculptures of the CMU clips, a union, a
//! prepared print), whose references `reference/generate.py` computed with trimesh, libigl,
//! manifold3d, scipy and lib3mf.
//!
//! The corpus is committed, so CI needs no step between cargo and Python
//! (`reference/compare.py` checks the references against the committed inputs). What could
//! drift is the Rust side: the first test builds every mesh again, here, and checks that the
//! committed files are what the crate makes now; when it fails, regenerate with
//!
//! ```text
//! cargo run --release --example write_reference_corpus
//! reference/.venv/bin/python reference/generate.py
//! ```
//!
//! The other tests compare the crate's metrics of those files with the references (the
//! generic tests in `reference_mesh.rs`, `reference_hull.rs` and `reference_3mf.rs` read
//! them too, with every other case).

mod common;

#[allow(dead_code)] // the example's writing half is not used here
#[path = "../examples/write_reference_corpus.rs"]
mod writer;

use std::collections::BTreeSet;

use common::clients::clients_required;
use common::corpus::{self, assert_close, Case, Tol, EXACT};
use common::facts;
use mosculp::export::read_3mf;
use mosculp::mesh::Mesh;
use parry3d_f64::transformation::try_convex_hull;
use writer::{corpus_meshes, Format};

fn rust_cases() -> Vec<Case> {
    corpus::cases(None)
        .into_iter()
        .filter(|c| c.json.parent().is_some_and(|p| p.ends_with("rust")))
        .collect()
}

/// The largest coordinate difference of two equally long point lists (infinite if they are
/// not equally long).
fn max_gap(a: &[nalgebra::Point3<f64>], b: &[nalgebra::Point3<f64>]) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).amax())
        .fold(0.0, f64::max)
}

/// Largest coordinate magnitude of a mesh.
fn extent(m: &Mesh) -> f64 {
    m.positions
        .iter()
        .fold(0.0f64, |s, p| s.max(p.coords.amax()))
}

/// The crate's mesh now is the committed one. Topology must be identical. Positions: the
/// same code on the same inputs gives the same bits on one machine; another CPU or libm may
/// round a sine or a square root in the last bit, which smoothing and the booleans carry on
/// at about that size, so 1e-9 of the extent is allowed (far below a voxel, 6-8 cm).
#[test]
fn committed_rust_meshes_are_what_the_crate_makes_now() {
    let meshes = corpus_meshes();
    let cmu = meshes.iter().filter(|m| m.name.starts_with("cmu_")).count();
    if cmu < 2 {
        assert!(
            !clients_required(),
            "{} missing and MOSCULP_REQUIRE_CLIENTS=1 (apt-get install assimp-testmodels)",
            writer::CMU_DIR
        );
        eprintln!(
            "SKIPPED: the CMU sculptures ({} is missing: apt-get install assimp-testmodels)",
            writer::CMU_DIR
        );
    }
    let dir = corpus::corpus_dir().join("rust");
    let again = "regenerate: cargo run --release --example write_reference_corpus && \
                 reference/.venv/bin/python reference/generate.py";
    for m in &meshes {
        let path = dir.join(m.file_name());
        assert!(
            path.exists(),
            "{} is not committed; {again}",
            path.display()
        );
        let tol = 1e-9 * extent(&m.mesh).max(1.0);
        match m.format {
            Format::Obj => {
                let committed = corpus::read_obj_plain(&path);
                assert!(
                    committed.triangles == m.mesh.triangles,
                    "{}: triangles differ; {again}",
                    m.file_name()
                );
                let worst = max_gap(&committed.positions, &m.mesh.positions);
                assert!(
                    worst <= tol,
                    "{}: vertices moved by {worst:e}; {again}",
                    m.file_name()
                );
            }
            Format::ThreeMf => {
                // The print is compared as a set of vertices, with its counts, volume and
                // area: `fab::prepare_with` numbers the vertices and triangles of thickened
                // solids differently from run to run (the same geometry; a known fab bug, see
                // the harness report), so an order-exact check would fail on a correct file.
                let committed = read_3mf(&path).unwrap_or_else(|e| panic!("{e}"));
                assert_eq!(
                    (committed.positions.len(), committed.triangles.len()),
                    (m.mesh.positions.len(), m.mesh.triangles.len()),
                    "{}: counts; {again}",
                    m.file_name()
                );
                let sorted = |v: &[nalgebra::Point3<f64>]| {
                    let mut v = v.to_vec();
                    v.sort_by(|a, b| {
                        a.coords
                            .iter()
                            .zip(b.coords.iter())
                            .fold(std::cmp::Ordering::Equal, |o, (x, y)| {
                                o.then(x.total_cmp(y))
                            })
                    });
                    v
                };
                let worst = max_gap(&sorted(&committed.positions), &sorted(&m.mesh.positions));
                assert!(
                    worst <= tol,
                    "{}: vertices moved by {worst:e}; {again}",
                    m.file_name()
                );
                for (what, a, b) in [
                    (
                        "volume",
                        facts::signed_volume(&committed),
                        facts::signed_volume(&m.mesh),
                    ),
                    ("area", facts::area(&committed), facts::area(&m.mesh)),
                ] {
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs(),
                        "{}: {what} {a} vs {b}; {again}",
                        m.file_name()
                    );
                }
            }
            Format::Stl => {
                let soup = corpus::read_stl_soup(&path);
                assert_eq!(soup.len(), m.mesh.triangles.len(), "{}; {again}", m.name);
                for (corners, t) in soup.iter().zip(&m.mesh.triangles) {
                    for (c, &i) in corners.iter().zip(t) {
                        // the file holds float32: the f64 vertex rounded once
                        let p = m.mesh.positions[i as usize].map(|x| x as f32 as f64);
                        assert!(
                            (c - p).amax() <= tol,
                            "{}: corner {c} vs {p}; {again}",
                            m.file_name()
                        );
                    }
                }
            }
        }
    }
}

/// Every kind the issue asks for is there: sculptures of the bundled jump and (committed)
/// of the two CMU clips, a union, a print read by lib3mf, an STL.
#[test]
fn the_rust_corpus_has_sculptures_a_union_and_a_print() {
    let names: BTreeSet<(String, String)> = rust_cases()
        .into_iter()
        .map(|c| (c.kind.clone(), c.name.clone()))
        .collect();
    for (kind, name) in [
        ("mesh", "jump_sculpture"),
        ("mesh", "cmu_01_01_sculpture"),
        ("mesh", "cmu_01_03_sculpture"),
        ("mesh", "jump_union_with_figures"),
        ("stl", "jump_union_with_figures_soup"),
        ("threemf", "jump_print_j750"),
    ] {
        assert!(
            names.contains(&(kind.to_string(), name.to_string())),
            "no {kind} case {name} in reference/corpus/rust: {names:?}"
        );
    }
}

/// The crate's metrics of the Rust-written meshes against trimesh, libigl, manifold3d and
/// qhull: volume, area, Euler number, components, watertightness, genus, hull volume.
#[test]
fn crate_metrics_of_rust_meshes_match_the_references() {
    // Sums over ~5,000 triangles in another order (the crate sums tetrahedra to the bbox
    // centre, the reference to the origin): rounding only.
    let volume = Tol {
        rel: 1e-9,
        abs: 1e-15,
        why: "tetrahedron sums to two reference points",
    };
    // The same polytope from different triangulations (see reference_hull.rs).
    let hull = Tol {
        rel: 1e-9,
        abs: 0.0,
        why: "same polytope, different triangulation and summation",
    };
    let cases: Vec<Case> = rust_cases()
        .into_iter()
        .filter(|c| c.kind == "mesh")
        .collect();
    assert!(cases.len() >= 4);
    for c in &cases {
        let m = corpus::read_obj_plain(&c.input_path("mesh"));
        let what = |f: &str| format!("{}: {f}", c.name);
        assert!(c.bool("/is_watertight") && c.bool("/is_winding_consistent"));
        assert_eq!(
            m.is_watertight(),
            c.bool("/is_watertight"),
            "{}",
            what("watertight")
        );
        assert!(m.is_outward(), "{}", what("outward"));
        assert_close(
            &what("volume"),
            m.signed_volume(),
            c.f64("/signed_volume"),
            volume,
        );
        assert_close(&what("area"), m.area(), c.f64("/area"), EXACT);
        assert_eq!(
            m.euler_characteristic(),
            c.i64("/euler_characteristic"),
            "{}",
            what("Euler")
        );
        assert_eq!(
            m.connected_components().len() as u64,
            c.u64("/components_by_vertex"),
            "{}",
            what("components")
        );
        assert_eq!(
            m.genus(),
            c.get("/genus_sum_of_components").and_then(|g| g.as_i64()),
            "{}",
            what("genus")
        );
        let used: BTreeSet<u32> = m.triangles.iter().flatten().copied().collect();
        let points: Vec<_> = used.iter().map(|&i| m.positions[i as usize]).collect();
        let (positions, triangles) = try_convex_hull(&points).expect("hull");
        let h = Mesh {
            positions,
            triangles,
            colours: None,
        };
        assert_close(
            &what("hull volume"),
            facts::signed_volume(&h),
            c.f64("/convex_hull_volume"),
            hull,
        );
    }
}

/// lib3mf read the print the crate wrote as one closed, oriented object in millimetres,
/// without a warning, with the vertices, triangles and volume the crate wrote.
#[test]
fn lib3mf_reads_the_rust_print_as_written() {
    let c = corpus::case("rust/jump_print_j750");
    assert_eq!(c.expected["unit"], "MilliMeter");
    assert_eq!(c.expected["warnings"].as_array().map(Vec::len), Some(0));
    let objects = c.expected["objects"].as_array().expect("objects");
    assert_eq!(objects.len(), 1);
    let o = &objects[0];
    assert_eq!(o["is_manifold_and_oriented"].as_bool(), Some(true));
    let m = read_3mf(&c.input_path("3mf")).unwrap();
    assert_eq!(o["vertex_count"].as_u64(), Some(m.positions.len() as u64));
    assert_eq!(o["triangle_count"].as_u64(), Some(m.triangles.len() as u64));
    // lib3mf keeps float32 coordinates (see reference_3mf.rs)
    let f32_volume = Tol {
        rel: 1e-6,
        abs: 1e-9,
        why: "lib3mf reads coordinates as float32",
    };
    assert_close(
        "print volume (mm^3)",
        facts::signed_volume(&m),
        o["volume"].as_f64().unwrap(),
        f32_volume,
    );
    assert!(m.colours.is_some(), "the print keeps its colours");
    assert!(!c.expected["colour_groups"].as_object().unwrap().is_empty());
}

/// Two `fab` bugs the corpus print showed, now fixed: translucent colours (the engine's
/// property count misread) and a print that differed from run to run (parallel booleans).
mod fab_regressions {
    use super::*;
    use mosculp::sculpt::{sculpt_with, SculptOptions};

    /// The print's colours are the scene's, and the scene is opaque; about two thirds of the
    /// print's vertices come out translucent (alpha 0.01-0.98; `#FFFFFF03`..`#FFFFFFFA` and
    /// others in the 3MF). Struts alone already bring some (249 of 2,795 vertices with
    /// `thicken_walls: false`), thickening pieces most (8,884 of 13,288): the pieces' colours,
    /// or their interpolation in the booleans, lose the alpha.
    #[test]
    fn print_colours_are_opaque() {
        let job = corpus_meshes()
            .into_iter()
            .find(|m| m.format == Format::ThreeMf)
            .expect("the print");
        let colours = job.mesh.colours.expect("colours");
        let mut alphas: Vec<f32> = colours
            .iter()
            .map(|c| c[3])
            .filter(|&a| a < 0.999)
            .collect();
        alphas.sort_by(f32::total_cmp);
        let low = alphas.iter().filter(|&&a| a < 0.9).count();
        let sample: Vec<f32> = alphas
            .iter()
            .step_by(alphas.len().max(8) / 8)
            .copied()
            .collect();
        let s = sculpt_with(
            &mosculp::motion::default_motion(),
            &SculptOptions {
                voxel: Some(0.06),
                ..SculptOptions::default()
            },
        )
        .unwrap();
        let least = s.scene.parts[0]
            .mesh
            .colours
            .as_ref()
            .unwrap()
            .iter()
            .map(|c| c[3])
            .fold(1.0f32, f32::min);
        assert!(
            alphas.is_empty(),
            "{} of {} vertices are translucent ({low} under 0.9; alphas {sample:?}); the sculpture's least alpha is {least}",
            alphas.len(),
            colours.len()
        );
    }

    /// `prepare_with` is deterministic for a given input (ARCHITECTURE.md); with thickening
    /// it numbers vertices and triangles differently from run to run.
    #[test]
    fn the_print_is_the_same_twice() {
        let a = corpus_meshes().pop().expect("the print").mesh;
        let b = corpus_meshes().pop().expect("the print").mesh;
        assert!(a.triangles == b.triangles && a.positions == b.positions);
    }
}
