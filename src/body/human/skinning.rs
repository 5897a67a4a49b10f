//! Linear blend skinning of the body: every skin vertex moved by the weighted sum of its
//! joints' rigid motions, `v' = sum_k w_k * pose[j_k] * (v - joint_rest[j_k])`.
//!
//! `pose` is one rigid transform per joint of [`HumanBody::skeleton`], in world metres with
//! +Z up, as [`Motion::joint_transforms`](crate::motion::Motion::joint_transforms) gives for a
//! motion on that skeleton: its rotation is the joint's rotation relative to the rest pose and
//! its translation the joint's world position.

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use rayon::prelude::*;

use super::{HumanBody, HumanError};

/// Vertices per rayon task: large enough that the split costs little.
const CHUNK: usize = 1024;

impl HumanBody<'_> {
    /// Skins the body into `out` (resized to the vertex count; no allocation when it already
    /// has that length): the posed skin vertices in world metres.
    ///
    /// # Errors
    /// [`HumanError::PoseLength`] when `pose` does not have one transform per joint.
    pub fn skin_into(
        &self,
        pose: &[Isometry3<f64>],
        out: &mut Vec<Point3<f64>>,
    ) -> Result<(), HumanError> {
        if pose.len() != self.joints.len() {
            return Err(HumanError::PoseLength {
                given: pose.len(),
                expected: self.joints.len(),
            });
        }
        // Per joint: x -> r * x + b with b = t - r * joint_rest.
        let mut mats = [(Matrix3::zeros(), Vector3::zeros()); 256];
        for ((m, iso), rest) in mats.iter_mut().zip(pose).zip(&self.joints) {
            let r = iso.rotation.to_rotation_matrix().into_inner();
            *m = (r, iso.translation.vector - r * rest.coords);
        }
        out.resize(self.vertices.len(), Point3::origin());
        let model = self.model;
        out.par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(c, chunk)| {
                let start = c * CHUNK;
                for (i, o) in chunk.iter_mut().enumerate() {
                    let v = start + i;
                    let x = self.vertices[v].coords;
                    let (js, ws) = (&model.skin_joints[v], &model.skin_weights[v]);
                    let mut acc = Vector3::zeros();
                    for k in 0..4 {
                        if ws[k] != 0.0 {
                            let (r, b) = &mats[usize::from(js[k])];
                            acc += (r * x + b) * ws[k];
                        }
                    }
                    *o = Point3::from(acc);
                }
            });
        Ok(())
    }

    /// The posed skin vertices (see [`HumanBody::skin_into`]).
    ///
    /// # Errors
    /// As [`HumanBody::skin_into`].
    pub fn skin(&self, pose: &[Isometry3<f64>]) -> Result<Vec<Point3<f64>>, HumanError> {
        let mut out = Vec::new();
        self.skin_into(pose, &mut out)?;
        Ok(out)
    }
}
