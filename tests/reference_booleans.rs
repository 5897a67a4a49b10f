//! Booleans: manifold-rust (the crate's boolean engine, a port of Manifold 3.5.4) against
//! Python manifold3d 3.5.5 on the corpus pairs (overlapping, touching, nested, disjoint,
//! linked). `fab`'s union is compared here too once it exists.

mod common;

use common::corpus::{self, assert_close, Tol};
use manifold_rust::manifold::Manifold;
use manifold_rust::types::MeshGL64;
use mosculp::mesh::Mesh;

fn manifold_of(m: &Mesh) -> Manifold {
    let mesh = MeshGL64 {
        num_prop: 3,
        vert_properties: m.positions.iter().flat_map(|p| [p.x, p.y, p.z]).collect(),
        tri_verts: m.triangles.iter().flatten().map(|&i| i as u64).collect(),
        ..Default::default()
    };
    Manifold::from_mesh_gl64(&mesh)
}

/// Both run the same algorithm in f64 on the same input; results differ only where the
/// port's arithmetic order differs from the C++ one: rounding of sums of triangle terms.
/// An absolute part (relative to the inputs' volume) covers empty results.
fn tol(scale: f64) -> Tol {
    Tol {
        rel: 1e-9,
        abs: 1e-12 * scale,
        why: "same algorithm, f64, C++ vs Rust port",
    }
}

#[test]
fn booleans_match_manifold3d() {
    let cases = corpus::cases(Some("boolean"));
    assert!(cases.len() >= 6);
    for c in &cases {
        let a = manifold_of(&corpus::read_obj_plain(&c.input_path("a")));
        let b = manifold_of(&corpus::read_obj_plain(&c.input_path("b")));
        let scale = c.f64("/volume_a") + c.f64("/volume_b");
        assert_close(
            &format!("{}: A", c.name),
            a.volume(),
            c.f64("/volume_a"),
            tol(scale),
        );
        assert_close(
            &format!("{}: B", c.name),
            b.volume(),
            c.f64("/volume_b"),
            tol(scale),
        );
        for (op, r) in [
            ("union", a.union(&b)),
            ("intersection", a.intersection(&b)),
            ("difference", a.difference(&b)),
        ] {
            let what = |f: &str| format!("{}: {op} {f}", c.name);
            assert_eq!(
                r.is_empty(),
                c.bool(&format!("/{op}/is_empty")),
                "{}",
                what("empty")
            );
            assert_close(
                &what("volume"),
                r.volume(),
                c.f64(&format!("/{op}/volume")),
                tol(scale),
            );
            assert_close(
                &what("area"),
                r.surface_area(),
                c.f64(&format!("/{op}/area")),
                tol(scale.powf(2.0 / 3.0)),
            );
            assert_eq!(
                r.genus() as i64,
                c.i64(&format!("/{op}/genus")),
                "{}",
                what("genus")
            );
            assert_eq!(
                r.decompose().len() as u64,
                c.u64(&format!("/{op}/components")),
                "{}",
                what("components")
            );
            assert_eq!(
                (r.num_vert() as u64, r.num_tri() as u64),
                (
                    c.u64(&format!("/{op}/vertex_count")),
                    c.u64(&format!("/{op}/triangle_count"))
                ),
                "{}",
                what("vertex and triangle counts")
            );
        }
    }
}
