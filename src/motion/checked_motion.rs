//! The [`Motion`] type: a skeleton with its frames, checked once when it is made.
//!
//! Every maker (the BVH reader, slicing, resampling, takes, tests) goes through
//! [`Motion::new`], so the rest of the crate can rely on its invariants without checking
//! again: a root at index 0 and every other joint after its parent, finite offsets, at least
//! one frame, every frame row as long as the skeleton's channel count, every value finite and
//! a finite positive frame time.

use super::{LengthUnit, MotionError, Skeleton, UpAxis};
use crate::units::is_positive_finite;

/// A skeletal motion: a skeleton, one row of channel values per frame, and how the file's
/// units and axes map to the world. Made only by [`Motion::new`] (and the `with_*` methods),
/// which check it.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    skeleton: Skeleton,
    frames: Vec<Vec<f64>>,
    frame_time: f64,
    unit: LengthUnit,
    up: UpAxis,
    source: String,
    warnings: Vec<String>,
}

impl Motion {
    /// A checked motion.
    ///
    /// - `skeleton`: joints in topological order, index 0 the only root;
    /// - `frames`: channel values, one row per frame, in the order the joints and their
    ///   channels appear (positions in file units, rotations in degrees);
    /// - `frame_time`: seconds between frames (BVH `Frame Time`);
    /// - `unit`, `up`: the file's length unit and up axis;
    /// - `source`: where the motion came from (file name or description), for messages.
    ///
    /// # Errors
    /// [`MotionError::InvalidMotion`] naming `source` when the skeleton is empty, its first
    /// joint is not the only root, a joint comes before its parent, an offset is not finite,
    /// there is no frame, a frame row's length differs from the channel count, a value is not
    /// finite or `frame_time` is not a finite positive number of seconds.
    pub fn new(
        skeleton: Skeleton,
        frames: Vec<Vec<f64>>,
        frame_time: f64,
        unit: LengthUnit,
        up: UpAxis,
        source: impl Into<String>,
    ) -> Result<Motion, MotionError> {
        let source = source.into();
        if let Err(message) = check(&skeleton, &frames, frame_time) {
            return Err(MotionError::InvalidMotion {
                source_name: source,
                message,
            });
        }
        Ok(Motion {
            skeleton,
            frames,
            frame_time,
            unit,
            up,
            source,
            warnings: Vec::new(),
        })
    }

    /// The same motion with other frames (same skeleton, frame time, unit, axes, source and
    /// warnings), checked like [`Motion::new`].
    ///
    /// # Errors
    /// As [`Motion::new`].
    pub fn with_frames(&self, frames: Vec<Vec<f64>>) -> Result<Motion, MotionError> {
        self.rebuilt(self.skeleton.clone(), frames)
    }

    /// The same motion on another skeleton (same frames, timing, unit, axes, source and
    /// warnings), checked like [`Motion::new`] (for changing bone lengths or names).
    ///
    /// # Errors
    /// As [`Motion::new`], for example when the frame rows do not fit the new skeleton.
    pub fn with_skeleton(&self, skeleton: Skeleton) -> Result<Motion, MotionError> {
        self.rebuilt(skeleton, self.frames.clone())
    }

    /// A checked motion of `skeleton` and `frames` with this one's timing, unit, axes, source
    /// and warnings.
    fn rebuilt(&self, skeleton: Skeleton, frames: Vec<Vec<f64>>) -> Result<Motion, MotionError> {
        let mut m = Motion::new(
            skeleton,
            frames,
            self.frame_time,
            self.unit,
            self.up,
            self.source.clone(),
        )?;
        m.warnings = self.warnings.clone();
        Ok(m)
    }

    /// The same motion with `change` applied to a copy of every frame row, checked like
    /// [`Motion::new`] (for shifting, rescaling or perturbing the values).
    ///
    /// # Errors
    /// As [`Motion::new`], for example when `change` writes a value that is not finite.
    pub fn map_rows(&self, mut change: impl FnMut(&mut [f64])) -> Result<Motion, MotionError> {
        let mut frames = self.frames.clone();
        for row in &mut frames {
            change(row);
        }
        self.with_frames(frames)
    }

    /// The same motion with another length unit (the values are kept; only their meaning
    /// changes).
    pub fn with_unit(mut self, unit: LengthUnit) -> Motion {
        self.unit = unit;
        self
    }

    /// The same motion with another up axis (the values are kept; only their meaning changes).
    pub fn with_up(mut self, up: UpAxis) -> Motion {
        self.up = up;
        self
    }

    /// The same motion under another source name.
    pub fn with_source(mut self, source: impl Into<String>) -> Motion {
        self.source = source.into();
        self
    }

    /// The same motion with one more warning (see [`Motion::warnings`]).
    pub fn with_warning(mut self, warning: impl Into<String>) -> Motion {
        self.warnings.push(warning.into());
        self
    }

    /// The joint hierarchy.
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// Channel values, one row per frame, in the order the joints and their channels appear.
    /// Positions in file units, rotations in degrees, exactly as read.
    pub fn frames(&self) -> &[Vec<f64>] {
        &self.frames
    }

    /// Seconds between frames as the file gives it (BVH `Frame Time`); finite and positive.
    /// Timing uses [`Motion::frame_period`], which snaps it to a whole rate.
    pub fn frame_time(&self) -> f64 {
        self.frame_time
    }

    /// The file's length unit.
    pub fn unit(&self) -> LengthUnit {
        self.unit
    }

    /// The file's up axis.
    pub fn up(&self) -> UpAxis {
        self.up
    }

    /// Where the motion came from (file name, or a description), for messages and metadata.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// What the reader let pass but a user should hear about (for example more frame lines
    /// than the file declares, or a reference frame left out), one sentence each; the command
    /// line prints them to stderr.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }
}

/// Says what is wrong with the parts of a motion, if anything (see [`Motion::new`]).
fn check(skeleton: &Skeleton, frames: &[Vec<f64>], frame_time: f64) -> Result<(), String> {
    let joints = &skeleton.joints;
    if joints.is_empty() {
        return Err("the skeleton has no joints".into());
    }
    for (j, joint) in joints.iter().enumerate() {
        match joint.parent {
            None if j == 0 => {}
            None => return Err(format!("joint '{}' is a second root", joint.name)),
            Some(p) if p < j => {}
            Some(p) => {
                return Err(format!(
                    "joint '{}' has parent index {p}, not before it",
                    joint.name
                ))
            }
        }
        if !joint.offset.iter().all(|v| v.is_finite()) {
            return Err(format!("joint '{}' has a non-finite offset", joint.name));
        }
    }
    if frames.is_empty() {
        return Err("it has no frames".into());
    }
    let count = skeleton.channel_count();
    for (f, row) in frames.iter().enumerate() {
        if row.len() != count {
            return Err(format!(
                "frame {f} has {} channel values, the skeleton declares {count}",
                row.len()
            ));
        }
        if let Some(v) = row.iter().find(|v| !v.is_finite()) {
            return Err(format!("frame {f} holds the value {v}"));
        }
    }
    if !is_positive_finite(frame_time) {
        return Err(format!(
            "frame time {frame_time} is not a positive number of seconds"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::{test_motion, Channel, Joint};
    use nalgebra::Vector3;

    fn joint(name: &str, parent: Option<usize>, channels: Vec<Channel>) -> Joint {
        test_motion::joint(name, parent, Vector3::zeros(), channels)
    }

    fn make(joints: Vec<Joint>, frames: Vec<Vec<f64>>, frame_time: f64) -> Result<Motion, String> {
        test_motion::metre_motion(joints, frames, frame_time, UpAxis::Y, "test.bvh")
            .map_err(|e| e.to_string())
    }

    #[test]
    fn accepts_a_consistent_motion() {
        let j = vec![joint("root", None, vec![Channel::Xposition])];
        let m = make(j, vec![vec![1.0], vec![2.0]], 0.01).unwrap();
        assert_eq!(m.frames(), &[vec![1.0], vec![2.0]]);
        assert_eq!(m.frame_time(), 0.01);
        assert_eq!(m.source(), "test.bvh");
        assert!(m.warnings().is_empty());
    }

    #[test]
    fn rejects_inconsistent_parts_naming_the_source() {
        let one = || vec![joint("root", None, vec![Channel::Xposition])];
        let cases: Vec<(Result<Motion, String>, &str)> = vec![
            (make(vec![], vec![vec![]], 0.01), "no joints"),
            (make(one(), vec![], 0.01), "no frames"),
            (make(one(), vec![vec![1.0, 2.0]], 0.01), "frame 0 has 2"),
            (
                make(one(), vec![vec![f64::NAN]], 0.01),
                "holds the value NaN",
            ),
            (make(one(), vec![vec![1.0]], 0.0), "frame time 0"),
            (
                make(one(), vec![vec![1.0]], f64::INFINITY),
                "frame time inf",
            ),
            (
                make(
                    vec![joint("a", None, vec![]), joint("b", None, vec![])],
                    vec![vec![]],
                    0.01,
                ),
                "second root",
            ),
            (
                make(
                    vec![joint("a", None, vec![]), joint("b", Some(1), vec![])],
                    vec![vec![]],
                    0.01,
                ),
                "not before it",
            ),
        ];
        for (result, expect) in cases {
            let e = result.unwrap_err();
            assert!(
                e.contains("test.bvh") && e.contains(expect),
                "{e} / {expect}"
            );
        }
    }
}
