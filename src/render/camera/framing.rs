//! Framing: where a camera stands, and how far from the scene, for every point to fall inside
//! the picture's margin from a given direction.

use nalgebra::{Point3, Vector3};

use super::bounds::SceneBounds;
use super::projection::{Camera, CameraProjection, Projection};

/// Camera basis for an azimuth and elevation: (right, up, forward), forward from the camera
/// to the target.
fn basis(az: f64, el: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let dir = Vector3::new(az.sin() * el.cos(), -az.cos() * el.cos(), el.sin());
    let forward = -dir;
    let right = Vector3::new(az.cos(), az.sin(), 0.0);
    let up = right.cross(&forward);
    (right, up, forward)
}

/// The framing of a point set from one direction: lateral shift and the nearest distance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fit {
    centre: Point3<f64>,
    right: Vector3<f64>,
    up: Vector3<f64>,
    forward: Vector3<f64>,
    shift_right: f64,
    shift_up: f64,
    /// Distance along `forward` from the camera to `centre` (perspective), or a safe
    /// standoff (orthographic).
    pub(crate) distance: f64,
    pub(crate) half_height: f64,
    depth_min: f64,
    depth_max: f64,
    radius: f64,
    projection: Projection,
    aspect: f64,
}

impl Fit {
    /// Frames `points` from azimuth `az` and elevation `el` (radians) in a picture of
    /// `aspect` = width / height, keeping the fraction `margin` of each half-size free.
    pub(crate) fn new(
        points: &[Point3<f64>],
        az: f64,
        el: f64,
        projection: Projection,
        aspect: f64,
        margin: f64,
    ) -> Fit {
        let (right, up, forward) = basis(az, el);
        let SceneBounds { centre, radius, .. } = SceneBounds::of(points);
        let keep = 1.0 - margin;
        let [nearest, depth_max] = max_each(points, centre, |q| {
            let z = q.dot(&forward);
            [-z, z]
        });
        let mut fit = Fit {
            centre,
            right,
            up,
            forward,
            shift_right: 0.0,
            shift_up: 0.0,
            distance: 0.0,
            half_height: 0.0,
            depth_min: -nearest,
            depth_max,
            radius,
            projection,
            aspect,
        };
        match projection {
            Projection::Perspective { fov_y } => fit.fit_perspective(points, fov_y, keep),
            Projection::Orthographic => fit.fit_orthographic(points, keep),
        }
        fit
    }

    /// The exact perspective fit: the nearest distance at which every point projects inside
    /// the margin, and the sideways shifts that centre the picture.
    fn fit_perspective(&mut self, points: &[Point3<f64>], fov_y: f64, keep: f64) {
        let (centre, right, up, forward) = (self.centre, self.right, self.up, self.forward);
        let ty = (fov_y / 2.0).tan() * keep;
        let tx = ty * self.aspect;
        let [a, b, c, d] = max_each(points, centre, |q| {
            let (x, y, z) = (q.dot(&right), q.dot(&up), q.dot(&forward));
            [x / tx - z, -x / tx - z, y / ty - z, -y / ty - z]
        });
        self.shift_right = tx * (a - b) / 2.0;
        self.shift_up = ty * (c - d) / 2.0;
        let (dx, dy) = ((a + b) / 2.0, (c + d) / 2.0);
        // Keep the nearest point at least a little in front of the camera.
        self.distance = dx.max(dy).max(-self.depth_min + 0.05 * self.radius);
        // The axis that does not bind is seen from farther than its own fit: centre it
        // again at the final distance.
        if dx < self.distance {
            self.shift_right = centre_at(points, centre, right, forward, self.distance);
        }
        if dy < self.distance {
            self.shift_up = centre_at(points, centre, up, forward, self.distance);
        }
    }

    /// The orthographic fit: the picture's half-height and centre from the points' extent,
    /// the camera a safe standoff in front of the nearest.
    fn fit_orthographic(&mut self, points: &[Point3<f64>], keep: f64) {
        let (right, up) = (self.right, self.up);
        let [x1, left, y1, down] = max_each(points, self.centre, |q| {
            let (x, y) = (q.dot(&right), q.dot(&up));
            [x, -x, y, -y]
        });
        let (x0, y0) = (-left, -down);
        self.shift_right = (x0 + x1) / 2.0;
        self.shift_up = (y0 + y1) / 2.0;
        let hh = ((y1 - y0) / 2.0).max((x1 - x0) / 2.0 / self.aspect);
        self.half_height = (hh / keep).max(1e-6);
        self.distance = -self.depth_min + 2.0 * self.radius;
    }

    /// The camera at `distance` (at least this fit's own distance for a complete view).
    pub(crate) fn camera(&self, distance: f64) -> Camera {
        let target = self.centre + self.right * self.shift_right + self.up * self.shift_up;
        let eye = target - self.forward * distance;
        // The floor reaches about 4 radii beyond the scene; keep it inside the far plane.
        let far = distance + self.depth_max.max(0.0) + 8.0 * self.radius;
        let (projection, near) = match self.projection {
            Projection::Perspective { fov_y } => (
                CameraProjection::Perspective { fov_y },
                ((distance + self.depth_min) * 0.5)
                    .max(distance * 1e-3)
                    .max(1e-4),
            ),
            Projection::Orthographic => (
                CameraProjection::Orthographic {
                    half_height: self.half_height,
                },
                (distance + self.depth_min - 0.5 * self.radius).max(1e-4),
            ),
        };
        Camera {
            eye,
            right: self.right,
            up: self.up,
            forward: self.forward,
            projection,
            aspect: self.aspect,
            near,
            far,
        }
    }
}

/// The largest value of each of `N` measures over the points, each measured on a point's
/// offset from `centre` (smallest values are the negated largest of negated measures).
fn max_each<const N: usize>(
    points: &[Point3<f64>],
    centre: Point3<f64>,
    measures: impl Fn(Vector3<f64>) -> [f64; N],
) -> [f64; N] {
    let mut max = [f64::NEG_INFINITY; N];
    for p in points {
        for (m, v) in max.iter_mut().zip(measures(p - centre)) {
            *m = m.max(v);
        }
    }
    max
}

/// The sideways shift along `axis` that centres the points' perspective projection when the
/// camera stands `distance` behind `centre` along `forward` (bisection on the shift: the sum
/// of the largest and smallest projected offsets decreases as the shift grows).
fn centre_at(
    points: &[Point3<f64>],
    centre: Point3<f64>,
    axis: Vector3<f64>,
    forward: Vector3<f64>,
    distance: f64,
) -> f64 {
    let xz: Vec<(f64, f64)> = points
        .iter()
        .map(|p| {
            let q = p - centre;
            (q.dot(&axis), q.dot(&forward) + distance)
        })
        .collect();
    let balance = |a: f64| {
        let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
        for &(x, z) in &xz {
            let t = (x - a) / z;
            hi = hi.max(t);
            lo = lo.min(t);
        }
        hi + lo
    };
    let span = xz.iter().map(|&(x, _)| x.abs()).fold(0.0, f64::max) + 1e-9;
    let (mut lo, mut hi) = (-span, span);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if balance(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use super::super::view::{View, ViewDirection};
    use super::*;

    fn cube(h: f64) -> Vec<Point3<f64>> {
        let mut v = Vec::new();
        for x in [-h, h] {
            for y in [-h, h] {
                for z in [0.0, 2.0 * h] {
                    v.push(Point3::new(x + 3.0, y - 1.0, z));
                }
            }
        }
        v
    }

    #[test]
    fn basis_is_orthonormal_right_handed_and_z_up() {
        for (az, el) in [(0.0, 0.0), (0.7, 0.3), (-2.0, 1.2), (1.0, FRAC_PI_2)] {
            let (r, u, f) = basis(az, el);
            assert!((r.norm() - 1.0).abs() < 1e-12 && (u.norm() - 1.0).abs() < 1e-12);
            assert!(r.dot(&u).abs() < 1e-12 && r.dot(&f).abs() < 1e-12);
            // right x up = -forward (camera looks down its -Z).
            assert!((r.cross(&u) + f).norm() < 1e-12);
            if el < 1.5 {
                assert!(u.z > 0.0);
            }
        }
        // Front view looks along +Y with +X to the right.
        let (r, _, f) = basis(0.0, 0.0);
        assert!((f - Vector3::y()).norm() < 1e-12 && (r - Vector3::x()).norm() < 1e-12);
        // Side view (azimuth 90 degrees) looks from +X towards -X.
        let (_, _, f) = basis(FRAC_PI_2, 0.0);
        assert!((f + Vector3::x()).norm() < 1e-12);
    }

    #[test]
    fn perspective_fit_touches_the_margin_and_centres() {
        let pts = cube(0.5);
        for dir in [
            ViewDirection::Front,
            ViewDirection::ThreeQuarter,
            ViewDirection::Top,
            ViewDirection::Angles {
                azimuth: 2.0,
                elevation: -0.3,
            },
        ] {
            let view = View {
                margin: 0.1,
                ..View::from_direction(dir)
            };
            let cam = view.frame(&pts, 1.5);
            let ndc: Vec<_> = pts.iter().map(|p| cam.project(p).unwrap()).collect();
            let xs = ndc.iter().map(|p| p.x);
            let ys = ndc.iter().map(|p| p.y);
            let (x0, x1) = (xs.clone().fold(9.0, f64::min), xs.fold(-9.0, f64::max));
            let (y0, y1) = (ys.clone().fold(9.0, f64::min), ys.fold(-9.0, f64::max));
            // Everything inside the margin, and the binding side exactly on it.
            assert!(x1 <= 0.9 + 1e-9 && x0 >= -0.9 - 1e-9, "{dir:?} x {x0} {x1}");
            assert!(y1 <= 0.9 + 1e-9 && y0 >= -0.9 - 1e-9, "{dir:?} y {y0} {y1}");
            let touches = (x1 - 0.9).abs() < 1e-9 || (y1 - 0.9).abs() < 1e-9;
            assert!(touches, "{dir:?}: not tight");
            // Centred: symmetric extents on both axes.
            assert!((x0 + x1).abs() < 1e-9 && (y0 + y1).abs() < 1e-9, "{dir:?}");
            // All points between near and far.
            assert!(ndc.iter().all(|p| p.z > 0.0 && p.z < 1.0));
        }
    }

    #[test]
    fn orthographic_fit_matches_extent() {
        // Front orthographic view of a 1 m cube: 1 m tall on screen -> half height 0.5/keep
        // unless the width binds (aspect 1 here, width 1 m too).
        let pts = cube(0.5);
        let view = View {
            margin: 0.0,
            ..View::from_angles(0.0, 0.0).orthographic()
        };
        let cam = view.frame(&pts, 1.0);
        match cam.projection {
            CameraProjection::Orthographic { half_height } => {
                assert!((half_height - 0.5).abs() < 1e-12)
            }
            _ => panic!("not orthographic"),
        }
        for p in &pts {
            let q = cam.project(p).unwrap();
            assert!((q.x.abs() - 1.0).abs() < 1e-9 && (q.y.abs() - 1.0).abs() < 1e-9);
        }
    }
}
