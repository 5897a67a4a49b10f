//! BlazePose's landmark model, decoded as MediaPipe's pose landmark graph does: 39
//! landmarks in the crop (33 body landmarks and the auxiliary ones that place the next
//! region), refined by the heatmap (`RefineLandmarksFromHeatmapCalculator`: 7 x 7 window,
//! refined where its peak confidence reaches 0.5), projected back to the image; plus the
//! heatmap's peaks per joint, the candidates of the temporal model ([`super::hmm`]).

use super::joints::JOINT_COUNT;
use super::roi::Roi;

/// The landmark model's square input, pixels.
pub const LANDMARK_SIZE: usize = 256;
/// Landmarks the model gives: 33 body landmarks and 6 auxiliary ones.
pub const MODEL_LANDMARKS: usize = 39;
/// Values per landmark: x, y, z (crop pixels), visibility and presence logits.
const LANDMARK_VALUES: usize = 5;
/// The heatmap's side, cells.
pub const HEATMAP_SIZE: usize = 64;
/// MediaPipe's refinement window, cells.
const REFINE_KERNEL: usize = 7;
/// The peak confidence from which MediaPipe refines a landmark by the heatmap.
const MIN_CONFIDENCE_TO_REFINE: f32 = 0.5;
/// The weakest heatmap peak taken as a candidate.
const MIN_PEAK: f32 = 0.1;
/// At most this many candidates per joint and frame.
pub const MAX_CANDIDATES: usize = 4;

/// A possible place of one joint in one frame (image pixels) and its heatmap confidence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    /// Position, x (pixels).
    pub x: f64,
    /// Position, y (pixels).
    pub y: f64,
    /// The heatmap's confidence there, `[0, 1]` (the HMM's emission probability).
    pub score: f32,
}

/// One joint as the landmark model saw it in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Landmark {
    /// Position, image pixels (refined by the heatmap as MediaPipe does).
    pub x: f64,
    /// Position, y (pixels).
    pub y: f64,
    /// Probability that the joint is visible (not occluded), `[0, 1]`.
    pub visibility: f32,
    /// Probability that the joint is inside the frame, `[0, 1]`.
    pub presence: f32,
    /// Where the heatmap places the joint: the landmark itself first, then other peaks,
    /// strongest first (at most [`MAX_CANDIDATES`]).
    pub candidates: Vec<Candidate>,
}

/// One person's pose in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// The model's probability that a person is in the region, `[0, 1]`.
    pub score: f32,
    /// The 33 body joints.
    pub joints: Vec<Landmark>,
    /// The region for the next frame, from the auxiliary landmarks 33 and 34 (MediaPipe's
    /// `pose_landmarks_to_roi`).
    pub next_roi: Roi,
}

fn sigmoid(v: f32) -> f32 {
    1.0 / (1.0 + (-v).exp())
}

/// The heatmap, `HEATMAP_SIZE` x `HEATMAP_SIZE` x `MODEL_LANDMARKS` logits, row-major.
struct Heatmap<'a>(&'a [f32]);

impl Heatmap<'_> {
    fn at(&self, row: usize, col: usize, joint: usize) -> f32 {
        sigmoid(self.0[(row * HEATMAP_SIZE + col) * MODEL_LANDMARKS + joint])
    }

    /// The confidence-weighted mean cell (normalised to `[0, 1]`) and the peak confidence
    /// of the window of side `kernel` around `(row, col)`.
    fn window_mean(&self, row: usize, col: usize, joint: usize, kernel: usize) -> ([f64; 2], f32) {
        let off = (kernel - 1) / 2;
        let (mut sum, mut wx, mut wy, mut peak) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
        for r in row.saturating_sub(off)..(row + off + 1).min(HEATMAP_SIZE) {
            for c in col.saturating_sub(off)..(col + off + 1).min(HEATMAP_SIZE) {
                let conf = self.at(r, c, joint);
                sum += conf;
                wx += c as f32 * conf;
                wy += r as f32 * conf;
                peak = peak.max(conf);
            }
        }
        let n = HEATMAP_SIZE as f64;
        if sum > 0.0 {
            ([(wx / sum) as f64 / n, (wy / sum) as f64 / n], peak)
        } else {
            ([(col as f64) / n, (row as f64) / n], peak)
        }
    }

    /// The local maxima (3 x 3) of joint `joint` of at least [`MIN_PEAK`], strongest
    /// first: cell row, column and confidence.
    fn peaks(&self, joint: usize) -> Vec<(usize, usize, f32)> {
        let mut peaks = Vec::new();
        for r in 0..HEATMAP_SIZE {
            for c in 0..HEATMAP_SIZE {
                let v = self.at(r, c, joint);
                if v < MIN_PEAK {
                    continue;
                }
                let is_max = (r.saturating_sub(1)..(r + 2).min(HEATMAP_SIZE)).all(|rr| {
                    (c.saturating_sub(1)..(c + 2).min(HEATMAP_SIZE))
                        .all(|cc| (rr, cc) == (r, c) || self.at(rr, cc, joint) < v)
                });
                if is_max {
                    peaks.push((r, c, v));
                }
            }
        }
        peaks.sort_by(|a, b| b.2.total_cmp(&a.2));
        peaks
    }
}

/// Decodes the landmark model's outputs for a crop of `roi`: `landmarks` (39 x 5), `flag`
/// (the pose presence), `heatmap` (64 x 64 x 39 logits). `None` when an output is shorter
/// than the model's.
pub fn decode_pose(landmarks: &[f32], flag: f32, heatmap: &[f32], roi: &Roi) -> Option<Pose> {
    if landmarks.len() < MODEL_LANDMARKS * LANDMARK_VALUES
        || heatmap.len() < HEATMAP_SIZE * HEATMAP_SIZE * MODEL_LANDMARKS
    {
        return None;
    }
    let heat = Heatmap(heatmap);
    let n = LANDMARK_SIZE as f64;
    let crop_point = |j: usize| {
        let v = &landmarks[j * LANDMARK_VALUES..];
        [v[0] as f64 / n, v[1] as f64 / n]
    };
    let mut joints = Vec::with_capacity(JOINT_COUNT);
    for j in 0..JOINT_COUNT {
        let v = &landmarks[j * LANDMARK_VALUES..(j + 1) * LANDMARK_VALUES];
        let mut p = crop_point(j);
        let cell = |t: f64| (t * HEATMAP_SIZE as f64).floor();
        let (col, row) = (cell(p[0]), cell(p[1]));
        let inside =
            (0.0..HEATMAP_SIZE as f64).contains(&col) && (0.0..HEATMAP_SIZE as f64).contains(&row);
        let mut score = 0.0;
        if inside {
            let (mean, peak) = heat.window_mean(row as usize, col as usize, j, REFINE_KERNEL);
            if peak >= MIN_CONFIDENCE_TO_REFINE {
                p = mean;
            }
            score = heat.window_mean(row as usize, col as usize, j, 3).1;
        }
        let at = roi.to_image(p[0], p[1]);
        let mut candidates = vec![Candidate {
            x: at[0],
            y: at[1],
            score,
        }];
        for (r, c, _) in heat.peaks(j) {
            if candidates.len() == MAX_CANDIDATES {
                break;
            }
            if inside && (r as f64 - row).abs() <= 2.0 && (c as f64 - col).abs() <= 2.0 {
                continue; // the landmark's own peak
            }
            let (mean, peak) = heat.window_mean(r, c, j, REFINE_KERNEL);
            let q = roi.to_image(mean[0], mean[1]);
            candidates.push(Candidate {
                x: q[0],
                y: q[1],
                score: peak,
            });
        }
        joints.push(Landmark {
            x: at[0],
            y: at[1],
            visibility: sigmoid(v[3]),
            presence: sigmoid(v[4]),
            candidates,
        });
    }
    let [c, s] = [33, 34].map(|j| {
        let p = crop_point(j);
        roi.to_image(p[0], p[1])
    });
    Some(Pose {
        score: flag,
        joints,
        next_roi: Roi::from_alignment(c, s),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn landmarks_project_through_the_region_and_peaks_become_candidates() {
        let mut lm = vec![0.0f32; MODEL_LANDMARKS * LANDMARK_VALUES];
        for j in 0..MODEL_LANDMARKS {
            // every landmark at crop pixel (64, 128), visibility logit 0
            lm[j * 5] = 64.0;
            lm[j * 5 + 1] = 128.0;
        }
        // auxiliary: centre at the crop's centre, scale point 64 px above
        lm[33 * 5..33 * 5 + 2].copy_from_slice(&[128.0, 128.0]);
        lm[34 * 5..34 * 5 + 2].copy_from_slice(&[128.0, 64.0]);
        let mut heat = vec![-10.0f32; HEATMAP_SIZE * HEATMAP_SIZE * MODEL_LANDMARKS];
        // joint 0: a strong peak at its landmark's cell (row 32, col 16), a weaker one
        // far away (row 10, col 50)
        heat[(32 * HEATMAP_SIZE + 16) * MODEL_LANDMARKS] = 5.0;
        heat[(10 * HEATMAP_SIZE + 50) * MODEL_LANDMARKS] = 0.0;
        let roi = Roi {
            cx: 500.0,
            cy: 300.0,
            size: 512.0,
            rotation: 0.0,
        };
        let pose = decode_pose(&lm, 0.9, &heat, &roi).unwrap();
        let j0 = &pose.joints[0];
        // refined to the peak cell's corner, (16/64, 32/64) of the region, as MediaPipe does
        assert!((j0.x - (244.0 + 128.0)).abs() < 0.01 && (j0.y - (44.0 + 256.0)).abs() < 0.01);
        assert!((j0.visibility - 0.5).abs() < 1e-6);
        assert_eq!(j0.candidates.len(), 2);
        assert!((j0.candidates[1].score - 0.5).abs() < 1e-6);
        assert!((j0.candidates[1].x - (244.0 + 50.0 * 8.0)).abs() < 0.01);
        // joint 1 has no peak: unrefined, one candidate of low score
        let j1 = &pose.joints[1];
        assert!((j1.x - (244.0 + 128.0)).abs() < 1e-9 && (j1.y - 300.0).abs() < 1e-9);
        assert_eq!(j1.candidates.len(), 1);
        assert!(j1.candidates[0].score < 0.01);
        // next region: centre of the crop, side 2 x 128 px x 1.25
        assert!(
            (pose.next_roi.cx - 500.0).abs() < 1e-9 && (pose.next_roi.size - 320.0).abs() < 1e-9
        );
        assert!(decode_pose(&lm[..10], 0.9, &heat, &roi).is_none());
    }
}
