//! Key poses (paper section 4.4, Figure 10): poses spread evenly along the motion's path in
//! pose space (the summed RMS movement of all joints), each moved to the stillest frame
//! near it (where the body pauses between movements), joined by translation arrows of the
//! whole body; arrows that are too short or too slow are dropped, the others keep the
//! middle half of the way between their two poses.

use super::curves::MotionCurve;
use super::hierarchy::SkeletalNode;
use super::translation_arrows::TranslationArrow;
use crate::motion::{JointPositions, Pose};

/// Largest automatic number of key poses.
const MAX_KEYS: usize = 8;

/// RMS distance between the joints of two poses, metres.
fn pose_distance(a: &JointPositions, b: &JointPositions) -> f64 {
    let n = a.len().max(1) as f64;
    (a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).norm_squared())
        .sum::<f64>()
        / n)
        .sqrt()
}

/// The key poses of `positions` (one pose per frame): `count` of them, or, with `None`,
/// one more than the motion's pose-space path in body sizes (2 to 8). The first and last
/// frames are always key poses. Frames, ascending.
pub fn choose_key_poses(
    positions: &[JointPositions],
    count: Option<usize>,
    body_size: f64,
) -> Vec<usize> {
    let n = positions.len();
    if n < 2 {
        return vec![0; n.min(1)];
    }
    let steps: Vec<f64> = positions
        .windows(2)
        .map(|w| pose_distance(&w[0], &w[1]))
        .collect();
    let mut along = vec![0.0];
    for s in &steps {
        along.push(along.last().copied().unwrap_or(0.0) + s);
    }
    let total = along[n - 1];
    let k = count
        .unwrap_or_else(|| (total / body_size.max(1e-9)).round() as usize + 1)
        .clamp(2, MAX_KEYS.max(count.unwrap_or(0)))
        .min(n);
    let window = (n / (4 * k)).max(1);
    let mut keys = vec![0];
    for i in 1..k - 1 {
        let goal = total * i as f64 / (k - 1) as f64;
        let at = along.iter().position(|&a| a >= goal).unwrap_or(n - 1);
        // The stillest frame within the window (the step into it and out of it).
        let (lo, hi) = (at.saturating_sub(window).max(1), (at + window).min(n - 2));
        let still = (lo..=hi)
            .min_by(|&a, &b| {
                let sa = steps[a - 1] + steps[a];
                let sb = steps[b - 1] + steps[b];
                sa.total_cmp(&sb)
            })
            .unwrap_or(at);
        if still > *keys.last().unwrap_or(&0) {
            keys.push(still);
        }
    }
    if *keys.last().unwrap_or(&0) != n - 1 {
        keys.push(n - 1);
    }
    keys
}

/// The arrows between consecutive key poses: the whole-body `node`'s motion between them
/// (`poses` are the motion's world transforms), the middle half of its fitted curve; an
/// arrow is dropped when its ends are less than `min_length` metres apart or its mean
/// speed is below `min_speed` metres per second.
pub fn key_pose_arrows(
    node: &SkeletalNode,
    poses: &[Pose],
    keys: &[usize],
    frame_time: f64,
    width: f64,
    min_length: f64,
    min_speed: f64,
) -> Vec<TranslationArrow> {
    keys.windows(2)
        .filter_map(|w| {
            let curve = MotionCurve::new(node, poses, w[0]..w[1] + 1, 0.0, frame_time);
            let arrow = TranslationArrow::from_curve(&node.name, &curve, width)?;
            let chord = (arrow.arc.head - arrow.arc.tail).norm();
            if chord < min_length || arrow.mean_speed() < min_speed {
                return None;
            }
            let mut half = arrow.part(0.25, 0.75);
            half.node = format!("key poses {}-{}", w[0], w[1]);
            Some(half)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::hierarchy::Hierarchy;
    use super::super::test_rig::Rig;
    use super::*;

    #[test]
    fn hops_give_a_key_pose_at_each_pause_and_arrows_between() {
        // Three 0.6 m hops along +X, each 40 frames, with 20 still frames between.
        let mut rig = Rig::new(160);
        let mut x = 0.0;
        for f in 0..160 {
            let phase = f % 60;
            if phase < 40 {
                x += 0.6 / 40.0 * (1.0 - (std::f64::consts::TAU * phase as f64 / 40.0).cos());
            }
            rig.set_position(f, "Hips", [x, 0.0, 0.0]);
        }
        let m = rig.motion();
        let keys = choose_key_poses(&m.all_joint_positions(), Some(4), 1.7);
        assert_eq!(keys.len(), 4, "{keys:?}");
        assert_eq!((keys[0], keys[3]), (0, 159));
        for k in &keys[1..3] {
            assert!(k % 60 >= 39, "key pose {k} should be in a pause: {keys:?}");
        }
        let h = Hierarchy::new(m.skeleton());
        let whole = h.level(1).next().unwrap();
        let arrows = key_pose_arrows(
            whole,
            &m.all_joint_transforms(),
            &keys,
            1.0 / 60.0,
            0.04,
            0.1,
            0.05,
        );
        assert_eq!(arrows.len(), 3);
        for a in &arrows {
            assert!(a.direction().x > 0.999, "{}", a.direction());
        }
    }
}
