//! The error type of the `volumes` module.
//!
//! Variants keep bad input (a take list that cannot be parsed, takes with different key
//! counts, a skeleton without a requested part) apart from internal failures (a hull that
//! could not be built), and each names the take, key or argument at fault.

use crate::motion::{BodyPart, MotionError};

/// Everything that can go wrong while building or comparing motion volumes.
#[derive(Debug, thiserror::Error)]
pub enum VolumeError {
    /// No takes were given (or a segmentation found none).
    #[error("no takes: motion volumes need at least one take")]
    NoTakes,

    /// Segmentation found no repeated action in a motion (nothing moved, or the actions
    /// found are all unlike each other).
    #[error("{source_name}: no repeated action found: {message}")]
    NoRepeats {
        /// The motion's source name.
        source_name: String,
        /// What was found instead, e.g. "4 actions of the right hand, no two alike".
        message: String,
    },

    /// A take list (`--takes`) could not be parsed.
    #[error("bad take list '{spec}': {message}")]
    BadTakeList {
        /// The list as given.
        spec: String,
        /// What is wrong, e.g. "'310..' has no end frame".
        message: String,
    },

    /// A take range reaches outside its motion or selects too few frames.
    #[error("take {take} ({start}..{end}) does not fit {source_name}, which has {frame_count} frames (a take needs at least 2)")]
    BadTakeRange {
        /// Index of the range in the list (0-based).
        take: usize,
        /// First frame of the range.
        start: usize,
        /// One past the last frame of the range.
        end: usize,
        /// The motion's source name.
        source_name: String,
        /// Frames in the motion.
        frame_count: usize,
    },

    /// A key list (`--keys`) could not be parsed.
    #[error("bad key list '{spec}': {message}")]
    BadKeyList {
        /// The list as given.
        spec: String,
        /// What is wrong.
        message: String,
    },

    /// The key timings of a take are unusable (wrong count, out of range, not increasing).
    #[error("take {take} ({source_name}): {message}")]
    BadKeys {
        /// Index of the take (0-based).
        take: usize,
        /// The take's source name.
        source_name: String,
        /// What is wrong, e.g. "3 keys expected, 2 given".
        message: String,
    },

    /// A take is too short or otherwise unusable.
    #[error("take {take} ({source_name}): {message}")]
    BadTake {
        /// Index of the take (0-based).
        take: usize,
        /// The take's source name.
        source_name: String,
        /// What is wrong.
        message: String,
    },

    /// An option is out of its valid range.
    #[error("bad option {name} = {value}: {message}")]
    BadOption {
        /// The option's field name.
        name: &'static str,
        /// Its value, as text.
        value: String,
        /// The valid range.
        message: String,
    },

    /// The grid for a part's volume would be too large (voxel too small for the motion's
    /// extent).
    #[error(
        "{what}: a grid of {nx} x {ny} x {nz} samples is over the limit of {limit} samples; \
         use a larger voxel"
    )]
    GridTooLarge {
        /// What the grid was for, e.g. "right hand volume".
        what: String,
        /// Samples along x.
        nx: usize,
        /// Samples along y.
        ny: usize,
        /// Samples along z.
        nz: usize,
        /// The limit ([`super::MAX_GRID_SAMPLES`]).
        limit: usize,
    },

    /// A body part could not be found in a take's skeleton.
    #[error("take {take}: {source}")]
    Part {
        /// Index of the take (0-based).
        take: usize,
        /// What the motion module said.
        #[source]
        source: MotionError,
    },

    /// The comparison set misses a part that the reference has (never happens for sets made
    /// by [`super::motion_volumes`] with the same skeleton naming).
    #[error("the reference has no volume for the {part}")]
    MissingPart {
        /// The part.
        part: BodyPart,
    },

    /// An orientational hull could not be built (degenerate or non-finite arrow corners).
    #[error("orientation hull of the {part} at sample {sample}: {message}")]
    Hull {
        /// The part.
        part: BodyPart,
        /// Index of the sample point along the centre trajectory.
        sample: usize,
        /// What parry said.
        message: String,
    },
}

/// Checks that every `(name, value)` is finite and at least 0; `need` says what is needed
/// (`"a finite number >= 0 is needed"`).
///
/// # Errors
/// [`VolumeError::BadOption`] naming the first bad one.
pub(crate) fn check_non_negative(
    fields: &[(&'static str, f64)],
    need: &str,
) -> Result<(), VolumeError> {
    for &(name, v) in fields {
        if !(v.is_finite() && v >= 0.0) {
            return Err(VolumeError::BadOption {
                name,
                value: v.to_string(),
                message: need.into(),
            });
        }
    }
    Ok(())
}
