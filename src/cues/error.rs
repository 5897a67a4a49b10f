//! The error type of the `cues` module: bad options and motions that cannot be illustrated,
//! each naming the motion (its source) and the value or part at fault.

use crate::motion::MotionError;

/// Everything that can go wrong while analysing a motion for cues.
#[derive(Debug, thiserror::Error)]
pub enum CueError {
    /// An option is out of its range (`name` is the option, `message` says the range).
    #[error("cue option {name} = {value}: {message}")]
    BadOption {
        /// The option, as the paper names it (`gamma`, `w_c`, `n_s`...).
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// The allowed range, e.g. "must be in [0, 1]".
        message: String,
    },

    /// The pose to illustrate lies outside the motion.
    #[error("{source_name}: pose frame {frame} is outside the motion's {frame_count} frames")]
    BadPose {
        /// The motion's source name.
        source_name: String,
        /// The frame asked for.
        frame: usize,
        /// Frames in the motion.
        frame_count: usize,
    },

    /// The motion has too few frames to show motion (at least 2 are needed).
    #[error("{source_name}: {frame_count} frame(s); cues need at least 2")]
    TooShort {
        /// The motion's source name.
        source_name: String,
        /// Frames in the motion.
        frame_count: usize,
    },

    /// The skeleton lacks a part that the cues need (the body model of a node).
    #[error("{source_name}: {source}")]
    Motion {
        /// The motion's source name.
        source_name: String,
        /// What the motion module said.
        #[source]
        source: MotionError,
    },
}
