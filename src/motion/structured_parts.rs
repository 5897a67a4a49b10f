//! Body parts in a skeleton whose human structure is known (`skeleton_structure.rs`):
//! structure first, names second.
//!
//! Each part is looked for only in its own chain: an arm's joints in that arm's chain, the
//! head in the spine above the chest fork. Within a chain the names decide where they can
//! (the rules of `name_finder.rs`: the hand is the topmost joint named like a hand, the elbow
//! its nearest ancestor named like a forearm, ...); where they cannot, the chain's shape does:
//!
//! - no hand (foot) joint but a forearm (shin) joint: the forearm's end is the hand, and the
//!   hand part is the single point there;
//! - no names at all: the last long bone of the chain (at least 45 % of its longest) is the
//!   forearm (shin), the long bone before it the upper arm (thigh); shorter bones after it are
//!   the hand (foot) with its fingers (toes);
//! - no head joint: with three or more joints above the chest fork, the first is the neck base
//!   and the one before the chain end the head; with two, the chest fork is the neck base and
//!   the first the head, so the neck chain's end is the head top;
//! - the torso starts at the spine-named joint nearest the root, else at the pelvis fork.

use super::name_finder::Finder;
use super::part_aliases::{LimbChain, ARM_CHAIN, HEAD, LEG_CHAIN};
use super::skeleton_structure::{HumanStructure, LimbChainFound, SideSource};
use super::{BodyPart, Bone, Side, Skeleton};

/// The joints of one limb: root (shoulder, hip), middle (elbow, knee), tip (wrist, ankle) and
/// the tip's end (farthest finger or toe tip; the tip itself when there is none).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct LimbJoints {
    root: usize,
    middle: usize,
    tip: usize,
    end: usize,
}

/// Every part's joints in a skeleton of known human structure.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct StructuredParts {
    head: usize,
    head_top: usize,
    neck_base: usize,
    torso_start: usize,
    /// Left and right arm.
    arms: [LimbJoints; 2],
    /// Left and right leg.
    legs: [LimbJoints; 2],
}

impl StructuredParts {
    /// Finds every part (rules in the module docs).
    pub(super) fn new(skeleton: &Skeleton, human: &HumanStructure) -> StructuredParts {
        let names = Finder::new(skeleton);
        let limb = |k: usize, arm: bool| {
            let (limbs, source, chain) = if arm {
                (&human.arms, human.arm_sides, &ARM_CHAIN)
            } else {
                (&human.legs, human.leg_sides, &LEG_CHAIN)
            };
            let side = [Side::Left, Side::Right][k];
            let named = (source == SideSource::Names).then_some(side);
            limb_joints(skeleton, &names, &limbs[k], named, chain)
        };
        let (neck_base, head) = head_joints(&names, human);
        let head_top = names.farthest_descendant(head).unwrap_or(head);
        let torso_start = names.torso_start(neck_base).0.unwrap_or(human.pelvis);
        StructuredParts {
            head,
            head_top,
            neck_base,
            torso_start,
            arms: [limb(0, true), limb(1, true)],
            legs: [limb(0, false), limb(1, false)],
        }
    }

    /// The bone of `part`.
    pub(super) fn bone(&self, part: BodyPart) -> Bone {
        use BodyPart::*;
        let k = usize::from(part.is_right());
        let (arm, leg) = (self.arms[k], self.legs[k]);
        let (start, end) = match part {
            Head => (self.head, self.head_top),
            Neck => (self.neck_base, self.head),
            Torso => (self.torso_start, self.neck_base),
            Pelvis => (self.legs[0].root, self.legs[1].root),
            LeftUpperArm | RightUpperArm => (arm.root, arm.middle),
            LeftForearm | RightForearm => (arm.middle, arm.tip),
            LeftHand | RightHand => (arm.tip, arm.end),
            LeftThigh | RightThigh => (leg.root, leg.middle),
            LeftShin | RightShin => (leg.middle, leg.tip),
            LeftFoot | RightFoot => (leg.tip, leg.end),
        };
        Bone { part, start, end }
    }
}

/// Neck base and head joint (rules in the module docs).
fn head_joints(names: &Finder, human: &HumanStructure) -> (usize, usize) {
    let at = human
        .spine
        .iter()
        .position(|&j| j == human.chest)
        .unwrap_or(0);
    let above = &human.spine[at + 1..];
    if let Some(&head) = above.iter().find(|&&j| names.matches(j, None, HEAD)) {
        let base = names.neck_base_of(head).unwrap_or(human.chest);
        return (base, head);
    }
    match above.len() {
        0 | 1 => (human.chest, human.chest),
        2 => (human.chest, above[0]),
        m => (above[0], above[m - 2]),
    }
}

/// Root, middle and tip of one limb chain (rules in the module docs); `side` is the side the
/// joint names carry, `None` when the sides came from the rest pose.
fn limb_joints(
    skeleton: &Skeleton,
    names: &Finder,
    limb: &LimbChainFound,
    side: Option<Side>,
    chain: &LimbChain,
) -> LimbJoints {
    let parent = |j: usize| skeleton.joints[j].parent.unwrap_or(limb.fork);
    let first = Some(limb.first());
    let named_root = |middle: usize| {
        names
            .ancestor_named(middle, side, chain.root)
            .unwrap_or_else(|| parent(middle))
    };
    let (root, middle, tip) = if let Some(tip) = names.topmost_below(first, side, chain.tip) {
        let middle = names
            .ancestor_named(tip, side, chain.middle)
            .unwrap_or_else(|| parent(tip));
        (named_root(middle), middle, tip)
    } else if let Some(middle) = names.topmost_below(first, side, chain.middle) {
        let at = limb.path.iter().position(|&j| j == middle);
        let tip = at
            .and_then(|i| limb.path.get(i + 1))
            .copied()
            .unwrap_or(middle);
        (named_root(middle), middle, tip)
    } else {
        long_bones(skeleton, limb)
    };
    let end = names.farthest_descendant(tip).unwrap_or(tip);
    LimbJoints {
        root,
        middle,
        tip,
        end,
    }
}

/// Root, middle and tip of an unnamed limb chain from its bone lengths: the last long bone is
/// the forearm (shin), the long bone before it the upper arm (thigh).
fn long_bones(skeleton: &Skeleton, limb: &LimbChainFound) -> (usize, usize, usize) {
    let mut joints = vec![limb.fork];
    joints.extend(&limb.path);
    let length = |i: usize| skeleton.joints[joints[i]].offset.norm();
    let longest = (1..joints.len()).map(length).fold(0.0, f64::max);
    let long: Vec<usize> = (1..joints.len())
        .filter(|&i| length(i) >= 0.45 * longest)
        .collect();
    let last = long.last().copied().unwrap_or(joints.len() - 1);
    let before = long
        .iter()
        .rev()
        .find(|&&i| i < last)
        .copied()
        .unwrap_or(last.saturating_sub(1).max(1));
    let (tip, middle) = (joints[last], joints[last - 1]);
    let root = joints[before.saturating_sub(1)];
    (root, middle, tip)
}
