//! Body parts found by joint names alone, the rules that predate the structural mapping of
//! `skeleton_map.rs` and that it falls back to when a skeleton's structure is not recognised.
//!
//! Cores (see `joint_name.rs`) are compared to the alias tables of `part_aliases.rs`.
//! Limbs are found from the far end up, which resolves names that mean different joints in
//! different rigs ("Shoulder" is the collar bone in CMU and Mixamo but the upper arm in other
//! rigs): the hand (or foot) is the topmost joint of that side named like a hand / wrist (foot /
//! ankle); the elbow (knee) is its nearest ancestor of the same side named like a forearm
//! (shin), and the shoulder (hip) the nearest ancestor of that named like an upper arm (thigh).
//! Runs of split joints with one core (`lForearmBend` -> `lForearmTwist`, `upper_arm.L` ->
//! `upper_arm.L.001`) count from their first joint. A missing elbow, knee, shoulder or hip falls
//! back to the parent joint.

use super::joint_name::{normalise_joint_name, JointKey};
use super::part_aliases::{LimbChain, ARM_CHAIN, HEAD, LEG_CHAIN, NECK, SPINE};
use super::units::rest_positions_file;
use super::{BodyPart, Bone, MotionError, Side, Skeleton};

/// Joint roles found in a skeleton, used to build bones.
pub(super) struct Finder<'a> {
    skeleton: &'a Skeleton,
    keys: Vec<JointKey>,
}

impl<'a> Finder<'a> {
    pub(super) fn new(skeleton: &'a Skeleton) -> Finder<'a> {
        let keys = skeleton
            .joints
            .iter()
            .map(|j| normalise_joint_name(&j.name))
            .collect();
        Finder { skeleton, keys }
    }

    pub(super) fn matches(&self, j: usize, side: Option<Side>, aliases: &[&str]) -> bool {
        let k = &self.keys[j];
        !self.skeleton.joints[j].is_end_site
            && k.side == side
            && aliases.iter().any(|a| *a == k.base)
    }

    pub(super) fn parent(&self, j: usize) -> Option<usize> {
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
        self.topmost_below(None, side, aliases)
    }

    /// As [`Finder::topmost`], among `top` and its descendants when `top` is given.
    pub(super) fn topmost_below(
        &self,
        top: Option<usize>,
        side: Option<Side>,
        aliases: &[&str],
    ) -> Option<usize> {
        let cands: Vec<usize> = (0..self.skeleton.joints.len())
            .filter(|&j| top.is_none_or(|t| t == j || self.is_ancestor(t, j)))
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
    pub(super) fn ancestor_named(
        &self,
        j: usize,
        side: Option<Side>,
        aliases: &[&str],
    ) -> Option<usize> {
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
    pub(super) fn farthest_descendant(&self, j: usize) -> Option<usize> {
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
        self.neck_base_of(head)
            .ok_or_else(|| self.unknown(part, "the head has no parent joint".into()))
    }

    /// The topmost of the neck-named joints just above `head`, else its parent.
    pub(super) fn neck_base_of(&self, head: usize) -> Option<usize> {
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
    }

    /// The spine-named ancestor of `top` nearest the root, else the root.
    pub(super) fn torso_start(&self, top: usize) -> (Option<usize>, usize) {
        let mut low = None;
        let mut root = top;
        while let Some(a) = self.parent(root) {
            if self.matches(a, None, SPINE) {
                low = Some(a);
            }
            root = a;
        }
        (low, root)
    }

    fn tip(&self, part: BodyPart, j: usize, what: &str) -> Result<usize, MotionError> {
        self.farthest_descendant(j)
            .ok_or_else(|| self.unknown(part, format!("no joint or end site below the {what}")))
    }

    pub(super) fn bone(&self, part: BodyPart) -> Result<Bone, MotionError> {
        use BodyPart::*;
        let (start, end) = match part {
            Head => {
                let h = self.head(part)?;
                (h, self.tip(part, h, "head")?)
            }
            Neck => (self.neck_base(part)?, self.head(part)?),
            Torso => {
                let top = self.neck_base(part)?;
                let (low, root) = self.torso_start(top);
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
