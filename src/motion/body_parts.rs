//! Canonical body parts and how they are found in skeletons with different naming: CMU
//! (`LeftUpLeg`, `LHipJoint`), Mixamo (`mixamorig:LeftArm`), 3ds Max Biped (`Bip01 L UpperArm`),
//! DAZ (`lShldr`, `lForeArm`, `lThigh`, `lShin`), Unreal (`upperarm_l`, `calf_l`), Blender
//! (`DEF-forearm.L`), MotionBuilder / Truebones / SMPL-style (`LeftElbow`, `L_Knee`) and more.
//!
//! # Matching
//!
//! Each joint name is normalised: namespaces (`mixamorig:`, `Armature|`) and known prefixes
//! (`Bip01 `, `DEF-`, `CC_Base_`, `Character1_`, `J_Bip_`, ...) are dropped; the side is read
//! from a `Left`/`Right` word or prefix, an `L`/`R` token (`_l`, `.L`, ` L `), or a capital or
//! lowercase `L`/`R` glued before a capitalised word (`LHipJoint`, `lShldr`) or a capital after
//! one (`HandL`); what is left, lowercased without separators, trailing digits and `bend` /
//! `twist`, is the *core* (`forearm`, `upleg`, `spine`). Cores are compared to alias tables.
//!
//! Limbs are found from the far end up, which resolves names that mean different joints in
//! different rigs ("Shoulder" is the collar bone in CMU and Mixamo but the upper arm in other
//! rigs): the hand (or foot) is the topmost joint of that side named like a hand / wrist (foot /
//! ankle); the elbow (knee) is its nearest ancestor of the same side named like a forearm
//! (shin), and the shoulder (hip) the nearest ancestor of that named like an upper arm (thigh).
//! Runs of split joints with one core (`lForearmBend` -> `lForearmTwist`, `upper_arm.L` ->
//! `upper_arm.L.001`) count from their first joint. A missing elbow, knee, shoulder or hip falls
//! back to the parent joint.

use std::fmt;

use super::units::rest_positions_file;
use super::{MotionError, Skeleton};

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

/// Groups accepted by [`parse_parts`] besides the part slugs.
const GROUPS: [(&str, &[BodyPart]); 11] = {
    use BodyPart::*;
    [
        ("all", &BodyPart::ALL),
        ("body", &BodyPart::ALL),
        (
            "arms",
            &[
                LeftUpperArm,
                LeftForearm,
                LeftHand,
                RightUpperArm,
                RightForearm,
                RightHand,
            ],
        ),
        (
            "legs",
            &[
                LeftThigh, LeftShin, LeftFoot, RightThigh, RightShin, RightFoot,
            ],
        ),
        ("left-arm", &[LeftUpperArm, LeftForearm, LeftHand]),
        ("right-arm", &[RightUpperArm, RightForearm, RightHand]),
        ("left-leg", &[LeftThigh, LeftShin, LeftFoot]),
        ("right-leg", &[RightThigh, RightShin, RightFoot]),
        ("hands", &[LeftHand, RightHand]),
        ("feet", &[LeftFoot, RightFoot]),
        ("trunk", &[Neck, Torso, Pelvis]),
    ]
};

/// The words [`parse_parts`] accepts, comma-separated (for help texts and errors).
pub fn part_words() -> String {
    let mut words: Vec<&str> = GROUPS.iter().map(|(w, _)| *w).collect();
    words.extend(BodyPart::ALL.iter().map(|p| p.slug()));
    words.join(", ")
}

/// Parses a comma-separated list of part slugs and groups (`all`/`body`, `arms`, `legs`,
/// `left-arm`, `right-arm`, `left-leg`, `right-leg`, `hands`, `feet`, `trunk`, and every
/// [`BodyPart::slug`], among them `head` and `torso`). Case-insensitive; `_` may stand for `-`.
/// Repeats are dropped; the order is that of first mention.
///
/// # Errors
/// [`MotionError::UnknownPartName`] for an empty list or an unknown word, listing the valid
/// words.
pub fn parse_parts(spec: &str) -> Result<Vec<BodyPart>, MotionError> {
    let mut out: Vec<BodyPart> = Vec::new();
    let unknown = |word: &str| MotionError::UnknownPartName {
        word: word.to_string(),
        spec: spec.to_string(),
        valid: part_words(),
    };
    for raw in spec.split(',') {
        let word = raw.trim().to_ascii_lowercase().replace(['_', ' '], "-");
        let parts: Vec<BodyPart> = if let Some(p) = BodyPart::from_slug(&word) {
            vec![p]
        } else if let Some((_, group)) = GROUPS.iter().find(|(w, _)| *w == word) {
            group.to_vec()
        } else {
            return Err(unknown(raw.trim()));
        };
        for p in parts {
            if !out.contains(&p) {
                out.push(p);
            }
        }
    }
    Ok(out)
}

/// A normalised joint name: side and core (see the docs atop `body_parts.rs`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JointKey {
    /// Side read from the name, if any.
    pub side: Option<Side>,
    /// Lowercase name without prefixes, side markers and separators (digits kept).
    pub core: String,
    /// [`JointKey::core`] without trailing digits and a trailing `bend`/`twist`.
    pub base: String,
}

const PREFIXES: [&str; 12] = [
    "def-",
    "org-",
    "mch-",
    "cc_base_",
    "j_bip_",
    "valvebiped.",
    "jnt_",
    "b_",
    "bip001",
    "bip01",
    "bip02",
    "character",
];

fn side_word(w: &str) -> Option<Side> {
    match w.to_ascii_lowercase().as_str() {
        "l" | "left" | "lft" => Some(Side::Left),
        "r" | "right" | "rgt" | "rt" => Some(Side::Right),
        _ => None,
    }
}

/// Normalises a joint name into side and core (see the docs atop `body_parts.rs`).
pub fn normalise_joint_name(name: &str) -> JointKey {
    let mut s = name.trim();
    if let Some(i) = s.rfind([':', '|']) {
        s = &s[i + 1..];
    }
    // drop known prefixes (repeatedly), and "Character1_"-style numbered prefixes
    loop {
        let lower = s.to_ascii_lowercase();
        let Some(p) = PREFIXES.iter().find(|p| lower.starts_with(*p)) else {
            break;
        };
        let mut rest = &s[p.len()..];
        if *p == "character" {
            let digits = rest.len() - rest.trim_start_matches(|c: char| c.is_ascii_digit()).len();
            if digits == 0 || !rest[digits..].starts_with(['_', ' ']) {
                break;
            }
            rest = &rest[digits..];
        }
        if *p == "b_" && rest.is_empty() {
            break;
        }
        s = rest.trim_start_matches([' ', '_', '-', '.']);
        if s.is_empty() {
            break;
        }
    }
    let mut side = None;
    let mut pieces: Vec<String> = Vec::new();
    for tok in s.split([' ', '_', '-', '.', ':']).filter(|t| !t.is_empty()) {
        if let Some(sd) = side_word(tok) {
            side = side.or(Some(sd));
            continue;
        }
        let lower = tok.to_ascii_lowercase();
        let has_lower = tok.chars().any(|c| c.is_ascii_lowercase());
        let b = tok.as_bytes();
        let mut piece: &str = tok;
        if let Some(rest) = strip_ci(&lower, "left") {
            side = side.or(Some(Side::Left));
            piece = &tok[tok.len() - rest.len()..];
        } else if let Some(rest) = strip_ci(&lower, "right") {
            side = side.or(Some(Side::Right));
            piece = &tok[tok.len() - rest.len()..];
        } else if has_lower
            && b.len() >= 2
            && matches!(b[0], b'L' | b'R' | b'l' | b'r')
            && b[1].is_ascii_uppercase()
        {
            side = side.or(Some(if b[0].eq_ignore_ascii_case(&b'l') {
                Side::Left
            } else {
                Side::Right
            }));
            piece = &tok[1..];
        } else if has_lower
            && b.len() >= 2
            && matches!(b[b.len() - 1], b'L' | b'R')
            && b[b.len() - 2].is_ascii_lowercase()
        {
            side = side.or(Some(if b[b.len() - 1] == b'L' {
                Side::Left
            } else {
                Side::Right
            }));
            piece = &tok[..tok.len() - 1];
        } else if lower.len() > 5 && lower.ends_with("right") {
            side = side.or(Some(Side::Right));
            piece = &tok[..tok.len() - 5];
        } else if lower.len() > 4 && lower.ends_with("left") {
            side = side.or(Some(Side::Left));
            piece = &tok[..tok.len() - 4];
        }
        pieces.push(piece.to_ascii_lowercase());
    }
    let core: String = pieces.concat();
    let mut base = core
        .trim_end_matches(|c: char| c.is_ascii_digit())
        .to_string();
    for suffix in ["bend", "twist"] {
        if base.len() > suffix.len() && base.ends_with(suffix) {
            base.truncate(base.len() - suffix.len());
            base = base
                .trim_end_matches(|c: char| c.is_ascii_digit())
                .to_string();
        }
    }
    JointKey { side, core, base }
}

/// `word` with the prefix `prefix` removed when `word` is longer than it.
fn strip_ci<'a>(word: &'a str, prefix: &str) -> Option<&'a str> {
    if word.len() > prefix.len() {
        word.strip_prefix(prefix)
    } else {
        None
    }
}

const HAND: &[&str] = &["hand", "wrist", "palm"];
const ELBOW: &[&str] = &[
    "forearm", "lowerarm", "loarm", "elbow", "lowarm", "radius", "ulna",
];
const UPPER_ARM: &[&str] = &["arm", "upperarm", "uparm", "shldr", "humerus", "shoulder"];
const FOOT: &[&str] = &["foot", "ankle"];
const KNEE: &[&str] = &[
    "leg", "lowerleg", "loleg", "lowleg", "shin", "calf", "knee", "tibia", "crus",
];
const THIGH: &[&str] = &["upleg", "upperleg", "thigh", "hip", "femur", "uleg"];

/// Name lists of a three-joint limb (arm or leg), root to tip.
struct LimbChain {
    root: &'static [&'static str],
    middle: &'static [&'static str],
    tip: &'static [&'static str],
    /// What the middle and tip joints are called in error messages.
    words: [&'static str; 2],
}

const ARM_CHAIN: LimbChain = LimbChain {
    root: UPPER_ARM,
    middle: ELBOW,
    tip: HAND,
    words: ["elbow", "hand or wrist"],
};

const LEG_CHAIN: LimbChain = LimbChain {
    root: THIGH,
    middle: KNEE,
    tip: FOOT,
    words: ["knee", "foot or ankle"],
};
const HEAD: &[&str] = &["head", "skull"];
const NECK: &[&str] = &["neck", "necklower", "neckupper", "neckbase"];
const SPINE: &[&str] = &[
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

/// Joint roles found in a skeleton, used to build bones.
struct Finder<'a> {
    skeleton: &'a Skeleton,
    keys: Vec<JointKey>,
}

impl<'a> Finder<'a> {
    fn new(skeleton: &'a Skeleton) -> Finder<'a> {
        let keys = skeleton
            .joints
            .iter()
            .map(|j| normalise_joint_name(&j.name))
            .collect();
        Finder { skeleton, keys }
    }

    fn matches(&self, j: usize, side: Option<Side>, aliases: &[&str]) -> bool {
        let k = &self.keys[j];
        !self.skeleton.joints[j].is_end_site
            && k.side == side
            && aliases.iter().any(|a| *a == k.base)
    }

    fn parent(&self, j: usize) -> Option<usize> {
        self.skeleton.joints[j].parent
    }

    fn is_ancestor(&self, a: usize, mut j: usize) -> bool {
        while let Some(p) = self.parent(j) {
            if p == a {
                return true;
            }
            j = p;
        }
        false
    }

    /// Topmost joint of `side` named like `aliases` (no matching ancestor); ties go to the one
    /// with children, then to the first in file order.
    fn topmost(&self, side: Option<Side>, aliases: &[&str]) -> Option<usize> {
        let cands: Vec<usize> = (0..self.skeleton.joints.len())
            .filter(|&j| self.matches(j, side, aliases))
            .collect();
        let tops: Vec<usize> = cands
            .iter()
            .copied()
            .filter(|&j| !cands.iter().any(|&a| a != j && self.is_ancestor(a, j)))
            .collect();
        tops.iter()
            .copied()
            .find(|&j| self.has_children(j))
            .or_else(|| tops.first().copied())
    }

    fn has_children(&self, j: usize) -> bool {
        self.skeleton.joints.iter().any(|c| c.parent == Some(j))
    }

    /// Nearest proper ancestor of `j` of `side` named like `aliases`, moved up through
    /// ancestors with the same base name (split joints such as `ForearmBend`/`ForearmTwist`).
    fn ancestor_named(&self, j: usize, side: Option<Side>, aliases: &[&str]) -> Option<usize> {
        let mut cur = self.parent(j);
        while let Some(a) = cur {
            if self.matches(a, side, aliases) {
                let mut top = a;
                while let Some(p) = self.parent(top) {
                    if self.matches(p, side, aliases) && self.keys[p].base == self.keys[top].base {
                        top = p;
                    } else {
                        break;
                    }
                }
                return Some(top);
            }
            cur = self.parent(a);
        }
        None
    }

    /// Descendant of `j` farthest from it in the rest pose.
    fn farthest_descendant(&self, j: usize) -> Option<usize> {
        let rest = rest_positions_file(self.skeleton);
        let mut best: Option<(usize, f64)> = None;
        for d in j + 1..self.skeleton.joints.len() {
            if self.is_ancestor(j, d) {
                let dist = (rest[d] - rest[j]).norm();
                if best.is_none_or(|(_, b)| dist > b) {
                    best = Some((d, dist));
                }
            }
        }
        best.map(|(d, _)| d)
    }

    fn unknown(&self, part: BodyPart, missing: String) -> MotionError {
        MotionError::UnknownPart {
            part,
            missing,
            joints: self
                .skeleton
                .joints
                .iter()
                .map(|j| j.name.clone())
                .collect(),
        }
    }

    fn side_word(side: Side) -> &'static str {
        match side {
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// (shoulder, elbow, wrist) of one arm; missing shoulder/elbow fall back to parents.
    fn arm(&self, part: BodyPart, side: Side) -> Result<(usize, usize, usize), MotionError> {
        self.limb_chain(part, side, &ARM_CHAIN)
    }

    /// (hip, knee, ankle) of one leg.
    fn leg(&self, part: BodyPart, side: Side) -> Result<(usize, usize, usize), MotionError> {
        self.limb_chain(part, side, &LEG_CHAIN)
    }

    /// (root, middle, tip) joints of a three-joint limb: the tip is the topmost joint named
    /// like `chain.tip` on `side`; middle and root are the nearest ancestors named like them,
    /// else the plain parent (skeletons with unnamed or merged joints).
    fn limb_chain(
        &self,
        part: BodyPart,
        side: Side,
        chain: &LimbChain,
    ) -> Result<(usize, usize, usize), MotionError> {
        let sw = Self::side_word(side);
        let [middle_word, tip_word] = chain.words;
        let tip = self
            .topmost(Some(side), chain.tip)
            .ok_or_else(|| self.unknown(part, format!("no joint named like a {sw} {tip_word}")))?;
        let middle = self
            .ancestor_named(tip, Some(side), chain.middle)
            .or_else(|| self.parent(tip))
            .ok_or_else(|| {
                self.unknown(part, format!("the {sw} {tip_word} has no parent joint"))
            })?;
        let root = self
            .ancestor_named(middle, Some(side), chain.root)
            .or_else(|| self.parent(middle))
            .ok_or_else(|| {
                self.unknown(part, format!("the {sw} {middle_word} has no parent joint"))
            })?;
        Ok((root, middle, tip))
    }

    fn head(&self, part: BodyPart) -> Result<usize, MotionError> {
        self.topmost(None, HEAD)
            .ok_or_else(|| self.unknown(part, "no joint named like a head".into()))
    }

    fn neck_base(&self, part: BodyPart) -> Result<usize, MotionError> {
        let head = self.head(part)?;
        let mut cur = self.parent(head);
        let mut base = None;
        while let Some(a) = cur {
            if self.matches(a, None, NECK) {
                base = Some(a);
            } else if base.is_some() {
                break;
            }
            cur = self.parent(a);
        }
        base.or_else(|| self.parent(head))
            .ok_or_else(|| self.unknown(part, "the head has no parent joint".into()))
    }

    fn tip(&self, part: BodyPart, j: usize, what: &str) -> Result<usize, MotionError> {
        self.farthest_descendant(j)
            .ok_or_else(|| self.unknown(part, format!("no joint or end site below the {what}")))
    }

    fn bone(&self, part: BodyPart) -> Result<Bone, MotionError> {
        use BodyPart::*;
        let (start, end) = match part {
            Head => {
                let h = self.head(part)?;
                (h, self.tip(part, h, "head")?)
            }
            Neck => (self.neck_base(part)?, self.head(part)?),
            Torso => {
                let top = self.neck_base(part)?;
                let mut low = None;
                let mut root = top;
                while let Some(a) = self.parent(root) {
                    if self.matches(a, None, SPINE) {
                        low = Some(a);
                    }
                    root = a;
                }
                (low.unwrap_or(root), top)
            }
            Pelvis => {
                let (l, _, _) = self.leg(part, Side::Left)?;
                let (r, _, _) = self.leg(part, Side::Right)?;
                (l, r)
            }
            LeftUpperArm | RightUpperArm => {
                let (s, e, _) = self.arm(part, part.side().unwrap_or(Side::Left))?;
                (s, e)
            }
            LeftForearm | RightForearm => {
                let (_, e, w) = self.arm(part, part.side().unwrap_or(Side::Left))?;
                (e, w)
            }
            LeftHand | RightHand => {
                let (_, _, w) = self.arm(part, part.side().unwrap_or(Side::Left))?;
                (w, self.tip(part, w, "hand")?)
            }
            LeftThigh | RightThigh => {
                let (h, k, _) = self.leg(part, part.side().unwrap_or(Side::Left))?;
                (h, k)
            }
            LeftShin | RightShin => {
                let (_, k, a) = self.leg(part, part.side().unwrap_or(Side::Left))?;
                (k, a)
            }
            LeftFoot | RightFoot => {
                let (_, _, a) = self.leg(part, part.side().unwrap_or(Side::Left))?;
                (a, self.tip(part, a, "foot")?)
            }
        };
        Ok(Bone { part, start, end })
    }
}

impl Skeleton {
    /// Locates a body part (rules in the docs atop `body_parts.rs`).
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
    /// first joint whose normalised name (side and core, see the docs atop `body_parts.rs`) equals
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

#[cfg(test)]
mod tests {
    use super::*;

    fn key(name: &str) -> (Option<Side>, String) {
        let k = normalise_joint_name(name);
        (k.side, k.base)
    }

    #[test]
    fn normalises_common_naming() {
        use Side::*;
        let cases: &[(&str, Option<Side>, &str)] = &[
            ("mixamorig:LeftForeArm", Some(Left), "forearm"),
            ("mixamorig1:RightUpLeg", Some(Right), "upleg"),
            ("Bip01 L UpperArm", Some(Left), "upperarm"),
            ("Bip01 R Calf", Some(Right), "calf"),
            ("Bip001 L Forearm", Some(Left), "forearm"),
            ("upperarm_l", Some(Left), "upperarm"),
            ("calf_r", Some(Right), "calf"),
            ("DEF-upper_arm.L", Some(Left), "upperarm"),
            ("DEF-forearm.R.001", Some(Right), "forearm"),
            ("CC_Base_L_Upperarm", Some(Left), "upperarm"),
            ("lShldr", Some(Left), "shldr"),
            ("rForeArm", Some(Right), "forearm"),
            ("lShldrBend", Some(Left), "shldr"),
            ("lForearmTwist", Some(Left), "forearm"),
            ("LHipJoint", Some(Left), "hipjoint"),
            ("RThumb", Some(Right), "thumb"),
            ("LeftUpLeg", Some(Left), "upleg"),
            ("LowerBack", None, "lowerback"),
            ("Spine1", None, "spine"),
            ("spine_01", None, "spine"),
            ("L_Knee", Some(Left), "knee"),
            ("Character1_LeftHand", Some(Left), "hand"),
            ("J_Bip_R_LowerLeg", Some(Right), "lowerleg"),
            ("HandL", Some(Left), "hand"),
            ("Left Arm", Some(Left), "arm"),
            ("Armature|mixamorig:Head", None, "head"),
            ("Hips", None, "hips"),
            ("Root", None, "root"),
            ("RIGHTARM", Some(Right), "arm"),
            ("LOWERBACK", None, "lowerback"),
        ];
        for (name, side, base) in cases {
            assert_eq!(key(name), (*side, base.to_string()), "{name}");
        }
    }

    #[test]
    fn parses_part_lists() {
        assert_eq!(parse_parts("all").unwrap(), BodyPart::ALL.to_vec());
        assert_eq!(
            parse_parts("left-arm, head").unwrap(),
            vec![
                BodyPart::LeftUpperArm,
                BodyPart::LeftForearm,
                BodyPart::LeftHand,
                BodyPart::Head
            ]
        );
        assert_eq!(
            parse_parts("Left_Forearm,arms").unwrap()[..2],
            [BodyPart::LeftForearm, BodyPart::LeftUpperArm]
        );
        assert_eq!(
            parse_parts("feet").unwrap(),
            vec![BodyPart::LeftFoot, BodyPart::RightFoot]
        );
        assert_eq!(parse_parts("torso").unwrap(), vec![BodyPart::Torso]);
        let e = parse_parts("arms,elbow").unwrap_err().to_string();
        assert!(
            e.contains("'elbow'") && e.contains("left-forearm") && e.contains("legs"),
            "{e}"
        );
        assert!(parse_parts("").is_err());
        assert!(parse_parts("arms,").is_err());
    }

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
