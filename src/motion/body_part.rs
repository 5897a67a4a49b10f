//! Canonical body parts ([`BodyPart`]), the sides of the body ([`Side`]) and a part located
//! in a skeleton ([`Bone`]): the vocabulary that sculptures, body models and volumes share.

use std::fmt;

/// A side of the body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The performer's left.
    Left,
    /// The performer's right.
    Right,
}

/// A canonical body segment, the unit in which sculptures and body models are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum BodyPart {
    /// Head joint to the top of the head (its end site).
    Head,
    /// Base of the neck to the head joint.
    Neck,
    /// Lowest spine joint (or the root) to the base of the neck.
    Torso,
    /// Left hip joint to right hip joint.
    Pelvis,
    /// Left shoulder joint to left elbow.
    LeftUpperArm,
    /// Left elbow to left wrist.
    LeftForearm,
    /// Left wrist to the farthest finger tip.
    LeftHand,
    /// Right shoulder joint to right elbow.
    RightUpperArm,
    /// Right elbow to right wrist.
    RightForearm,
    /// Right wrist to the farthest finger tip.
    RightHand,
    /// Left hip joint to left knee.
    LeftThigh,
    /// Left knee to left ankle.
    LeftShin,
    /// Left ankle to the left toe tip.
    LeftFoot,
    /// Right hip joint to right knee.
    RightThigh,
    /// Right knee to right ankle.
    RightShin,
    /// Right ankle to the right toe tip.
    RightFoot,
}

impl BodyPart {
    /// Every part, head first.
    pub const ALL: [BodyPart; 16] = [
        BodyPart::Head,
        BodyPart::Neck,
        BodyPart::Torso,
        BodyPart::Pelvis,
        BodyPart::LeftUpperArm,
        BodyPart::LeftForearm,
        BodyPart::LeftHand,
        BodyPart::RightUpperArm,
        BodyPart::RightForearm,
        BodyPart::RightHand,
        BodyPart::LeftThigh,
        BodyPart::LeftShin,
        BodyPart::LeftFoot,
        BodyPart::RightThigh,
        BodyPart::RightShin,
        BodyPart::RightFoot,
    ];

    /// Human-readable name, e.g. "left forearm".
    pub fn name(self) -> &'static str {
        match self {
            BodyPart::Head => "head",
            BodyPart::Neck => "neck",
            BodyPart::Torso => "torso",
            BodyPart::Pelvis => "pelvis",
            BodyPart::LeftUpperArm => "left upper arm",
            BodyPart::LeftForearm => "left forearm",
            BodyPart::LeftHand => "left hand",
            BodyPart::RightUpperArm => "right upper arm",
            BodyPart::RightForearm => "right forearm",
            BodyPart::RightHand => "right hand",
            BodyPart::LeftThigh => "left thigh",
            BodyPart::LeftShin => "left shin",
            BodyPart::LeftFoot => "left foot",
            BodyPart::RightThigh => "right thigh",
            BodyPart::RightShin => "right shin",
            BodyPart::RightFoot => "right foot",
        }
    }

    /// Command-line word, e.g. "left-forearm".
    pub fn slug(self) -> &'static str {
        match self {
            BodyPart::Head => "head",
            BodyPart::Neck => "neck",
            BodyPart::Torso => "torso",
            BodyPart::Pelvis => "pelvis",
            BodyPart::LeftUpperArm => "left-upper-arm",
            BodyPart::LeftForearm => "left-forearm",
            BodyPart::LeftHand => "left-hand",
            BodyPart::RightUpperArm => "right-upper-arm",
            BodyPart::RightForearm => "right-forearm",
            BodyPart::RightHand => "right-hand",
            BodyPart::LeftThigh => "left-thigh",
            BodyPart::LeftShin => "left-shin",
            BodyPart::LeftFoot => "left-foot",
            BodyPart::RightThigh => "right-thigh",
            BodyPart::RightShin => "right-shin",
            BodyPart::RightFoot => "right-foot",
        }
    }

    /// The part with this slug (case-insensitive; `_` and spaces may stand for `-`).
    pub fn from_slug(word: &str) -> Option<BodyPart> {
        let w = word.trim().to_ascii_lowercase().replace(['_', ' '], "-");
        BodyPart::ALL.into_iter().find(|p| p.slug() == w)
    }

    /// The side of a limb part; `None` for head, neck, torso and pelvis.
    pub fn side(self) -> Option<Side> {
        use BodyPart::*;
        match self {
            LeftUpperArm | LeftForearm | LeftHand | LeftThigh | LeftShin | LeftFoot => {
                Some(Side::Left)
            }
            RightUpperArm | RightForearm | RightHand | RightThigh | RightShin | RightFoot => {
                Some(Side::Right)
            }
            Head | Neck | Torso | Pelvis => None,
        }
    }

    /// Whether the part is on the left side.
    pub fn is_left(self) -> bool {
        self.side() == Some(Side::Left)
    }

    /// Whether the part is on the right side.
    pub fn is_right(self) -> bool {
        self.side() == Some(Side::Right)
    }

    /// The same part on the other side (itself for central parts).
    pub fn mirrored(self) -> BodyPart {
        use BodyPart::*;
        match self {
            LeftUpperArm => RightUpperArm,
            LeftForearm => RightForearm,
            LeftHand => RightHand,
            RightUpperArm => LeftUpperArm,
            RightForearm => LeftForearm,
            RightHand => LeftHand,
            LeftThigh => RightThigh,
            LeftShin => RightShin,
            LeftFoot => RightFoot,
            RightThigh => LeftThigh,
            RightShin => LeftShin,
            RightFoot => LeftFoot,
            other => other,
        }
    }
}

impl fmt::Display for BodyPart {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A body segment located in a skeleton: the joint indices of its two ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bone {
    /// Which part this is.
    pub part: BodyPart,
    /// Joint at the proximal end (elbow for a forearm, wrist for a hand, left hip for the pelvis).
    pub start: usize,
    /// Joint at the distal end (wrist for a forearm, finger tip for a hand, right hip for the
    /// pelvis).
    pub end: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slugs_and_names_are_consistent() {
        for p in BodyPart::ALL {
            assert_eq!(BodyPart::from_slug(p.slug()), Some(p));
            assert_eq!(p.slug().replace('-', " "), p.name());
            assert_eq!(p.mirrored().mirrored(), p);
            assert_eq!(p.is_left(), p.mirrored().is_right());
        }
        assert_eq!(BodyPart::LeftForearm.name(), "left forearm");
        assert!(BodyPart::LeftForearm.is_left());
        assert_eq!(BodyPart::Head.side(), None);
    }
}
