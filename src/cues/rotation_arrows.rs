//! Rotation arrows (paper section 4.1, Figure 4b): when a node rolls about its own axis, the
//! point at `gamma` barely moves, so the roll is read from the rotations instead: the twist
//! of the node's root joint about its bone axis, relative to the sequence's first frame,
//! between its two extremes. The arrow is a circular arc about the axis at the pose, of
//! radius a little beyond the limb's surface and arc angle `phi` (or the measured roll).

use std::ops::Range;

use nalgebra::{Point3, UnitQuaternion, Vector3};

use super::hierarchy::SkeletalNode;
use super::ribbons::{arrow_ribbon, Ribbon};
use crate::motion::Pose;

/// Samples along a rotation arrow.
const ARC_SAMPLES: usize = 48;

/// A node's roll over a sequence: its range and the frames of its two extremes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Roll {
    /// Largest minus smallest twist angle, radians (non-negative).
    pub angle: f64,
    /// Frame of the first extreme in time.
    pub from_frame: usize,
    /// Frame of the second extreme in time.
    pub to_frame: usize,
    /// +1 when the twist grows from the first extreme to the second (counter-clockwise about
    /// the axis), else -1.
    pub sign: f64,
}

/// The unit bone axis of `node` in its pivot joint's frame, at `pose`.
fn local_axis(node: &SkeletalNode, pose: &Pose) -> Vector3<f64> {
    let d = pose[node.axis_tip].translation.vector - pose[node.pivot].translation.vector;
    let d = pose[node.pivot].rotation.inverse() * d;
    if d.norm() > 1e-12 {
        d.normalize()
    } else {
        Vector3::z()
    }
}

/// The twist of rotation `q` about the unit axis `a`, radians in `(-pi, pi]`.
fn twist_about(q: &UnitQuaternion<f64>, a: &Vector3<f64>) -> f64 {
    let q = q.quaternion();
    2.0 * q.imag().dot(a).atan2(q.w)
}

/// The roll of `node` over `frames` of `poses`: the twist of the pivot's world rotation,
/// relative to the first frame, about the bone axis (in the pivot's frame), unwrapped from
/// frame to frame.
pub fn measure_roll(node: &SkeletalNode, poses: &[Pose], frames: Range<usize>) -> Roll {
    let first = &poses[frames.start];
    let axis = local_axis(node, first);
    let r0 = first[node.pivot].rotation;
    let (mut prev, mut offset) = (0.0, 0.0);
    let (mut lo, mut hi) = ((0.0, frames.start), (0.0, frames.start));
    for f in frames {
        let q = r0.inverse() * poses[f][node.pivot].rotation;
        let raw = twist_about(&q, &axis);
        let mut t = raw + offset;
        while t - prev > std::f64::consts::PI {
            offset -= std::f64::consts::TAU;
            t -= std::f64::consts::TAU;
        }
        while t - prev < -std::f64::consts::PI {
            offset += std::f64::consts::TAU;
            t += std::f64::consts::TAU;
        }
        prev = t;
        if t < lo.0 {
            lo = (t, f);
        }
        if t > hi.0 {
            hi = (t, f);
        }
    }
    let (from, to, sign) = if lo.1 <= hi.1 {
        (lo.1, hi.1, 1.0)
    } else {
        (hi.1, lo.1, -1.0)
    };
    Roll {
        angle: hi.0 - lo.0,
        from_frame: from,
        to_frame: to,
        sign,
    }
}

/// A rotation arrow: an arc about a node's axis at the pose.
#[derive(Clone, Debug, PartialEq)]
pub struct RotationArrow {
    /// The node.
    pub node: String,
    /// The roll measured.
    pub roll: Roll,
    /// Centre of the arc (on the axis, at the node's `gamma` point), world metres.
    pub centre: Point3<f64>,
    /// Unit axis at the pose (pivot towards the axis tip), world.
    pub axis: Vector3<f64>,
    /// Arc radius, metres.
    pub radius: f64,
    /// Arc angle drawn, radians (`phi`, or the measured roll).
    pub arc: f64,
    /// Body width, metres.
    pub width: f64,
}

impl RotationArrow {
    /// The arrow of `node` with `roll`, drawn at `pose` about `centre`.
    pub fn new(
        node: &SkeletalNode,
        roll: Roll,
        pose: &Pose,
        centre: Point3<f64>,
        radius: f64,
        phi: Option<f64>,
        width: f64,
    ) -> RotationArrow {
        let axis = pose[node.pivot].rotation * local_axis(node, pose);
        RotationArrow {
            node: node.name.clone(),
            roll,
            centre,
            axis,
            radius,
            arc: phi.unwrap_or(roll.angle),
            width,
        }
    }

    /// Points along the arc, tail first, for the unit `view` direction: the arc is centred
    /// on the side of the axis that faces the camera and turns the way the roll does.
    pub fn path(&self, view: &Vector3<f64>) -> Vec<Point3<f64>> {
        let a = self.axis;
        let towards = -(view - a * a.dot(view));
        let u = if towards.norm() > 1e-6 {
            towards.normalize()
        } else {
            let other = if a.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            a.cross(&other).normalize()
        };
        let w = a.cross(&u);
        (0..=ARC_SAMPLES)
            .map(|k| {
                let th = self.roll.sign * self.arc * (k as f64 / ARC_SAMPLES as f64 - 0.5);
                self.centre + (u * th.cos() + w * th.sin()) * self.radius
            })
            .collect()
    }

    /// The view-facing ribbon for the unit `view` direction (shade 1 throughout).
    pub fn ribbon(&self, view: &Vector3<f64>) -> Option<Ribbon> {
        let path = self.path(view);
        arrow_ribbon(&path, &vec![1.0; path.len()], self.width, view)
    }
}
