//! [`HumanModel`]: the MakeHuman body as read from its asset (rest mesh, rig, skin weights
//! and macro morph targets), before any shape is chosen.

use nalgebra::{Point3, Vector3};

/// A joint of the body's rig: the `cmu_mb` bones (a joint at each bone's head) and an end
/// site at each leaf bone's tail, named like CMU's BVH joints.
#[derive(Clone, Debug, PartialEq)]
pub struct HumanJoint {
    /// CMU name, e.g. "LeftForeArm"; end sites are "<bone> End", e.g. "Head End".
    pub name: String,
    /// Parent joint index; `None` for the root ("Hips", index 0). Smaller than this index.
    pub parent: Option<usize>,
    /// Whether this is a leaf bone's tail (no vertex is weighted to it).
    pub is_end_site: bool,
}

/// One macro feature of the asset (gender, muscle, weight, height, proportions): the
/// parameter values at which its targets are fully on.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Feature {
    /// Name, as in [`super::HumanShape::NAMES`].
    pub(super) name: String,
    /// Increasing parameter values, one per anchor.
    pub(super) anchors: Vec<f64>,
}

/// One morph target: which anchor of each feature it belongs to (`None`: any), a constant
/// factor, and its deltas (shared between targets with equal deltas).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct MorphTarget {
    /// Anchor index per feature, `None` where the target does not depend on the feature.
    pub(super) anchors: Vec<Option<usize>>,
    /// Constant factor (1/3 for the race targets, 1 otherwise).
    pub(super) factor: f64,
    /// Index into [`HumanModel::blocks`].
    pub(super) block: usize,
}

/// The deltas of one or more targets: sparse on the skin, dense on the joints (metres).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct DeltaBlock {
    /// Delta of every joint, indexed like the joints.
    pub(super) joints: Vec<Vector3<f64>>,
    /// Skin vertices that move, increasing.
    pub(super) vertices: Vec<u32>,
    /// Their deltas, in metres, world axes.
    pub(super) deltas: Vec<Vector3<f64>>,
}

/// The body model: the CC0 MakeHuman skin (closed, triangulated), its CMU-named rig, top-4
/// skin weights and macro morph targets, in metres with +Z up (the crate's convention),
/// facing -Y. Parsed from the asset by [`HumanModel::parse`]; the bundled one is
/// [`HumanModel::bundled`]. Shape it with [`HumanModel::shaped`].
#[derive(Clone, Debug, PartialEq)]
pub struct HumanModel {
    pub(super) source: String,
    pub(super) rest_vertices: Vec<Point3<f64>>,
    pub(super) triangles: Vec<[u32; 3]>,
    pub(super) joints: Vec<HumanJoint>,
    pub(super) rest_joints: Vec<Point3<f64>>,
    pub(super) skin_joints: Vec<[u8; 4]>,
    pub(super) skin_weights: Vec<[f64; 4]>,
    pub(super) features: Vec<Feature>,
    pub(super) targets: Vec<MorphTarget>,
    pub(super) blocks: Vec<DeltaBlock>,
}

impl HumanModel {
    /// Where the model was read from.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Skin vertices of the unshaped base mesh (no target applied), metres.
    pub fn base_vertices(&self) -> &[Point3<f64>] {
        &self.rest_vertices
    }

    /// Triangles of the skin, counter-clockwise seen from outside.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The rig's joints, parents first (index 0 is "Hips").
    pub fn joints(&self) -> &[HumanJoint] {
        &self.joints
    }

    /// Per skin vertex: up to four joint indices with weights summing to 1 (unused slots
    /// have weight 0), heaviest first.
    pub fn skin_weights(&self) -> impl ExactSizeIterator<Item = ([u8; 4], [f64; 4])> + '_ {
        self.skin_joints
            .iter()
            .copied()
            .zip(self.skin_weights.iter().copied())
    }

    /// Number of morph targets.
    pub fn target_count(&self) -> usize {
        self.targets.len()
    }
}
