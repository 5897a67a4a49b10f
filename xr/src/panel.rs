//! The panel beside the sculpture: title, key timing, part groups (shown or hidden, the
//! selected one marked) and the deviation figures of a volumes comparison report.
//!
//! The panel is a model (lines of text, [`panel_lines`]) that the frame loop draws in the
//! headset through the library's renderer, as a picture of the lines
//! ([`mosculp::render::text_image()`], made again only when the lines change) on a quad
//! ([`panel_quad`]) that floats just above the left controller, turned to face the head.
//! The deviation figures come from the JSON report `mosculp volumes --compare ... --json` prints (a
//! `ComparisonReport`: `parts[].name`, `parts[].overall.max_outside`, `.mean_outside`,
//! `.fraction_outside` and the same per key in `parts[].keys[]`).

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3, Vector3};

use crate::interaction::{ComparisonView, Viewer};
use crate::scene::ViewerScene;

/// One part's deviation from the reference volumes (metres).
#[derive(Clone, Debug, PartialEq)]
pub struct PartDeviation {
    /// Human part name (`right hand`).
    pub name: String,
    /// Largest distance outside the reference volume, metres.
    pub max_outside: f64,
    /// Mean distance outside, metres.
    pub mean_outside: f64,
    /// Share of samples outside, `[0, 1]`.
    pub fraction_outside: f64,
    /// Largest distance outside per key timing (from 0), metres.
    pub key_max_outside: Vec<f64>,
}

/// Why a report cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The file could not be read.
    #[error("cannot read the report {path}: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause (already in the message, so not a `source`).
        cause: std::io::Error,
    },
    /// The file is not a comparison report.
    #[error("{path} is not a volumes comparison report: {detail}")]
    Malformed {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        detail: String,
    },
}

/// Reads the deviation figures of a comparison report (JSON).
///
/// # Errors
/// [`ReportError::Io`], or [`ReportError::Malformed`] when it is not JSON or has no `parts`.
pub fn read_report(path: &Path) -> Result<Vec<PartDeviation>, ReportError> {
    let text = std::fs::read_to_string(path).map_err(|cause| ReportError::Io {
        path: path.to_path_buf(),
        cause,
    })?;
    let malformed = |detail: String| ReportError::Malformed {
        path: path.to_path_buf(),
        detail,
    };
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| malformed(e.to_string()))?;
    parse_report(&json).ok_or_else(|| malformed("no `parts` list with names and figures".into()))
}

/// The deviations of a parsed report, `None` when it has no `parts` list.
pub fn parse_report(json: &serde_json::Value) -> Option<Vec<PartDeviation>> {
    let num = |v: &serde_json::Value, k: &str| v.get(k).and_then(|x| x.as_f64()).unwrap_or(0.0);
    json.get("parts")?
        .as_array()?
        .iter()
        .map(|p| {
            let overall = p.get("overall")?;
            Some(PartDeviation {
                name: p.get("name")?.as_str()?.to_owned(),
                max_outside: num(overall, "max_outside"),
                mean_outside: num(overall, "mean_outside"),
                fraction_outside: num(overall, "fraction_outside"),
                key_max_outside: p
                    .get("keys")
                    .and_then(|k| k.as_array())
                    .map(|k| k.iter().map(|d| num(d, "max_outside")).collect())
                    .unwrap_or_default(),
            })
        })
        .collect()
}

fn length(m: f64) -> String {
    if m < 0.01 {
        format!("{:.0} mm", mosculp::units::m_to_mm(m))
    } else {
        format!("{:.0} cm", m * 100.0)
    }
}

/// The panel's lines for the current state.
pub fn panel_lines(
    scene: &ViewerScene,
    viewer: &Viewer,
    deviations: &[PartDeviation],
) -> Vec<String> {
    let mut lines = vec![scene.title.clone()];
    let key = viewer.key.and_then(|k| scene.keys.get(k));
    lines.push(match key {
        Some(k) => format!("{} of {}", k.label, scene.keys.len()),
        None if scene.keys.is_empty() => "no key timings".to_owned(),
        None => format!("all {} key timings", scene.keys.len()),
    });
    if scene.has_comparison {
        lines.push(
            match viewer.comparison {
                ComparisonView::Overlay => "reference and compared sets overlaid",
                ComparisonView::Reference => "reference set",
                ComparisonView::Compared => "compared set",
            }
            .to_owned(),
        );
    }
    for (g, name) in scene.groups.iter().enumerate() {
        let mark = if g == viewer.selected_group { ">" } else { " " };
        let shown = if viewer.group_visible[g] {
            "shown"
        } else {
            "hidden"
        };
        lines.push(format!("{mark} {name}: {shown}"));
    }
    for d in deviations {
        let at_key = key
            .and_then(|k| d.key_max_outside.get(k.index))
            .map(|m| format!("; {} at this key", length(*m)))
            .unwrap_or_default();
        lines.push(format!(
            "{}: {} outside at most, mean {}, {:.0}% of samples outside{at_key}",
            d.name,
            length(d.max_outside),
            length(d.mean_outside),
            100.0 * d.fraction_outside
        ));
    }
    lines
}

/// Size of one panel picture pixel in the stage, metres: a 24-pixel line is 12 mm tall,
/// about 1.5 degrees at a held controller's 0.45 m from the eyes (easily read; a 56-column
/// line is 0.3 m wide).
pub const PANEL_M_PER_PX: f64 = 0.0005;

/// Gap between the left grip and the panel's bottom edge, metres.
pub const PANEL_ABOVE_GRIP_M: f64 = 0.06;

/// Where the panel floats when the left hand is not tracked: this far ahead of the head
/// (horizontally) and this far below the eyes, metres.
pub const PANEL_UNTRACKED_M: (f64, f64) = (0.6, 0.2);

/// A quad in the stage (metres, Z-up): `centre ± half_right ± half_up`, the picture's top
/// edge along `centre + half_up`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelQuad {
    /// Centre, metres.
    pub centre: Point3<f64>,
    /// Centre to the middle of the right edge, metres.
    pub half_right: Vector3<f64>,
    /// Centre to the middle of the top edge, metres.
    pub half_up: Vector3<f64>,
}

impl PanelQuad {
    /// Centre, half right and half up as arrays (for the run summary's JSON).
    pub fn to_arrays(&self) -> [[f64; 3]; 3] {
        [
            self.centre.coords.into(),
            self.half_right.into(),
            self.half_up.into(),
        ]
    }
}

/// Where the panel goes for a picture of `picture_px` (width, height) pixels.
///
/// It rides just above the left controller's grip ([`PANEL_ABOVE_GRIP_M`]), upright and
/// turned to face `head` (the point between the eyes). Why there: a coach walks around the
/// sculpture and stops anywhere, so a panel fixed beside the sculpture would often be seen
/// edge-on, from behind or hidden by it; held in the off hand like a clipboard it is
/// readable from everywhere, raised when wanted and lowered out of the view otherwise,
/// and the right hand stays free for the group buttons. Untracked left hand: ahead of and
/// below the eyes ([`PANEL_UNTRACKED_M`], along `head_forward` made horizontal).
pub fn panel_quad(
    left_grip: Option<&Isometry3<f64>>,
    head: &Point3<f64>,
    head_forward: &Vector3<f64>,
    picture_px: (u32, u32),
) -> PanelQuad {
    let half_w = picture_px.0 as f64 * PANEL_M_PER_PX / 2.0;
    let half_h = picture_px.1 as f64 * PANEL_M_PER_PX / 2.0;
    let centre = match left_grip {
        Some(grip) => {
            Point3::from(grip.translation.vector) + Vector3::z() * (PANEL_ABOVE_GRIP_M + half_h)
        }
        None => {
            let ahead = Vector3::new(head_forward.x, head_forward.y, 0.0)
                .try_normalize(1e-9)
                .unwrap_or_else(Vector3::y);
            head + ahead * PANEL_UNTRACKED_M.0 - Vector3::z() * PANEL_UNTRACKED_M.1
        }
    };
    // Upright, facing the head: looking from the head, right = forward x Z.
    let toward_panel = centre - head;
    let right = toward_panel
        .cross(&Vector3::z())
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::x);
    let up = right
        .cross(&toward_panel)
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::z);
    PanelQuad {
        centre,
        half_right: right * half_w,
        half_up: up * half_h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interaction::ScaleMode;
    use crate::scene::group_scene;
    use mosculp::mesh::{Mesh, Part, Scene};
    use nalgebra::Point3;

    #[test]
    fn panel_lists_groups_and_deviations() {
        let m = Mesh::new(
            vec![
                Point3::origin(),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            vec![[0, 1, 2]],
        );
        let scene = group_scene(
            Scene {
                parts: vec![
                    Part::new("volume right hand", m.clone(), [1.0; 4]),
                    Part::new("key 1 primary take 1", m, [1.0; 4]),
                ],
            },
            "jumps".into(),
        )
        .unwrap();
        let mut v = Viewer::new(&scene, ScaleMode::TABLETOP);
        v.key = Some(0);
        v.group_visible[1] = false;
        let json = serde_json::json!({"parts": [{"name": "right hand", "overall":
            {"max_outside": 0.12, "mean_outside": 0.03, "fraction_outside": 0.4},
            "keys": [{"max_outside": 0.05}]}]});
        let d = parse_report(&json).unwrap();
        let lines = panel_lines(&scene, &v, &d);
        assert_eq!(lines[0], "jumps");
        assert_eq!(lines[1], "key 1 of 1");
        assert_eq!(lines[2], "> volumes: shown");
        assert_eq!(lines[3], "  keyposes: hidden");
        assert_eq!(
            lines[4],
            "right hand: 12 cm outside at most, mean 3 cm, 40% of samples outside; 5 cm at this key"
        );
        assert!(parse_report(&serde_json::json!({"x": 1})).is_none());
    }

    #[test]
    fn panel_floats_above_the_left_grip_facing_the_head() {
        let head = Point3::new(0.0, 0.0, 1.6);
        let grip = Isometry3::translation(-0.2, 0.4, 1.0);
        let q = panel_quad(Some(&grip), &head, &Vector3::y(), (600, 200));
        assert!((q.half_right.norm() - 0.15).abs() < 1e-12);
        assert!((q.half_up.norm() - 0.05).abs() < 1e-12);
        // The bottom edge is at least 6 cm above the grip (more as it tilts back to face
        // the head), and the panel's centre right above it.
        let bottom = q.centre.z - q.half_up.z;
        assert!((1.0 + PANEL_ABOVE_GRIP_M - 1e-12..1.0 + 0.07 + 0.05).contains(&bottom));
        assert_eq!((q.centre.x, q.centre.y), (-0.2, 0.4));
        // Faces the head: both edges are square to the line of sight, right is to the
        // viewer's right (+X when looking along +Y) and up is up.
        let sight = (q.centre - head).normalize();
        assert!(sight.dot(&q.half_right).abs() < 1e-12 && sight.dot(&q.half_up).abs() < 1e-12);
        assert!(q.half_right.x > 0.0 && q.half_up.z > 0.0);
        // Untracked: ahead of the head, below the eyes.
        let q = panel_quad(None, &head, &Vector3::new(0.0, 1.0, -1.0), (600, 200));
        assert!((q.centre - Point3::new(0.0, 0.6, 1.4)).norm() < 1e-12);
    }
}
