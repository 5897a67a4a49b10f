//! [`HumanBody`]: the model at one shape, in its rest pose (the rig's A-pose): skin vertices
//! and joints in metres, +Z up, facing -Y, the origin near the pelvis (MakeHuman's; the soles
//! are at about z = -0.82 m whatever the shape).

use nalgebra::Point3;

use super::model::HumanModel;
use super::{HumanError, HumanShape};
use crate::mesh::Mesh;

/// The body at one shape in its rest pose. Made by [`HumanModel::shaped`]; pose it with
/// [`HumanBody::skin_into`], drive it through [`HumanBody::skeleton`].
#[derive(Clone, Debug, PartialEq)]
pub struct HumanBody<'m> {
    pub(super) model: &'m HumanModel,
    pub(super) shape: HumanShape,
    pub(super) vertices: Vec<Point3<f64>>,
    pub(super) joints: Vec<Point3<f64>>,
}

impl HumanModel {
    /// The body at `shape`: base vertices and joints plus every morph target's deltas times
    /// its weight ([`HumanModel::target_weights`]).
    ///
    /// # Errors
    /// [`HumanError::ShapeOutOfRange`] when a parameter is outside `[0, 1]` or not finite.
    pub fn shaped(&self, shape: &HumanShape) -> Result<HumanBody<'_>, HumanError> {
        shape.check()?;
        let weights = self.block_weights(shape);
        let mut vertices = self.rest_vertices.clone();
        for (block, &w) in self.blocks.iter().zip(&weights) {
            if w == 0.0 {
                continue;
            }
            for (&v, d) in block.vertices.iter().zip(&block.deltas) {
                vertices[v as usize] += d * w;
            }
        }
        Ok(HumanBody {
            model: self,
            shape: *shape,
            vertices,
            joints: self.joints_with(&weights),
        })
    }

    /// Rest joint positions at `shape` only (no skin: what the shape fit evaluates), metres.
    ///
    /// # Errors
    /// As [`HumanModel::shaped`].
    pub fn shaped_joints(&self, shape: &HumanShape) -> Result<Vec<Point3<f64>>, HumanError> {
        shape.check()?;
        Ok(self.joints_with(&self.block_weights(shape)))
    }

    fn joints_with(&self, block_weights: &[f64]) -> Vec<Point3<f64>> {
        let mut joints = self.rest_joints.clone();
        for (block, &w) in self.blocks.iter().zip(block_weights) {
            for (j, d) in joints.iter_mut().zip(&block.joints) {
                *j += d * w;
            }
        }
        joints
    }
}

impl HumanBody<'_> {
    /// The model this body was shaped from.
    pub fn model(&self) -> &HumanModel {
        self.model
    }

    /// The shape parameters.
    pub fn shape(&self) -> HumanShape {
        self.shape
    }

    /// Rest-pose skin vertices, metres, +Z up.
    pub fn vertices(&self) -> &[Point3<f64>] {
        &self.vertices
    }

    /// Rest-pose joint positions, metres, +Z up, indexed like [`HumanModel::joints`] and like
    /// the joints of [`HumanBody::skeleton`].
    pub fn joints(&self) -> &[Point3<f64>] {
        &self.joints
    }

    /// The rest body as a mesh in metres (closed, edge-manifold, outward: `mesh::Solid::new`
    /// accepts it).
    pub fn rest_mesh(&self) -> Mesh {
        Mesh::new(self.vertices.clone(), self.model.triangles.clone())
    }
}
