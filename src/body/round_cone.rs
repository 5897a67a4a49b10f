//! The limb primitive: a round cone (two spheres and the cone tangent to both), with its
//! signed distance. A capsule is a round cone with equal radii, a sphere one with no length.

use nalgebra::{Point3, Vector3};

use crate::mesh::Aabb;

/// The convex hull of two spheres: centres `a`, `b` (metres) and radii `radius_a`, `radius_b`
/// (metres, non-negative).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoundCone {
    /// Centre of the first sphere.
    pub a: Point3<f64>,
    /// Centre of the second sphere.
    pub b: Point3<f64>,
    /// Radius at `a`.
    pub radius_a: f64,
    /// Radius at `b`.
    pub radius_b: f64,
}

impl RoundCone {
    /// A sphere of `radius` at `centre`.
    pub fn sphere(centre: Point3<f64>, radius: f64) -> Self {
        RoundCone {
            a: centre,
            b: centre,
            radius_a: radius,
            radius_b: radius,
        }
    }

    /// Signed distance from `p` to the surface (negative inside). Exact outside; inside it is
    /// the distance to the nearest of the two spheres or the cone's side, which has the right
    /// sign and is 1-Lipschitz, all that meshing needs.
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let axis = self.b - self.a;
        let length = axis.norm();
        let (ra, rb) = (self.radius_a, self.radius_b);
        // One sphere contains the other (or no length): the shape is the bigger sphere.
        if length <= (ra - rb).abs() || length < 1e-12 {
            return if ra >= rb {
                (p - self.a).norm() - ra
            } else {
                (p - self.b).norm() - rb
            };
        }
        let u = axis / length;
        let pa = p - self.a;
        // 2D coordinates in the half-plane through the axis: x along it, y away from it.
        let x = pa.dot(&u);
        let y = (pa - u * x).norm();
        // The side line touches both circles; its outward normal is (s, c).
        let s = (ra - rb) / length;
        let c = (1.0 - s * s).sqrt();
        let along_side = x * c - y * s;
        if along_side < 0.0 {
            (x * x + y * y).sqrt() - ra
        } else if along_side > length * c {
            ((x - length).powi(2) + y * y).sqrt() - rb
        } else {
            x * s + y * c - ra
        }
    }

    /// Axis-aligned bounds of the shape, metres.
    pub fn bounds(&self) -> Aabb {
        let ra = Vector3::repeat(self.radius_a);
        let rb = Vector3::repeat(self.radius_b);
        let min = (self.a - ra).inf(&(self.b - rb));
        let max = (self.a + ra).sup(&(self.b + rb));
        Aabb::new(min, max)
    }

    /// The same shape with both radii multiplied by `factor`.
    pub fn scaled_radii(&self, factor: f64) -> Self {
        RoundCone {
            radius_a: self.radius_a * factor,
            radius_b: self.radius_b * factor,
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capsule_distance_matches_segment_distance() {
        let c = RoundCone {
            a: Point3::origin(),
            b: Point3::new(0.0, 0.0, 2.0),
            radius_a: 0.5,
            radius_b: 0.5,
        };
        assert!((c.signed_distance(&Point3::new(1.0, 0.0, 1.0)) - 0.5).abs() < 1e-12);
        assert!((c.signed_distance(&Point3::new(0.0, 0.0, 3.0)) - 0.5).abs() < 1e-12);
        assert!((c.signed_distance(&Point3::new(0.0, 0.0, -1.0)) - 0.5).abs() < 1e-12);
        assert!((c.signed_distance(&Point3::new(0.0, 0.0, 1.0)) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn round_cone_surface_points_have_zero_distance() {
        // Cone from radius 1 at the origin to radius 0.5 at x = 4: the side is tangent to both
        // circles; its tangent points lie on the surface.
        let c = RoundCone {
            a: Point3::origin(),
            b: Point3::new(4.0, 0.0, 0.0),
            radius_a: 1.0,
            radius_b: 0.5,
        };
        let s: f64 = 0.5 / 4.0;
        let cth = (1.0 - s * s).sqrt();
        let on_side_1 = Point3::new(s, cth, 0.0); // tangent point on the big sphere
        let on_side_2 = Point3::new(4.0 + 0.5 * s, 0.0, 0.5 * cth); // on the small sphere
        assert!(c.signed_distance(&on_side_1).abs() < 1e-12);
        assert!(c.signed_distance(&on_side_2).abs() < 1e-12);
        // Half-way along the side, pushed out by 0.25 along the normal.
        let mid = Point3::new((s + 4.0 + 0.5 * s) / 2.0, (cth + 0.5 * cth) / 2.0, 0.0);
        let out = mid + Vector3::new(s, cth, 0.0) * 0.25;
        assert!((c.signed_distance(&out) - 0.25).abs() < 1e-12);
        assert!(c.signed_distance(&Point3::new(2.0, 0.0, 0.0)) < -0.5);
        assert!((c.signed_distance(&Point3::new(-2.0, 0.0, 0.0)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn contained_sphere_is_the_bigger_sphere() {
        let c = RoundCone {
            a: Point3::origin(),
            b: Point3::new(0.1, 0.0, 0.0),
            radius_a: 1.0,
            radius_b: 0.2,
        };
        assert!((c.signed_distance(&Point3::new(0.0, 3.0, 0.0)) - 2.0).abs() < 1e-12);
    }
}
