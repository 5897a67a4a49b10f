//! Shapes that can be written into a distance field: limb round cones (swept style) and
//! thick triangles (ribbon style), prepared once so the per-voxel work is a few flops.

use nalgebra::{Point3, Vector3};

use crate::body::RoundCone;
use crate::mesh::Aabb;

/// A solid with a signed distance (negative inside, metres) and bounds.
pub trait Primitive: Sync {
    /// Signed distance from `p` to the surface; exact outside, correct sign inside, 1-Lipschitz.
    fn signed_distance(&self, p: &Point3<f64>) -> f64;
    /// Axis-aligned bounds, metres.
    fn bounds(&self) -> Aabb;
    /// The x interval of the line `(x, y, z)` where points may lie within `grow` of the
    /// shape, or `None` for "the whole bounds" (a shape that cannot say better). Lets thin
    /// diagonal shapes skip most of their bounding box.
    fn x_interval(&self, _y: f64, _z: f64, _grow: f64) -> Option<(f64, f64)> {
        None
    }
}

/// Hull of two optional intervals.
fn hull(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> Option<(f64, f64)> {
    match (a, b) {
        (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
        (a, None) => a,
        (None, b) => b,
    }
}

/// x interval of the line `(x, y, z)` inside the sphere at `c` of radius `r`.
fn sphere_x_interval(c: &Point3<f64>, r: f64, y: f64, z: f64) -> Option<(f64, f64)> {
    let h = r * r - (y - c.y).powi(2) - (z - c.z).powi(2);
    (h >= 0.0).then(|| (c.x - h.sqrt(), c.x + h.sqrt()))
}

/// x interval of the line `(x, y, z)` inside the finite cylinder of radius `r` around the
/// segment from `a` along unit `u` for `length`.
fn cylinder_x_interval(
    a: &Point3<f64>,
    u: &Vector3<f64>,
    length: f64,
    r: f64,
    y: f64,
    z: f64,
) -> Option<(f64, f64)> {
    let (dy, dz) = (y - a.y, z - a.z);
    let k = dy * u.y + dz * u.z;
    let q = dy * dy + dz * dz;
    // Along the axis: 0 <= X ux + k <= length, with X = x - a.x.
    let (mut lo, mut hi) = if u.x.abs() > 1e-12 {
        let (t0, t1) = (-k / u.x, (length - k) / u.x);
        (t0.min(t1), t0.max(t1))
    } else if (0.0..=length).contains(&k) {
        (f64::NEG_INFINITY, f64::INFINITY)
    } else {
        return None;
    };
    // Across it: X^2 (1 - ux^2) - 2 X ux k + q - k^2 <= r^2.
    let qa = 1.0 - u.x * u.x;
    let qb = -2.0 * u.x * k;
    let qc = q - k * k - r * r;
    if qa > 1e-12 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            return None;
        }
        let root = disc.sqrt();
        lo = lo.max((-qb - root) / (2.0 * qa));
        hi = hi.min((-qb + root) / (2.0 * qa));
    } else if qc > 0.0 {
        return None;
    }
    (lo <= hi).then(|| (lo + a.x, hi + a.x))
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
        PreparedCone {
            cone,
            axis,
            length,
            sin,
            cos,
            is_sphere,
        }
    }
}

impl Primitive for PreparedCone {
    // Same formula as `RoundCone::signed_distance`, with the axis frame cached.
    fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        let c = &self.cone;
        if self.is_sphere {
            return if c.radius_a >= c.radius_b {
                (p - c.a).norm() - c.radius_a
            } else {
                (p - c.b).norm() - c.radius_b
            };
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

    fn bounds(&self) -> Aabb {
        self.cone.bounds()
    }

    // The round cone lies inside the capsule of its larger radius.
    fn x_interval(&self, y: f64, z: f64, grow: f64) -> Option<(f64, f64)> {
        let c = &self.cone;
        let r = c.radius_a.max(c.radius_b) + grow;
        let caps = hull(
            sphere_x_interval(&c.a, r, y, z),
            sphere_x_interval(&c.b, r, y, z),
        );
        if self.is_sphere {
            return caps.or(Some((f64::INFINITY, f64::NEG_INFINITY)));
        }
        hull(
            caps,
            cylinder_x_interval(&c.a, &self.axis, self.length, r, y, z),
        )
        .or(Some((f64::INFINITY, f64::NEG_INFINITY)))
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

    fn bounds(&self) -> Aabb {
        let [a, b, c] = self.corners;
        let r = Vector3::repeat(self.half_thickness);
        let t = Aabb::of_triangle(&a, &b, &c);
        Aabb::new(t.min - r, t.max + r)
    }
}

/// The point of triangle `abc` closest to `p`, by the triangle's Voronoi regions (vertex,
/// edge, face). Degenerate triangles fall into an edge or vertex region and stay exact.
pub fn closest_point_on_triangle(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> Point3<f64> {
    let ab = b - a;
    let ac = c - a;
    // Projections of the vector from a corner to `p` on the two edges from `a`.
    let dots = |corner: &Point3<f64>| {
        let v = p - corner;
        (ab.dot(&v), ac.dot(&v))
    };
    // The point at `n / (n - m)` along the edge from `start` by `dir`, when `p` lies in that
    // edge's region (`area <= 0`, `n >= 0`, `m <= 0`).
    let on_edge = |area: f64, n: f64, m: f64, start: &Point3<f64>, dir: Vector3<f64>| {
        (area <= 0.0 && n >= 0.0 && m <= 0.0).then(|| start + dir * (n / (n - m)))
    };
    let (d1, d2) = dots(a);
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let (d3, d4) = dots(b);
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if let Some(q) = on_edge(vc, d1, d3, a, ab) {
        return q;
    }
    let (d5, d6) = dots(c);
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if let Some(q) = on_edge(vb, d2, d6, a, ac) {
        return q;
    }
    let va = d3 * d6 - d5 * d4;
    if let Some(q) = on_edge(va, d4 - d3, d6 - d5, b, c - b) {
        return q;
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
            RoundCone {
                a: Point3::new(0.1, 0.2, 0.3),
                b: Point3::new(0.5, -0.2, 0.9),
                radius_a: 0.1,
                radius_b: 0.04,
            },
            RoundCone {
                a: Point3::new(0.0, 0.0, 0.0),
                b: Point3::new(0.0, 0.0, 0.01),
                radius_a: 0.1,
                radius_b: 0.2,
            },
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
    fn x_interval_holds_every_point_within_grow() {
        let cone = PreparedCone::new(RoundCone {
            a: Point3::new(0.1, 0.2, 0.3),
            b: Point3::new(0.5, -0.2, 0.9),
            radius_a: 0.1,
            radius_b: 0.04,
        });
        let grow = 0.02;
        let mut skipped = 0;
        for iy in -40..40 {
            for iz in -20..60 {
                let (y, z) = (iy as f64 * 0.01, iz as f64 * 0.02);
                let (lo, hi) = cone.x_interval(y, z, grow).unwrap();
                for ix in -40..80 {
                    let x = ix as f64 * 0.01;
                    let inside_band = cone.signed_distance(&Point3::new(x, y, z)) < grow;
                    if inside_band {
                        assert!(
                            x >= lo - 1e-12 && x <= hi + 1e-12,
                            "({x},{y},{z}) outside [{lo},{hi}]"
                        );
                    } else if x < lo || x > hi {
                        skipped += 1;
                    }
                }
            }
        }
        assert!(
            skipped > 100_000,
            "the interval should skip most far points: {skipped}"
        );
    }

    #[test]
    fn closest_point_regions() {
        let (a, b, c) = (
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        );
        assert!(
            (closest_point_on_triangle(&Point3::new(0.2, 0.2, 1.0), &a, &b, &c)
                - Point3::new(0.2, 0.2, 0.0))
            .norm()
                < 1e-12
        );
        assert_eq!(
            closest_point_on_triangle(&Point3::new(-1.0, -1.0, 0.0), &a, &b, &c),
            a
        );
        assert_eq!(
            closest_point_on_triangle(&Point3::new(2.0, -0.5, 0.0), &a, &b, &c),
            b
        );
        let on_hyp = closest_point_on_triangle(&Point3::new(1.0, 1.0, 0.0), &a, &b, &c);
        assert!((on_hyp - Point3::new(0.5, 0.5, 0.0)).norm() < 1e-12);
    }
}
