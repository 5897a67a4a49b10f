//! Length units and up axes of motion files: parsing the `--units` / `--up` words, and
//! detecting both from the rest skeleton when the user gives none.
//!
//! # Detection rule
//!
//! BVH files carry no unit. The reader measures the rest skeleton (all channels zero, so
//! each joint sits at the sum of the offsets above it) in file units:
//!
//! - **Up axis**: let `ey` and `ez` be the extents (max - min) of the rest joint positions along
//!   file Y and Z. The file is Z-up when `ez > 1.5 * ey`; otherwise Y-up (the BVH convention).
//! - **Unit**: the *implied standing height* `h` is the extent of the rest positions along the
//!   up axis. When the skeleton is not upright (`h` below a quarter of its largest extent along
//!   any axis), its largest extent is used instead. The unit chosen is the one among metres,
//!   centimetres, millimetres, inches and CMU units (1/0.45 inch) for which `h` in metres is
//!   closest to 1.7 m in log scale (`|ln(h * metres_per_unit / 1.7)|` smallest). A skeleton with
//!   no extent at all is taken to be in metres.
//!
//! With this rule the boundaries fall at implied heights of 44.9 file units between CMU units
//! and inches, 106.7 between inches and centimetres, and 537.6 between centimetres and
//! millimetres; the CMU clips (about 25 units tall) come out as CMU units, a 170 cm skeleton
//! as centimetres, a 67 inch one as inches and a 1.75 m one as metres.

use std::fmt;
use std::str::FromStr;

use nalgebra::Vector3;

use super::{LengthUnit, MotionError, Skeleton, UpAxis};
use crate::units::is_positive_finite;

/// The standing height, in metres, that unit detection aims for.
pub const TYPICAL_HEIGHT_M: f64 = 1.7;

impl LengthUnit {
    /// Every unit, in the order detection considers them.
    pub const ALL: [LengthUnit; 5] = [
        LengthUnit::Metre,
        LengthUnit::Centimetre,
        LengthUnit::Millimetre,
        LengthUnit::Inch,
        LengthUnit::Cmu,
    ];

    /// The short word used on the command line and in reports: "m", "cm", "mm", "in", "cmu".
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Metre => "m",
            LengthUnit::Centimetre => "cm",
            LengthUnit::Millimetre => "mm",
            LengthUnit::Inch => "in",
            LengthUnit::Cmu => "cmu",
        }
    }
}

/// `Display` as the short command-line word (`symbol()`), for the unit and axis types.
macro_rules! display_as_symbol {
    ($($t:ty),*) => {$(
        impl fmt::Display for $t {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.symbol())
            }
        }
    )*};
}

display_as_symbol!(LengthUnit, UpAxis);

impl FromStr for LengthUnit {
    type Err = MotionError;

    /// Parses "m", "cm", "mm", "in", "cmu" (case-insensitive; long forms such as "metres",
    /// "centimeters", "inch" are accepted too).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let w = s.trim().to_ascii_lowercase();
        Ok(match w.as_str() {
            "m" | "metre" | "metres" | "meter" | "meters" => LengthUnit::Metre,
            "cm" | "centimetre" | "centimetres" | "centimeter" | "centimeters" => {
                LengthUnit::Centimetre
            }
            "mm" | "millimetre" | "millimetres" | "millimeter" | "millimeters" => {
                LengthUnit::Millimetre
            }
            "in" | "inch" | "inches" | "\"" => LengthUnit::Inch,
            "cmu" => LengthUnit::Cmu,
            _ => {
                return Err(MotionError::UnknownUnit {
                    word: s.to_string(),
                })
            }
        })
    }
}

impl UpAxis {
    /// The short word used on the command line: "y" or "z".
    pub fn symbol(self) -> &'static str {
        match self {
            UpAxis::Y => "y",
            UpAxis::Z => "z",
        }
    }

    /// Maps a vector in file axes to world axes (+Z up): `(x, y, z) -> (x, -z, y)` for Y-up
    /// files, unchanged for Z-up files. A proper rotation (no mirroring).
    pub fn to_world(self, v: Vector3<f64>) -> Vector3<f64> {
        match self {
            UpAxis::Y => Vector3::new(v.x, -v.z, v.y),
            UpAxis::Z => v,
        }
    }

    /// Inverse of [`UpAxis::to_world`]: world axes back to file axes.
    pub fn to_file(self, v: Vector3<f64>) -> Vector3<f64> {
        match self {
            UpAxis::Y => Vector3::new(v.x, v.z, -v.y),
            UpAxis::Z => v,
        }
    }
}

impl FromStr for UpAxis {
    type Err = MotionError;

    /// Parses "y" or "z" (case-insensitive; "+y", "y-up" and "yup" are accepted too).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let w = s.trim().to_ascii_lowercase();
        let w = w.trim_start_matches('+');
        let w = w.trim_end_matches("up").trim_end_matches(['-', '_']);
        match w {
            "y" => Ok(UpAxis::Y),
            "z" => Ok(UpAxis::Z),
            _ => Err(MotionError::UnknownUpAxis {
                word: s.to_string(),
            }),
        }
    }
}

/// Rest positions of every joint in file units and file axes: the sum of the offsets from the
/// root, with all channels zero.
pub fn rest_positions_file(skeleton: &Skeleton) -> Vec<Vector3<f64>> {
    let mut out: Vec<Vector3<f64>> = Vec::with_capacity(skeleton.joints.len());
    for joint in &skeleton.joints {
        let base = joint
            .parent
            .and_then(|p| out.get(p).copied())
            .unwrap_or_else(Vector3::zeros);
        out.push(base + joint.offset);
    }
    out
}

/// Extents (max - min per axis) of the rest joint positions, in file units and axes.
pub fn rest_extents(skeleton: &Skeleton) -> Vector3<f64> {
    let rest = rest_positions_file(skeleton);
    let Some(first) = rest.first() else {
        return Vector3::zeros();
    };
    let (mut lo, mut hi) = (*first, *first);
    for p in &rest {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    hi - lo
}

/// Detects the up axis of a skeleton by the rule in the [module docs](self): Z when the rest
/// skeleton extends more than 1.5 times as far along Z as along Y, otherwise Y.
pub fn detect_up_axis(skeleton: &Skeleton) -> UpAxis {
    let e = rest_extents(skeleton);
    if e.z > 1.5 * e.y {
        UpAxis::Z
    } else {
        UpAxis::Y
    }
}

/// The implied standing height of the rest skeleton in file units (see the
/// [module docs](self)): the extent along `up`, or the largest extent when the skeleton is not
/// upright.
pub fn implied_height(skeleton: &Skeleton, up: UpAxis) -> f64 {
    let e = rest_extents(skeleton);
    let along_up = match up {
        UpAxis::Y => e.y,
        UpAxis::Z => e.z,
    };
    let largest = e.max();
    if along_up < 0.25 * largest {
        largest
    } else {
        along_up
    }
}

/// Detects the length unit of a skeleton by the rule in the [module docs](self).
pub fn detect_unit(skeleton: &Skeleton, up: UpAxis) -> LengthUnit {
    unit_for_height(implied_height(skeleton, up))
}

/// The unit for which a standing height of `height` file units is closest to 1.7 m in log
/// scale; metres when `height` is not a positive finite number.
pub fn unit_for_height(height: f64) -> LengthUnit {
    if !is_positive_finite(height) {
        return LengthUnit::Metre;
    }
    let score = |u: &LengthUnit| (height * u.metres() / TYPICAL_HEIGHT_M).ln().abs();
    // the first of equally good units, as ALL orders them (metres first)
    LengthUnit::ALL
        .into_iter()
        .min_by(|a, b| score(a).total_cmp(&score(b)))
        .unwrap_or(LengthUnit::Metre)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_unit_words() {
        assert_eq!("m".parse::<LengthUnit>().unwrap(), LengthUnit::Metre);
        assert_eq!("CM".parse::<LengthUnit>().unwrap(), LengthUnit::Centimetre);
        assert_eq!("mm".parse::<LengthUnit>().unwrap(), LengthUnit::Millimetre);
        assert_eq!(" inches ".parse::<LengthUnit>().unwrap(), LengthUnit::Inch);
        assert_eq!("cmu".parse::<LengthUnit>().unwrap(), LengthUnit::Cmu);
        let err = "feet".parse::<LengthUnit>().unwrap_err().to_string();
        assert!(err.contains("feet") && err.contains("cmu"), "{err}");
        for u in LengthUnit::ALL {
            assert_eq!(u.symbol().parse::<LengthUnit>().unwrap(), u);
        }
    }

    #[test]
    fn parses_up_words() {
        assert_eq!("Y".parse::<UpAxis>().unwrap(), UpAxis::Y);
        assert_eq!("z-up".parse::<UpAxis>().unwrap(), UpAxis::Z);
        assert_eq!("+z".parse::<UpAxis>().unwrap(), UpAxis::Z);
        assert!("x".parse::<UpAxis>().is_err());
    }

    #[test]
    fn world_mapping_is_a_rotation_about_x() {
        let v = Vector3::new(1.0, 2.0, 3.0);
        assert_eq!(UpAxis::Y.to_world(v), Vector3::new(1.0, -3.0, 2.0));
        assert_eq!(UpAxis::Y.to_file(UpAxis::Y.to_world(v)), v);
        // file up (+Y) becomes world up (+Z); file forward (+Z) becomes world -Y
        assert_eq!(UpAxis::Y.to_world(Vector3::y()), Vector3::z());
        assert_eq!(UpAxis::Z.to_world(v), v);
    }

    #[test]
    fn unit_boundaries_follow_the_log_rule() {
        // geometric means of neighbouring implied heights
        let b_cmu_in = TYPICAL_HEIGHT_M / (LengthUnit::Cmu.metres() * 0.0254).sqrt();
        let b_in_cm = TYPICAL_HEIGHT_M / (0.0254f64 * 0.01).sqrt();
        let b_cm_mm = TYPICAL_HEIGHT_M / (0.01f64 * 0.001).sqrt();
        assert!((b_cmu_in - 44.9).abs() < 0.1, "{b_cmu_in}");
        assert!((b_in_cm - 106.7).abs() < 0.1, "{b_in_cm}");
        assert!((b_cm_mm - 537.6).abs() < 0.1, "{b_cm_mm}");
        assert_eq!(unit_for_height(1.75), LengthUnit::Metre);
        assert_eq!(unit_for_height(25.0), LengthUnit::Cmu);
        assert_eq!(unit_for_height(44.0), LengthUnit::Cmu);
        assert_eq!(unit_for_height(46.0), LengthUnit::Inch);
        assert_eq!(unit_for_height(67.0), LengthUnit::Inch);
        assert_eq!(unit_for_height(170.0), LengthUnit::Centimetre);
        assert_eq!(unit_for_height(1700.0), LengthUnit::Millimetre);
        assert_eq!(unit_for_height(0.0), LengthUnit::Metre);
        assert_eq!(unit_for_height(f64::NAN), LengthUnit::Metre);
    }
}
