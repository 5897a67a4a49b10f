//! The error type of retargeting ([`RetargetError`]).

use super::MotionError;

/// Everything that can stop a retargeting (see `retarget.rs`).
#[derive(Debug, thiserror::Error)]
pub enum RetargetError {
    /// A part that retargeting needs (both thighs and shins: they give the leg-length ratio
    /// and place the root) is not found in one of the two skeletons.
    #[error("{rig}: cannot retarget onto or from this skeleton: no {part} ({reason})")]
    MissingPart {
        /// The motion file or target rig named in the message.
        rig: String,
        /// The part's name, e.g. "left thigh".
        part: &'static str,
        /// Why it was not found (the skeleton map's reason) or why it is unusable.
        reason: String,
    },

    /// A retargeting option is out of its range.
    #[error("retarget option {name} = {value} is not a positive number ({unit})")]
    BadOption {
        /// The option's field name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The unit the option is in.
        unit: &'static str,
    },

    /// The retargeted motion could not be built (a programming error or a target skeleton that
    /// is not a valid one: see [`MotionError::InvalidMotion`]).
    #[error(transparent)]
    Motion(#[from] MotionError),
}
