//! A small human rig for the known-answer tests of this module (compiled for tests only):
//! metres, +Z up, facing -Y (its left is +X), every joint with three position and three
//! rotation channels so a test can drive any joint directly.

use nalgebra::Vector3;

use crate::motion::{Channel, Joint, LengthUnit, Motion, Skeleton, UpAxis};

/// Joints: name, parent name, offset from the parent (metres); an empty name ends a chain
/// with an end site.
const JOINTS: [(&str, &str, [f64; 3]); 23] = [
    ("Hips", "", [0.0, 0.0, 1.0]),
    ("LeftUpLeg", "Hips", [0.1, 0.0, -0.05]),
    ("LeftLeg", "LeftUpLeg", [0.0, 0.0, -0.42]),
    ("LeftFoot", "LeftLeg", [0.0, 0.0, -0.42]),
    ("LeftFoot End", "LeftFoot", [0.0, -0.15, -0.07]),
    ("RightUpLeg", "Hips", [-0.1, 0.0, -0.05]),
    ("RightLeg", "RightUpLeg", [0.0, 0.0, -0.42]),
    ("RightFoot", "RightLeg", [0.0, 0.0, -0.42]),
    ("RightFoot End", "RightFoot", [0.0, -0.15, -0.07]),
    ("Spine", "Hips", [0.0, 0.0, 0.1]),
    ("Neck", "Spine", [0.0, 0.0, 0.45]),
    ("Head", "Neck", [0.0, 0.0, 0.1]),
    ("Head End", "Head", [0.0, 0.0, 0.2]),
    ("LeftShoulder", "Spine", [0.05, 0.0, 0.4]),
    ("LeftArm", "LeftShoulder", [0.15, 0.0, 0.0]),
    ("LeftForeArm", "LeftArm", [0.28, 0.0, 0.0]),
    ("LeftHand", "LeftForeArm", [0.25, 0.0, 0.0]),
    ("LeftHand End", "LeftHand", [0.1, 0.0, 0.0]),
    ("RightShoulder", "Spine", [-0.05, 0.0, 0.4]),
    ("RightArm", "RightShoulder", [-0.15, 0.0, 0.0]),
    ("RightForeArm", "RightArm", [-0.28, 0.0, 0.0]),
    ("RightHand", "RightForeArm", [-0.25, 0.0, 0.0]),
    ("RightHand End", "RightHand", [-0.1, 0.0, 0.0]),
];

const CHANNELS: [Channel; 6] = [
    Channel::Xposition,
    Channel::Yposition,
    Channel::Zposition,
    Channel::Zrotation,
    Channel::Xrotation,
    Channel::Yrotation,
];

/// A take on the rig being written frame by frame.
pub(crate) struct Rig {
    joints: Vec<Joint>,
    frames: Vec<Vec<f64>>,
    /// Seconds per frame (1/60).
    pub frame_time: f64,
}

impl Rig {
    /// The rig standing still (rest pose) for `n` frames at 60 frames per second.
    pub fn new(n: usize) -> Rig {
        let mut joints: Vec<Joint> = Vec::new();
        for (name, parent, offset) in JOINTS {
            let parent = joints.iter().position(|j| j.name == parent);
            let end = name.ends_with(" End");
            joints.push(Joint {
                name: name.to_owned(),
                parent,
                offset: Vector3::from(offset),
                channels: if end { vec![] } else { CHANNELS.to_vec() },
                is_end_site: end,
            });
        }
        let width = joints.iter().map(|j| j.channels.len()).sum();
        Rig {
            joints,
            frames: vec![vec![0.0; width]; n],
            frame_time: 1.0 / 60.0,
        }
    }

    fn first_channel(&self, name: &str) -> usize {
        let j = self
            .joints
            .iter()
            .position(|j| j.name == name)
            .expect("a joint of the rig");
        self.joints[..j].iter().map(|j| j.channels.len()).sum()
    }

    /// Sets the position channels (metres, added to the offset) of `joint` at `frame`.
    pub fn set_position(&mut self, frame: usize, joint: &str, p: [f64; 3]) {
        let c = self.first_channel(joint);
        self.frames[frame][c..c + 3].copy_from_slice(&p);
    }

    /// Sets the rotation channels of `joint` at `frame`, degrees about Z, then X, then Y
    /// (the rotation is `Rz Rx Ry` in the parent's frame).
    pub fn set_rotation(&mut self, frame: usize, joint: &str, zxy: [f64; 3]) {
        let c = self.first_channel(joint) + 3;
        self.frames[frame][c..c + 3].copy_from_slice(&zxy);
    }

    /// The take as a checked motion.
    pub fn motion(&self) -> Motion {
        let skeleton = Skeleton {
            joints: self.joints.clone(),
            part_overrides: Vec::new(),
        };
        Motion::new(
            skeleton,
            self.frames.clone(),
            self.frame_time,
            LengthUnit::Metre,
            UpAxis::Z,
            "test rig",
        )
        .expect("a consistent test rig")
    }
}
