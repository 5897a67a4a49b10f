//! Booleans: manifold-rust (the crate's boolean engine, a port of Manifold 3.5.4) against
//! Python manifold3d 3.5.5 on the corpus pairs (overlapping, touching, nested, disjoint,
//! linked), and `fab::union_parts` (the crate's union entry point) against manifold3d's union.

mod common;

use common::corpus::{self, assert_close, Tol};
use common::engine::manifold_of;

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
    let cases = corpus::cases_at_least("boolean", 6);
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

/// `fab::union_parts` (which imports, repairs and unites through the same engine) gives
/// manifold3d's union volume and genus on every corpus pair.
#[test]
fn fab_union_parts_matches_manifold3d() {
    for c in corpus::cases(Some("boolean")) {
        let part = |key: &str| {
            mosculp::mesh::Part::new(
                key,
                corpus::read_obj_plain(&c.input_path(key)),
                [0.5, 0.5, 0.5, 1.0],
            )
        };
        let u = mosculp::fab::union_parts(&[part("a"), part("b")])
            .unwrap_or_else(|e| panic!("{}: {e}", c.name))
            .into_mesh();
        let scale = c.f64("/volume_a") + c.f64("/volume_b");
        assert_close(
            &format!("{}: union_parts volume", c.name),
            common::facts::signed_volume(&u),
            c.f64("/union/volume"),
            tol(scale),
        );
        let chi = common::facts::euler_characteristic(&u);
        assert_eq!(
            1 - chi / 2,
            c.i64("/union/genus"),
            "{}: union_parts genus",
            c.name
        );
    }
}
