//! The camera a cue picture is drawn for: a direction (azimuth and elevation, the renderer's
//! convention: azimuth about +Z from the front, the -Y side) and an orthographic projection
//! onto the picture plane. Arrows are built to face it. The automatic camera looks side-on
//! at the body's main travel (from the side it faces), or three-quarter at a body that stays
//! in place, 15 degrees above the floor.

use nalgebra::{Point3, Vector3};

/// A view direction with its picture axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CueCamera {
    /// Azimuth, radians.
    pub azimuth: f64,
    /// Elevation above the floor, radians.
    pub elevation: f64,
    /// Unit direction from the camera into the scene.
    pub view: Vector3<f64>,
    /// Unit vector to the right of the picture.
    pub right: Vector3<f64>,
    /// Unit vector up in the picture.
    pub up: Vector3<f64>,
}

impl CueCamera {
    /// The camera at `azimuth` and `elevation` (radians; elevation within +-pi/2).
    pub fn from_angles(azimuth: f64, elevation: f64) -> CueCamera {
        let (sa, ca) = azimuth.sin_cos();
        let (se, ce) = elevation.sin_cos();
        let eye = Vector3::new(sa * ce, -ca * ce, se);
        let right = Vector3::new(ca, sa, 0.0);
        let up = right.cross(&(-eye)).normalize();
        CueCamera {
            azimuth,
            elevation,
            view: -eye,
            right,
            up: if up.z < 0.0 { -up } else { up },
        }
    }

    /// The automatic camera: side-on to `travel` (a unit horizontal direction) on the side
    /// the body `facing` turns to, or three-quarter to `facing` without travel.
    pub fn auto(travel: Option<Vector3<f64>>, facing: &Vector3<f64>) -> CueCamera {
        let eye = match travel {
            Some(t) => {
                let across = Vector3::new(-t.y, t.x, 0.0);
                if across.dot(facing) >= 0.0 {
                    across
                } else {
                    -across
                }
            }
            None => {
                let (s, c) = 30f64.to_radians().sin_cos();
                Vector3::new(
                    facing.x * c - facing.y * s,
                    facing.x * s + facing.y * c,
                    0.0,
                )
            }
        };
        CueCamera::from_angles(eye.x.atan2(-eye.y), 15f64.to_radians())
    }

    /// The picture coordinates of `p` (metres along `right` and `up`) and its depth (metres
    /// along the view).
    pub fn project(&self, p: &Point3<f64>) -> (f64, f64, f64) {
        (
            p.coords.dot(&self.right),
            p.coords.dot(&self.up),
            p.coords.dot(&self.view),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_auto_camera_looks_across_the_travel() {
        let cam = CueCamera::auto(Some(Vector3::x()), &-Vector3::y());
        assert!(cam.view.x.abs() < 1e-12, "{}", cam.view);
        assert!(
            cam.view.y > 0.9,
            "it looks from the front (-Y): {}",
            cam.view
        );
        assert!((cam.right.dot(&cam.up)).abs() < 1e-12);
        assert!((cam.up.dot(&cam.view)).abs() < 1e-12);
        let front = CueCamera::from_angles(0.0, 0.0);
        assert!((front.view - Vector3::y()).norm() < 1e-12);
        assert!((front.right - Vector3::x()).norm() < 1e-12);
        assert!((front.up - Vector3::z()).norm() < 1e-12);
    }
}
