//! The names body-part joints go by in common rigs, as normalised cores (see `joint_name.rs`),
//! compared by the name rules of `name_finder.rs` and `skeleton_map.rs`.

pub(super) const HAND: &[&str] = &["hand", "wrist", "palm"];
pub(super) const ELBOW: &[&str] = &[
    "forearm", "lowerarm", "loarm", "elbow", "lowarm", "radius", "ulna",
];
pub(super) const UPPER_ARM: &[&str] = &["arm", "upperarm", "uparm", "shldr", "humerus", "shoulder"];
pub(super) const FOOT: &[&str] = &["foot", "ankle"];
pub(super) const KNEE: &[&str] = &[
    "leg", "lowerleg", "loleg", "lowleg", "shin", "calf", "knee", "tibia", "crus",
];
pub(super) const THIGH: &[&str] = &["upleg", "upperleg", "thigh", "hip", "femur", "uleg"];

/// Name lists of a three-joint limb (arm or leg), root to tip.
pub(super) struct LimbChain {
    /// Names of the root joint (upper arm, thigh).
    pub(super) root: &'static [&'static str],
    /// Names of the middle joint (forearm, shin).
    pub(super) middle: &'static [&'static str],
    /// Names of the tip joint (hand, foot).
    pub(super) tip: &'static [&'static str],
    /// What the middle and tip joints are called in error messages.
    pub(super) words: [&'static str; 2],
}

pub(super) const ARM_CHAIN: LimbChain = LimbChain {
    root: UPPER_ARM,
    middle: ELBOW,
    tip: HAND,
    words: ["elbow", "hand or wrist"],
};

pub(super) const LEG_CHAIN: LimbChain = LimbChain {
    root: THIGH,
    middle: KNEE,
    tip: FOOT,
    words: ["knee", "foot or ankle"],
};
pub(super) const HEAD: &[&str] = &["head", "skull"];
pub(super) const NECK: &[&str] = &["neck", "necklower", "neckupper", "neckbase"];
pub(super) const SPINE: &[&str] = &[
    "spine",
    "lowerback",
    "upperback",
    "back",
    "ab",
    "abdomen",
    "abdomenlower",
    "abdomenupper",
    "chest",
    "chestlower",
    "chestupper",
    "upperchest",
    "torso",
    "waist",
    "spinelower",
    "spineupper",
    "lowerspine",
    "upperspine",
    "midspine",
    "trunk",
    "spn",
];
