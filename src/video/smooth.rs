//! From the model's per-frame poses to the keypoints written: missing joints interpolated,
//! each joint's place chosen by the HMM among the heatmap's candidates, per-joint
//! confidence, then left/right repair.

use super::flip::{flips, FlipLabel};
use super::hmm::viterbi;
use super::interpolate::interpolate_gaps;
use super::joints::{mirror_joint, JOINT_COUNT};
use super::keypoints::FrameKeypoints;
use super::landmarks::{Candidate, Pose};

/// A joint counts as detected in a frame when one of its candidates has at least this
/// heatmap confidence; elsewhere it is interpolated.
pub const MIN_DETECTED: f32 = 0.3;

/// How the model's poses are smoothed.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothOptions {
    /// The HMM's transition standard deviation, pixels (MoSculp: 3).
    pub sigma_px: f64,
    /// Run left/right repair.
    pub flip_repair: bool,
    /// The user's left/right labels, `(frame, label)`.
    pub labels: Vec<(usize, FlipLabel)>,
}

impl Default for SmoothOptions {
    fn default() -> Self {
        SmoothOptions {
            sigma_px: 3.0,
            flip_repair: true,
            labels: Vec::new(),
        }
    }
}

/// One joint's track: place and confidence per frame, and where it was interpolated.
struct JointTrack {
    points: Vec<[f64; 2]>,
    confidence: Vec<f64>,
    interpolated: Vec<bool>,
}

fn track_joint(poses: &[Option<Pose>], j: usize, sigma_px: f64) -> Option<JointTrack> {
    let detected = |p: &Pose| {
        p.joints[j]
            .candidates
            .iter()
            .any(|c| c.score >= MIN_DETECTED)
    };
    let anchor: Vec<Option<[f64; 2]>> = poses
        .iter()
        .map(|p| {
            p.as_ref()
                .filter(|p| detected(p))
                .map(|p| [p.joints[j].x, p.joints[j].y])
        })
        .collect();
    // a joint never detected keeps the model's landmarks wherever there is a pose
    let any_detected = anchor.iter().any(Option::is_some);
    let filled = if any_detected {
        interpolate_gaps(&anchor)?
    } else {
        interpolate_gaps(
            &poses
                .iter()
                .map(|p| p.as_ref().map(|p| [p.joints[j].x, p.joints[j].y]))
                .collect::<Vec<_>>(),
        )?
    };
    let frames: Vec<Vec<Candidate>> = poses
        .iter()
        .zip(&anchor)
        .zip(&filled)
        .map(|((p, a), f)| match (p, a) {
            (Some(p), Some(_)) => p.joints[j].candidates.clone(),
            _ => vec![Candidate {
                x: f[0],
                y: f[1],
                score: 0.0,
            }],
        })
        .collect();
    let path = viterbi(&frames, sigma_px);
    let mut track = JointTrack {
        points: Vec::with_capacity(poses.len()),
        confidence: Vec::with_capacity(poses.len()),
        interpolated: Vec::with_capacity(poses.len()),
    };
    for (t, (&k, cands)) in path.iter().zip(&frames).enumerate() {
        let c = cands[k];
        let interpolated = anchor[t].is_none();
        let visibility = poses[t]
            .as_ref()
            .map_or(0.0, |p| p.joints[j].visibility as f64);
        track.points.push([c.x, c.y]);
        track.confidence.push(if interpolated {
            0.0
        } else {
            c.score as f64 * visibility
        });
        track.interpolated.push(interpolated);
    }
    Some(track)
}

/// The median distance between the middle of the shoulders and the middle of the hips
/// (pixels), the body size that flip repair measures motion in.
fn torso_px(points: &[Option<Vec<[f64; 2]>>]) -> f64 {
    let mid =
        |p: &[[f64; 2]], a: usize, b: usize| [(p[a][0] + p[b][0]) / 2.0, (p[a][1] + p[b][1]) / 2.0];
    let mut sizes: Vec<f64> = points
        .iter()
        .flatten()
        .map(|p| {
            let (s, h) = (mid(p, 11, 12), mid(p, 23, 24));
            (s[0] - h[0]).hypot(s[1] - h[1])
        })
        .filter(|d| d.is_finite())
        .collect();
    sizes.sort_by(f64::total_cmp);
    sizes.get(sizes.len() / 2).copied().unwrap_or(1.0).max(1.0)
}

/// The keypoints of every frame (`times[t]` seconds) from the model's poses (`None`: no
/// person in that frame).
pub fn smooth_poses(
    poses: &[Option<Pose>],
    times: &[f64],
    options: &SmoothOptions,
) -> Vec<FrameKeypoints> {
    let tracks: Vec<JointTrack> = (0..JOINT_COUNT)
        .filter_map(|j| track_joint(poses, j, options.sigma_px))
        .collect();
    let complete = tracks.len() == JOINT_COUNT;
    let points: Vec<Option<Vec<[f64; 2]>>> = (0..poses.len())
        .map(|t| {
            (complete && poses[t].is_some()).then(|| tracks.iter().map(|tr| tr.points[t]).collect())
        })
        .collect();
    let swaps = if options.flip_repair && complete {
        flips(&points, &options.labels, torso_px(&points))
    } else {
        vec![false; poses.len()]
    };
    (0..poses.len())
        .map(|t| {
            let from = |j: usize| if swaps[t] { mirror_joint(j) } else { j };
            let pose = poses[t].as_ref();
            FrameKeypoints {
                index: t,
                time: times.get(t).copied().unwrap_or(0.0),
                person: pose.is_some(),
                swapped: swaps[t],
                points: if complete {
                    (0..JOINT_COUNT)
                        .map(|j| {
                            let tr = &tracks[from(j)];
                            [tr.points[t][0], tr.points[t][1], tr.confidence[t]]
                        })
                        .collect()
                } else {
                    Vec::new()
                },
                raw: pose.map_or_else(Vec::new, |p| {
                    p.joints
                        .iter()
                        .map(|l| [l.x, l.y, l.visibility as f64])
                        .collect()
                }),
                interpolated: if complete {
                    (0..JOINT_COUNT)
                        .filter(|&j| tracks[from(j)].interpolated[t])
                        .collect()
                } else {
                    Vec::new()
                },
                stable_points: Vec::new(),
                homography: None,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::video::landmarks::Landmark;
    use crate::video::roi::Roi;

    fn pose(t: usize, weak: &[usize]) -> Pose {
        Pose {
            score: 0.9,
            joints: (0..JOINT_COUNT)
                .map(|j| {
                    let (x, y) = (2.0 * t as f64 + 10.0 * (j % 2) as f64, 5.0 * j as f64);
                    let score = if weak.contains(&j) { 0.05 } else { 0.9 };
                    Landmark {
                        x,
                        y,
                        visibility: 1.0,
                        presence: 1.0,
                        candidates: vec![Candidate { x, y, score }],
                    }
                })
                .collect(),
            next_roi: Roi::letterbox(10, 10),
        }
    }

    #[test]
    fn undetected_joints_are_interpolated_and_empty_frames_filled() {
        let poses = vec![
            Some(pose(0, &[])),
            Some(pose(1, &[3])),
            None,
            Some(pose(3, &[])),
        ];
        let times = [0.0, 0.1, 0.2, 0.3];
        let k = smooth_poses(&poses, &times, &SmoothOptions::default());
        assert_eq!(k.len(), 4);
        assert_eq!(k[1].interpolated, vec![3]);
        assert!(!k[2].person && k[2].raw.is_empty() && k[2].interpolated.len() == JOINT_COUNT);
        // joint 3 moves 2 px a frame: frame 1's interpolated place is on the line
        assert!((k[1].points[3][0] - 12.0).abs() < 1e-9 && k[1].points[3][2] == 0.0);
        assert!((k[2].points[0][0] - 4.0).abs() < 1e-9);
        assert!((k[0].points[0][2] - 0.9).abs() < 1e-6);
        assert!(k.iter().all(|f| !f.swapped));
        // no person anywhere: frames without points
        let none = smooth_poses(&[None, None], &[0.0, 1.0], &SmoothOptions::default());
        assert!(none.iter().all(|f| f.points.is_empty() && !f.person));
    }
}
