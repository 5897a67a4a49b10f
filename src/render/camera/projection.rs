//! Projections: how the user asks for the scene to be projected ([`Projection`], framed to
//! the scene), and a placed camera's projection and matrices ([`Camera`],
//! [`CameraProjection`]), depth in `[0, 1]` as wgpu has it.

use nalgebra::{Matrix4, Point3, Vector3};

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
}
