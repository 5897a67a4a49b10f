//! Views as the user gives them: a direction (named, automatic or by angles), a projection
//! and a margin; parsed from and written as text, checked, and framed to a scene's points.
//! Angles and directions follow the conventions of [`super`].

use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::str::FromStr;

use nalgebra::Point3;

use super::framing::Fit;
use super::projection::{Camera, Projection};
use crate::render::names::unknown;
use crate::render::RenderError;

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
        let expected = "auto, front, side, top, three-quarter, or AZIMUTH,ELEVATION in degrees \
                        (e.g. 30,20), optionally followed by :ortho";
        let err = || unknown("view", s, expected);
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

#[cfg(test)]
mod tests {
    use super::*;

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
