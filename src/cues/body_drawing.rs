//! The character drawn under the cues: today the limb model's round cones (a mannequin),
//! as shapes for the SVG and as a closed mesh for scenes. The one place to change when a
//! human body model replaces the mannequin.

use nalgebra::Point3;

use crate::body::{BodyModel, RoundCone};
use crate::mesh::{shapes, Mesh};

/// Rings and segments of the capsules of [`body_mesh`].
const RINGS: usize = 8;
const SEGMENTS: usize = 16;

/// The body's shapes at one pose (`joints`: world joint positions of the frame), in limb
/// order.
pub fn body_outline(model: &BodyModel, joints: &[Point3<f64>]) -> Vec<RoundCone> {
    model.shapes(joints).collect()
}

/// The body at one pose as one mesh: a capsule per limb (the round cone's larger radius),
/// world metres; each capsule a closed shell.
pub fn body_mesh(model: &BodyModel, joints: &[Point3<f64>]) -> Mesh {
    let mut mesh = Mesh::default();
    for cone in body_outline(model, joints) {
        let r = cone.radius_a.max(cone.radius_b).max(1e-3);
        let (a, b) = (cone.a, cone.b);
        mesh.append(&shapes::capsule(
            [a.x, a.y, a.z],
            [b.x, b.y, b.z],
            r,
            RINGS,
            SEGMENTS,
        ));
    }
    mesh
}
