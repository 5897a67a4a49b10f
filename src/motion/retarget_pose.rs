//! One frame of retargeting: the target's world joint rotations from the source's pose by the
//! [`Plan`], and its joint positions with the root placed so that the hips' midpoint is the
//! source's scaled by the leg-length ratio.

use nalgebra::{Matrix3, Point3, Vector3};

use super::retarget_geometry::{frame, rotation_between};
use super::retarget_plan::{Driver, Plan};
use super::retarget_rig::RigView;
use super::Pose;

/// The target's pose in one frame.
#[derive(Clone, Debug)]
pub(super) struct TargetPose {
    /// World rotation of every joint relative to rest (world axes).
    pub rotations: Vec<Matrix3<f64>>,
    /// World position of every joint, metres.
    pub positions: Vec<Point3<f64>>,
}

/// The target's pose for the source pose `source` (world transforms, see `kinematics.rs`);
/// `scale` is the leg-length ratio, target over source.
pub(super) fn solve_frame(
    plan: &Plan,
    src: &RigView,
    tgt: &RigView,
    scale: f64,
    source: &Pose,
) -> TargetPose {
    let q: Vec<Matrix3<f64>> = source
        .iter()
        .map(|t| t.rotation.to_rotation_matrix().into_inner())
        .collect();
    let p: Vec<Point3<f64>> = source
        .iter()
        .map(|t| Point3::from(t.translation.vector))
        .collect();
    let joints = &tgt.skeleton.joints;
    let mut w = vec![Matrix3::identity(); joints.len()];
    for (j, driver) in plan.drivers.iter().enumerate() {
        w[j] = match driver {
            Driver::Rest => continue,
            Driver::Aligned { source, align } => q[*source] * align,
            Driver::Segment(s) => {
                let s = &plan.segments[*s];
                let d = p[s.src.1] - p[s.src.0];
                match frame(&d, &(q[s.twist] * s.src_ref)) {
                    Some(f) => f * s.target_rest_t,
                    None => q[s.twist] * s.align,
                }
            }
        };
    }
    for fix in &plan.fixes {
        let mut at = Vector3::zeros();
        for pair in fix.joints.windows(2) {
            at += w[pair[0]] * (tgt.rest[pair[1]] - tgt.rest[pair[0]]);
        }
        let swing = rotation_between(&at, &(p[fix.src.1] - p[fix.src.0]));
        for &j in &fix.joints[..fix.joints.len() - 1] {
            w[j] = swing * w[j];
        }
    }
    let mut positions = vec![Point3::origin(); joints.len()];
    for (j, joint) in joints.iter().enumerate() {
        if let Some(parent) = joint.parent {
            if matches!(plan.drivers[j], Driver::Rest) {
                w[j] = w[parent];
            }
            positions[j] = positions[parent] + w[parent] * (tgt.rest[j] - tgt.rest[parent]);
        }
    }
    let mid = |pos: &[Point3<f64>], hips: [usize; 2]| {
        Point3::from((pos[hips[0]].coords + pos[hips[1]].coords) * 0.5)
    };
    let shift = mid(&p, src.hips).coords * scale - mid(&positions, tgt.hips).coords;
    for x in &mut positions {
        *x += shift;
    }
    TargetPose {
        rotations: w,
        positions,
    }
}
