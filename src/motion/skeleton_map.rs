//! Locating body parts in a skeleton: [`Skeleton::bone`], [`Skeleton::bones`],
//! [`Skeleton::map`] and [`Skeleton::find_joint`].
//!
//! Structure first, names second: when the skeleton has a human structure
//! (`skeleton_structure.rs`), each part is found in its own chain (`structured_parts.rs`);
//! otherwise the name rules alone (`name_finder.rs`) are tried, and their errors say that the
//! skeleton's structure is not a human one, and why.

use super::joint_name::normalise_joint_name;
use super::name_finder::Finder;
use super::skeleton_structure::{find_human, is_at_or_above, SideSource};
use super::structured_parts::StructuredParts;
use super::{BodyPart, Bone, MotionError, Skeleton};

/// How the parts of a skeleton were found.
#[derive(Clone, Debug, PartialEq)]
pub enum MapMethod {
    /// By the human structure (legs, spine, arms and head chains), names deciding within.
    Structure {
        /// Where the legs' sides came from.
        leg_sides: SideSource,
        /// Where the arms' sides came from.
        arm_sides: SideSource,
    },
    /// By names alone, as the structure is not a human one for the reason given.
    Names {
        /// Why the structure is not taken for a human, e.g. "its spine runs across".
        not_human: String,
    },
}

/// How a skeleton's joints map to body parts (what `mosculp inspect` prints).
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletonMap {
    /// Every part of [`BodyPart::ALL`], in that order, with its bone or why it was not found.
    pub bones: Vec<(BodyPart, Result<Bone, String>)>,
    /// The part each joint belongs to, indexed like [`Skeleton::joints`]; `None` where no
    /// part was found above or at the joint. A joint between a part's two ends belongs to it,
    /// joints above the hip joints to the pelvis, others (clavicles, fingers, twist bones,
    /// props, end sites) to the part of their nearest ancestor that has one.
    pub joint_parts: Vec<Option<BodyPart>>,
    /// How the parts were found.
    pub method: MapMethod,
    /// The parts a map file gave (see `map_file.rs`), in its order.
    pub overridden: Vec<BodyPart>,
}

impl SkeletonMap {
    /// Whether every part was found (the skeleton can be sculpted as a human body).
    pub fn is_complete(&self) -> bool {
        self.bones.iter().all(|(_, b)| b.is_ok())
    }

    /// This map with the parts of `bones` replaced (a map file's), the joints' parts redone.
    pub fn overridden(mut self, skeleton: &Skeleton, bones: &[Bone]) -> SkeletonMap {
        for bone in bones {
            if let Some(slot) = self.bones.iter_mut().find(|(p, _)| *p == bone.part) {
                slot.1 = Ok(*bone);
            }
            self.overridden.push(bone.part);
        }
        self.joint_parts = joint_parts(skeleton, &self.bones);
        self
    }
}

/// The error of the name rules, saying also why the structure is not a human one.
fn not_human(e: MotionError, reason: &str) -> MotionError {
    match e {
        MotionError::UnknownPart {
            part,
            missing,
            joints,
        } => MotionError::UnknownPart {
            part,
            missing: format!(
                "{missing}; the skeleton is not a human one by its structure: {reason}; \
                 the parts of a human body need a human skeleton"
            ),
            joints,
        },
        other => other,
    }
}

/// The part of every joint for the bones found (rules at [`SkeletonMap::joint_parts`]).
fn joint_parts(
    skeleton: &Skeleton,
    bones: &[(BodyPart, Result<Bone, String>)],
) -> Vec<Option<BodyPart>> {
    let n = skeleton.joints.len();
    let mut parts: Vec<Option<BodyPart>> = vec![None; n];
    let found = || bones.iter().filter_map(|(_, b)| b.as_ref().ok());
    for bone in found().filter(|b| b.part != BodyPart::Pelvis) {
        let mut cur = bone.end;
        while cur != bone.start && is_at_or_above(skeleton, bone.start, cur) {
            let Some(p) = skeleton.joints[cur].parent else {
                break;
            };
            cur = p;
            parts[cur] = parts[cur].or(Some(bone.part));
        }
        parts[bone.start] = parts[bone.start].or(Some(bone.part));
    }
    for bone in found().filter(|b| b.part == BodyPart::Pelvis) {
        for (j, part) in parts.iter_mut().enumerate() {
            if part.is_none()
                && (is_at_or_above(skeleton, j, bone.start)
                    || is_at_or_above(skeleton, j, bone.end))
            {
                *part = Some(BodyPart::Pelvis);
            }
        }
    }
    for j in 0..n {
        if parts[j].is_none() {
            parts[j] = skeleton.joints[j].parent.and_then(|p| parts[p]);
        }
    }
    parts
}

impl Skeleton {
    /// Locates a body part (rules in the docs of `skeleton_map.rs`).
    ///
    /// # Errors
    /// [`MotionError::UnknownPart`] saying which joint is missing and listing all joint names.
    pub fn bone(&self, part: BodyPart) -> Result<Bone, MotionError> {
        Ok(self.bones(&[part])?[0])
    }

    /// Locates several body parts, in the order given.
    ///
    /// # Errors
    /// As [`Skeleton::bone`], for the first part that cannot be found.
    pub fn bones(&self, parts: &[BodyPart]) -> Result<Vec<Bone>, MotionError> {
        let given = |part: BodyPart| self.part_overrides.iter().find(|b| b.part == part).copied();
        match find_human(self) {
            Ok(human) => {
                let found = StructuredParts::new(self, &human);
                Ok(parts
                    .iter()
                    .map(|&p| given(p).unwrap_or_else(|| found.bone(p)))
                    .collect())
            }
            Err(reason) => {
                let finder = Finder::new(self);
                parts
                    .iter()
                    .map(|&p| match given(p) {
                        Some(bone) => Ok(bone),
                        None => finder.bone(p).map_err(|e| not_human(e, &reason)),
                    })
                    .collect()
            }
        }
    }

    /// The mapping of every joint to a body part, and how it was found.
    pub fn map(&self) -> SkeletonMap {
        let (bones, method) = match find_human(self) {
            Ok(human) => {
                let found = StructuredParts::new(self, &human);
                let bones = BodyPart::ALL.map(|p| (p, Ok(found.bone(p)))).to_vec();
                let method = MapMethod::Structure {
                    leg_sides: human.leg_sides,
                    arm_sides: human.arm_sides,
                };
                (bones, method)
            }
            Err(reason) => {
                let finder = Finder::new(self);
                let bones = BodyPart::ALL
                    .map(|p| (p, finder.bone(p).map_err(|e| e.to_string())))
                    .to_vec();
                (bones, MapMethod::Names { not_human: reason })
            }
        };
        let map = SkeletonMap {
            joint_parts: joint_parts(self, &bones),
            bones,
            method,
            overridden: Vec::new(),
        };
        if self.part_overrides.is_empty() {
            map
        } else {
            map.overridden(self, &self.part_overrides)
        }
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
