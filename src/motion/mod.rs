//! Skeletons and motions: BVH reading and writing, forward kinematics, canonical body parts,
//! frame ranges, resampling, retargeting onto another skeleton and length units.
//!
//! A [`Motion`] keeps the channel values exactly as the file had them (file units, file axes)
//! and converts at the edge: [`Motion::joint_transforms`] and [`Motion::joint_positions`] give
//! world poses in metres with +Z up (see the crate conventions).
//!
//! This module imports no other module of the crate but the ground-floor `units`.

use nalgebra::{Isometry3, Point3, Vector3};

/// One of the six BVH channel kinds; the order of a joint's channels is the file's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Translation along the file's X axis, in file length units.
    Xposition,
    /// Translation along the file's Y axis, in file length units.
    Yposition,
    /// Translation along the file's Z axis, in file length units.
    Zposition,
    /// Rotation about the file's X axis, in degrees (as BVH stores it).
    Xrotation,
    /// Rotation about the file's Y axis, in degrees.
    Yrotation,
    /// Rotation about the file's Z axis, in degrees.
    Zrotation,
}

/// A joint of a skeleton. `End Site`s are joints too, with no channels and `is_end_site` set,
/// so that bone tips (head top, finger tips, toes) can be reached like any joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name as written in the file (end sites get `"<parent> End"`).
    pub name: String,
    /// Index of the parent joint; `None` for the root. Always smaller than this joint's index.
    pub parent: Option<usize>,
    /// Offset from the parent in the parent's frame, in file units and file axes.
    pub offset: Vector3<f64>,
    /// Channels in file order; empty for end sites.
    pub channels: Vec<Channel>,
    /// Whether this joint came from an `End Site` block.
    pub is_end_site: bool,
}

/// A joint hierarchy in topological order (parents before children).
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    /// Joints, parents before children; index 0 is the root.
    pub joints: Vec<Joint>,
    /// Bones given by hand for some parts (a map file, `--map`); they win over the mapping
    /// found from the structure and the names ([`Skeleton::bones`]). Default: none.
    pub part_overrides: Vec<Bone>,
}

/// Which file axis points up. BVH files are usually Y-up; the library is Z-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum UpAxis {
    /// File +Y is up (the BVH convention; CMU, Mixamo). Mapped to world by (x, y, z) -> (x, -z, y).
    #[default]
    Y,
    /// File +Z is up (some exporters). Mapped to world unchanged.
    Z,
}

/// A length unit of a motion file, as a scale factor to metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LengthUnit {
    /// Metres.
    Metre,
    /// Centimetres.
    Centimetre,
    /// Millimetres.
    Millimetre,
    /// Inches.
    Inch,
    /// CMU motion-capture units: 1/0.45 inch (= 0.056444 m), as CMU's ASF files declare.
    Cmu,
}

impl LengthUnit {
    /// Metres per file unit.
    pub fn metres(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Centimetre => 0.01,
            LengthUnit::Millimetre => 0.001,
            LengthUnit::Inch => 0.0254,
            LengthUnit::Cmu => 0.0254 / 0.45,
        }
    }
}

/// World pose of one frame: one rigid transform per joint (metres, +Z up).
pub type Pose = Vec<Isometry3<f64>>;

/// Joint positions of one frame in world metres, +Z up, indexed like [`Skeleton::joints`].
pub type JointPositions = Vec<Point3<f64>>;

mod body_part;
mod bvh_read;
mod bvh_tokens;
mod bvh_write;
mod checked_motion;
mod error;
mod frame_span;
mod joint_name;
mod kinematics;
mod map_file;
mod name_finder;
mod part_aliases;
mod part_list;
mod reference_frame;
mod resample;
mod retarget;
mod retarget_channels;
mod retarget_error;
mod retarget_feet;
mod retarget_geometry;
mod retarget_plan;
mod retarget_pose;
mod retarget_report;
mod retarget_rig;
pub mod rotation;
mod skeleton_map;
mod skeleton_structure;
mod structured_parts;
#[cfg(test)]
mod test_motion;
pub mod units;

pub use body_part::{BodyPart, Bone, Side};
pub use bvh_read::{parse_bvh, read_bvh, read_bvh_with, BvhOptions};
pub use bvh_write::{write_bvh, write_bvh_file};
pub use checked_motion::Motion;
pub use error::MotionError;
pub use frame_span::FrameSpan;
pub use joint_name::{normalise_joint_name, JointKey};
pub use kinematics::FkPlan;
pub use map_file::{parse_map_file, MapFileError, MapOverrides};
pub use part_list::{parse_parts, part_words};
pub use reference_frame::{ReferenceCheck, JUMP_FACTOR};
pub use retarget::{retarget, RetargetOptions, Retargeted};
pub use retarget_error::RetargetError;
pub use retarget_plan::{MatchedChains, PartMatch};
pub use retarget_report::{FrameError, RetargetReport};
pub use retarget_rig::TargetRig;
pub use skeleton_map::{MapMethod, SkeletonMap};
pub use skeleton_structure::SideSource;

/// The bundled default motion: about three seconds of CMU subject 1, trial 1 (one forward
/// jump and landing), as BVH text. See `assets/SOURCE.md`.
pub const DEFAULT_MOTION_BVH: &str = include_str!("../../assets/01_01_jump.bvh");

/// Source name of [`default_motion`].
pub const DEFAULT_MOTION_SOURCE: &str = "assets/01_01_jump.bvh";

/// The bundled default motion ([`DEFAULT_MOTION_BVH`]), parsed with unit and up-axis
/// detection (CMU units, Y-up); its source is `"assets/01_01_jump.bvh"`.
pub fn default_motion() -> Motion {
    // The bundled text is fixed at compile time and checked by the tests.
    parse_bvh(
        DEFAULT_MOTION_BVH,
        DEFAULT_MOTION_SOURCE,
        &BvhOptions::default(),
    )
    .expect("the bundled default motion is valid BVH")
}

impl Skeleton {
    /// Index of the first channel of every joint within a frame row, and the total count.
    pub fn channel_layout(&self) -> (Vec<usize>, usize) {
        let mut starts = Vec::with_capacity(self.joints.len());
        let mut n = 0;
        for j in &self.joints {
            starts.push(n);
            n += j.channels.len();
        }
        (starts, n)
    }

    /// Total number of channels (values per frame row).
    pub fn channel_count(&self) -> usize {
        self.joints.iter().map(|j| j.channels.len()).sum()
    }

    /// Indices of the direct children of joint `j`, in file order.
    pub fn children(&self, j: usize) -> Vec<usize> {
        (j + 1..self.joints.len())
            .filter(|&c| self.joints[c].parent == Some(j))
            .collect()
    }
}
