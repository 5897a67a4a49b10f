//! The retargeted motion's channels: the target skeleton with every joint able to take any
//! rotation (three rotation channels; the root also three position channels), and the frame
//! rows from world rotations and the root's world position.
//!
//! A joint that already has three distinct rotation channels keeps them in its order; one
//! with fewer gets `Zrotation Xrotation Yrotation` after its position channels, and a root
//! without all three position channels gets `Xposition Yposition Zposition` first. Non-root
//! position channels are written as zero (the target keeps its own bone lengths). Euler angles
//! are taken nearest to the previous frame's, so the tracks are continuous.

use nalgebra::{Matrix3, Point3};

use super::retarget_geometry::file_to_world;
use super::rotation::{matrix_to_euler, Axis};
use super::{Channel, LengthUnit, Skeleton, UpAxis};

/// Where one joint's values go in a frame row.
#[derive(Clone, Debug)]
struct JointSlots {
    /// Rotation axes in channel order and their row indices; `None` for end sites.
    rotation: Option<([Axis; 3], [usize; 3])>,
    /// Row indices of the X, Y, Z position channels (the root's only; `usize::MAX` if none).
    position: [usize; 3],
}

/// Writes frame rows for the retargeted skeleton.
#[derive(Clone, Debug)]
pub(super) struct ChannelWriter {
    /// The target skeleton with the channels it needs.
    pub skeleton: Skeleton,
    /// Names of the joints whose channels were added or replaced.
    pub changed: Vec<String>,
    slots: Vec<JointSlots>,
    channel_count: usize,
    /// File-to-world axes.
    axes: Matrix3<f64>,
    /// File units per metre.
    per_metre: f64,
}

const ZXY: [Channel; 3] = [Channel::Zrotation, Channel::Xrotation, Channel::Yrotation];
const XYZ_POSITION: [Channel; 3] = [Channel::Xposition, Channel::Yposition, Channel::Zposition];

/// The rotation axes of `channels` when they are three distinct ones.
fn three_rotations(channels: &[Channel]) -> Option<[Axis; 3]> {
    let axes: Vec<Axis> = channels.iter().filter_map(|c| c.rotation_axis()).collect();
    let distinct =
        axes.len() == 3 && axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2];
    distinct.then(|| [axes[0], axes[1], axes[2]])
}

impl ChannelWriter {
    /// The writer for `target` (offsets in `unit`, up axis `up`).
    pub fn new(target: &Skeleton, unit: LengthUnit, up: UpAxis) -> ChannelWriter {
        let mut skeleton = target.clone();
        let mut changed = Vec::new();
        for (j, joint) in skeleton.joints.iter_mut().enumerate() {
            if joint.is_end_site {
                continue;
            }
            let positions = joint
                .channels
                .iter()
                .filter(|c| c.position_axis().is_some());
            let root_ok = j != 0 || positions.clone().count() == 3;
            if three_rotations(&joint.channels).is_some() && root_ok {
                continue;
            }
            let mut channels: Vec<Channel> = if j == 0 && !root_ok {
                XYZ_POSITION.to_vec()
            } else {
                positions.copied().collect()
            };
            match three_rotations(&joint.channels) {
                Some(_) => channels.extend(
                    joint
                        .channels
                        .iter()
                        .filter(|c| c.rotation_axis().is_some()),
                ),
                None => channels.extend(ZXY),
            }
            joint.channels = channels;
            changed.push(joint.name.clone());
        }
        let mut slots = Vec::with_capacity(skeleton.joints.len());
        let mut next = 0;
        for (j, joint) in skeleton.joints.iter().enumerate() {
            let mut slot = JointSlots {
                rotation: None,
                position: [usize::MAX; 3],
            };
            let mut rot = Vec::new();
            for c in &joint.channels {
                if let (Some(axis), true) = (c.position_axis(), j == 0) {
                    slot.position[axis.index()] = next;
                } else if let Some(axis) = c.rotation_axis() {
                    rot.push((axis, next));
                }
                next += 1;
            }
            if rot.len() == 3 {
                slot.rotation = Some((
                    [rot[0].0, rot[1].0, rot[2].0],
                    [rot[0].1, rot[1].1, rot[2].1],
                ));
            }
            slots.push(slot);
        }
        ChannelWriter {
            skeleton,
            changed,
            slots,
            channel_count: next,
            axes: file_to_world(up),
            per_metre: 1.0 / unit.metres(),
        }
    }

    /// The frame row of world rotations `w` (relative to rest, world axes) and the root's
    /// world position `root` (metres); `previous` holds each joint's angles of the last row
    /// (zeros at first) and is updated.
    pub fn row(
        &self,
        w: &[Matrix3<f64>],
        root: &Point3<f64>,
        previous: &mut [[f64; 3]],
    ) -> Vec<f64> {
        let mut row = vec![0.0; self.channel_count];
        let c = &self.axes;
        let file = |m: &Matrix3<f64>| c.transpose() * m * c;
        for (j, slot) in self.slots.iter().enumerate() {
            let joint = &self.skeleton.joints[j];
            if let Some((axes, at)) = slot.rotation {
                let local = match joint.parent {
                    Some(p) => file(&w[p]).transpose() * file(&w[j]),
                    None => file(&w[j]),
                };
                let angles = matrix_to_euler(&local, axes, previous[j]);
                previous[j] = angles;
                for k in 0..3 {
                    row[at[k]] = angles[k];
                }
            }
            if j == 0 {
                let at = c.transpose() * root.coords * self.per_metre - joint.offset;
                for k in 0..3 {
                    if slot.position[k] != usize::MAX {
                        row[slot.position[k]] = at[k];
                    }
                }
            }
        }
        row
    }
}
