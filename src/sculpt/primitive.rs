//! Shapes that can be written into a distance field: limb round cones (swept style) and
//! thick triangles (ribbon style), prepared once so the per-voxel work is a few flops.

use nalgebra::{Point3, Vector3};

use crate::body::RoundCone;

/// A solid with a signed distance (negative inside, metres) and bounds.
pub trait Primitive: Sync {
    /// Signed distance from `p` to the surface; exact outside, correct sign inside, 1-Lipschitz.
    fn signed_distance(&self, p: &Point3<f64>) -> f64;
    /// Axis-aligned bounds `(min, max)`.
    fn bounds(&self) -> (Point3<f64>, Point3<f64>);
}

/// A round cone with its axis frame precomputed.
#[derive(Clone, Copy, Debug)]
pub struct PreparedCone {
    cone: RoundCone,
    axis: Vector3<f64>,
    length: f64,
    sin: f64,
    cos: f64,
    /// `true` when the shape is just its bigger sphere.
    is_sphere: bool,
}

impl PreparedCone {
    /// Precomputes the axis and side slope of `cone`.
    pub fn new(cone: RoundCone) -> Self {
        let d = cone.b - cone.a;
        let length = d.norm();
        let is_sphere = length <= (cone.radius_a - cone.radius_b).abs() || length < 1e-12;
        let (axis, sin, cos) = if is_sphere {
            (Vector3::z(), 0.0, 1.0)
        } else {
            let s = (cone.radius_a - cone.radius_b) / length;
            (d / length, s, (1.0 - s * s).sqrt())
        };
        PreparedCone { cone, axis, length, sin, cos, is_sphere }
    }
}

impl Primitive for PreparedCone {
    // Same formula as `RoundCone::signed_distance`, with the axis frame cached.
    fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let c = &self.cone;
        if self.is_sphere {
            return if c.radius_a >= c.radius_b { (p - c.a).norm() - c.radius_a } else { (p - c.b).norm() - c.radius_b };
        }
        let pa = p - c.a;
        let x = pa.dot(&self.axis);
        let y = (pa.norm_squared() - x * x).max(0.0).sqrt();
        let along_side = x * self.cos - y * self.sin;
        if along_side < 0.0 {
            (x * x + y * y).sqrt() - c.radius_a
        } else if along_side > self.length * self.cos {
            ((x - self.length).powi(2) + y * y).sqrt() - c.radius_b
        } else {
            x * self.sin + y * self.cos - c.radius_a
        }
    }

    fn bounds(&self) -> (Point3<f64>, Point3<f64>) {
        self.cone.bounds()
    }
}

/// A triangle thickened by `half_thickness` on both sides (the points within that distance).
#[derive(Clone, Copy, Debug)]
pub struct ThickTriangle {
    /// The triangle's corners, metres.
    pub corners: [Point3<f64>; 3],
    /// Half the shell's thickness, metres.
    pub half_thickness: f64,
}

impl Primitive for ThickTriangle {
    fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let [a, b, c] = self.corners;
        (p - closest_point_on_triangle(p, &a, &b, &c)).norm() - self.half_thickness
    }

    fn bounds(&self) -> (Point3<f64>, Point3<f64>) {
        let [a, b, c] = self.corners;
        let r = Vector3::repeat(self.half_thickness);
        (a.inf(&b).inf(&c) - r, a.sup(&b).sup(&c) + r)
    }
}

/// The point of triangle `abc` closest to `p`, by the triangle's Voronoi regions (vertex,
/// edge, face). Degenerate triangles fall into an edge or vertex region and stay exact.
pub fn closest_point_on_triangle(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> Point3<f64> {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return a + ab * v;
    }
    let cp = p - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return a + ac * w;
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + (c - b) * w;
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    a + ab * v + ac * w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prepared_cone_agrees_with_round_cone() {
        let cones = [
            RoundCone { a: Point3::new(0.1, 0.2, 0.3), b: Point3::new(0.5, -0.2, 0.9), radius_a: 0.1, radius_b: 0.04 },
            RoundCone { a: Point3::new(0.0, 0.0, 0.0), b: Point3::new(0.0, 0.0, 0.01), radius_a: 0.1, radius_b: 0.2 },
            RoundCone::sphere(Point3::new(1.0, 1.0, 1.0), 0.3),
        ];
        for cone in cones {
            let prepared = PreparedCone::new(cone);
            for i in 0..200 {
                let t = i as f64 * 0.37;
                let p = Point3::new(t.sin(), (1.3 * t).cos(), (0.7 * t).sin() * 1.2);
                assert!((prepared.signed_distance(&p) - cone.signed_distance(&p)).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = (Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0));
        assert_eq!(closest_point_on_triangle(&Point3::new(0.2, 0.2, 1.0), &a, &b, &c), Point3::new(0.2, 0.2, 0.0));
        assert_eq!(closest_point_on_triangle(&Point3::new(-1.0, -1.0, 0.0), &a, &b, &c), a);
        assert_eq!(closest_point_on_triangle(&Point3::new(2.0, -0.5, 0.0), &a, &b, &c), b);
        let on_hyp = closest_point_on_triangle(&Point3::new(1.0, 1.0, 0.0), &a, &b, &c);
        assert!((on_hyp - Point3::new(0.5, 0.5, 0.0)).norm() < 1e-12);
    }
}
