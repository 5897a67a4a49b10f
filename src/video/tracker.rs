//! Following one person through a video as MediaPipe's pose graph does: detect the person
//! in the letterboxed frame, run the landmark model on the aligned region, take the next
//! frame's region from this frame's auxiliary landmarks, and detect again when the model
//! loses the person. With several people: the largest, or the one chosen by
//! [`PersonChoice::Index`]; later detections keep to the one followed.

use opencv::core::Mat;
use opencv::prelude::*;

use super::anchors::DETECTOR_SIZE;
use super::detect::{decode_detections, Detection};
use super::landmarks::{decode_pose, Pose, LANDMARK_SIZE};
use super::models::PoseModels;
use super::roi::Roi;

/// The pose flag below which the landmark model has lost the person (MediaPipe's 0.5).
pub const MIN_POSE_SCORE: f32 = 0.5;
/// A region smaller than this (pixels) is no person.
const MIN_ROI_PX: f64 = 8.0;

/// Which person to follow when the detector finds several.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PersonChoice {
    /// The one with the largest box.
    #[default]
    Largest,
    /// The `n`-th from the left (from 0) in the first frame with people.
    Index(usize),
}

/// Per-frame tracking state.
#[derive(Debug)]
pub struct Tracker {
    models: PoseModels,
    choice: PersonChoice,
    roi: Option<Roi>,
    /// Where the followed person was last seen (pixels), once one was chosen.
    last_center: Option<[f64; 2]>,
    /// Landmark model runs and detector runs so far.
    pub runs: (usize, usize),
}

impl Tracker {
    /// A tracker over loaded models.
    pub fn new(models: PoseModels, choice: PersonChoice) -> Tracker {
        Tracker {
            models,
            choice,
            roi: None,
            last_center: None,
            runs: (0, 0),
        }
    }

    /// The person in `frame`, or `None` when there is none.
    ///
    /// # Errors
    /// A message when OpenCV or ONNX Runtime fails.
    pub fn step(&mut self, frame: &Mat) -> Result<Option<Pose>, String> {
        let tracked = match self.roi {
            Some(roi) => self.landmarks(frame, &roi)?,
            None => None,
        };
        let pose = match tracked {
            Some(p) => Some(p),
            // lost (or not yet found): detect in this very frame
            None => match self.detect(frame)? {
                Some(roi) => self.landmarks(frame, &roi)?,
                None => None,
            },
        };
        self.roi = pose
            .as_ref()
            .map(|p| p.next_roi)
            .filter(|r| r.is_valid(MIN_ROI_PX));
        if let Some(p) = &pose {
            self.last_center = Some([p.next_roi.cx, p.next_roi.cy]);
        }
        Ok(pose)
    }

    fn landmarks(&mut self, frame: &Mat, roi: &Roi) -> Result<Option<Pose>, String> {
        self.runs.0 += 1;
        let input = super::crop::crop(frame, roi, LANDMARK_SIZE, 0.0, 1.0)?;
        let out = self.models.landmarks(input).map_err(|e| e.to_string())?;
        Ok(decode_pose(&out.landmarks, out.flag, &out.heatmap, roi)
            .filter(|p| p.score >= MIN_POSE_SCORE))
    }

    fn detect(&mut self, frame: &Mat) -> Result<Option<Roi>, String> {
        self.runs.1 += 1;
        let letterbox = Roi::letterbox(frame.cols().max(0) as usize, frame.rows().max(0) as usize);
        let input = super::crop::crop(frame, &letterbox, DETECTOR_SIZE, -1.0, 1.0)?;
        let (boxes, scores) = self.models.detect(input).map_err(|e| e.to_string())?;
        let found = decode_detections(&boxes, &scores, &letterbox);
        Ok(self
            .choose(found)
            .map(|d| d.roi())
            .filter(|r| r.is_valid(MIN_ROI_PX)))
    }

    /// The detection to follow among `found`.
    fn choose(&self, mut found: Vec<Detection>) -> Option<Detection> {
        let center = |d: &Detection| d.keypoints[0];
        if let Some(last) = self.last_center {
            let dist = |d: &Detection| (center(d)[0] - last[0]).hypot(center(d)[1] - last[1]);
            return found.into_iter().min_by(|a, b| dist(a).total_cmp(&dist(b)));
        }
        match self.choice {
            PersonChoice::Largest => found
                .into_iter()
                .max_by(|a, b| a.area().total_cmp(&b.area())),
            PersonChoice::Index(n) => {
                found.sort_by(|a, b| center(a)[0].total_cmp(&center(b)[0]));
                found.into_iter().nth(n)
            }
        }
    }
}
