//! The three lights of MoSculp's renderings and where they stand.
//!
//! An area light on each side of the picture (a square panel facing the scene, sampled at
//! 2x2 points in the shader) and a point light above. They are placed relative to the
//! camera and the scene's bounding sphere, so every view and every scene size is lit alike;
//! their falloff is normalised to the distance of the scene's centre.

use std::fmt;
use std::str::FromStr;

use nalgebra::{Point3, Vector3};

use super::camera::Camera;
use super::names::unknown;
use super::RenderError;

/// Which lights are on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Lights {
    /// The area light on the left of the picture (the key light, intensity 1).
    pub left: bool,
    /// The area light on the right of the picture (fill, intensity 0.6).
    pub right: bool,
    /// The point light above the scene (intensity 0.85).
    pub top: bool,
}

impl Default for Lights {
    /// All three on.
    fn default() -> Self {
        Lights::ALL
    }
}

impl Lights {
    /// All three lights.
    pub const ALL: Lights = Lights {
        left: true,
        right: true,
        top: true,
    };
    /// No lights (only the faint ambient light remains).
    pub const NONE: Lights = Lights {
        left: false,
        right: false,
        top: false,
    };

    /// Whether any light is on.
    pub fn any(self) -> bool {
        self.left || self.right || self.top
    }
}

impl FromStr for Lights {
    type Err = RenderError;

    /// Parses a comma-separated list of `left`, `right`, `top`, or `all` / `none`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let expected = "a comma-separated list of left, right, top; or all, none";
        let err = |word: &str| unknown("light", word, expected);
        let t = s.trim().to_ascii_lowercase();
        match t.as_str() {
            "all" => return Ok(Lights::ALL),
            "none" | "off" => return Ok(Lights::NONE),
            "" => return Err(err(s)),
            _ => {}
        }
        let mut lights = Lights::NONE;
        for word in t.split(',').map(str::trim) {
            match word {
                "left" => lights.left = true,
                "right" => lights.right = true,
                "top" => lights.top = true,
                _ => return Err(err(word)),
            }
        }
        Ok(lights)
    }
}

impl fmt::Display for Lights {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<&str> = [
            (self.left, "left"),
            (self.right, "right"),
            (self.top, "top"),
        ]
        .into_iter()
        .filter_map(|(on, n)| on.then_some(n))
        .collect();
        if names.is_empty() {
            f.write_str("none")
        } else {
            f.write_str(&names.join(","))
        }
    }
}

/// One placed light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedLight {
    /// Centre of the light, world metres.
    pub position: Point3<f64>,
    /// Half-extent vectors of the panel (zero for a point light), metres.
    pub half_u: Vector3<f64>,
    /// Second half-extent vector.
    pub half_v: Vector3<f64>,
    /// Intensity (0 when off).
    pub intensity: f64,
    /// Where the light's shadow camera looks.
    pub target: Point3<f64>,
    /// Up vector for the shadow camera.
    pub shadow_up: Vector3<f64>,
}

/// Places the left, right and top lights for a scene of this centre and radius seen by
/// `camera`. Lights that are off get intensity 0 but a valid placement.
pub fn place_lights(
    lights: Lights,
    centre: Point3<f64>,
    radius: f64,
    camera: &Camera,
) -> [PlacedLight; 3] {
    let z = Vector3::z();
    let right = Vector3::new(camera.right.x, camera.right.y, 0.0)
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::x);
    // Horizontal direction from the scene towards the camera (right x up = backwards).
    let toward = right.cross(&z);
    let r = radius;
    let panel = |pos: Point3<f64>, intensity: f64| {
        let to_centre = (centre - pos).normalize();
        let u = to_centre.cross(&z).normalize() * (0.6 * r);
        let v = u.cross(&to_centre).normalize() * (0.6 * r);
        PlacedLight {
            position: pos,
            half_u: u,
            half_v: v,
            intensity,
            target: centre,
            shadow_up: z,
        }
    };
    let on = |b: bool, i: f64| if b { i } else { 0.0 };
    let left = panel(
        centre - right * (2.4 * r) + toward * (1.6 * r) + z * (1.6 * r),
        on(lights.left, 1.0),
    );
    let rightl = panel(
        centre + right * (2.4 * r) + toward * (1.6 * r) + z * (1.6 * r),
        on(lights.right, 0.6),
    );
    let top = PlacedLight {
        position: centre + z * (3.0 * r) + toward * (0.4 * r),
        half_u: Vector3::zeros(),
        half_v: Vector3::zeros(),
        intensity: on(lights.top, 0.85),
        target: centre,
        shadow_up: toward,
    };
    [left, rightl, top]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::camera::View;

    #[test]
    fn lights_parse_any_combination() {
        assert_eq!(
            "left,top".parse::<Lights>().unwrap().to_string(),
            "left,top"
        );
        assert_eq!("ALL".parse::<Lights>().unwrap(), Lights::ALL);
        assert_eq!("none".parse::<Lights>().unwrap(), Lights::NONE);
        assert!(!Lights::NONE.any());
        let e = "left,bottom".parse::<Lights>().unwrap_err().to_string();
        assert!(e.contains("bottom") && e.contains("top"), "{e}");
        assert!("".parse::<Lights>().is_err());
    }

    #[test]
    fn lights_sit_left_right_and_above_in_the_picture() {
        let pts = vec![Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0)];
        for view in ["front", "side", "top", "three-quarter", "130,40"] {
            let cam = view.parse::<View>().unwrap().frame(&pts, 1.3);
            let c = Point3::new(0.5, 0.5, 0.5);
            let [l, r, t] = place_lights(Lights::ALL, c, 0.9, &cam);
            let side = |p: Point3<f64>| (p - c).dot(&cam.right);
            assert!(side(l.position) < 0.0 && side(r.position) > 0.0, "{view}");
            assert!(t.position.z > l.position.z && l.position.z > c.z, "{view}");
            // The side lights stand on the camera's side of the scene, the top one nearly
            // above it.
            let front = |p: Point3<f64>| (p - c).dot(&-cam.forward);
            assert!(front(l.position) > 0.0 && front(r.position) > 0.0, "{view}");
            let horizontal = Vector3::new(t.position.x - c.x, t.position.y - c.y, 0.0).norm();
            assert!(horizontal < 0.2 * (t.position.z - c.z), "{view}");
            // Panels face the centre: their half extents are perpendicular to the direction.
            for p in [l, r] {
                let d = (c - p.position).normalize();
                assert!(p.half_u.dot(&d).abs() < 1e-9 && p.half_v.dot(&d).abs() < 1e-9);
                assert!((p.half_u.norm() - 0.54).abs() < 1e-9);
            }
            assert_eq!(t.half_u, Vector3::zeros());
        }
        let cam = View::default().frame(&pts, 1.0);
        let off = place_lights(Lights::NONE, Point3::origin(), 1.0, &cam);
        assert!(off.iter().all(|l| l.intensity == 0.0));
    }
}
