//! Generalized winding numbers: how many times a closed surface wraps around a point.
//!
//! Used to tell a cavity (an inward-wound shell inside a solid) from a shell wound inside
//! out. The solid angle of each triangle is computed with the arctangent formula of
//! Van Oosterom and Strackee, which is stable for points close to the surface.

use super::Mesh;
use nalgebra::Point3;
use std::f64::consts::PI;

/// Solid angle (steradians, signed by winding) of triangle `a b c` seen from `p`.
fn solid_angle(p: &Point3<f64>, [a, b, c]: [Point3<f64>; 3]) -> f64 {
    let (a, b, c) = (a - p, b - p, c - p);
    let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
    let num = a.dot(&b.cross(&c));
    let den = la * lb * lc + a.dot(&b) * lc + a.dot(&c) * lb + b.dot(&c) * la;
    2.0 * num.atan2(den)
}

/// Winding number at `p` of the given triangles of `mesh`.
pub(crate) fn winding_number_of(
    mesh: &Mesh,
    triangles: impl Iterator<Item = usize>,
    p: &Point3<f64>,
) -> f64 {
    let mut s = super::metrics::Neumaier::default();
    for t in triangles {
        if let Some(tri) = mesh.triangle_points(t) {
            s.add(solid_angle(p, tri));
        }
    }
    s.sum() / (4.0 * PI)
}

/// Generalized winding number of the whole mesh at `p`: 1 inside a closed outward shell, 0
/// outside, -1 inside an inverted one; fractional for open meshes. O(triangles).
pub fn winding_number(mesh: &Mesh, p: &Point3<f64>) -> f64 {
    winding_number_of(mesh, 0..mesh.triangles.len(), p)
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;

    #[test]
    fn cube_winding() {
        let m = cube([0.0; 3], 1.0);
        assert!((winding_number(&m, &Point3::new(0.5, 0.5, 0.5)) - 1.0).abs() < 1e-12);
        assert!((winding_number(&m, &Point3::new(0.999, 0.01, 0.5)) - 1.0).abs() < 1e-9);
        assert!(winding_number(&m, &Point3::new(1.5, 0.5, 0.5)).abs() < 1e-12);
        let mut open = m.clone();
        open.triangles.truncate(10);
        let w = winding_number(&open, &Point3::new(0.5, 0.5, 0.5));
        assert!(w > 0.5 && w < 0.95, "{w}");
    }
}
