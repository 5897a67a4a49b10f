//! A leading reference pose is not motion.
//!
//! Many mocap conversions (the CMU BVH files among them) start with a reference frame: the
//! skeleton in (nearly) its rest pose, arms out, after which the take proper begins. A sculpture
//! of the whole clip would sweep the jump from that pose into the first real frame as a fan of
//! arms. [`Motion::reference_frame_check`] recognises such a frame by two signs:
//!
//! - **a jump**: the largest joint displacement between frames 0 and 1 exceeds
//!   [`JUMP_FACTOR`] times the typical (median) one between the following frames;
//! - **at rest**: frame 0 is clearly nearer the rest pose (every channel zero) than frame 1,
//!   less than half as far, by the same measure.
//!
//! Displacements are measured on the pose's shape: joint positions relative to the root, in
//! world metres, so a reference frame placed at the origin and one at the take's start place are
//! treated alike. A take that merely starts at rest and moves off smoothly shows no jump and
//! keeps its first frame; so does a clip of fewer than three frames.

use nalgebra::Point3;

use super::Motion;

/// How many times the typical frame-to-frame displacement the jump out of frame 0 must exceed.
pub const JUMP_FACTOR: f64 = 10.0;

/// Frame steps after the first one over which the typical displacement is measured.
const TYPICAL_STEPS: usize = 120;

/// The measurements behind a reference-frame verdict, in world metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceCheck {
    /// Largest joint displacement (root-relative) between frames 0 and 1.
    pub jump: f64,
    /// Median of the same displacement over the frame steps that follow.
    pub typical: f64,
    /// Largest joint distance of frame 0 from the rest pose (root-relative).
    pub rest_gap_first: f64,
    /// Largest joint distance of frame 1 from the rest pose (root-relative).
    pub rest_gap_second: f64,
}

impl ReferenceCheck {
    /// Whether frame 0 is a reference pose: a jump above [`JUMP_FACTOR`] typical steps, from
    /// a frame less than half as far from rest as frame 1.
    pub fn is_reference(&self) -> bool {
        self.jump > JUMP_FACTOR * self.typical && self.rest_gap_first < 0.5 * self.rest_gap_second
    }
}

/// Largest distance between corresponding joints of two poses, each taken relative to its root.
fn shape_distance(a: &[Point3<f64>], b: &[Point3<f64>]) -> f64 {
    let (ra, rb) = (a[0], b[0]);
    a.iter()
        .zip(b)
        .map(|(p, q)| ((p - ra) - (q - rb)).norm())
        .fold(0.0, f64::max)
}

/// The median of some non-negative numbers (0 for none).
fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let mid = values.len() / 2;
    if values.len() % 2 == 1 {
        values[mid]
    } else {
        0.5 * (values[mid - 1] + values[mid])
    }
}

impl Motion {
    /// The measurements that decide whether frame 0 is a reference pose (see the docs atop
    /// `reference_frame.rs`); `None` for a clip of fewer than three frames.
    pub fn reference_frame_check(&self) -> Option<ReferenceCheck> {
        let n = self.frame_count();
        if n < 3 {
            return None;
        }
        let plan = self.fk_plan();
        let end = n.min(TYPICAL_STEPS + 2);
        let poses: Vec<_> = self.frames()[..end]
            .iter()
            .map(|row| plan.positions(row))
            .collect();
        let rest = self.rest_positions();
        let steps = poses[1..]
            .windows(2)
            .map(|w| shape_distance(&w[0], &w[1]))
            .collect();
        Some(ReferenceCheck {
            jump: shape_distance(&poses[0], &poses[1]),
            typical: median(steps),
            rest_gap_first: shape_distance(&poses[0], &rest),
            rest_gap_second: shape_distance(&poses[1], &rest),
        })
    }

    /// The motion without its leading reference frame when it has one (see
    /// [`Motion::reference_frame_check`]), with a note in [`Motion::warnings`]; otherwise the
    /// motion unchanged.
    pub fn without_reference_frame(self) -> Motion {
        let Some(check) = self
            .reference_frame_check()
            .filter(ReferenceCheck::is_reference)
        else {
            return self;
        };
        let note = format!(
            "{}: frame 0 is a reference pose, not motion (it is {:.2} m from the rest pose and \
             jumps {:.2} m to frame 1, {:.0} times the typical {:.4} m between frames); it is \
             left out and the motion starts at the file's frame 1 (keep it with \
             --keep-reference-frame)",
            self.source(),
            check.rest_gap_first,
            check.jump,
            check.jump / check.typical.max(f64::MIN_POSITIVE),
            check.typical,
        );
        match self.with_frames(self.frames()[1..].to_vec()) {
            Ok(rest) => rest.with_warning(note),
            Err(_) => self,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::test_motion::root_and_tip;
    use crate::motion::{Channel, UpAxis};
    use nalgebra::Vector3;

    /// A root turning about Z at `step` degrees per frame from 30 degrees, its first frame
    /// replaced by `first` (degrees).
    fn turning(first: Option<f64>, step: f64) -> Motion {
        let mut rows: Vec<Vec<f64>> = (0..50).map(|i| vec![30.0 + step * i as f64]).collect();
        if let Some(a) = first {
            rows[0] = vec![a];
        }
        root_and_tip(
            vec![Channel::Zrotation],
            Vector3::x(),
            rows,
            0.01,
            UpAxis::Y,
            "turn",
        )
    }

    #[test]
    fn a_rest_frame_before_the_take_is_left_out_with_a_note() {
        let m = turning(Some(0.0), 0.5);
        let check = m.reference_frame_check().unwrap();
        assert!(check.is_reference(), "{check:?}");
        let kept = m.clone().without_reference_frame();
        assert_eq!(kept.frame_count(), 49);
        assert_eq!(kept.frames(), &m.frames()[1..]);
        assert_eq!(kept.warnings().len(), 1);
        assert!(kept.warnings()[0].contains("frame 0 is a reference pose"));
    }

    #[test]
    fn a_take_without_a_reference_frame_loses_nothing() {
        // starts at rest and moves off smoothly: no jump
        let m = turning(None, 0.5).map_rows(|r| r[0] -= 30.0).unwrap();
        assert_eq!(m.clone().without_reference_frame(), m);
        // jumps at frame 0, but not from the rest pose
        let m = turning(Some(120.0), 0.5);
        assert_eq!(m.clone().without_reference_frame(), m);
        // a still clip
        let m = turning(None, 0.0);
        assert_eq!(m.clone().without_reference_frame(), m);
        // too short to tell
        let m = turning(Some(0.0), 0.5);
        let short = m.with_frames(m.frames()[..2].to_vec()).unwrap();
        assert!(short.reference_frame_check().is_none());
        assert_eq!(short.clone().without_reference_frame(), short);
    }
}
