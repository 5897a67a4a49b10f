//! A skeleton map file (`--map map.toml`): overrides of the detected length unit, up axis and
//! body-part joints, for skeletons that the structural and name rules map wrongly.
//!
//! ```toml
//! units = "cm"                              # m, cm, mm, in or cmu
//! up = "z"                                  # y or z
//!
//! [parts]                                   # part slug = [start joint, end joint]
//! head = ["Neck", "Neck End"]
//! left-hand = ["LeftLowerArm End", "LeftLowerArm End"]
//! ```
//!
//! Joints are found by [`Skeleton::find_joint`] (exact, case-insensitive, then normalised name).
//! Every error names the file and the line.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use super::{BodyPart, Bone, LengthUnit, Skeleton, UpAxis};

/// A map file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum MapFileError {
    /// Bad TOML, an unknown key, an unknown unit, axis, part or joint.
    #[error("{file}, line {line}: {message}")]
    Bad {
        /// The map file as named.
        file: String,
        /// 1-based line of the offending text.
        line: usize,
        /// What is wrong there.
        message: String,
    },
}

/// The overrides a map file gives (absent keys leave the detected values).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MapOverrides {
    /// The length unit, with the line that gives it.
    pub unit: Option<(LengthUnit, usize)>,
    /// The up axis, with the line that gives it.
    pub up: Option<(UpAxis, usize)>,
    /// Bones of parts, in the file's order.
    pub bones: Vec<Bone>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMap {
    units: Option<Spanned<String>>,
    up: Option<Spanned<String>>,
    #[serde(default)]
    parts: BTreeMap<Spanned<String>, Spanned<Vec<String>>>,
}

/// A word of the file and the byte offset where it stands.
fn word(w: &Spanned<String>) -> (&str, usize) {
    (w.get_ref().as_str(), w.span().start)
}

/// 1-based line of byte `offset` of `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Parses a map file's `text` against `skeleton`; `file` names it in errors.
///
/// # Errors
/// [`MapFileError::Bad`] naming the line, for bad TOML, unknown keys, units, axes, parts and
/// joints, and parts not given as two joint names.
pub fn parse_map_file(
    text: &str,
    file: &str,
    skeleton: &Skeleton,
) -> Result<MapOverrides, MapFileError> {
    let bad = |offset: usize, message: String| MapFileError::Bad {
        file: file.to_string(),
        line: line_of(text, offset),
        message,
    };
    let raw: RawMap = toml::from_str(text).map_err(|e| {
        let offset = e.span().map_or(0, |s| s.start);
        bad(offset, e.message().trim().to_string())
    })?;
    let mut out = MapOverrides::default();
    if let Some((w, at)) = raw.units.as_ref().map(word) {
        let unit = w
            .parse::<LengthUnit>()
            .map_err(|e| bad(at, e.to_string()))?;
        out.unit = Some((unit, line_of(text, at)));
    }
    if let Some((w, at)) = raw.up.as_ref().map(word) {
        let up = w.parse::<UpAxis>().map_err(|e| bad(at, e.to_string()))?;
        out.up = Some((up, line_of(text, at)));
    }
    let mut parts: Vec<_> = raw.parts.iter().collect();
    parts.sort_by_key(|(k, _)| k.span().start);
    for (key, joints) in parts {
        let part = BodyPart::from_slug(key.get_ref()).ok_or_else(|| {
            let all: Vec<&str> = BodyPart::ALL.iter().map(|p| p.slug()).collect();
            let message = format!(
                "unknown part '{}'; parts are {}",
                key.get_ref(),
                all.join(", ")
            );
            bad(key.span().start, message)
        })?;
        let at = joints.span().start;
        let [start, end] = joints.get_ref().as_slice() else {
            return Err(bad(at, format!("{part}: give [start joint, end joint]")));
        };
        let find = |name: &str| {
            skeleton
                .find_joint(name)
                .ok_or_else(|| bad(at, format!("{part}: no joint called '{name}'")))
        };
        out.bones.push(Bone {
            part,
            start: find(start)?,
            end: find(end)?,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::default_motion;

    #[test]
    fn reads_units_up_and_parts() {
        let m = default_motion();
        let text = "units = \"cm\"\nup = \"z\"\n\n[parts]\nhead = [\"Neck1\", \"Head End\"]\n";
        let o = parse_map_file(text, "map.toml", m.skeleton()).unwrap();
        assert_eq!(o.unit, Some((LengthUnit::Centimetre, 1)));
        assert_eq!(o.up, Some((UpAxis::Z, 2)));
        let names = m.skeleton().joint_names();
        let b = o.bones[0];
        assert_eq!(
            (b.part, names[b.start], names[b.end]),
            (BodyPart::Head, "Neck1", "Head End")
        );
    }

    #[test]
    fn errors_name_the_file_and_line() {
        let m = default_motion();
        let err = |text: &str| {
            parse_map_file(text, "map.toml", m.skeleton())
                .unwrap_err()
                .to_string()
        };
        let e = err("up = \"y\"\n[parts]\nhead = [\"Neck1\", \"Nose\"]\n");
        assert!(
            e.starts_with("map.toml, line 3:") && e.contains("'Nose'"),
            "{e}"
        );
        let e = err("[parts]\n\nelbow = [\"LeftArm\", \"LeftForeArm\"]\n");
        assert!(
            e.starts_with("map.toml, line 3:") && e.contains("'elbow'"),
            "{e}"
        );
        let e = err("units = \"furlong\"\n");
        assert!(e.starts_with("map.toml, line 1:"), "{e}");
        let e = err("\nscale = 2\n");
        assert!(e.starts_with("map.toml, line 2:"), "{e}");
        let e = err("[parts]\nhead = [\"Head\"]\n");
        assert!(e.starts_with("map.toml, line 2:"), "{e}");
    }
}
