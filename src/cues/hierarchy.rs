//! The motion hierarchy (paper section 3.1, Figure 3): four levels of skeletal nodes, each a
//! group of bones that together hold every bone of the skeleton, built from the mapped
//! skeleton ([`Skeleton::map`]) so that any rig the body-part mapping understands works.
//!
//! Level 1 is the whole body, level 2 the upper and lower body, level 3 the torso, head and
//! four limbs, level 4 the limb segments (upper arm, forearm with hand, thigh, shin with
//! foot) with torso and head repeated, as the paper duplicates them to balance the tree.
//! Nodes of levels 3 and 4 have an articulated path (their longest chain of bones, root
//! first) along which `gamma` places the point whose motion curve is analysed; the nodes of
//! levels 1 and 2, with no such chain, have one representative joint instead.

use crate::motion::{BodyPart, Bone, Skeleton};

/// One node of the motion hierarchy: a group of bones and where its motion is measured.
#[derive(Clone, Debug, PartialEq)]
pub struct SkeletalNode {
    /// Name, e.g. `"left arm"`, `"upper body"`.
    pub name: String,
    /// Level, 1..=4.
    pub level: usize,
    /// The body parts whose bones the node holds.
    pub parts: Vec<BodyPart>,
    /// The articulated path: joint indices root first; one joint for a node with a fixed
    /// representative point (`gamma` does not move it).
    pub path: Vec<usize>,
    /// The joint whose frame is the node's local space (the parent of the path's root);
    /// `None`: world space (the whole body, the lower body).
    pub frame_joint: Option<usize>,
    /// The joint whose rotation the node's rolls are taken from (the path's root).
    pub pivot: usize,
    /// The joint the node's roll axis points to from the pivot.
    pub axis_tip: usize,
}

/// The four levels of skeletal nodes of one skeleton.
#[derive(Clone, Debug, PartialEq)]
pub struct Hierarchy {
    /// Every node, level 1 first.
    pub nodes: Vec<SkeletalNode>,
    /// Nodes that could not be built (a part not found), with why.
    pub missing: Vec<(String, String)>,
}

use BodyPart::*;

/// The groups of levels 3 and 4: name, level and parts (a chain, root first).
const CHAIN_NODES: [(&str, usize, &[BodyPart]); 16] = [
    ("torso", 3, &[Torso]),
    ("head", 3, &[Neck, Head]),
    ("left arm", 3, &[LeftUpperArm, LeftForearm, LeftHand]),
    ("right arm", 3, &[RightUpperArm, RightForearm, RightHand]),
    ("left leg", 3, &[LeftThigh, LeftShin, LeftFoot]),
    ("right leg", 3, &[RightThigh, RightShin, RightFoot]),
    ("torso", 4, &[Torso]),
    ("head", 4, &[Neck, Head]),
    ("left upper arm", 4, &[LeftUpperArm]),
    ("left forearm", 4, &[LeftForearm, LeftHand]),
    ("right upper arm", 4, &[RightUpperArm]),
    ("right forearm", 4, &[RightForearm, RightHand]),
    ("left thigh", 4, &[LeftThigh]),
    ("left shin", 4, &[LeftShin, LeftFoot]),
    ("right thigh", 4, &[RightThigh]),
    ("right shin", 4, &[RightShin, RightFoot]),
];

/// The joints of a chain of bones, root first, each joint once.
fn chain_path(bones: &[Bone]) -> Vec<usize> {
    let mut path: Vec<usize> = Vec::with_capacity(bones.len() + 1);
    for b in bones {
        for j in [b.start, b.end] {
            if path.last() != Some(&j) {
                path.push(j);
            }
        }
    }
    path
}

impl Hierarchy {
    /// The hierarchy of `skeleton`, from its body-part map.
    ///
    /// Level 1 and the lower body are measured at the root in world space; the upper body at
    /// the base of the neck in the root's frame (so bending over shows, travel does not);
    /// the chains of levels 3 and 4 in the frame of their root's parent. The pelvis belongs
    /// to the torso at levels 3 and 4 (its bone runs across the hips, not along a chain).
    pub fn new(skeleton: &Skeleton) -> Hierarchy {
        let map = skeleton.map();
        let bone = |p: BodyPart| -> Result<Bone, String> {
            map.bones
                .iter()
                .find(|(q, _)| *q == p)
                .map(|(_, b)| b.clone())
                .unwrap_or_else(|| Err(format!("{p} is not mapped")))
        };
        let mut nodes = Vec::new();
        let mut missing = Vec::new();
        let neck_base = bone(Torso).map(|b| b.end).unwrap_or(0);
        let spine_root = bone(Torso).map(|b| b.start).unwrap_or(0);
        let all: Vec<BodyPart> = BodyPart::ALL.to_vec();
        let upper: Vec<BodyPart> = all
            .iter()
            .copied()
            .filter(|p| !matches!(p, Pelvis) && !p.slug().contains("thigh"))
            .filter(|p| !p.slug().contains("shin") && !p.slug().contains("foot"))
            .collect();
        let lower: Vec<BodyPart> = all.iter().copied().filter(|p| !upper.contains(p)).collect();
        let fixed = |name: &str, level, parts: Vec<BodyPart>, joint, frame| SkeletalNode {
            name: name.to_owned(),
            level,
            parts,
            path: vec![joint],
            frame_joint: frame,
            pivot: if joint == neck_base { spine_root } else { 0 },
            axis_tip: neck_base,
        };
        nodes.push(fixed("whole body", 1, all, 0, None));
        nodes.push(fixed("upper body", 2, upper, neck_base, Some(0)));
        nodes.push(fixed("lower body", 2, lower, 0, None));
        for (name, level, parts) in CHAIN_NODES {
            let bones: Result<Vec<Bone>, String> = parts.iter().map(|&p| bone(p)).collect();
            match bones {
                Ok(bones) => {
                    let path = chain_path(&bones);
                    let mut node_parts = parts.to_vec();
                    if name == "torso" {
                        node_parts.insert(0, Pelvis);
                    }
                    nodes.push(SkeletalNode {
                        name: name.to_owned(),
                        level,
                        parts: node_parts,
                        frame_joint: skeleton.joints[path[0]].parent,
                        pivot: path[0],
                        axis_tip: path[1.min(path.len() - 1)],
                        path,
                    });
                }
                Err(why) => missing.push((format!("{name} (level {level})"), why)),
            }
        }
        Hierarchy { nodes, missing }
    }

    /// The nodes of one level, in the order above.
    pub fn level(&self, level: usize) -> impl Iterator<Item = &SkeletalNode> {
        self.nodes.iter().filter(move |n| n.level == level)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_rig::Rig;
    use super::*;

    #[test]
    fn every_level_holds_every_part() {
        let rig = Rig::new(2);
        let h = Hierarchy::new(rig.motion().skeleton());
        assert!(h.missing.is_empty(), "{:?}", h.missing);
        assert_eq!(h.level(1).count(), 1);
        assert_eq!(h.level(2).count(), 2);
        assert_eq!(h.level(3).count(), 6);
        assert_eq!(h.level(4).count(), 10);
        for level in 1..=4 {
            let mut parts: Vec<BodyPart> = h.level(level).flat_map(|n| n.parts.clone()).collect();
            parts.sort();
            let mut all = BodyPart::ALL.to_vec();
            all.sort();
            assert_eq!(parts, all, "level {level}");
        }
        let arm = h.level(3).find(|n| n.name == "left arm").unwrap();
        assert_eq!(arm.path.len(), 4, "shoulder, elbow, wrist, finger tip");
    }
}
