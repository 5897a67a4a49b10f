//! Feet kept on the ground: foot contacts of the source from height and speed, and a vertical
//! root correction of the target so that its feet are as high over the floor as the source's
//! (scaled) while they touch it.
//!
//! A foot's height is that of its lowest joint (ankle, toes, toe tip); the source's floor is
//! the 5 % quantile of the frames' lowest foot heights (the lowest of all is often a toe dipping
//! through the floor), the target's the same scaled by the leg-length ratio.
//! A foot is in contact when it is less than `contact_height` over the floor and its joints'
//! mean moves slower than `contact_speed`. At a frame with contacts the root moves up or down
//! by the mean, over the feet in contact, of (wanted height - target height); between
//! contacts the correction is interpolated linearly, before the first and after the last it
//! is held. The legs themselves are not changed (no leg IK): the correction is small where the
//! two skeletons' legs have alike proportions, and the report gives it.

use super::JointPositions;

/// The joints of the two feet (left, right) in one skeleton (see `RigView::foot_joints`).
pub(super) type FeetJoints = [Vec<usize>; 2];

/// The thresholds of foot contact.
#[derive(Clone, Copy, Debug)]
pub(super) struct ContactRule {
    /// Highest foot height over the floor that touches it, metres (source scale).
    pub height: f64,
    /// Fastest foot speed that stands, metres per second (source scale).
    pub speed: f64,
    /// Seconds between frames.
    pub period: f64,
}

/// The source's foot contacts and the target's vertical root correction.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct FootCorrection {
    /// Per frame, whether the source's left and right foot touch the floor.
    pub contacts: Vec<[bool; 2]>,
    /// Per frame, metres the target's root moves up (negative: down).
    pub lift: Vec<f64>,
    /// The source's floor height, metres.
    pub floor: f64,
}

/// The quantile of the frames' lowest foot heights taken for the floor: low, but above the
/// few frames where a toe dips through the floor.
const FLOOR_QUANTILE: f64 = 0.05;

/// Height of the lowest of `joints`.
fn lowest(pos: &JointPositions, joints: &[usize]) -> f64 {
    joints
        .iter()
        .map(|&j| pos[j].z)
        .fold(f64::INFINITY, f64::min)
}

/// The source's contacts and the target's correction (rules in the module docs); `scale` is
/// the leg-length ratio, target over source.
pub(super) fn foot_correction(
    source: &[JointPositions],
    target: &[JointPositions],
    feet: (&FeetJoints, &FeetJoints),
    scale: f64,
    rule: ContactRule,
) -> FootCorrection {
    let n = source.len();
    let heights: Vec<[f64; 2]> = source
        .iter()
        .map(|pos| [lowest(pos, &feet.0[0]), lowest(pos, &feet.0[1])])
        .collect();
    let mut lows: Vec<f64> = heights.iter().map(|h| h[0].min(h[1])).collect();
    lows.sort_by(f64::total_cmp);
    let floor = lows[((n - 1) as f64 * FLOOR_QUANTILE) as usize];
    let mean = |pos: &JointPositions, joints: &[usize]| {
        let sum = joints
            .iter()
            .fold(nalgebra::Vector3::zeros(), |a, &j| a + pos[j].coords);
        sum / joints.len().max(1) as f64
    };
    let contacts: Vec<[bool; 2]> = (0..n)
        .map(|f| {
            let (a, b) = (f.saturating_sub(1), (f + 1).min(n - 1));
            [0, 1].map(|k| {
                let span = (b - a).max(1) as f64 * rule.period;
                let speed =
                    (mean(&source[b], &feet.0[k]) - mean(&source[a], &feet.0[k])).norm() / span;
                heights[f][k] - floor < rule.height && (b == a || speed < rule.speed)
            })
        })
        .collect();
    let wanted: Vec<Option<f64>> = (0..n)
        .map(|f| {
            let lifts: Vec<f64> = (0..2)
                .filter(|&k| contacts[f][k])
                .map(|k| scale * heights[f][k] - lowest(&target[f], &feet.1[k]))
                .collect();
            (!lifts.is_empty()).then(|| lifts.iter().sum::<f64>() / lifts.len() as f64)
        })
        .collect();
    FootCorrection {
        contacts,
        lift: interpolate(&wanted),
        floor,
    }
}

/// The known values, linearly interpolated between and held beyond; zeros when none is known.
fn interpolate(known: &[Option<f64>]) -> Vec<f64> {
    let marks: Vec<(usize, f64)> = known
        .iter()
        .enumerate()
        .filter_map(|(f, v)| v.map(|v| (f, v)))
        .collect();
    let (Some(&first), Some(&last)) = (marks.first(), marks.last()) else {
        return vec![0.0; known.len()];
    };
    let mut out = vec![0.0; known.len()];
    for (f, slot) in out.iter_mut().enumerate() {
        *slot = if f <= first.0 {
            first.1
        } else if f >= last.0 {
            last.1
        } else {
            let k = marks.partition_point(|&(g, _)| g <= f);
            let ((f0, v0), (f1, v1)) = (marks[k - 1], marks[k]);
            v0 + (v1 - v0) * (f - f0) as f64 / (f1 - f0) as f64
        };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn interpolation_holds_the_ends_and_joins_the_marks() {
        let known = [None, Some(1.0), None, None, Some(4.0), None];
        assert_eq!(interpolate(&known), vec![1.0, 1.0, 2.0, 3.0, 4.0, 4.0]);
        assert_eq!(interpolate(&[None, None]), vec![0.0, 0.0]);
    }

    #[test]
    fn a_standing_foot_touches_and_a_raised_or_moving_one_does_not() {
        // one joint per foot: left stands at 0.02 m, right rises then moves fast
        let frames: Vec<JointPositions> = (0..6)
            .map(|f| {
                let right = if f < 3 {
                    Point3::new(0.0, 0.0, 0.3)
                } else {
                    Point3::new(f as f64, 0.0, 0.0)
                };
                vec![Point3::new(0.0, 0.0, 0.02), right]
            })
            .collect();
        let feet: FeetJoints = [vec![0], vec![1]];
        let rule = ContactRule {
            height: 0.05,
            speed: 0.5,
            period: 0.1,
        };
        // the target's feet stand 1 cm lower than wanted: lift +0.01 at every contact
        let target: Vec<JointPositions> = frames
            .iter()
            .map(|p| {
                p.iter()
                    .map(|x| x - nalgebra::Vector3::z() * 0.01)
                    .collect()
            })
            .collect();
        let c = foot_correction(&frames, &target, (&feet, &feet), 1.0, rule);
        assert!(c.floor.abs() < 1e-12);
        assert!(c.contacts.iter().all(|k| k[0]));
        assert!(c.contacts.iter().all(|k| !k[1]));
        for lift in c.lift {
            assert!((lift - 0.01).abs() < 1e-12, "{lift}");
        }
    }
}
