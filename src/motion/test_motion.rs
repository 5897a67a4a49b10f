//! Small hand-made motions for the unit tests of this module (compiled for tests only).

use nalgebra::Vector3;

use super::{Channel, Joint, LengthUnit, Motion, MotionError, Skeleton, UpAxis};

/// A joint named `name` under `parent` with the given offset (file units) and channels; an end
/// site when it has no channels and a parent.
pub(crate) fn joint(
    name: &str,
    parent: Option<usize>,
    offset: Vector3<f64>,
    channels: Vec<Channel>,
) -> Joint {
    Joint {
        name: name.into(),
        is_end_site: parent.is_some() && channels.is_empty(),
        parent,
        offset,
        channels,
    }
}

/// A root at the origin with `channels` and an end site `tip` at `tip_offset`, in metres.
pub(crate) fn root_and_tip(
    channels: Vec<Channel>,
    tip_offset: Vector3<f64>,
    frames: Vec<Vec<f64>>,
    frame_time: f64,
    up: UpAxis,
    source: &str,
) -> Motion {
    let joints = vec![
        joint("root", None, Vector3::zeros(), channels),
        joint("tip", Some(0), tip_offset, vec![]),
    ];
    metre_motion(joints, frames, frame_time, up, source).expect("a consistent test motion")
}

/// A motion in metres of the given joints and frames, checked by [`Motion::new`].
pub(crate) fn metre_motion(
    joints: Vec<Joint>,
    frames: Vec<Vec<f64>>,
    frame_time: f64,
    up: UpAxis,
    source: &str,
) -> Result<Motion, MotionError> {
    let skeleton = Skeleton {
        joints,
        part_overrides: Vec::new(),
    };
    Motion::new(skeleton, frames, frame_time, LengthUnit::Metre, up, source)
}
