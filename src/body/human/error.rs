//! [`HumanError`]: what can go wrong reading the body asset, shaping, skinning or fitting it.

use thiserror::Error;

/// An error of the human body model (`body::human`).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum HumanError {
    /// The asset's bytes are not a valid body asset: `source` names the asset, `offset` the
    /// byte where reading failed, `message` what was wrong there.
    #[error("{source_name}: bad body asset at byte {offset}: {message}")]
    BadAsset {
        /// Name of the asset (e.g. "assets/human/makehuman_cmu_mb.bin").
        source_name: String,
        /// Byte offset in the asset where the problem was found.
        offset: usize,
        /// What was wrong.
        message: String,
    },
    /// A shape parameter is outside its range or not finite.
    #[error("body shape: {name} = {value} is outside [{low}, {high}]")]
    ShapeOutOfRange {
        /// Parameter name, e.g. "height".
        name: &'static str,
        /// The value given.
        value: f64,
        /// Lowest allowed value.
        low: f64,
        /// Highest allowed value.
        high: f64,
    },
    /// A pose does not have one transform per joint of the body's skeleton.
    #[error(
        "body skinning: the pose has {given} joint transforms, the body's skeleton {expected}"
    )]
    PoseLength {
        /// Transforms given.
        given: usize,
        /// Joints of the body's skeleton.
        expected: usize,
    },
    /// The shape fit could not run: no usable target length, or the optimiser failed.
    #[error("body shape fit: {0}")]
    Fit(String),
}
