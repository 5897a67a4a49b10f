//! Retargeting: a motion of one mapped skeleton played by another ([`retarget`]).
//!
//! Every mapped target bone's world direction follows the matching source bone's, frame by
//! frame, after a per-bone rest-pose alignment (so T-pose and A-pose sources or targets give
//! the same result); chains of different joint counts are matched part by part; unmapped
//! target joints keep their rest orientation relative to their parent (`retarget_plan.rs`).
//! The root trajectory is the source's scaled by the leg-length ratio (the hips' midpoint
//! follows the source's, times the ratio, about the world origin), and the feet are kept on
//! the ground where the source's are by a small vertical root correction
//! (`retarget_feet.rs`). The result is a [`Motion`] on the target skeleton with the source's
//! frames and rate, and a [`RetargetReport`].

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::retarget_channels::ChannelWriter;
use super::retarget_error::RetargetError;
use super::retarget_feet::{foot_correction, ContactRule, FeetJoints};
use super::retarget_plan::Plan;
use super::retarget_pose::{solve_frame, TargetPose};
use super::retarget_report::{position_errors, RetargetReport};
use super::retarget_rig::{RigView, TargetRig};
use super::{JointPositions, Motion};
use crate::units::is_positive_finite;

/// How to retarget.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RetargetOptions {
    /// Highest height of a foot's lowest joint over the floor that still touches it, metres
    /// (source scale). Default 0.05.
    pub contact_height_m: f64,
    /// Fastest speed of a foot that still stands, metres per second (source scale).
    /// Default 0.5.
    pub contact_speed_m_s: f64,
    /// Whether to move the root up or down so that the target's feet are as high over the
    /// floor as the source's (scaled) while those touch it. Default true.
    pub keep_feet_on_ground: bool,
}

impl Default for RetargetOptions {
    fn default() -> Self {
        RetargetOptions {
            contact_height_m: 0.05,
            contact_speed_m_s: 0.5,
            keep_feet_on_ground: true,
        }
    }
}

/// A retargeted motion and what was done to make it.
#[derive(Clone, Debug)]
pub struct Retargeted {
    /// The motion on the target skeleton (with the channels it needed, see
    /// [`RetargetReport::changed_channels`]): the source's frames and frame time, the
    /// target's unit and up axis.
    pub motion: Motion,
    /// The parts matched, the contacts and the joint-position errors.
    pub report: RetargetReport,
}

/// The source motion played by the target rig (rules in the module docs).
///
/// # Errors
/// [`RetargetError::BadOption`] for a threshold that is not a positive number;
/// [`RetargetError::MissingPart`] naming the motion or rig when a thigh or shin is not found
/// or the hips coincide; [`RetargetError::Motion`] when the target skeleton is not a valid one.
pub fn retarget(
    source: &Motion,
    target: &TargetRig,
    options: &RetargetOptions,
) -> Result<Retargeted, RetargetError> {
    for (name, value, unit) in [
        ("contact_height_m", options.contact_height_m, "metres"),
        (
            "contact_speed_m_s",
            options.contact_speed_m_s,
            "metres per second",
        ),
    ] {
        if !is_positive_finite(value) {
            return Err(RetargetError::BadOption { name, value, unit });
        }
    }
    let src = RigView::new(
        source.skeleton(),
        source.unit(),
        source.up(),
        source.source(),
    )?;
    let tgt = RigView::new(target.skeleton, target.unit, target.up, target.name)?;
    let plan = Plan::new(&src, &tgt);
    let scale = tgt.leg_length / src.leg_length;
    let poses = source.all_joint_transforms();
    let mut solved: Vec<TargetPose> = poses
        .par_iter()
        .map(|pose| solve_frame(&plan, &src, &tgt, scale, pose))
        .collect();
    let source_positions: Vec<JointPositions> = poses
        .iter()
        .map(|pose| {
            pose.iter()
                .map(|t| Point3::from(t.translation.vector))
                .collect()
        })
        .collect();
    let feet = |rig: &RigView| -> FeetJoints { [rig.foot_joints(0), rig.foot_joints(1)] };
    let target_positions: Vec<JointPositions> =
        solved.iter().map(|p| p.positions.clone()).collect();
    let rule = ContactRule {
        height: options.contact_height_m,
        speed: options.contact_speed_m_s,
        period: source.frame_period(),
    };
    let (src_feet, tgt_feet) = (feet(&src), feet(&tgt));
    let mut correction = foot_correction(
        &source_positions,
        &target_positions,
        (&src_feet, &tgt_feet),
        scale,
        rule,
    );
    if !options.keep_feet_on_ground {
        correction.lift.iter_mut().for_each(|l| *l = 0.0);
    }
    for (pose, lift) in solved.iter_mut().zip(&correction.lift) {
        pose.positions[0] += Vector3::z() * *lift;
    }
    let writer = ChannelWriter::new(target.skeleton, target.unit, target.up);
    let mut previous = vec![[0.0; 3]; target.skeleton.joints.len()];
    let rows: Vec<Vec<f64>> = solved
        .iter()
        .map(|p| writer.row(&p.rotations, &p.positions[0], &mut previous))
        .collect();
    let motion = Motion::new(
        writer.skeleton.clone(),
        rows,
        source.frame_time(),
        target.unit,
        target.up,
        format!("{} retargeted onto {}", source.source(), target.name),
    )?;
    let played = motion.all_joint_positions();
    let (frame_errors, mean, worst, worst_frame) =
        position_errors(&source_positions, &played, &plan.mapped, scale);
    let report = RetargetReport {
        parts: plan.parts,
        leg_ratio: scale,
        mapped_joints: plan.mapped,
        contacts: correction.contacts,
        root_lift_m: correction.lift,
        floor_m: correction.floor,
        frame_errors,
        mean_error_m: mean,
        worst_error_m: worst,
        worst_frame,
        changed_channels: writer.changed,
    };
    Ok(Retargeted { motion, report })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::{parse_bvh, BvhOptions};

    #[test]
    fn identity_keeps_every_joint_of_the_default_clip() {
        let m = crate::motion::default_motion();
        let out = retarget(&m, &TargetRig::of(&m), &RetargetOptions::default()).unwrap();
        assert!((out.report.leg_ratio - 1.0).abs() < 1e-12);
        let (a, b) = (m.all_joint_positions(), out.motion.all_joint_positions());
        let mut worst = 0.0_f64;
        for (mapped, _) in &out.report.mapped_joints {
            for (pa, pb) in a.iter().zip(&b) {
                worst = worst.max((pa[*mapped] - pb[*mapped]).norm());
            }
        }
        assert!(worst < 1e-9, "{worst}");
    }

    #[test]
    fn bad_options_and_legless_skeletons_are_errors() {
        let m = crate::motion::default_motion();
        let bad = RetargetOptions {
            contact_speed_m_s: -1.0,
            ..RetargetOptions::default()
        };
        let e = retarget(&m, &TargetRig::of(&m), &bad).unwrap_err();
        assert!(e.to_string().contains("contact_speed_m_s"), "{e}");
        let arm = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n\
                   End Site\n{\nOFFSET 0 10 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0\n";
        let arm = parse_bvh(arm, "arm.bvh", &BvhOptions::default()).unwrap();
        let e = retarget(&arm, &TargetRig::of(&m), &RetargetOptions::default()).unwrap_err();
        assert!(e.to_string().contains("arm.bvh"), "{e}");
    }
}
