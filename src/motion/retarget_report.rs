//! What a retargeting did and how well the target follows ([`RetargetReport`]): the parts
//! matched, the leg-length ratio, the foot contacts and root correction, and the joint-position
//! error of the mapped joints against the source scaled by the leg-length ratio.

use super::retarget_plan::PartMatch;
use super::JointPositions;

/// The joint-position error of one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameError {
    /// Mean over the mapped joints of the distance to the scaled source joint, metres.
    pub mean_m: f64,
    /// Largest such distance, metres.
    pub worst_m: f64,
    /// Index (in the target skeleton) of the joint with the largest distance.
    pub worst_joint: usize,
}

/// The report of one retargeting.
#[derive(Clone, Debug, PartialEq)]
pub struct RetargetReport {
    /// Every part but the pelvis (which turns the legs' fork), in [`super::BodyPart::ALL`]
    /// order: the joints matched, or why the part was not matched.
    pub parts: Vec<PartMatch>,
    /// Target leg length over source leg length (thigh plus shin at rest, mean of both legs):
    /// the factor the root trajectory and the error reference are scaled by.
    pub leg_ratio: f64,
    /// (target joint, source joint) pairs whose positions the errors compare: the ends of the
    /// matched parts and the hips.
    pub mapped_joints: Vec<(usize, usize)>,
    /// Per frame, whether the source's left and right foot touch the floor.
    pub contacts: Vec<[bool; 2]>,
    /// Per frame, how far the target's root was moved up to keep its feet on the ground
    /// (metres; negative is down).
    pub root_lift_m: Vec<f64>,
    /// The source's floor height, metres (the target's is this times `leg_ratio`).
    pub floor_m: f64,
    /// Per frame, the joint-position error of the mapped joints.
    pub frame_errors: Vec<FrameError>,
    /// Mean of the joint-position error over all frames and mapped joints, metres.
    pub mean_error_m: f64,
    /// Largest joint-position error of the clip, metres.
    pub worst_error_m: f64,
    /// The frame of the largest error.
    pub worst_frame: usize,
    /// Target joints whose channels were added or replaced so they can take any rotation.
    pub changed_channels: Vec<String>,
}

/// The per-frame errors of `target` against `source` scaled by `scale`, at `mapped` joints;
/// and the mean, the worst and its frame over the clip.
pub(super) fn position_errors(
    source: &[JointPositions],
    target: &[JointPositions],
    mapped: &[(usize, usize)],
    scale: f64,
) -> (Vec<FrameError>, f64, f64, usize) {
    let frames: Vec<FrameError> = source
        .iter()
        .zip(target)
        .map(|(s, t)| {
            let mut e = FrameError {
                mean_m: 0.0,
                worst_m: 0.0,
                worst_joint: mapped.first().map_or(0, |m| m.0),
            };
            for &(jt, js) in mapped {
                let d = (t[jt].coords - s[js].coords * scale).norm();
                e.mean_m += d / mapped.len() as f64;
                if d > e.worst_m {
                    (e.worst_m, e.worst_joint) = (d, jt);
                }
            }
            e
        })
        .collect();
    let mean = frames.iter().map(|e| e.mean_m).sum::<f64>() / frames.len().max(1) as f64;
    let (worst_frame, worst) = frames
        .iter()
        .enumerate()
        .fold((0, 0.0), |(bf, bw), (f, e)| {
            if e.worst_m > bw {
                (f, e.worst_m)
            } else {
                (bf, bw)
            }
        });
    (frames, mean, worst, worst_frame)
}

impl RetargetReport {
    /// The report as lines of text: the parts matched, the ratio, contacts and error summary.
    pub fn summary(&self) -> Vec<String> {
        let mut lines = Vec::new();
        for m in &self.parts {
            lines.push(match &m.matched {
                Ok(c) => format!(
                    "  {:<16} {} -> {}{}",
                    m.part.slug(),
                    c.source.join(" > "),
                    c.target.join(" > "),
                    if c.joint_by_joint {
                        ""
                    } else {
                        " (as one bone)"
                    }
                ),
                Err(why) => format!("  {:<16} not matched: {why}", m.part.slug()),
            });
        }
        let contact = |k: usize| self.contacts.iter().filter(|c| c[k]).count();
        let lift = self
            .root_lift_m
            .iter()
            .fold(0.0_f64, |a, &b| a.max(b.abs()));
        lines.push(format!("leg-length ratio {:.4}", self.leg_ratio));
        lines.push(format!(
            "foot contacts: left {} frames, right {} frames; root lifted by up to {:.1} mm",
            contact(0),
            contact(1),
            crate::units::m_to_mm(lift)
        ));
        lines.push(format!(
            "joint-position error of the mapped joints: mean {:.1} mm, worst {:.1} mm (frame {})",
            crate::units::m_to_mm(self.mean_error_m),
            crate::units::m_to_mm(self.worst_error_m),
            self.worst_frame
        ));
        if !self.changed_channels.is_empty() {
            lines.push(format!(
                "channels added to: {}",
                self.changed_channels.join(", ")
            ));
        }
        lines
    }
}
