//! Views and framing: where the camera looks from, and how far it stands so the scene fits.
//!
//! Directions are given by an azimuth about +Z and an elevation above the floor plane, in
//! radians. Azimuth 0 looks from the front, the camera on the -Y side (a BVH performer facing
//! the file's +Z faces world -Y); positive azimuth turns the camera towards +X, so
//! `azimuth = pi/2` looks from the +X side. The camera's direction from its target is
//! `(sin az cos el, -cos az cos el, sin el)`; its right is `(cos az, sin az, 0)`, so +Z is up
//! in the picture (and +Y in a top view).

use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::str::FromStr;

use nalgebra::{Matrix4, Point3, Vector3};

use super::RenderError;

/// Where the camera looks from.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum ViewDirection {
    /// Chosen from the scene: looking across its longest horizontal axis (a sequence of
    /// jumps is seen from the side), turned 30 degrees towards three-quarter, 20 degrees
    /// above the floor. Three-quarter where the footprint is round. The default.
    #[default]
    Auto,
    /// From the front (-Y side), 10 degrees above the floor.
    Front,
    /// From the +X side, 10 degrees above the floor.
    Side,
    /// From straight above, +Y up in the picture.
    Top,
    /// From front-right: azimuth 45 degrees, elevation 25 degrees.
    ThreeQuarter,
    /// Explicit angles, in radians (see the module doc).
    Angles {
        /// Azimuth about +Z from the front, radians.
        azimuth: f64,
        /// Elevation above the floor plane, radians, in `[-pi/2, pi/2]`.
        elevation: f64,
    },
}

/// How the scene is projected onto the picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Perspective with a vertical field of view, radians in `(0, pi)`.
    Perspective {
        /// Vertical field of view, radians.
        fov_y: f64,
    },
    /// Orthographic (parallel) projection; the extent comes from the framing.
    Orthographic,
}

impl Default for Projection {
    /// Perspective with a 30 degree vertical field of view.
    fn default() -> Self {
        Projection::Perspective {
            fov_y: 30f64.to_radians(),
        }
    }
}

/// A camera description that is framed to each scene: direction, projection, margin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Where the camera looks from. Default [`ViewDirection::Auto`].
    pub direction: ViewDirection,
    /// Projection. Default perspective, 30 degree vertical field of view.
    pub projection: Projection,
    /// Fraction of the picture's half-width and half-height left free around the scene,
    /// in `[0, 0.9]`. Default 0.08.
    pub margin: f64,
}

impl Default for View {
    fn default() -> Self {
        View {
            direction: ViewDirection::Auto,
            projection: Projection::default(),
            margin: 0.08,
        }
    }
}

impl View {
    /// The default view from another direction.
    pub fn from_direction(direction: ViewDirection) -> Self {
        View {
            direction,
            ..View::default()
        }
    }

    /// The default view from explicit angles (radians).
    pub fn from_angles(azimuth: f64, elevation: f64) -> Self {
        View::from_direction(ViewDirection::Angles { azimuth, elevation })
    }

    /// This view with an orthographic projection.
    pub fn orthographic(self) -> Self {
        View {
            projection: Projection::Orthographic,
            ..self
        }
    }

    /// Azimuth and elevation (radians) this view uses for a scene with these points.
    pub fn angles(&self, points: &[Point3<f64>]) -> (f64, f64) {
        let deg = f64::to_radians;
        match self.direction {
            ViewDirection::Auto => (auto_azimuth(points), deg(20.0)),
            ViewDirection::Front => (0.0, deg(10.0)),
            ViewDirection::Side => (FRAC_PI_2, deg(10.0)),
            ViewDirection::Top => (0.0, FRAC_PI_2),
            ViewDirection::ThreeQuarter => (deg(45.0), deg(25.0)),
            ViewDirection::Angles { azimuth, elevation } => (azimuth, elevation),
        }
    }

    /// Checks the numbers (finite angles, elevation within +-90 degrees, field of view,
    /// margin).
    ///
    /// # Errors
    /// [`RenderError::BadSetting`] naming the value.
    pub fn validate(&self) -> Result<(), RenderError> {
        if let ViewDirection::Angles { azimuth, elevation } = self.direction {
            if !azimuth.is_finite() || !elevation.is_finite() || elevation.abs() > FRAC_PI_2 {
                return Err(RenderError::BadSetting(format!(
                    "view angles ({azimuth}, {elevation}) rad: need finite values and an \
                     elevation within +-pi/2"
                )));
            }
        }
        if let Projection::Perspective { fov_y } = self.projection {
            if !(fov_y > 1e-3 && fov_y < 3.0) {
                return Err(RenderError::BadSetting(format!(
                    "field of view {fov_y} rad must be in (0.001, 3)"
                )));
            }
        }
        if !(0.0..=0.9).contains(&self.margin) {
            return Err(RenderError::BadSetting(format!(
                "view margin {} must be in [0, 0.9]",
                self.margin
            )));
        }
        Ok(())
    }

    /// The camera that shows all `points` from this view in a picture of `aspect` =
    /// width / height, centred, with the margin kept free.
    ///
    /// The fit is exact for perspective: the nearest distance at which every point projects
    /// inside the margin, with the camera shifted sideways to centre the picture.
    ///
    /// Precondition: `points` is non-empty and finite (the renderer checks).
    pub fn frame(&self, points: &[Point3<f64>], aspect: f64) -> Camera {
        let (az, el) = self.angles(points);
        let fit = Fit::new(points, az, el, self.projection, aspect, self.margin);
        fit.camera(fit.distance)
    }
}

impl FromStr for View {
    type Err = RenderError;

    /// Parses `auto`, `front`, `side`, `top`, `three-quarter` (or `threequarter`, `3/4`), or
    /// `AZIMUTH,ELEVATION` in degrees (`30,20`); an `:ortho` suffix makes it orthographic
    /// (`front:ortho`).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = || RenderError::Parse {
            what: "view",
            input: s.to_string(),
            expected: "auto, front, side, top, three-quarter, or AZIMUTH,ELEVATION in degrees \
                       (e.g. 30,20), optionally followed by :ortho"
                .to_string(),
        };
        let t = s.trim().to_ascii_lowercase();
        let (name, ortho) = match t.split_once(':') {
            Some((n, "ortho" | "orthographic")) => (n.trim().to_string(), true),
            Some(_) => return Err(err()),
            None => (t.clone(), false),
        };
        let direction = match name.as_str() {
            "auto" | "default" => ViewDirection::Auto,
            "front" => ViewDirection::Front,
            "side" => ViewDirection::Side,
            "top" => ViewDirection::Top,
            "three-quarter" | "threequarter" | "three_quarter" | "3/4" => {
                ViewDirection::ThreeQuarter
            }
            other => {
                let (a, e) = other.split_once(',').ok_or_else(err)?;
                let a: f64 = a.trim().parse().map_err(|_| err())?;
                let e: f64 = e.trim().parse().map_err(|_| err())?;
                if !a.is_finite() || !e.is_finite() || e.abs() > 90.0 {
                    return Err(err());
                }
                ViewDirection::Angles {
                    azimuth: a.to_radians(),
                    elevation: e.to_radians(),
                }
            }
        };
        let view = View::from_direction(direction);
        Ok(if ortho { view.orthographic() } else { view })
    }
}

impl fmt::Display for View {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.direction {
            ViewDirection::Auto => f.write_str("auto")?,
            ViewDirection::Front => f.write_str("front")?,
            ViewDirection::Side => f.write_str("side")?,
            ViewDirection::Top => f.write_str("top")?,
            ViewDirection::ThreeQuarter => f.write_str("three-quarter")?,
            ViewDirection::Angles { azimuth, elevation } => {
                write!(f, "{},{}", azimuth.to_degrees(), elevation.to_degrees())?
            }
        }
        if self.projection == Projection::Orthographic {
            f.write_str(":ortho")?;
        }
        Ok(())
    }
}

/// Azimuth across the longest horizontal axis of the points, turned 30 degrees; 45 degrees
/// where the footprint is round (principal axes within a factor 1.5 in spread).
fn auto_azimuth(points: &[Point3<f64>]) -> f64 {
    let n = points.len().max(1) as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p.x / n, y + p.y / n));
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p.x - mx, p.y - my);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    // Eigenvalues of the 2x2 covariance.
    let tr = sxx + syy;
    let det = sxx * syy - sxy * sxy;
    let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
    let (l1, l2) = (tr / 2.0 + disc, tr / 2.0 - disc);
    if l1 <= 1.5 * 1.5 * l2.max(0.0) || l1 <= 0.0 {
        return 45f64.to_radians();
    }
    // Principal axis angle, then the camera looks along the perpendicular from the -Y side.
    let axis = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (ax, ay) = (axis.cos(), axis.sin());
    // Perpendicular camera direction (horizontal) with a non-positive y (front side).
    let (mut px, mut py) = (-ay, ax);
    if py > 0.0 || (py == 0.0 && px < 0.0) {
        px = -px;
        py = -py;
    }
    let az = px.atan2(-py);
    az + 30f64.to_radians()
}

/// Camera basis for an azimuth and elevation: (right, up, forward), forward from the camera
/// to the target.
fn basis(az: f64, el: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let dir = Vector3::new(az.sin() * el.cos(), -az.cos() * el.cos(), el.sin());
    let forward = -dir;
    let right = Vector3::new(az.cos(), az.sin(), 0.0);
    let up = right.cross(&forward);
    (right, up, forward)
}

/// The projection of a framed [`Camera`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraProjection {
    /// Perspective with a vertical field of view in radians.
    Perspective {
        /// Vertical field of view, radians.
        fov_y: f64,
    },
    /// Orthographic with a half-height of the picture, in metres.
    Orthographic {
        /// Half the picture height, metres.
        half_height: f64,
    },
    /// Perspective with a frustum that need not be centred on the view axis, as a headset's
    /// eyes have: the angles of the picture's four edges from the axis, radians in
    /// `(-pi/2, pi/2)` (OpenXR's `XrFovf`), `left < right` and `down < up`. The camera's
    /// `aspect` is not used (the angles fix the shape); the picture should have the
    /// frustum's shape, `(tan right - tan left) / (tan up - tan down)`, for square pixels.
    OffAxis {
        /// Left edge, radians (negative when left of the axis).
        left: f64,
        /// Right edge, radians.
        right: f64,
        /// Top edge, radians.
        up: f64,
        /// Bottom edge, radians (negative when below the axis).
        down: f64,
    },
}

/// A framed camera: position, orthonormal basis, projection and depth range (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Camera position.
    pub eye: Point3<f64>,
    /// Unit vector to the right of the picture.
    pub right: Vector3<f64>,
    /// Unit vector up in the picture.
    pub up: Vector3<f64>,
    /// Unit viewing direction.
    pub forward: Vector3<f64>,
    /// Projection.
    pub projection: CameraProjection,
    /// Width / height of the picture (not used by [`CameraProjection::OffAxis`], whose
    /// angles give the shape).
    pub aspect: f64,
    /// Near clipping distance, metres.
    pub near: f64,
    /// Far clipping distance, metres.
    pub far: f64,
}

impl Camera {
    /// World to camera (right-handed, looking down camera -Z).
    pub fn view_matrix(&self) -> Matrix4<f64> {
        let e = self.eye.coords;
        let (r, u, f) = (self.right, self.up, self.forward);
        Matrix4::new(
            r.x,
            r.y,
            r.z,
            -r.dot(&e),
            u.x,
            u.y,
            u.z,
            -u.dot(&e),
            -f.x,
            -f.y,
            -f.z,
            f.dot(&e),
            0.0,
            0.0,
            0.0,
            1.0,
        )
    }

    /// Camera to clip space, depth in `[0, 1]` (wgpu's convention).
    pub fn projection_matrix(&self) -> Matrix4<f64> {
        let (n, f) = (self.near, self.far);
        match self.projection {
            CameraProjection::Perspective { fov_y } => {
                let u = (fov_y / 2.0).tan();
                let r = u * self.aspect;
                frustum(-r, r, u, -u, n, f)
            }
            CameraProjection::OffAxis {
                left,
                right,
                up,
                down,
            } => frustum(left.tan(), right.tan(), up.tan(), down.tan(), n, f),
            CameraProjection::Orthographic { half_height } => {
                let hw = half_height * self.aspect;
                Matrix4::new(
                    1.0 / hw,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    1.0 / half_height,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    1.0 / (n - f),
                    n / (n - f),
                    0.0,
                    0.0,
                    0.0,
                    1.0,
                )
            }
        }
    }

    /// World to clip space.
    pub fn view_proj(&self) -> Matrix4<f64> {
        self.projection_matrix() * self.view_matrix()
    }

    /// Where a world point lands in normalised device coordinates (x right, y up, both in
    /// `[-1, 1]` inside the picture) and its depth in `[0, 1]`; `None` behind the camera.
    pub fn project(&self, p: &Point3<f64>) -> Option<Point3<f64>> {
        let c = self.view_proj() * p.to_homogeneous();
        (c.w > 0.0).then(|| Point3::new(c.x / c.w, c.y / c.w, c.z / c.w))
    }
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
    pub(crate) fn new(
        points: &[Point3<f64>],
        az: f64,
        el: f64,
        projection: Projection,
        aspect: f64,
        margin: f64,
    ) -> Fit {
        let (right, up, forward) = basis(az, el);
        let (lo, hi) = bounds(points);
        let centre = nalgebra::center(&lo, &hi);
        let radius = points
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.0, f64::max)
            .max(1e-6);
        let keep = 1.0 - margin;
        let (mut depth_min, mut depth_max) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in points {
            let z = (p - centre).dot(&forward);
            depth_min = depth_min.min(z);
            depth_max = depth_max.max(z);
        }
        let mut fit = Fit {
            centre,
            right,
            up,
            forward,
            shift_right: 0.0,
            shift_up: 0.0,
            distance: 0.0,
            half_height: 0.0,
            depth_min,
            depth_max,
            radius,
            projection,
            aspect,
        };
        match projection {
            Projection::Perspective { fov_y } => {
                let ty = (fov_y / 2.0).tan() * keep;
                let tx = ty * aspect;
                let (mut a, mut b, mut c, mut d) = (
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                );
                for p in points {
                    let q = p - centre;
                    let (x, y, z) = (q.dot(&right), q.dot(&up), q.dot(&forward));
                    a = a.max(x / tx - z);
                    b = b.max(-x / tx - z);
                    c = c.max(y / ty - z);
                    d = d.max(-y / ty - z);
                }
                fit.shift_right = tx * (a - b) / 2.0;
                fit.shift_up = ty * (c - d) / 2.0;
                let (dx, dy) = ((a + b) / 2.0, (c + d) / 2.0);
                // Keep the nearest point at least a little in front of the camera.
                fit.distance = dx.max(dy).max(-depth_min + 0.05 * radius);
                // The axis that does not bind is seen from farther than its own fit: centre it
                // again at the final distance.
                if dx < fit.distance {
                    fit.shift_right = centre_at(points, centre, right, forward, fit.distance);
                }
                if dy < fit.distance {
                    fit.shift_up = centre_at(points, centre, up, forward, fit.distance);
                }
            }
            Projection::Orthographic => {
                let (mut x0, mut x1, mut y0, mut y1) = (
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                );
                for p in points {
                    let q = p - centre;
                    let (x, y) = (q.dot(&right), q.dot(&up));
                    x0 = x0.min(x);
                    x1 = x1.max(x);
                    y0 = y0.min(y);
                    y1 = y1.max(y);
                }
                fit.shift_right = (x0 + x1) / 2.0;
                fit.shift_up = (y0 + y1) / 2.0;
                let hh = ((y1 - y0) / 2.0).max((x1 - x0) / 2.0 / aspect);
                fit.half_height = (hh / keep).max(1e-6);
                fit.distance = -depth_min + 2.0 * radius;
            }
        }
        fit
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

/// Axis-aligned bounds of a non-empty point set.
pub(crate) fn bounds(points: &[Point3<f64>]) -> (Point3<f64>, Point3<f64>) {
    let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

/// The perspective projection of the frustum whose sides lie at the tangents `left < right`
/// and `down < up` of the view direction (one metre ahead), with depth `near..far` mapped to
/// `[0, 1]` (wgpu's convention).
fn frustum(left: f64, right: f64, up: f64, down: f64, near: f64, far: f64) -> Matrix4<f64> {
    let (l, r, u, d, n, f) = (left, right, up, down, near, far);
    Matrix4::new(
        2.0 / (r - l),
        0.0,
        (r + l) / (r - l),
        0.0,
        0.0,
        2.0 / (u - d),
        (u + d) / (u - d),
        0.0,
        0.0,
        0.0,
        f / (n - f),
        n * f / (n - f),
        0.0,
        0.0,
        -1.0,
        0.0,
    )
}

#[cfg(test)]
mod tests {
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
    fn off_axis_edges_land_on_the_picture_edges() {
        let (left, right, up, down) = (-0.9, 0.6, 0.7, -1.0);
        let cam = Camera {
            eye: Point3::new(1.0, 2.0, 3.0),
            right: Vector3::x(),
            up: Vector3::z(),
            forward: Vector3::y(),
            projection: CameraProjection::OffAxis {
                left,
                right,
                up,
                down,
            },
            aspect: 123.0, // unused
            near: 0.1,
            far: 50.0,
        };
        // A point at angle `a` right of the axis and `b` above it, 4 m ahead.
        let at = |a: f64, b: f64| {
            let p =
                cam.eye + 4.0 * (Vector3::y() + a.tan() * Vector3::x() + b.tan() * Vector3::z());
            cam.project(&p).unwrap()
        };
        let (tl, tr, tu, td) = (left.tan(), right.tan(), up.tan(), down.tan());
        for (p, x, y) in [
            (at(left, up), -1.0, 1.0),
            (at(right, down), 1.0, -1.0),
            // The view axis lands off the middle, toward the narrower sides.
            (at(0.0, 0.0), -(tr + tl) / (tr - tl), -(tu + td) / (tu - td)),
        ] {
            assert!((p.x - x).abs() < 1e-12 && (p.y - y).abs() < 1e-12, "{p:?}");
            assert!(p.z > 0.0 && p.z < 1.0);
        }
        // Symmetric angles give the symmetric perspective.
        let sym = Camera {
            projection: CameraProjection::OffAxis {
                left: -0.5,
                right: 0.5,
                up: 0.5,
                down: -0.5,
            },
            ..cam
        };
        let per = Camera {
            projection: CameraProjection::Perspective { fov_y: 1.0 },
            aspect: 1.0,
            ..cam
        };
        let d = sym.projection_matrix() - per.projection_matrix();
        assert!(d.abs().max() < 1e-12);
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

    #[test]
    fn view_strings_parse_and_reject() {
        assert_eq!(
            "front".parse::<View>().unwrap().direction,
            ViewDirection::Front
        );
        assert_eq!(
            "Three-Quarter".parse::<View>().unwrap().direction,
            ViewDirection::ThreeQuarter
        );
        let v: View = "30, -20:ortho".parse().unwrap();
        assert_eq!(v.projection, Projection::Orthographic);
        match v.direction {
            ViewDirection::Angles { azimuth, elevation } => {
                assert!((azimuth - 30f64.to_radians()).abs() < 1e-12);
                assert!((elevation + 20f64.to_radians()).abs() < 1e-12);
            }
            d => panic!("{d:?}"),
        }
        for bad in [
            "backside",
            "30",
            "30,abc",
            "10,95",
            "top:fisheye",
            "nan,0",
            "",
        ] {
            let e = bad.parse::<View>().unwrap_err();
            assert!(e.to_string().contains("three-quarter"), "{bad}: {e}");
        }
        // Display round-trips.
        for s in ["top", "side:ortho", "three-quarter"] {
            assert_eq!(s.parse::<View>().unwrap().to_string(), s);
        }
    }

    #[test]
    fn auto_view_looks_across_a_long_scene() {
        // A scene long along X: the camera should look roughly along Y (across the long axis),
        // turned 30 degrees.
        let pts: Vec<_> = (0..100)
            .map(|i| Point3::new(i as f64 * 0.1, (i % 3) as f64 * 0.05, (i % 7) as f64 * 0.1))
            .collect();
        let az = auto_azimuth(&pts);
        assert!((az - 30f64.to_radians()).abs() < 0.05, "{az}");
        // Long along Y: camera from the +X or -X side, i.e. +-90 degrees, plus 30.
        let pts_y: Vec<_> = pts.iter().map(|p| Point3::new(p.y, p.x, p.z)).collect();
        let az = auto_azimuth(&pts_y);
        let base = az - 30f64.to_radians();
        assert!((base.abs() - FRAC_PI_2).abs() < 0.05, "{az}");
    }

    #[test]
    fn bad_view_numbers_are_rejected() {
        assert!(View::default().validate().is_ok());
        assert!(View::from_angles(0.0, 2.0).validate().is_err());
        assert!(View::from_angles(f64::NAN, 0.0).validate().is_err());
        let v = View {
            projection: Projection::Perspective { fov_y: 0.0 },
            ..View::default()
        };
        assert!(v.validate().is_err());
    }
}
