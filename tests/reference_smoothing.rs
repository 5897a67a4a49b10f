//! The crate's Laplacian and Taubin smoothing against the reference: the uniform umbrella
//! operator built from libigl's adjacency matrix (equal to trimesh's `filter_laplacian` /
//! `filter_taubin` on closed meshes), with the parameters stored in each case.

mod common;

use common::corpus::{self, assert_close, Tol};
use mosculp::mesh::{laplacian_smooth, taubin_smooth};

#[test]
fn smoothing_matches_the_umbrella_reference() {
    let cases = corpus::cases_at_least("smoothing", 4);
    for c in &cases {
        let mut m = corpus::read_obj_plain(&c.input_path("mesh"));
        let iterations = c.input["iterations"].as_u64().expect("iterations") as usize;
        let lambda = c.input["lambda"].as_f64().expect("lambda");
        match c.input["operator"].as_str() {
            Some("laplacian") => laplacian_smooth(&mut m, iterations, lambda),
            Some("taubin") => {
                let mu = c.input["mu"].as_f64().expect("mu");
                taubin_smooth(&mut m, iterations, lambda, mu)
            }
            other => panic!("{}: unknown operator {other:?}", c.name),
        }
        let expected = c.points("/positions");
        assert_eq!(m.positions.len(), expected.len(), "{}", c.name);
        let scale = expected
            .iter()
            .map(|p| p.coords.abs().max())
            .fold(0.0f64, f64::max);
        // each step is a mean of a few neighbours (summed in another order than scipy's
        // sparse product), at most 20 steps: rounding grows linearly, ~1e-15 of the size
        let tol = Tol {
            rel: 0.0,
            abs: 1e-12 * scale,
            why: "same operator, summation order differs",
        };
        for (i, (p, q)) in m.positions.iter().zip(&expected).enumerate() {
            for k in 0..3 {
                assert_close(&format!("{}: vertex {i}[{k}]", c.name), p[k], q[k], tol);
            }
        }
        assert_close(
            &format!("{}: volume after smoothing", c.name),
            common::facts::signed_volume(&m),
            c.f64("/signed_volume"),
            Tol {
                rel: 1e-9,
                abs: 1e-12 * scale.powi(3),
                why: "follows from the positions",
            },
        );
    }
}
