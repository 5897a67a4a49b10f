//! The keypoints file (`take.keypoints.json`, README "The keypoints file"): what
//! `mosculp track` writes and the 3D fit reads, and the user labels file it reads.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::VideoError;
use super::flip::FlipLabel;

/// The value of [`Keypoints::format`].
pub const KEYPOINTS_FORMAT: &str = "mosculp-keypoints";
/// The version of the format this program writes.
pub const KEYPOINTS_VERSION: u32 = 1;

/// A tracked video's 2D keypoints.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Keypoints {
    /// Always [`KEYPOINTS_FORMAT`].
    pub format: String,
    /// [`KEYPOINTS_VERSION`].
    pub version: u32,
    /// The video, as given.
    pub source: String,
    /// Frame width after rotation, pixels.
    pub width: u32,
    /// Frame height after rotation, pixels.
    pub height: u32,
    /// Frames per second the container gives.
    pub fps: f64,
    /// The rotation the container asks for, applied to the frames, degrees clockwise.
    pub rotation_deg: i32,
    /// The pose model.
    pub model: String,
    /// The joint names, in the order of every frame's `points`.
    pub joints: Vec<String>,
    /// The bones, as pairs of joint indices (for drawing).
    pub skeleton: Vec<[usize; 2]>,
    /// How the raw model output was smoothed and repaired.
    pub smoothing: Smoothing,
    /// Camera stabilisation (`--stabilise`): how the frames were registered; `null` when
    /// they were not (the image and the stabilised frame are then the same).
    pub stabilisation: Option<Stabilisation>,
    /// One entry per decoded frame, in order.
    pub frames: Vec<FrameKeypoints>,
}

/// The temporal processing applied.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Smoothing {
    /// The HMM's transition standard deviation, pixels (MoSculp: 3).
    pub hmm_sigma_px: f64,
    /// Whether left/right repair ran.
    pub flip_repair: bool,
    /// How many user labels it was given.
    pub labels: usize,
}

/// How the frames were registered to a fixed one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stabilisation {
    /// The frame whose image coordinates are the stabilised frame's.
    pub reference_frame: usize,
    /// How: features, matching, fit.
    pub method: String,
    /// Frames that could not be registered to the one before (taken as not moved).
    pub failed_frames: usize,
}

/// One frame's keypoints.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FrameKeypoints {
    /// The frame's index in the video, from 0.
    pub index: usize,
    /// Its presentation time, seconds.
    pub time: f64,
    /// Whether the model saw a person in it.
    pub person: bool,
    /// Whether left/right repair swapped this frame's joints.
    pub swapped: bool,
    /// Per joint `[x, y, confidence]`: pixels (x right, y down, from the top-left corner of
    /// the rotated frame) after the HMM, interpolation and repair; confidence in `[0, 1]`
    /// (the heatmap's at the chosen place times the model's visibility; 0 where
    /// interpolated).
    pub points: Vec<[f64; 3]>,
    /// Per joint `[x, y, visibility]`: the model's own landmarks, before any smoothing
    /// (empty without a person).
    pub raw: Vec<[f64; 3]>,
    /// The joints interpolated in this frame (not detected by the model).
    pub interpolated: Vec<usize>,
    /// Per joint `[x, y]` in the stabilised frame (the reference frame's pixels), where
    /// the frames were registered; else absent.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stable_points: Vec<[f64; 2]>,
    /// The homography (row-major 3 x 3) from this frame's pixels to the stabilised frame's,
    /// where the frames were registered; else absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub homography: Option<[[f64; 3]; 3]>,
}

/// MoSculp's sparse user labels: `{"swapped": [frames...], "correct": [frames...]}`, frame
/// indices from 0, at which the raw detection has left and right swapped or correct.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LabelsFile {
    /// Frames whose detection is swapped.
    #[serde(default)]
    pub swapped: Vec<usize>,
    /// Frames whose detection is correct.
    #[serde(default)]
    pub correct: Vec<usize>,
}

/// Reads a labels file into `(frame, label)` pairs, checking them against a video of
/// `frame_count` frames.
///
/// # Errors
/// [`VideoError::Io`] when unreadable, [`VideoError::Labels`] when malformed (with the
/// line and column), naming a frame twice or one past the video's end.
pub fn read_labels(path: &Path, frame_count: usize) -> Result<Vec<(usize, FlipLabel)>, VideoError> {
    let text = std::fs::read_to_string(path).map_err(|source| VideoError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let bad = |reason: String| VideoError::Labels {
        path: path.to_path_buf(),
        reason,
    };
    let file: LabelsFile = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    let mut labels: Vec<(usize, FlipLabel)> = file
        .swapped
        .iter()
        .map(|&t| (t, FlipLabel::Swapped))
        .chain(file.correct.iter().map(|&t| (t, FlipLabel::Correct)))
        .collect();
    labels.sort_by_key(|&(t, _)| t);
    for w in labels.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(bad(format!("frame {} is labelled twice", w[0].0)));
        }
    }
    if let Some(&(t, _)) = labels.iter().find(|&&(t, _)| t >= frame_count) {
        return Err(bad(format!(
            "frame {t} is past the video's last frame ({})",
            frame_count.saturating_sub(1)
        )));
    }
    Ok(labels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_read_and_checked() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("labels.json");
        std::fs::write(&p, r#"{"swapped": [7, 2], "correct": [40]}"#).unwrap();
        let l = read_labels(&p, 50).unwrap();
        assert_eq!(
            l,
            vec![
                (2, FlipLabel::Swapped),
                (7, FlipLabel::Swapped),
                (40, FlipLabel::Correct)
            ]
        );
        let e = read_labels(&p, 40).unwrap_err().to_string();
        assert!(e.contains("labels.json") && e.contains("frame 40"), "{e}");
        std::fs::write(&p, r#"{"swapped": [3], "correct": [3]}"#).unwrap();
        assert!(read_labels(&p, 50)
            .unwrap_err()
            .to_string()
            .contains("twice"));
        std::fs::write(&p, "{\"swaped\": [3]}").unwrap();
        let e = read_labels(&p, 50).unwrap_err().to_string();
        assert!(e.contains("line 1"), "{e}");
    }
}
