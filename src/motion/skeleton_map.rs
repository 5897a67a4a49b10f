//! Locating body parts in a skeleton: [`Skeleton::bone`], [`Skeleton::bones`] and
//! [`Skeleton::find_joint`].

use super::joint_name::normalise_joint_name;
use super::name_finder::Finder;
use super::{BodyPart, Bone, MotionError, Skeleton};

impl Skeleton {
    /// Locates a body part (rules in the docs of `name_finder.rs`).
    ///
    /// # Errors
    /// [`MotionError::UnknownPart`] saying which joint is missing and listing all joint names.
    pub fn bone(&self, part: BodyPart) -> Result<Bone, MotionError> {
        Finder::new(self).bone(part)
    }

    /// Locates several body parts, in the order given.
    ///
    /// # Errors
    /// As [`Skeleton::bone`], for the first part that cannot be found.
    pub fn bones(&self, parts: &[BodyPart]) -> Result<Vec<Bone>, MotionError> {
        let finder = Finder::new(self);
        parts.iter().map(|&p| finder.bone(p)).collect()
    }

    /// Index of the joint called `name`: an exact match, else a case-insensitive one, else the
    /// first joint whose normalised name (side and core, see `joint_name.rs`) equals
    /// that of `name` (so "LeftArm" finds "mixamorig:LeftArm" and "left_arm").
    pub fn find_joint(&self, name: &str) -> Option<usize> {
        let joints = &self.joints;
        joints
            .iter()
            .position(|j| j.name == name)
            .or_else(|| {
                joints
                    .iter()
                    .position(|j| j.name.eq_ignore_ascii_case(name))
            })
            .or_else(|| {
                let key = normalise_joint_name(name);
                if key.core.is_empty() {
                    return None;
                }
                joints.iter().position(|j| {
                    let k = normalise_joint_name(&j.name);
                    k.side == key.side && k.core == key.core
                })
            })
    }

    /// Names of all joints, in file order.
    pub fn joint_names(&self) -> Vec<&str> {
        self.joints.iter().map(|j| j.name.as_str()).collect()
    }
}
