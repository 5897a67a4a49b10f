//! The crate's mesh metrics and readers against the reference corpus (trimesh, libigl,
//! manifold3d), on analytic shapes and awkward meshes (open, non-manifold, self-intersecting,
//! inverted, duplicated, degenerate).

mod common;

use common::corpus::{self, assert_close, Case, Tol, EXACT, WINDING};
use mosculp::export::{read_obj, read_stl};
use mosculp::mesh::{winding_number, Mesh};

/// Largest coordinate magnitude of a case's mesh (for absolute tolerances).
fn scale(c: &Case) -> f64 {
    c.f64s("/bbox_min")
        .iter()
        .chain(c.f64s("/bbox_max").iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1e-300)
}

/// The crate sums tetrahedra to the bounding-box centre, the reference to the origin: for a
/// closed oriented mesh these are equal up to rounding, which is at most a few ulps of the
/// largest term, `scale^3`, per triangle; 1e-9 relative plus 1e-14 scale^3 absolute covers
/// that with room.
fn volume_tol(c: &Case) -> Tol {
    Tol {
        rel: 1e-9,
        abs: 1e-14 * scale(c).powi(3),
        why: "tetrahedron sums to two reference points (bbox centre vs origin)",
    }
}

#[test]
fn read_obj_gives_the_files_numbers_exactly() {
    for c in corpus::cases(Some("mesh")) {
        let path = c.input_path("mesh");
        let m = read_obj(&path).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let plain = corpus::read_obj_plain(&path);
        assert_eq!(m.positions, plain.positions, "{}: positions", c.name);
        assert_eq!(m.triangles, plain.triangles, "{}: triangles", c.name);
    }
}

#[test]
fn metrics_match_the_reference_on_every_mesh() {
    for (c, m) in corpus::meshes_at_least(25) {
        check_metrics(&c, &m);
    }
}

fn check_metrics(c: &Case, m: &Mesh) {
    let name = &c.name;
    let closed_oriented = c.bool("/is_watertight") && c.bool("/is_winding_consistent");
    if closed_oriented {
        assert_close(
            &format!("{name}: volume"),
            m.signed_volume(),
            c.f64("/signed_volume"),
            volume_tol(c),
        );
    }
    assert_close(&format!("{name}: area"), m.area(), c.f64("/area"), EXACT);
    assert_eq!(
        m.euler_characteristic(),
        c.i64("/euler_characteristic"),
        "{name}: Euler characteristic"
    );
    assert_eq!(
        m.connected_components().len() as u64,
        c.u64("/components_by_vertex"),
        "{name}: components (through shared vertices)"
    );
    assert_eq!(
        m.is_watertight(),
        c.bool("/is_watertight"),
        "{name}: watertight"
    );
    assert_eq!(
        m.is_edge_manifold(),
        c.bool("/is_edge_manifold"),
        "{name}: edge-manifold"
    );
    if c.u64("/nonmanifold_edge_count") == 0 {
        // trimesh's winding check and libigl's vertex-manifold check are defined on
        // edge-manifold meshes; the crate also flags the vertices of non-manifold edges
        assert_eq!(
            m.is_consistently_oriented(),
            c.bool("/is_winding_consistent"),
            "{name}: consistently oriented"
        );
        assert_eq!(
            m.non_manifold_vertices().is_empty(),
            c.bool("/is_vertex_manifold"),
            "{name}: vertex-manifold"
        );
    }
    match c.get("/genus_sum_of_components").and_then(|v| v.as_i64()) {
        Some(g) => assert_eq!(m.genus(), Some(g), "{name}: genus (sum over components)"),
        // undefined in the reference (not a closed oriented 2-manifold): the crate's genus
        // needs no orientation, so it may exist only for a misoriented closed mesh
        None => assert!(
            m.genus().is_none() || !c.bool("/is_winding_consistent"),
            "{name}: genus {:?} where the reference has none",
            m.genus()
        ),
    }
    let r = m.report();
    assert_eq!(r.edges as u64, c.u64("/edge_count"), "{name}: edges");
    assert_eq!(
        r.boundary_edges as u64,
        c.u64("/boundary_edge_count"),
        "{name}: boundary edges"
    );
    assert_eq!(
        r.non_manifold_edges as u64,
        c.u64("/nonmanifold_edge_count"),
        "{name}: non-manifold edges"
    );
    assert_eq!(
        r.referenced_vertices as u64,
        c.u64("/referenced_vertex_count"),
        "{name}: referenced vertices"
    );
    assert_eq!(
        m.degenerate_triangles(0.0).len() as u64,
        c.u64("/zero_area_triangle_count"),
        "{name}: zero-area triangles"
    );
    let b = m.bounding_box().expect("non-empty");
    let (lo, hi) = (c.f64s("/bbox_min"), c.f64s("/bbox_max"));
    for k in 0..3 {
        // min/max select input numbers, so they are exact; the one ulp allowed is serde_json's
        // default float parsing, which may round the last bit of the JSON text wrongly
        assert_ulps(b.min[k], lo[k], 1, &format!("{name}: bbox min"));
        assert_ulps(b.max[k], hi[k], 1, &format!("{name}: bbox max"));
    }
    if let (Some(g), true) = (c.get("/genus"), closed_oriented) {
        // manifold3d's genus is 1 - chi/2 of the whole surface
        let whole = 1 - m.euler_characteristic() / 2;
        assert_eq!(Some(whole), g.as_i64(), "{name}: manifold3d genus");
    }
}

/// `a` and `b` are at most `ulps` representable doubles apart.
#[track_caller]
fn assert_ulps(a: f64, b: f64, ulps: u64, what: &str) {
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 {
            i64::MIN - bits
        } else {
            bits
        }
    };
    let d = key(a).abs_diff(key(b));
    assert!(d <= ulps, "{what}: {a:?} vs {b:?} ({d} ulps apart)");
}

#[test]
fn weld_vertices_matches_the_reference_weld() {
    let mut welded_cases = 0;
    for c in corpus::cases(Some("mesh")) {
        let mut m = corpus::read_obj_plain(&c.input_path("mesh"));
        m.weld_vertices(0.0);
        let name = &c.name;
        let pre = match c.get("/welded") {
            Some(_) => {
                welded_cases += 1;
                "/welded"
            }
            // nothing to weld: the mesh must come back as it was
            None => "",
        };
        assert_eq!(
            m.positions.len() as u64,
            c.u64(&format!("{pre}/vertex_count")),
            "{name}: welded vertices"
        );
        assert_eq!(
            m.triangles.len() as u64,
            c.u64(&format!("{pre}/triangle_count")),
            "{name}: welded triangles"
        );
        assert_eq!(
            m.euler_characteristic(),
            c.i64(&format!("{pre}/euler_characteristic")),
            "{name}: welded Euler"
        );
        assert_eq!(
            m.is_watertight(),
            c.bool(&format!("{pre}/is_watertight")),
            "{name}: welded watertight"
        );
        assert_eq!(
            m.connected_components().len() as u64,
            c.u64(&format!("{pre}/components_by_vertex")),
            "{name}: welded components"
        );
    }
    assert!(
        welded_cases >= 3,
        "only {welded_cases} cases exercise welding"
    );
}

/// The crate's winding number sums the same solid angles as libigl: rounding only
/// (`corpus::WINDING`).
#[test]
fn winding_number_matches_libigl() {
    for (c, m) in corpus::meshes_at_least(25) {
        corpus::assert_at_samples(&c, "winding_number", "winding number", WINDING, |p| {
            winding_number(&m, p)
        });
    }
}

/// STL is a float32 triangle soup; the crate's reader welds bit-identical corners, so it
/// sees trimesh's topology (trimesh merged with `process=True`) directly.
#[test]
fn stl_read_matches_trimesh() {
    for c in corpus::cases(Some("stl")) {
        let name = &c.name;
        let m = read_stl(&c.input_path("stl")).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.positions.len() as u64, c.u64("/vertex_count"), "{name}");
        assert_eq!(m.triangles.len() as u64, c.u64("/triangle_count"), "{name}");
        // the same float32 corners as the tests' own reader, in the same triangles
        let soup = corpus::read_stl_soup(&c.input_path("stl"));
        assert_eq!(soup.len(), m.triangles.len(), "{name}");
        for (tri, corners) in m.triangles.iter().zip(&soup) {
            for (&i, p) in tri.iter().zip(corners) {
                assert_eq!(m.positions[i as usize], *p, "{name}");
            }
        }
        check_metrics(&c, &m);
    }
}
