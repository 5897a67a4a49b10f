//! The human structure of a skeleton, found without its names: the root, the pelvis fork, the
//! spine chain to the head, and the four limb chains at the forks, ending at End Sites.
//!
//! # Rule
//!
//! Every leaf (an End Site, or a joint without children) is a chain end. Walking the tree with
//! rest-pose bone lengths, each fork keeps its longest branch going and ends the others there;
//! a leaf's *reach* is the length of its branch from the fork where it ended (the longest leaf
//! of the whole tree reaches infinitely). A human has five chain ends that reach far (two feet,
//! two hands, the head top); fingers, toes, twist and roll bones, short props and extra spine
//! joints reach less than a fifth of the second-longest limb and are passed over.
//!
//! The *pelvis fork* is the joint with two of the five ends in two child branches of their own
//! (the legs) and the other three in a third (the spine). Of those three, the head top is the
//! one nearest the pelvis along the bones; the other two are the arms, and the highest point of
//! the spine where an arm branches off is the *chest fork*. A skeleton is taken for a human
//! only when its spine runs up, away from the feet (within about 50 degrees): a quadruped's
//! spine runs across.
//!
//! Left and right come from the joint names of each limb where they say so (most of its named
//! joints on one side, the two limbs on opposite sides), else from the rest pose: forward is
//! where the feet point (from the hips to the toes, averaged over both legs, made level), up is
//! from the pelvis to the head top, and the performer's right is forward x up.

use nalgebra::Vector3;

use super::joint_name::normalise_joint_name;
use super::units::rest_positions_file;
use super::{Side, Skeleton};

/// A limb found by structure: the chain from the joint after its fork to its End Site.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct LimbChainFound {
    /// The fork joint the limb branches off (pelvis fork for legs, a spine joint for arms).
    pub(super) fork: usize,
    /// Joints from the first one after the fork to the chain end, in order.
    pub(super) path: Vec<usize>,
}

impl LimbChainFound {
    /// First joint after the fork.
    pub(super) fn first(&self) -> usize {
        self.path[0]
    }

    /// The chain end (an End Site or childless joint).
    pub(super) fn end(&self) -> usize {
        self.path[self.path.len() - 1]
    }
}

/// Where the sides of a limb pair came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SideSource {
    /// The joint names say which side each limb is on.
    Names,
    /// The names do not say; the rest pose does (feet forward, pelvis up, right = forward x up).
    RestPose,
}

/// The human structure of a skeleton (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct HumanStructure {
    /// The joint where the legs and the spine branch.
    pub(super) pelvis: usize,
    /// The highest spine joint where an arm branches off.
    pub(super) chest: usize,
    /// The spine chain from the pelvis fork (first) to the head top (last).
    pub(super) spine: Vec<usize>,
    /// Left and right leg.
    pub(super) legs: [LimbChainFound; 2],
    /// Left and right arm.
    pub(super) arms: [LimbChainFound; 2],
    /// Where the sides of the legs came from.
    pub(super) leg_sides: SideSource,
    /// Where the sides of the arms came from.
    pub(super) arm_sides: SideSource,
}

/// Rest-pose lengths of a skeleton: joint positions, bone lengths and path lengths from the
/// root, in file units.
struct Lengths {
    rest: Vec<Vector3<f64>>,
    /// Distance from the root along the bones.
    along: Vec<f64>,
    children: Vec<Vec<usize>>,
}

impl Lengths {
    fn new(skeleton: &Skeleton) -> Lengths {
        let rest = rest_positions_file(skeleton);
        let n = skeleton.joints.len();
        let mut along = vec![0.0; n];
        let mut children = vec![Vec::new(); n];
        for (j, joint) in skeleton.joints.iter().enumerate() {
            if let Some(p) = joint.parent {
                along[j] = along[p] + joint.offset.norm();
                children[p].push(j);
            }
        }
        Lengths {
            rest,
            along,
            children,
        }
    }

    /// Chain ends with their reach (see the module docs), farthest-reaching first.
    fn chain_ends(&self) -> Vec<(usize, f64)> {
        let n = self.along.len();
        // the farthest leaf below each joint (ties: the first in file order)
        let mut deepest: Vec<usize> = (0..n).collect();
        for j in (0..n).rev() {
            for &c in &self.children[j] {
                let (a, b) = (deepest[j], deepest[c]);
                if deepest[j] == j || self.along[b] > self.along[a] {
                    deepest[j] = b;
                }
            }
        }
        let mut ends = vec![(deepest[0], f64::INFINITY)];
        for j in 0..n {
            for &c in &self.children[j] {
                let leaf = deepest[c];
                if leaf != deepest[j] {
                    ends.push((leaf, self.along[leaf] - self.along[j]));
                }
            }
        }
        ends.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        ends
    }
}

/// Whether `a` is `j` or one of its ancestors.
pub(super) fn is_at_or_above(skeleton: &Skeleton, a: usize, mut j: usize) -> bool {
    loop {
        if j == a {
            return true;
        }
        match skeleton.joints[j].parent {
            Some(p) => j = p,
            None => return false,
        }
    }
}

/// The joints from just below `top` down to `j`, in order (empty when `j == top`).
fn path_below(skeleton: &Skeleton, top: usize, j: usize) -> Vec<usize> {
    let mut path = Vec::new();
    let mut cur = j;
    while cur != top {
        path.push(cur);
        match skeleton.joints[cur].parent {
            Some(p) => cur = p,
            None => break,
        }
    }
    path.reverse();
    path
}

/// Finds the human structure of `skeleton` (rules in the module docs).
///
/// # Errors
/// A sentence saying why the skeleton is not taken for a human (too few long chains, no
/// pelvis fork, a spine that runs across), for messages.
pub(super) fn find_human(skeleton: &Skeleton) -> Result<HumanStructure, String> {
    let n = skeleton.joints.len();
    if n < 6 {
        return Err(format!("it has {n} joints, too few for a human"));
    }
    let lengths = Lengths::new(skeleton);
    let ends = lengths.chain_ends();
    let second = ends.get(1).map_or(0.0, |e| e.1);
    let long: Vec<usize> = ends
        .iter()
        .take_while(|e| e.1 >= 0.2 * second && e.1 > 0.0)
        .map(|e| e.0)
        .collect();
    if long.len() < 5 {
        return Err(format!(
            "it has {} long chains (a human has five: two legs, two arms and the head)",
            long.len()
        ));
    }
    let five = &long[..5];
    let (pelvis, legs_first, spine_first) = pelvis_fork(skeleton, &lengths, five)
        .ok_or("no joint has two legs and a spine with arms and head branching off it")?;
    let in_spine = |e: &&usize| is_at_or_above(skeleton, spine_first, **e);
    let mut upper: Vec<usize> = five.iter().filter(in_spine).copied().collect();
    upper.sort_by(|a, b| lengths.along[*a].total_cmp(&lengths.along[*b]));
    let head_top = upper[0];
    let mut spine = vec![pelvis];
    spine.extend(path_below(skeleton, pelvis, head_top));
    let leg_ends: Vec<usize> = legs_first
        .iter()
        .map(|&f| {
            *five
                .iter()
                .find(|&&e| is_at_or_above(skeleton, f, e))
                .unwrap_or(&f)
        })
        .collect();
    let up = (lengths.rest[pelvis] - (lengths.rest[leg_ends[0]] + lengths.rest[leg_ends[1]]) / 2.0)
        .try_normalize(1e-12)
        .unwrap_or_else(Vector3::y);
    let rise = (lengths.rest[head_top] - lengths.rest[pelvis])
        .try_normalize(1e-12)
        .map_or(0.0, |s| s.dot(&up));
    if rise < 0.6 {
        return Err("its spine runs across, not up from the legs (a quadruped?)".into());
    }
    let arm = |e: usize| {
        let mut fork = e;
        while !spine.contains(&fork) {
            fork = skeleton.joints[fork].parent.unwrap_or(pelvis);
        }
        LimbChainFound {
            fork,
            path: path_below(skeleton, fork, e),
        }
    };
    let arms = [arm(upper[1]), arm(upper[2])];
    let pos = |j: usize| spine.iter().position(|&s| s == j).unwrap_or(0);
    let chest = arms
        .iter()
        .map(|a| a.fork)
        .max_by_key(|&f| pos(f))
        .unwrap_or(pelvis);
    let legs = [0, 1].map(|k| LimbChainFound {
        fork: pelvis,
        path: path_below(skeleton, pelvis, leg_ends[k]),
    });
    // the spine stands straighter than the legs, whose ends (the toes) point forward
    let upright = (lengths.rest[head_top] - lengths.rest[pelvis])
        .try_normalize(1e-12)
        .unwrap_or(up);
    let forward = forward_of(&lengths, &legs, upright);
    let right = forward.cross(&upright);
    let (legs, leg_sides) = order_sides(skeleton, &lengths, legs, right);
    let (arms, arm_sides) = order_sides(skeleton, &lengths, arms, right);
    Ok(HumanStructure {
        pelvis,
        chest,
        spine,
        legs,
        arms,
        leg_sides,
        arm_sides,
    })
}

/// The pelvis fork and its two leg children and spine child, for the five chain ends.
fn pelvis_fork(
    skeleton: &Skeleton,
    lengths: &Lengths,
    five: &[usize],
) -> Option<(usize, [usize; 2], usize)> {
    (0..skeleton.joints.len()).find_map(|a| {
        let mut ones = Vec::new();
        let mut three = None;
        for &c in &lengths.children[a] {
            match five
                .iter()
                .filter(|&&e| is_at_or_above(skeleton, c, e))
                .count()
            {
                0 => {}
                1 => ones.push(c),
                3 => three = Some(c),
                _ => return None,
            }
        }
        match (ones.as_slice(), three) {
            (&[l, r], Some(s)) => Some((a, [l, r], s)),
            _ => None,
        }
    })
}

/// Forward in the rest pose: from the hip joints to the toe tips, averaged over both legs and
/// made level; lacking feet, the BVH habit (+Z when Y is up, -Y when Z is up).
fn forward_of(lengths: &Lengths, legs: &[LimbChainFound; 2], up: Vector3<f64>) -> Vector3<f64> {
    let r = &lengths.rest;
    let mut toes = Vector3::zeros();
    let mut span = 0.0;
    for leg in legs {
        toes += r[leg.end()] - r[leg.first()];
        span += (r[leg.end()] - r[leg.first()]).norm();
    }
    let level = toes - up * toes.dot(&up);
    if level.norm() > 0.05 * span {
        return level.normalize();
    }
    if up.y.abs() >= up.z.abs() {
        Vector3::z()
    } else {
        -Vector3::y()
    }
}

/// The side the names of a limb's joints say (most of the named ones), if any.
fn named_side(skeleton: &Skeleton, limb: &LimbChainFound) -> Option<Side> {
    let (mut left, mut right) = (0, 0);
    for &j in &limb.path {
        match normalise_joint_name(&skeleton.joints[j].name).side {
            Some(Side::Left) => left += 1,
            Some(Side::Right) => right += 1,
            None => {}
        }
    }
    match left.cmp(&right) {
        std::cmp::Ordering::Greater => Some(Side::Left),
        std::cmp::Ordering::Less => Some(Side::Right),
        std::cmp::Ordering::Equal => None,
    }
}

/// The pair as [left, right], by names where they say so, else by the rest pose.
fn order_sides(
    skeleton: &Skeleton,
    lengths: &Lengths,
    pair: [LimbChainFound; 2],
    right: Vector3<f64>,
) -> ([LimbChainFound; 2], SideSource) {
    let named = [
        named_side(skeleton, &pair[0]),
        named_side(skeleton, &pair[1]),
    ];
    let [a, b] = pair;
    match named {
        [Some(Side::Left), Some(Side::Right)] => ([a, b], SideSource::Names),
        [Some(Side::Right), Some(Side::Left)] => ([b, a], SideSource::Names),
        _ => {
            let mean = |l: &LimbChainFound| {
                l.path
                    .iter()
                    .map(|&j| lengths.rest[j])
                    .sum::<Vector3<f64>>()
                    / l.path.len() as f64
            };
            if mean(&a).dot(&right) <= mean(&b).dot(&right) {
                ([a, b], SideSource::RestPose)
            } else {
                ([b, a], SideSource::RestPose)
            }
        }
    }
}
