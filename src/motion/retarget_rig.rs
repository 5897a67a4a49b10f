//! One skeleton as retargeting sees it ([`RigView`]): rest joint positions in world metres,
//! the mapped parts, the body's rest axes and leg length; and the public description of a
//! skeleton to retarget onto ([`TargetRig`]).

use nalgebra::{Point3, Vector3};

use super::retarget_error::RetargetError;
use super::{BodyPart, Bone, FkPlan, LengthUnit, Motion, Skeleton, UpAxis};

/// A skeleton to retarget onto: its joints, the length unit and up axis its offsets are in,
/// and a name for messages (the rig's file, or a description).
#[derive(Clone, Copy, Debug)]
pub struct TargetRig<'a> {
    /// The target's joint hierarchy (offsets in `unit` along the axes `up` says).
    pub skeleton: &'a Skeleton,
    /// The length unit of the offsets.
    pub unit: LengthUnit,
    /// Which axis of the offsets points up.
    pub up: UpAxis,
    /// Name of the rig in messages and in the retargeted motion's source.
    pub name: &'a str,
}

impl<'a> TargetRig<'a> {
    /// The rig of a motion read from a file (its skeleton, unit, up axis and source name).
    pub fn of(motion: &'a Motion) -> TargetRig<'a> {
        TargetRig {
            skeleton: motion.skeleton(),
            unit: motion.unit(),
            up: motion.up(),
            name: motion.source(),
        }
    }
}

/// The legs' parts, which every retargeting needs.
const LEG_PARTS: [BodyPart; 4] = [
    BodyPart::LeftThigh,
    BodyPart::LeftShin,
    BodyPart::RightThigh,
    BodyPart::RightShin,
];

/// One skeleton, prepared for retargeting.
#[derive(Clone, Debug)]
pub(super) struct RigView<'a> {
    /// The joints.
    pub skeleton: &'a Skeleton,
    /// Name in messages.
    pub name: &'a str,
    /// Rest positions of the joints, world metres.
    pub rest: Vec<Point3<f64>>,
    /// The bone of every part of [`BodyPart::ALL`], in that order, where found.
    pub bones: Vec<Option<Bone>>,
    /// Left and right hip joints (the thighs' starts).
    pub hips: [usize; 2],
    /// The performer's left at rest (world, unit, horizontal).
    pub left: Vector3<f64>,
    /// The performer's facing direction at rest (world, unit, horizontal): left x up.
    pub forward: Vector3<f64>,
    /// Mean over both legs of the rest thigh plus shin length, metres.
    pub leg_length: f64,
}

impl<'a> RigView<'a> {
    /// Maps the skeleton and measures its rest pose.
    ///
    /// # Errors
    /// [`RetargetError::MissingPart`] when a thigh or shin is missing or the hips coincide.
    pub fn new(
        skeleton: &'a Skeleton,
        unit: LengthUnit,
        up: UpAxis,
        name: &'a str,
    ) -> Result<RigView<'a>, RetargetError> {
        let fk = FkPlan::new(skeleton, unit.metres(), up);
        let rest = fk.positions(&vec![0.0; fk.channel_count()]);
        let map = skeleton.map();
        let bones: Vec<Option<Bone>> = map.bones.iter().map(|(_, b)| b.clone().ok()).collect();
        let missing = |part: BodyPart, reason: String| RetargetError::MissingPart {
            rig: name.to_string(),
            part: part.name(),
            reason,
        };
        let mut leg_length = 0.0;
        for part in LEG_PARTS {
            match &map.bones[part_index(part)].1 {
                Ok(b) => leg_length += 0.5 * (rest[b.end] - rest[b.start]).norm(),
                Err(reason) => return Err(missing(part, reason.clone())),
            }
        }
        let hip = |part: BodyPart| bones[part_index(part)].map_or(0, |b| b.start);
        let hips = [hip(BodyPart::LeftThigh), hip(BodyPart::RightThigh)];
        let mut across = rest[hips[0]] - rest[hips[1]];
        across.z = 0.0;
        let Some(left) = across.try_normalize(1e-9) else {
            let reason = "the two hip joints are not side by side in the rest pose".to_string();
            return Err(missing(BodyPart::Pelvis, reason));
        };
        if leg_length <= 1e-9 {
            let reason = "the legs have no length in the rest pose".to_string();
            return Err(missing(BodyPart::LeftThigh, reason));
        }
        Ok(RigView {
            skeleton,
            name,
            rest,
            bones,
            hips,
            left,
            forward: left.cross(&Vector3::z()),
            leg_length,
        })
    }

    /// The bone of `part`, where found.
    pub fn bone(&self, part: BodyPart) -> Option<Bone> {
        self.bones[part_index(part)]
    }

    /// The joints from a bone's start down to its end, both included; `None` when the bone is
    /// a single point or its end is not below its start (the pelvis).
    pub fn chain(&self, bone: &Bone) -> Option<Vec<usize>> {
        if bone.start == bone.end {
            return None;
        }
        let mut path = vec![bone.end];
        let mut j = bone.end;
        while j != bone.start {
            j = self.skeleton.joints[j].parent?;
            path.push(j);
        }
        path.reverse();
        Some(path)
    }

    /// The joint nearest the root that has both hips at or below it.
    pub fn hips_fork(&self) -> usize {
        let ancestors = |mut j: usize| {
            let mut up = vec![j];
            while let Some(p) = self.skeleton.joints[j].parent {
                up.push(p);
                j = p;
            }
            up
        };
        let left = ancestors(self.hips[0]);
        ancestors(self.hips[1])
            .into_iter()
            .find(|j| left.contains(j))
            .unwrap_or(0)
    }

    /// The joints whose lowest point is the foot of side `k` (0 left, 1 right): the foot's
    /// chain from the ankle to the toe tip, or the ankle alone where there is no foot part.
    pub fn foot_joints(&self, k: usize) -> Vec<usize> {
        let (foot, shin) = [
            (BodyPart::LeftFoot, BodyPart::LeftShin),
            (BodyPart::RightFoot, BodyPart::RightShin),
        ][k];
        if let Some(chain) = self.bone(foot).and_then(|b| self.chain(&b)) {
            return chain;
        }
        let ankle = self
            .bone(foot)
            .map(|b| b.start)
            .or(self.bone(shin).map(|b| b.end));
        ankle.into_iter().collect()
    }
}

/// Index of `part` in [`BodyPart::ALL`].
pub(super) fn part_index(part: BodyPart) -> usize {
    BodyPart::ALL
        .iter()
        .position(|&p| p == part)
        .unwrap_or_default()
}
