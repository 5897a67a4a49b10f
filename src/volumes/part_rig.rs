//! Which joints stand for a body part's point and orientation in one skeleton ([`PartRig`]),
//! and a part's point over a whole motion; shared by key detection, take segmentation and
//! the tracks of [`part_track`](super::part_track), whose docs say which joint is used.

use nalgebra::Point3;

use crate::motion::{BodyPart, Bone, Motion, MotionError, Skeleton};

/// How to find a part's point and orientation in one skeleton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PartRig {
    /// The point is the midpoint of joints `a` and `b` (equal for a single joint).
    pub a: usize,
    pub b: usize,
    /// Joint whose rotation is the part's orientation.
    pub orient: usize,
}

impl PartRig {
    pub(crate) fn new(skeleton: &Skeleton, part: BodyPart) -> Result<PartRig, MotionError> {
        Ok(PartRig::from_bone(skeleton, skeleton.bone(part)?))
    }

    pub(crate) fn from_bone(skeleton: &Skeleton, bone: Bone) -> PartRig {
        let part = bone.part;
        let parent = |j: usize| skeleton.joints[j].parent.unwrap_or(j);
        match part {
            BodyPart::Pelvis => PartRig {
                a: bone.start,
                b: bone.end,
                orient: common_ancestor(skeleton, bone.start, bone.end),
            },
            BodyPart::Torso => PartRig {
                a: bone.end,
                b: bone.end,
                orient: parent(bone.end),
            },
            BodyPart::Head | BodyPart::Neck => PartRig {
                a: bone.start,
                b: bone.end,
                orient: bone.start,
            },
            _ => PartRig {
                a: bone.start,
                b: bone.start,
                orient: bone.start,
            },
        }
    }

    pub(crate) fn point(&self, joints: &[Point3<f64>]) -> Point3<f64> {
        Point3::from((joints[self.a].coords + joints[self.b].coords) * 0.5)
    }
}

/// Nearest common ancestor of two joints (parents have smaller indices).
fn common_ancestor(skeleton: &Skeleton, mut a: usize, mut b: usize) -> usize {
    while a != b {
        if a > b {
            match skeleton.joints[a].parent {
                Some(p) => a = p,
                None => return a,
            }
        } else {
            match skeleton.joints[b].parent {
                Some(p) => b = p,
                None => return b,
            }
        }
    }
    a
}

/// The point of `part` (see [`part_track`](super::part_track)'s docs) at every frame, world
/// metres, as recorded (no alignment).
pub(crate) fn part_points(
    motion: &Motion,
    part: BodyPart,
) -> Result<Vec<Point3<f64>>, MotionError> {
    let rig = PartRig::new(motion.skeleton(), part)?;
    Ok(motion
        .all_joint_positions()
        .iter()
        .map(|p| rig.point(p))
        .collect())
}
