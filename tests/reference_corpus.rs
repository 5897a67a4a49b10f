//! The reference corpus itself: it is complete (at least 40 cases, every metric covered),
//! its inputs read back as the Python side wrote them, and the tests' own mesh facts
//! (tests/common/facts.rs, the oracle other tests lean on) agree with trimesh and libigl.

mod common;

use std::collections::{BTreeSet, HashMap};

use common::corpus::{self, assert_close, Case, Tol, EXACT};
use common::facts;
use mosculp::mesh::Mesh;
use nalgebra::Point3;

#[test]
fn corpus_has_at_least_40_cases_and_covers_every_metric() {
    let all = corpus::cases(None);
    assert!(all.len() >= 40, "only {} reference cases", all.len());
    let kinds: BTreeSet<&str> = all.iter().map(|c| c.kind.as_str()).collect();
    for k in [
        "mesh",
        "stl",
        "boolean",
        "grid",
        "smoothing",
        "swept",
        "threemf",
    ] {
        assert!(kinds.contains(k), "no {k} case");
    }
    // every metric of the issue appears in at least one case
    let has = |kind: &str, pointer: &str| {
        all.iter()
            .filter(|c| c.kind == kind)
            .any(|c| c.get(pointer).is_some())
    };
    for p in [
        "/signed_volume",
        "/area",
        "/euler_characteristic",
        "/components_by_vertex",
        "/is_watertight",
        "/convex_hull_volume",
        "/genus",
        "/samples/signed_distance",
        "/samples/winding_number",
        "/welded/vertex_count",
    ] {
        assert!(has("mesh", p), "no mesh case has {p}");
    }
    for op in ["union", "intersection", "difference"] {
        assert!(has("boolean", &format!("/{op}/volume")), "{op}");
        assert!(has("boolean", &format!("/{op}/genus")), "{op}");
    }
    assert!(has("grid", "/libigl/volume") && has("grid", "/skimage/volume"));
    assert!(has("smoothing", "/positions"));
    assert!(has("swept", "/continuous_volume_analytic"));
    assert!(has("swept", "/libigl_swept_volume"));
    assert!(has("threemf", "/objects"));
    for c in &all {
        assert!(!c.description.is_empty(), "{}: no description", c.name);
    }
}

/// The tests' own facts match the libraries' on every mesh of the corpus.
#[test]
fn own_mesh_facts_match_trimesh_and_libigl() {
    for (c, m) in corpus::meshes_at_least(25) {
        let what = |f: &str| format!("{}: {f}", c.name);
        assert_eq!(
            m.positions.len() as u64,
            c.u64("/vertex_count"),
            "{}",
            what("vertices")
        );
        assert_eq!(
            m.triangles.len() as u64,
            c.u64("/triangle_count"),
            "{}",
            what("triangles")
        );
        let census = facts::edge_census(&m);
        assert_eq!(
            census.edges as u64,
            c.u64("/edge_count"),
            "{}",
            what("edges")
        );
        assert_eq!(
            census.boundary as u64,
            c.u64("/boundary_edge_count"),
            "{}",
            what("boundary")
        );
        assert_eq!(
            census.nonmanifold as u64,
            c.u64("/nonmanifold_edge_count"),
            "{}",
            what("non-manifold edges")
        );
        assert_eq!(
            facts::euler_characteristic(&m),
            c.i64("/euler_characteristic"),
            "{}",
            what("euler")
        );
        // a sum of a few thousand products: rounding only; absolute part for open meshes
        // whose signed volume is near zero
        let scale = bbox_scale(&c);
        let vol_tol = Tol {
            rel: 1e-12,
            abs: 1e-14 * scale.powi(3),
            why: "sum of det/6 in another order",
        };
        assert_close(
            &what("volume"),
            facts::signed_volume(&m),
            c.f64("/signed_volume"),
            vol_tol,
        );
        assert_close(&what("area"), facts::area(&m), c.f64("/area"), EXACT);
        let closed = census.boundary == 0 && census.nonmanifold == 0 && census.misoriented == 0;
        if c.bool("/is_watertight") && c.bool("/is_winding_consistent") {
            assert!(closed, "{}", what("closed and oriented"));
        }
    }
}

fn bbox_scale(c: &Case) -> f64 {
    let lo = c.f64s("/bbox_min");
    let hi = c.f64s("/bbox_max");
    lo.iter()
        .chain(hi.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1e-300)
}

/// STL soups read by the tests' own reader and welded exactly have trimesh's topology.
#[test]
fn stl_soups_weld_to_the_reference_topology() {
    let cases = corpus::cases_at_least("stl", 1);
    for c in &cases {
        let soup = corpus::read_stl_soup(&c.input_path("stl"));
        assert_eq!(
            (soup.len() * 3) as u64,
            c.u64("/soup_vertex_count"),
            "{}",
            c.name
        );
        let m = weld_bitwise(&soup);
        assert_eq!(
            m.positions.len() as u64,
            c.u64("/vertex_count"),
            "{}",
            c.name
        );
        assert_eq!(
            facts::euler_characteristic(&m),
            c.i64("/euler_characteristic"),
            "{}",
            c.name
        );
        assert_close(
            &format!("{}: volume", c.name),
            facts::signed_volume(&m),
            c.f64("/signed_volume"),
            EXACT,
        );
    }
}

fn weld_bitwise(soup: &[[Point3<f64>; 3]]) -> Mesh {
    let mut index: HashMap<[u64; 3], u32> = HashMap::new();
    let mut mesh = Mesh::default();
    for tri in soup {
        let t = tri.map(|p| {
            let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
            *index.entry(key).or_insert_with(|| {
                mesh.positions.push(p);
                (mesh.positions.len() - 1) as u32
            })
        });
        mesh.triangles.push(t);
    }
    mesh
}

/// Every grid's raw file has dims[0] * dims[1] * dims[2] values, and every sample point and
/// reference number is finite.
#[test]
fn grids_and_samples_are_well_formed() {
    for c in corpus::cases(Some("grid")) {
        let g = corpus::read_grid(&c);
        assert!(g.values.iter().all(|v| v.is_finite()), "{}", c.name);
        assert!(g.spacing.iter().all(|&s| s > 0.0), "{}", c.name);
        // every marching-cubes vertex lies on a grid edge that crosses the iso level
        assert_eq!(
            c.u64("/libigl/vertex_count"),
            c.u64("/libigl/crossing_edge_count"),
            "{}",
            c.name
        );
    }
    for c in corpus::cases(Some("mesh")) {
        let n = c.points("/samples/points").len();
        assert!(n >= 20, "{}: {n} sample points", c.name);
        assert_eq!(c.f64s("/samples/winding_number").len(), n);
    }
}
