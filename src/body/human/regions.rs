//! Per-vertex regions of the skin: the joint of each vertex's heaviest weight and, through a
//! skeleton map, its body part (what "the body's regions of the chosen parts" select).

use crate::motion::{BodyPart, SkeletonMap};

use super::HumanBody;

impl HumanBody<'_> {
    /// Per skin vertex, the joint (bone) with its heaviest skin weight (the first on ties).
    pub fn dominant_joints(&self) -> Vec<usize> {
        self.model
            .skin_weights()
            .map(|(js, ws)| {
                let heaviest = (1..4).fold(0, |best, k| if ws[k] > ws[best] { k } else { best });
                usize::from(js[heaviest])
            })
            .collect()
    }

    /// Per skin vertex, the body part of its dominant joint in `map` (the map of
    /// [`HumanBody::skeleton`]); `None` where the map gives that joint no part.
    pub fn vertex_parts(&self, map: &SkeletonMap) -> Vec<Option<BodyPart>> {
        self.dominant_joints()
            .into_iter()
            .map(|j| map.joint_parts.get(j).copied().flatten())
            .collect()
    }
}
