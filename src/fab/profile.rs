//! Printer profiles: what a printer can build, read from TOML and validated on load.
//!
//! A profile is one TOML file in `printer_profiles/` (all lengths in millimetres). The files
//! shipped with the crate are embedded in the binary, so [`Profile::load`] works anywhere;
//! a path to another file is read from disk. Unknown keys are errors (so a typo cannot pass
//! silently), and every value is checked: sizes positive and finite, layer range ordered,
//! walls and features smaller than the tray.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;

/// The profiles shipped with the crate: `(name, file name, TOML text)`.
const BUILTIN: [(&str, &str, &str); 3] = [
    (
        "j750",
        "j750.toml",
        include_str!("../../printer_profiles/j750.toml"),
    ),
    (
        "prusa_mk4",
        "prusa_mk4.toml",
        include_str!("../../printer_profiles/prusa_mk4.toml"),
    ),
    (
        "form3",
        "form3.toml",
        include_str!("../../printer_profiles/form3.toml"),
    ),
];

/// How a printer builds parts; decides defaults such as whether floating parts go on a base.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Technology {
    /// Material jetting with a dissolvable support (Stratasys PolyJet).
    Polyjet,
    /// Fused deposition of a filament through a nozzle.
    Fdm,
    /// Vat photopolymerisation (stereolithography).
    Sla,
}

/// What colour the printer can put on a part.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ColourCapability {
    /// Full colour per vertex/texture (PolyJet CMYK + white + clear).
    Full,
    /// One material colour per print.
    Single,
}

/// A file format a printer's software accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FileFormat {
    /// 3D Manufacturing Format (carries colour and units).
    #[serde(rename = "3mf")]
    ThreeMf,
    /// Binary STL (geometry only, no colour, no units).
    Stl,
    /// Wavefront OBJ.
    Obj,
    /// Binary glTF.
    Glb,
}

/// A printer: its build volume and the smallest things it builds reliably.
///
/// All lengths are **millimetres**. Construct with [`Profile::load`], [`Profile::builtin`]
/// or [`Profile::from_toml`], which validate every field.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Profile {
    /// Human-readable printer name (`"Stratasys J750"`).
    pub name: String,
    /// How the printer builds.
    pub technology: Technology,
    /// Build tray `[x, y, z]` in mm: width, depth, and maximum height.
    pub tray_mm: [f64; 3],
    /// Thinnest layer, mm.
    pub layer_min_mm: f64,
    /// Thickest layer, mm (at least `layer_min_mm`).
    pub layer_max_mm: f64,
    /// Recommended minimum wall thickness, mm; thinner walls are thickened by `prepare`.
    pub min_wall_mm: f64,
    /// Smallest detail the printer resolves (pin diameter, strut thickness), mm.
    pub min_feature_mm: f64,
    /// Minimum emboss height / deboss depth for legible surface detail, mm.
    pub emboss_mm: f64,
    /// Gap needed between surfaces that must not fuse, mm.
    pub clearance_mm: f64,
    /// Dimensional tolerance (plus or minus), mm.
    pub tolerance_mm: f64,
    /// Nozzle diameter for FDM printers, mm; absent for others.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nozzle_mm: Option<f64>,
    /// Colour capability.
    pub colour: ColourCapability,
    /// Accepted file formats, preferred first (never empty).
    pub formats: Vec<FileFormat>,
    /// Whether parts must stand on a flat face (FDM beds without supports).
    pub needs_flat_base: bool,
}

/// Why a profile could not be loaded. Each variant names the file (or `builtin:NAME`).
#[derive(Debug, thiserror::Error)]
pub enum ProfileError {
    /// The name is neither a built-in profile nor a readable file.
    #[error("no printer profile named `{name}` (built-in: {builtins}) and no file at that path")]
    UnknownName {
        /// What was asked for.
        name: String,
        /// The built-in names, comma-separated.
        builtins: String,
    },
    /// The file exists but could not be read.
    #[error("{file}: cannot read printer profile: {source}")]
    Io {
        /// The file.
        file: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The TOML does not parse or does not match the profile's keys (unknown or missing key,
    /// wrong type). The message carries the line and column.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A value is out of range.
    #[error("{file}{}: `{key}` {reason}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Invalid {
        /// The file.
        file: String,
        /// The 1-based line of the key, where found.
        line: Option<usize>,
        /// The offending key (`tray_mm`, `layer_min_mm`...).
        key: &'static str,
        /// What is wrong, with the value.
        reason: String,
    },
}

impl Profile {
    /// The names of the built-in profiles (`"j750"`, `"prusa_mk4"`, `"form3"`), J750 first.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN.iter().map(|(n, _, _)| *n).collect()
    }

    /// A built-in profile by name (case-insensitive; `"j750.toml"` also accepted).
    ///
    /// # Errors
    /// [`ProfileError::UnknownName`] when there is no such built-in profile; other variants
    /// only if an embedded file were invalid (a bug the tests catch).
    pub fn builtin(name: &str) -> Result<Profile, ProfileError> {
        let key = name.trim().to_ascii_lowercase();
        let key = key.strip_suffix(".toml").unwrap_or(&key);
        match BUILTIN.iter().find(|(n, _, _)| *n == key) {
            Some((n, _, text)) => Profile::from_toml(text, &format!("builtin:{n}")),
            None => Err(ProfileError::UnknownName {
                name: name.to_string(),
                builtins: Profile::builtin_names().join(", "),
            }),
        }
    }

    /// Loads a profile by built-in name (`"j750"`) or from a TOML file path.
    ///
    /// A built-in name wins over a file of the same name in the current folder; anything with
    /// a path separator or a `.toml` that is an existing file is read from disk.
    ///
    /// # Errors
    /// [`ProfileError`]: unknown name, unreadable file, bad TOML, or a value out of range
    /// (the error names the key and file).
    pub fn load(name_or_path: &str) -> Result<Profile, ProfileError> {
        let path = Path::new(name_or_path);
        let is_file = path.is_file();
        if name_or_path.contains(['/', '\\']) {
            if !is_file {
                return Profile::builtin(name_or_path);
            }
        } else {
            match Profile::builtin(name_or_path) {
                Err(ProfileError::UnknownName { .. }) if is_file => {}
                result => return result,
            }
        }
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ProfileError::Io {
            file: file.clone(),
            source,
        })?;
        Profile::from_toml(&text, &file)
    }

    /// Parses and validates a profile from TOML text; `file` names it in errors.
    ///
    /// # Errors
    /// [`ProfileError::Parse`] for bad TOML or unknown/missing keys, [`ProfileError::Invalid`]
    /// for values out of range.
    pub fn from_toml(text: &str, file: &str) -> Result<Profile, ProfileError> {
        let profile: Profile = toml::from_str(text).map_err(|e| ProfileError::Parse {
            file: file.to_string(),
            message: parse_message(text, &e),
        })?;
        profile
            .validate()
            .map_err(|(key, reason)| ProfileError::Invalid {
                file: file.to_string(),
                line: key_line(text, key),
                key,
                reason,
            })?;
        Ok(profile)
    }

    /// Checks every value; returns the first offending key and why.
    fn validate(&self) -> Result<(), (&'static str, String)> {
        fn positive(key: &'static str, v: f64) -> Result<(), (&'static str, String)> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((key, format!("must be a positive length in mm, got {v}")))
            }
        }
        if self.name.trim().is_empty() {
            return Err(("name", "must not be empty".into()));
        }
        for (i, v) in self.tray_mm.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                return Err((
                    "tray_mm",
                    format!(
                        "must be three positive lengths in mm, got {v} for {}",
                        ["x", "y", "z"][i]
                    ),
                ));
            }
        }
        positive("layer_min_mm", self.layer_min_mm)?;
        positive("layer_max_mm", self.layer_max_mm)?;
        if self.layer_min_mm > self.layer_max_mm {
            return Err((
                "layer_min_mm",
                format!(
                    "({} mm) is larger than layer_max_mm ({} mm)",
                    self.layer_min_mm, self.layer_max_mm
                ),
            ));
        }
        positive("min_wall_mm", self.min_wall_mm)?;
        positive("min_feature_mm", self.min_feature_mm)?;
        positive("emboss_mm", self.emboss_mm)?;
        positive("clearance_mm", self.clearance_mm)?;
        if !(self.tolerance_mm.is_finite() && self.tolerance_mm >= 0.0) {
            return Err((
                "tolerance_mm",
                format!("must be a length >= 0 in mm, got {}", self.tolerance_mm),
            ));
        }
        if let Some(n) = self.nozzle_mm {
            positive("nozzle_mm", n)?;
        }
        let smallest = self.tray_mm.iter().copied().fold(f64::INFINITY, f64::min);
        for (key, v) in [
            ("min_wall_mm", self.min_wall_mm),
            ("min_feature_mm", self.min_feature_mm),
            ("layer_max_mm", self.layer_max_mm),
        ] {
            if v >= smallest {
                return Err((
                    key,
                    format!(
                        "({v} mm) is not smaller than the tray's smallest side ({smallest} mm)"
                    ),
                ));
            }
        }
        if self.formats.is_empty() {
            return Err(("formats", "must list at least one file format".into()));
        }
        Ok(())
    }

    /// The tray as a vector `[x, y, z]` in mm.
    pub fn tray(&self) -> nalgebra::Vector3<f64> {
        nalgebra::Vector3::from(self.tray_mm)
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y, z] = self.tray_mm;
        write!(
            f,
            "{} ({:?}): tray {x} x {y} x {z} mm, layers {}-{} mm, min wall {} mm, min feature {} mm, {} colour",
            self.name,
            self.technology,
            self.layer_min_mm,
            self.layer_max_mm,
            self.min_wall_mm,
            self.min_feature_mm,
            match self.colour {
                ColourCapability::Full => "full",
                ColourCapability::Single => "single",
            }
        )
    }
}

/// The TOML error as one line: the message with `line L, column C`.
fn parse_message(text: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim().to_string();
    match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let col = before.len() - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
            format!("line {line}, column {col}: {msg}")
        }
        None => msg,
    }
}

/// The 1-based line on which `key = ...` appears, if it does.
fn key_line(text: &str, key: &str) -> Option<usize> {
    text.lines()
        .position(|l| {
            let l = l.trim_start();
            l.strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map(|i| i + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    const J750: &str = include_str!("../../printer_profiles/j750.toml");

    #[test]
    fn builtins_load_with_documented_values() {
        for name in Profile::builtin_names() {
            Profile::builtin(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        let j = Profile::load("j750").unwrap();
        assert_eq!(j.tray_mm, [490.0, 390.0, 200.0]);
        assert_eq!((j.layer_min_mm, j.layer_max_mm), (0.014, 0.027));
        assert_eq!((j.min_wall_mm, j.min_feature_mm), (1.0, 0.6));
        assert_eq!(j.colour, ColourCapability::Full);
        assert_eq!(j.formats[0], FileFormat::ThreeMf);
        let p = Profile::load("PRUSA_MK4.toml").unwrap();
        assert_eq!(p.tray_mm, [250.0, 210.0, 220.0]);
        assert_eq!(p.nozzle_mm, Some(0.4));
        assert!(p.needs_flat_base);
        let f = Profile::load("form3").unwrap();
        assert_eq!(f.tray_mm, [145.0, 145.0, 185.0]);
        assert_eq!((f.layer_min_mm, f.layer_max_mm), (0.025, 0.3));
    }

    fn invalid_key(text: &str) -> (&'static str, Option<usize>, String) {
        match Profile::from_toml(text, "bad.toml") {
            Err(ProfileError::Invalid { key, line, .. }) => {
                let msg = Profile::from_toml(text, "bad.toml")
                    .unwrap_err()
                    .to_string();
                assert!(msg.contains("bad.toml"), "{msg}");
                assert!(msg.contains(key), "{msg}");
                (key, line, msg)
            }
            other => panic!("expected Invalid, got {other:?}"),
        }
    }

    #[test]
    fn negative_or_zero_sizes_name_the_key() {
        let t = J750.replace(
            "tray_mm = [490.0, 390.0, 200.0]",
            "tray_mm = [490.0, -1.0, 200.0]",
        );
        let (key, line, msg) = invalid_key(&t);
        assert_eq!(key, "tray_mm");
        assert_eq!(line, key_line(&t, "tray_mm"));
        assert!(msg.contains("-1"), "{msg}");
        let t = J750.replace("min_wall_mm = 1.0", "min_wall_mm = 0.0");
        assert_eq!(invalid_key(&t).0, "min_wall_mm");
        let t = J750.replace("clearance_mm = 0.3", "clearance_mm = -0.3");
        assert_eq!(invalid_key(&t).0, "clearance_mm");
        let t = J750.replace("emboss_mm = 0.5", "emboss_mm = nan");
        assert_eq!(invalid_key(&t).0, "emboss_mm");
    }

    #[test]
    fn wall_larger_than_tray_and_inverted_layers_are_rejected() {
        let t = J750.replace("min_wall_mm = 1.0", "min_wall_mm = 250.0");
        let (key, _, msg) = invalid_key(&t);
        assert_eq!(key, "min_wall_mm");
        assert!(msg.contains("200"), "names the tray side: {msg}");
        let t = J750.replace("layer_min_mm = 0.014", "layer_min_mm = 0.05");
        let (key, line, msg) = invalid_key(&t);
        assert_eq!(key, "layer_min_mm");
        assert_eq!(line, Some(7));
        assert!(msg.contains("bad.toml:7"), "{msg}");
        assert!(msg.contains("layer_max_mm"), "{msg}");
    }

    #[test]
    fn unknown_and_missing_keys_are_parse_errors_naming_them() {
        let t = J750.replace("min_wall_mm", "min_wal_mm");
        let e = Profile::from_toml(&t, "typo.toml").unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, ProfileError::Parse { .. }), "{msg}");
        assert!(msg.starts_with("typo.toml: line"), "{msg}");
        assert!(msg.contains("min_wal_mm"), "{msg}");
        let t = J750.replace("emboss_mm = 0.5\n", "");
        let msg = Profile::from_toml(&t, "short.toml")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("emboss_mm"), "{msg}");
    }

    #[test]
    fn load_reads_files_and_reports_unknown_names() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("mine.toml");
        std::fs::write(&path, J750.replace("Stratasys J750", "My J750")).unwrap();
        let p = Profile::load(path.to_str().unwrap()).unwrap();
        assert_eq!(p.name, "My J750");
        let e = Profile::load("no_such_printer").unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("no_such_printer") && msg.contains("j750"),
            "{msg}"
        );
        let e = Profile::load(dir.path().join("missing.toml").to_str().unwrap()).unwrap_err();
        assert!(matches!(e, ProfileError::UnknownName { .. }), "{e}");
    }
}
