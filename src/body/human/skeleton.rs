//! The body's rig as a [`motion::Skeleton`](crate::motion::Skeleton), so that it maps,
//! animates and retargets like any BVH rig: CMU joint names, offsets in metres with +Z up
//! (use it with [`LengthUnit::Metre`] and [`UpAxis::Z`], as [`HumanBody::rest_motion`] does).

use crate::motion::{Channel, Joint, LengthUnit, Motion, MotionError, Skeleton, UpAxis};

use super::HumanBody;

/// Source name of the motions made by [`HumanBody::rest_motion`].
pub const HUMAN_SKELETON_SOURCE: &str = "the human body's rig";

impl HumanBody<'_> {
    /// The rig at this shape: one joint per `cmu_mb` bone head and an end site per leaf
    /// bone's tail, each offset its rest position minus its parent's (the root's offset is
    /// its rest position), in metres with +Z up. The root has CMU's six channels
    /// (`Xposition Yposition Zposition Zrotation Yrotation Xrotation`), the other joints
    /// `Zrotation Yrotation Xrotation`. Joint `j` is joint `j` of [`HumanBody::joints`].
    pub fn skeleton(&self) -> Skeleton {
        use Channel::*;
        let joints = self
            .model
            .joints
            .iter()
            .zip(&self.joints)
            .map(|(j, p)| {
                let offset = match j.parent {
                    Some(parent) => p - self.joints[parent],
                    None => p.coords,
                };
                let channels = match (j.parent, j.is_end_site) {
                    (_, true) => Vec::new(),
                    (None, false) => vec![
                        Xposition, Yposition, Zposition, Zrotation, Yrotation, Xrotation,
                    ],
                    (Some(_), false) => vec![Zrotation, Yrotation, Xrotation],
                };
                Joint {
                    name: j.name.clone(),
                    parent: j.parent,
                    offset,
                    channels,
                    is_end_site: j.is_end_site,
                }
            })
            .collect();
        Skeleton {
            joints,
            part_overrides: Vec::new(),
        }
    }

    /// A one-frame motion of [`HumanBody::skeleton`] at rest (every channel zero), in metres
    /// with +Z up, 1/120 s per frame: a template for motions of the body
    /// ([`Motion::with_frames`]).
    ///
    /// # Errors
    /// As [`Motion::new`] (not expected: the skeleton is checked when the asset is read).
    pub fn rest_motion(&self) -> Result<Motion, MotionError> {
        let skeleton = self.skeleton();
        let row = vec![0.0; skeleton.channel_count()];
        Motion::new(
            skeleton,
            vec![row],
            1.0 / 120.0,
            LengthUnit::Metre,
            UpAxis::Z,
            HUMAN_SKELETON_SOURCE,
        )
    }
}
