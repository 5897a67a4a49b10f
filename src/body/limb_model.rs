//! The limb model: every body part a round cone along its bone, radii proportional to the
//! bone's rest length, the head a sphere; for a skeleton that is not a human one (a
//! quadruped, a single arm, a prop), one capsule per bone ([`BodyModel::per_bone`]).

use std::collections::BTreeMap;

use nalgebra::Point3;

use super::round_cone::RoundCone;
use crate::motion::{BodyPart, Bone, Motion, MotionError};

/// Radii of one part as fractions of its bone's rest length: `(at the bone's start, at its
/// end)`. For the head, the first number is the sphere's radius as a fraction of the torso's
/// length (head bones are too unevenly defined across skeletons to scale a head from).
pub type RadiusRatios = (f64, f64);

/// Default radius ratios, chosen from adult proportions (a 0.28 m upper arm gets 48 mm at the
/// shoulder and 34 mm at the elbow; a 0.42 m thigh 67 mm and 46 mm).
pub fn default_radius_ratios(part: BodyPart) -> RadiusRatios {
    use BodyPart::*;
    match part {
        Head => (0.21, 0.21),
        Neck => (0.45, 0.45),
        Torso => (0.24, 0.27),
        Pelvis => (0.55, 0.55),
        LeftUpperArm | RightUpperArm => (0.17, 0.12),
        LeftForearm | RightForearm => (0.13, 0.09),
        LeftHand | RightHand => (0.20, 0.12),
        LeftThigh | RightThigh => (0.16, 0.11),
        LeftShin | RightShin => (0.11, 0.075),
        LeftFoot | RightFoot => (0.19, 0.12),
    }
}

/// Options of the limb model.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyOptions {
    /// Multiplies every radius. Default 1.0.
    pub radius_scale: f64,
    /// Radius ratios that replace [`default_radius_ratios`] for some parts. Default none.
    pub ratio_overrides: BTreeMap<BodyPart, RadiusRatios>,
}

impl Default for BodyOptions {
    fn default() -> Self {
        BodyOptions {
            radius_scale: 1.0,
            ratio_overrides: BTreeMap::new(),
        }
    }
}

/// What a limb stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimbLabel {
    /// A body part of a human skeleton.
    Part(BodyPart),
    /// On a skeleton that is not a human one: the bone that ends at this joint (index into
    /// the skeleton's joints), named after it.
    Joint(usize),
}

/// One limb: a bone, what it stands for, and its radii in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limb {
    /// Joint index of the bone's start (where `radius_start` applies).
    pub start: usize,
    /// Joint index of the bone's end.
    pub end: usize,
    /// The body part or joint the limb stands for.
    pub label: LimbLabel,
    /// Radius at the bone's start joint, metres.
    pub radius_start: f64,
    /// Radius at the bone's end joint, metres.
    pub radius_end: f64,
}

impl Limb {
    /// The limb's shape for joint positions of one frame (world metres). The head is a
    /// sphere centred half-way along its bone.
    pub fn shape(&self, joints: &[Point3<f64>]) -> RoundCone {
        let (a, b) = (joints[self.start], joints[self.end]);
        if self.label == LimbLabel::Part(BodyPart::Head) {
            RoundCone::sphere(nalgebra::center(&a, &b), self.radius_start)
        } else {
            RoundCone {
                a,
                b,
                radius_a: self.radius_start,
                radius_b: self.radius_end,
            }
        }
    }

    /// Index of the limb's colour among the part colours: the body part's, or the joint's.
    pub fn colour_index(&self) -> usize {
        match self.label {
            LimbLabel::Part(part) => part as usize,
            LimbLabel::Joint(joint) => joint,
        }
    }
}

/// Radius of a bone's capsule in the per-bone model, as a fraction of its rest length.
const PER_BONE_RADIUS_RATIO: f64 = 0.12;
/// Smallest and largest capsule radius of the per-bone model, as fractions of the rest
/// pose's largest extent (so that tiny end bones stay visible and long ones stay slim).
const PER_BONE_RADIUS_RANGE: (f64, f64) = (0.01, 0.04);

/// The body as limbs for a chosen set of parts of one skeleton.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyModel {
    /// Limbs in the order of the requested parts.
    pub limbs: Vec<Limb>,
}

impl BodyModel {
    /// Builds the limbs of `parts` for `motion`'s skeleton with default options.
    ///
    /// # Errors
    /// [`MotionError`] when a part has no matching joints (the message lists the joints).
    pub fn new(motion: &Motion, parts: &[BodyPart]) -> Result<Self, MotionError> {
        Self::with(motion, parts, &BodyOptions::default())
    }

    /// Builds the limbs of `parts` with `options`; bone lengths are rest lengths in metres.
    ///
    /// # Errors
    /// As [`BodyModel::new`].
    pub fn with(
        motion: &Motion,
        parts: &[BodyPart],
        options: &BodyOptions,
    ) -> Result<Self, MotionError> {
        let rest = motion.rest_positions();
        let bone_length = |bone: &Bone| (rest[bone.end] - rest[bone.start]).norm();
        let torso = motion.skeleton().bone(BodyPart::Torso).ok();
        let torso_length = torso.as_ref().map(bone_length);
        let limbs = motion
            .skeleton()
            .bones(parts)?
            .into_iter()
            .map(|bone| {
                let (ratio_start, ratio_end) = options
                    .ratio_overrides
                    .get(&bone.part)
                    .copied()
                    .unwrap_or_else(|| default_radius_ratios(bone.part));
                let length = match bone.part {
                    // A head is scaled from the torso; lacking one, from its own bone.
                    BodyPart::Head => torso_length.unwrap_or_else(|| 2.5 * bone_length(&bone)),
                    _ => bone_length(&bone),
                };
                Limb {
                    start: bone.start,
                    end: bone.end,
                    label: LimbLabel::Part(bone.part),
                    radius_start: ratio_start * length * options.radius_scale,
                    radius_end: ratio_end * length * options.radius_scale,
                }
            })
            .collect();
        Ok(BodyModel { limbs })
    }

    /// One capsule per bone of `motion`'s skeleton (every joint with a parent, end sites
    /// included, bones of zero rest length left out), for skeletons that are not human ones.
    /// Radius 12% of the bone's rest length, kept within 1% to 4% of the rest pose's largest
    /// extent, times `options.radius_scale`. `None` when the skeleton has no bone of
    /// positive length.
    pub fn per_bone(motion: &Motion, options: &BodyOptions) -> Option<Self> {
        let rest = motion.rest_positions();
        let extent = crate::mesh::Aabb::from_points(&rest).map_or(0.0, |b| b.size().max());
        let (low, high) = PER_BONE_RADIUS_RANGE;
        let limbs: Vec<Limb> = motion
            .skeleton()
            .joints
            .iter()
            .enumerate()
            .filter_map(|(end, joint)| {
                let start = joint.parent?;
                let length = (rest[end] - rest[start]).norm();
                (length > 1e-9).then(|| {
                    let radius = (PER_BONE_RADIUS_RATIO * length)
                        .clamp(low * extent, high * extent)
                        * options.radius_scale;
                    Limb {
                        start,
                        end,
                        label: LimbLabel::Joint(end),
                        radius_start: radius,
                        radius_end: radius,
                    }
                })
            })
            .collect();
        (!limbs.is_empty()).then_some(BodyModel { limbs })
    }

    /// Whether the limbs are the per-bone capsules of a skeleton that is not a human one.
    pub fn is_per_bone(&self) -> bool {
        self.limbs
            .iter()
            .any(|l| matches!(l.label, LimbLabel::Joint(_)))
    }

    /// The shapes of all limbs for joint positions of one frame.
    pub fn shapes<'a>(&'a self, joints: &'a [Point3<f64>]) -> impl Iterator<Item = RoundCone> + 'a {
        self.limbs.iter().map(move |limb| limb.shape(joints))
    }

    /// The largest radius of any limb, metres.
    pub fn max_radius(&self) -> f64 {
        self.limbs
            .iter()
            .map(|l| l.radius_start.max(l.radius_end))
            .fold(0.0, f64::max)
    }

    /// The smallest radius of any limb, metres.
    pub fn min_radius(&self) -> f64 {
        self.limbs
            .iter()
            .map(|l| l.radius_start.min(l.radius_end))
            .fold(f64::INFINITY, f64::min)
    }
}
