//! Forward kinematics: channel values to world joint transforms and positions.
//!
//! For a joint with channels listed e.g. `Zrotation Yrotation Xrotation` the local rotation is
//! `R = Rz * Ry * Rx` (column vectors, first channel outermost), and
//! `world(joint) = world(parent) * Translate(offset + position channels) * R`, all in file
//! units and file axes. The result is then scaled to metres ([`Motion::metres_per_unit`]) and
//! turned to +Z up ([`UpAxis::to_world`]).
//!
//! A [`Pose`] entry is the rigid motion of the joint relative to the rest pose, expressed in
//! world axes: its rotation is `C * R_world * C^T` (identity at rest, `C` the file-to-world
//! axis map) and its translation the joint's world position. A point `p` given in world metres
//! relative to the joint at rest (`p = x_rest - joint_rest`) moves to `pose[j] * p`.

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rayon::prelude::*;

use super::rotation::Axis;
use super::{JointPositions, Motion, Pose, Skeleton, UpAxis};

const NONE: usize = usize::MAX;

/// `m = m * R_axis(radians)`, touching only the two columns the rotation mixes.
#[inline]
fn post_rotate(m: &mut Matrix3<f64>, axis: Axis, radians: f64) {
    let (s, c) = radians.sin_cos();
    let (a, b) = match axis {
        Axis::X => (1, 2),
        Axis::Y => (2, 0),
        Axis::Z => (0, 1),
    };
    // R_axis maps column a to (c, s) in the (a, b) plane and column b to (-s, c)
    for row in 0..3 {
        let (ma, mb) = (m[(row, a)], m[(row, b)]);
        m[(row, a)] = ma * c + mb * s;
        m[(row, b)] = mb * c - ma * s;
    }
}

/// Per-joint recipe: where its channel values sit in a frame row.
#[derive(Clone, Debug)]
struct JointPlan {
    parent: usize,
    offset: Vector3<f64>,
    /// Row index of the X/Y/Z position channel, or `NONE`.
    pos: [usize; 3],
    /// Rotation channels in file order: axis and row index.
    rot: [(Axis, usize); 3],
    rot_count: usize,
}

/// Forward-kinematics recipe for a skeleton, built once and evaluated per frame without
/// allocating.
#[derive(Clone, Debug)]
pub struct FkPlan {
    joints: Vec<JointPlan>,
    channel_count: usize,
    scale: f64,
    axes: Matrix3<f64>,
}

impl FkPlan {
    /// Builds the recipe for a skeleton whose lengths are `metres_per_unit` metres per file
    /// unit and whose up axis is `up`.
    pub fn new(skeleton: &Skeleton, metres_per_unit: f64, up: UpAxis) -> FkPlan {
        let mut joints = Vec::with_capacity(skeleton.joints.len());
        let mut next = 0;
        for joint in &skeleton.joints {
            let mut plan = JointPlan {
                parent: joint.parent.unwrap_or(NONE),
                offset: joint.offset,
                pos: [NONE; 3],
                rot: [(Axis::X, 0); 3],
                rot_count: 0,
            };
            for ch in &joint.channels {
                if let Some(axis) = ch.position_axis() {
                    plan.pos[axis.index()] = next;
                } else if let Some(axis) = ch.rotation_axis() {
                    if plan.rot_count < 3 {
                        plan.rot[plan.rot_count] = (axis, next);
                        plan.rot_count += 1;
                    }
                }
                next += 1;
            }
            joints.push(plan);
        }
        let axes = match up {
            UpAxis::Y => Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0),
            UpAxis::Z => Matrix3::identity(),
        };
        FkPlan {
            joints,
            channel_count: next,
            scale: metres_per_unit,
            axes,
        }
    }

    /// Number of channel values a frame row must hold.
    pub fn channel_count(&self) -> usize {
        self.channel_count
    }

    /// Evaluates one frame in file units and axes: world rotation and translation of every
    /// joint, written into `rot` and `pos` (each as long as the skeleton).
    ///
    /// # Panics
    /// If `row` is shorter than [`FkPlan::channel_count`] or the buffers are too short.
    pub fn eval_file(&self, row: &[f64], rot: &mut [Matrix3<f64>], pos: &mut [Vector3<f64>]) {
        assert!(row.len() >= self.channel_count, "frame row too short");
        for (j, plan) in self.joints.iter().enumerate() {
            let mut local_t = plan.offset;
            for (k, &idx) in plan.pos.iter().enumerate() {
                if idx != NONE {
                    local_t[k] += row[idx];
                }
            }
            let mut r = if plan.parent == NONE {
                pos[j] = local_t;
                Matrix3::identity()
            } else {
                let (pr, pt) = (rot[plan.parent], pos[plan.parent]);
                pos[j] = pt + pr * local_t;
                pr
            };
            for &(axis, idx) in &plan.rot[..plan.rot_count] {
                post_rotate(&mut r, axis, row[idx].to_radians());
            }
            rot[j] = r;
        }
    }

    /// [`FkPlan::eval_file`] into new buffers: world rotations and translations (file units).
    fn eval_new(&self, row: &[f64]) -> (Vec<Matrix3<f64>>, Vec<Vector3<f64>>) {
        let n = self.joints.len();
        let mut rot = vec![Matrix3::identity(); n];
        let mut pos = vec![Vector3::zeros(); n];
        self.eval_file(row, &mut rot, &mut pos);
        (rot, pos)
    }

    /// A position in file units and axes as a world point (metres, +Z up).
    fn world_point(&self, p: &Vector3<f64>) -> Point3<f64> {
        Point3::from(self.axes * (p * self.scale))
    }

    /// World joint positions (metres, +Z up) of one frame row.
    pub fn positions(&self, row: &[f64]) -> JointPositions {
        let (_, pos) = self.eval_new(row);
        pos.iter().map(|p| self.world_point(p)).collect()
    }

    /// World joint transforms (metres, +Z up, rotation relative to rest) of one frame row.
    pub fn transforms(&self, row: &[f64]) -> Pose {
        let (rot, pos) = self.eval_new(row);
        rot.iter()
            .zip(&pos)
            .map(|(r, p)| {
                let world_r = self.axes * r * self.axes.transpose();
                let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
                    world_r,
                ));
                Isometry3::from_parts(Translation3::from(self.world_point(p).coords), q)
            })
            .collect()
    }
}

impl Motion {
    /// Metres per file length unit.
    pub fn metres_per_unit(&self) -> f64 {
        self.unit().metres()
    }

    /// The forward-kinematics recipe of this motion (build once, evaluate many rows).
    pub fn fk_plan(&self) -> FkPlan {
        FkPlan::new(self.skeleton(), self.metres_per_unit(), self.up())
    }

    /// World transforms of every joint at `frame` (see the docs atop `kinematics.rs`).
    ///
    /// # Panics
    /// If `frame >= self.frame_count()`.
    pub fn joint_transforms(&self, frame: usize) -> Pose {
        self.fk_plan().transforms(&self.frames()[frame])
    }

    /// World positions of every joint at `frame`, in metres, +Z up.
    ///
    /// # Panics
    /// If `frame >= self.frame_count()`.
    pub fn joint_positions(&self, frame: usize) -> JointPositions {
        self.fk_plan().positions(&self.frames()[frame])
    }

    /// World positions of every joint at every frame (in parallel over frames; the result is
    /// the same as calling [`Motion::joint_positions`] for each frame).
    pub fn all_joint_positions(&self) -> Vec<JointPositions> {
        let plan = self.fk_plan();
        let n = self.skeleton().joints.len();
        self.frames()
            .par_iter()
            .map_init(
                || (vec![Matrix3::identity(); n], vec![Vector3::zeros(); n]),
                |(rot, pos), row| {
                    plan.eval_file(row, rot, pos);
                    pos.iter().map(|p| plan.world_point(p)).collect()
                },
            )
            .collect()
    }

    /// World transforms of every joint at every frame (in parallel over frames).
    pub fn all_joint_transforms(&self) -> Vec<Pose> {
        let plan = self.fk_plan();
        self.frames()
            .par_iter()
            .map(|row| plan.transforms(row))
            .collect()
    }

    /// Joint positions of the rest pose (every channel zero), in world metres, +Z up.
    pub fn rest_positions(&self) -> JointPositions {
        let plan = self.fk_plan();
        plan.positions(&vec![0.0; plan.channel_count])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::test_motion::root_and_tip;
    use crate::motion::{Channel, LengthUnit};

    fn two_joint(channels: Vec<Channel>, row: Vec<f64>, up: UpAxis) -> Motion {
        root_and_tip(channels, Vector3::x(), vec![row], 0.01, up, "test")
    }

    #[test]
    fn post_rotation_matches_the_matrix_product() {
        use crate::motion::rotation::axis_rotation;
        let m0 = axis_rotation(Axis::X, 0.3) * axis_rotation(Axis::Y, -1.1);
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            let mut m = m0;
            post_rotate(&mut m, axis, 0.7);
            assert!(
                (m - m0 * axis_rotation(axis, 0.7)).norm() < 1e-14,
                "{axis:?}"
            );
        }
    }

    #[test]
    fn z_rotation_then_y_up_mapping() {
        // +90 about file Z takes the tip from file +X to file +Y, which is world +Z.
        let m = two_joint(vec![Channel::Zrotation], vec![90.0], UpAxis::Y);
        let p = m.joint_positions(0);
        assert!(
            (p[1] - Point3::new(0.0, 0.0, 1.0)).norm() < 1e-12,
            "{:?}",
            p[1]
        );
        let m = two_joint(vec![Channel::Zrotation], vec![90.0], UpAxis::Z);
        let p = m.joint_positions(0);
        assert!((p[1] - Point3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn transforms_agree_with_positions_and_rest() {
        let ch = vec![
            Channel::Xposition,
            Channel::Yposition,
            Channel::Zposition,
            Channel::Yrotation,
            Channel::Xrotation,
            Channel::Zrotation,
        ];
        let m = two_joint(ch, vec![0.5, 1.0, -2.0, 30.0, -40.0, 75.0], UpAxis::Y);
        let pose = m.joint_transforms(0);
        let pos = m.joint_positions(0);
        let rest = m.rest_positions();
        for j in 0..2 {
            assert!((pose[j].translation.vector - pos[j].coords).norm() < 1e-12);
        }
        // the tip is the root transform applied to the tip's rest offset in world axes
        let moved = pose[0] * Point3::from(rest[1] - rest[0]);
        assert!((moved - pos[1]).norm() < 1e-12);
        // world root position is the file position mapped (x, -z, y)
        assert!((pos[0] - Point3::new(0.5, 2.0, 1.0)).norm() < 1e-12);
    }

    #[test]
    fn scale_applies_to_offsets_and_positions() {
        let m = two_joint(vec![Channel::Xposition], vec![100.0], UpAxis::Z)
            .with_unit(LengthUnit::Centimetre);
        let p = m.joint_positions(0);
        assert!((p[0] - Point3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
        assert!((p[1] - Point3::new(1.01, 0.0, 0.0)).norm() < 1e-12);
    }
}
