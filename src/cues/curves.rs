//! Motion curves (paper section 3): the positions, frame after frame, of the point at
//! `gamma` along a skeletal node's articulated path, in world space (global) and in the
//! frame of the node's parent joint (local: the node's own movement, without what the body
//! above it does).

use std::ops::Range;

use nalgebra::{Point3, Vector3};

use super::hierarchy::SkeletalNode;
use crate::motion::Pose;

/// The point at `gamma` in `[0, 1]` along the joints `path` (root first) of one pose: the
/// path's length is the sum of its bone lengths, the point lies at `gamma` of it. A path of
/// one joint is that joint.
pub fn point_at_gamma(path: &[usize], pose: &Pose, gamma: f64) -> Point3<f64> {
    let at = |j: usize| Point3::from(pose[j].translation.vector);
    if path.len() < 2 {
        return at(path[0]);
    }
    let lengths: Vec<f64> = path
        .windows(2)
        .map(|w| (at(w[1]) - at(w[0])).norm())
        .collect();
    let total: f64 = lengths.iter().sum();
    let mut left = gamma.clamp(0.0, 1.0) * total;
    for (k, &len) in lengths.iter().enumerate() {
        if left <= len || k + 1 == lengths.len() {
            let f = if len > 0.0 {
                (left / len).min(1.0)
            } else {
                0.0
            };
            return at(path[k]) + (at(path[k + 1]) - at(path[k])) * f;
        }
        left -= len;
    }
    at(path[path.len() - 1])
}

/// One node's motion curve over a range of frames.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionCurve {
    /// The frames, half-open.
    pub frames: Range<usize>,
    /// World positions (metres), one per frame.
    pub global: Vec<Point3<f64>>,
    /// Positions in the frame of the node's `frame_joint` (metres); world for nodes without.
    pub local: Vec<Point3<f64>>,
    /// Seconds between frames.
    pub frame_time: f64,
}

/// The diagonal of the axis-aligned box of `points`, metres (0 for none): the amplitude of a
/// motion (paper section 4.2).
pub fn box_diagonal(points: &[Point3<f64>]) -> f64 {
    let Some(first) = points.first() else {
        return 0.0;
    };
    let (mut lo, mut hi) = (first.coords, first.coords);
    for p in points {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    (hi - lo).norm()
}

impl MotionCurve {
    /// The curve of `node` at `gamma` over `frames` of `poses` (world transforms per frame).
    pub fn new(
        node: &SkeletalNode,
        poses: &[Pose],
        frames: Range<usize>,
        gamma: f64,
        frame_time: f64,
    ) -> MotionCurve {
        let mut global = Vec::with_capacity(frames.len());
        let mut local = Vec::with_capacity(frames.len());
        for pose in &poses[frames.clone()] {
            let p = point_at_gamma(&node.path, pose, gamma);
            global.push(p);
            local.push(match node.frame_joint {
                Some(f) => pose[f].inverse_transform_point(&p),
                None => p,
            });
        }
        MotionCurve {
            frames,
            global,
            local,
            frame_time,
        }
    }

    /// Amplitude of the global curve (its box diagonal), metres.
    pub fn global_amplitude(&self) -> f64 {
        box_diagonal(&self.global)
    }

    /// Amplitude of the local curve, metres.
    pub fn local_amplitude(&self) -> f64 {
        box_diagonal(&self.local)
    }

    /// Length of the global curve (sum of its steps), metres.
    pub fn length(&self) -> f64 {
        self.global.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
    }

    /// Speed of the global curve at each frame, metres per second (central differences,
    /// one-sided at the ends; 0 for a single frame).
    pub fn speeds(&self) -> Vec<f64> {
        let n = self.global.len();
        (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                if a == b {
                    0.0
                } else {
                    (self.global[b] - self.global[a]).norm() / ((b - a) as f64 * self.frame_time)
                }
            })
            .collect()
    }

    /// The least-squares velocity (metres per second) of the global points `range` (indices
    /// into the curve): the slope of the line fitted through them over time; zero for fewer
    /// than two points.
    pub fn fitted_velocity(&self, range: Range<usize>) -> Vector3<f64> {
        let pts = &self.global[range];
        let n = pts.len() as f64;
        if pts.len() < 2 {
            return Vector3::zeros();
        }
        let t_mean = (n - 1.0) / 2.0;
        let p_mean = pts.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
        let (mut num, mut den) = (Vector3::zeros(), 0.0);
        for (i, p) in pts.iter().enumerate() {
            let dt = i as f64 - t_mean;
            num += (p.coords - p_mean) * dt;
            den += dt * dt;
        }
        num / den / self.frame_time
    }
}

#[cfg(test)]
mod tests {
    use super::super::hierarchy::Hierarchy;
    use super::super::test_rig::Rig;
    use super::*;

    #[test]
    fn gamma_walks_the_arm_by_length() {
        let rig = Rig::new(1);
        let m = rig.motion();
        let h = Hierarchy::new(m.skeleton());
        let arm = h.level(3).find(|n| n.name == "left arm").unwrap();
        let pose = m.joint_transforms(0);
        // Shoulder joint at x = 0.2, path 0.28 + 0.25 + 0.1 = 0.63 m along +X.
        let p = point_at_gamma(&arm.path, &pose, 0.5);
        assert!((p.x - (0.2 + 0.315)).abs() < 1e-12, "{p}");
        let tip = point_at_gamma(&arm.path, &pose, 1.0);
        assert!((tip.x - 0.83).abs() < 1e-12);
        assert!((box_diagonal(&[p, tip]) - 0.315).abs() < 1e-12);
    }

    #[test]
    fn local_curve_leaves_out_the_body_above() {
        let mut rig = Rig::new(10);
        for f in 0..10 {
            rig.set_position(f, "Hips", [0.1 * f as f64, 0.0, 0.0]);
        }
        let m = rig.motion();
        let poses = m.all_joint_transforms();
        let h = Hierarchy::new(m.skeleton());
        let arm = h.level(3).find(|n| n.name == "left arm").unwrap();
        let c = MotionCurve::new(arm, &poses, 0..10, 0.75, rig.frame_time);
        assert!(c.local_amplitude() < 1e-12);
        assert!((c.global_amplitude() - 0.9).abs() < 1e-12);
        let v = c.fitted_velocity(0..10);
        assert!((v - Vector3::new(6.0, 0.0, 0.0)).norm() < 1e-9, "{v}");
    }
}
