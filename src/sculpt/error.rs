//! [`SculptError`] and the grid limit it enforces.

use thiserror::Error;

use crate::motion::MotionError;

/// Largest grid a sculpture may sample (about 2.4 GB of labelled samples).
pub const MAX_GRID_SAMPLES: usize = 200_000_000;

/// Why a sculpture could not be made.
#[derive(Debug, Error)]
pub enum SculptError {
    /// The motion or the part selection is unusable.
    #[error(transparent)]
    Motion(#[from] MotionError),
    /// The motion has no frames.
    #[error("the motion '{0}' has no frames to sculpt")]
    EmptyMotion(String),
    /// No body part was selected.
    #[error("no body parts selected")]
    NoParts,
    /// An option is out of range.
    #[error("option {name}: {message}")]
    BadOption {
        /// The option's name as the user sees it.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The human body could not be shaped or driven by the motion.
    #[error("{0}")]
    Human(String),
    /// The voxel is too small for the sculpture's size.
    #[error("a {voxel_mm:.2} mm voxel needs {samples} samples for this sculpture (limit {limit}); use a larger --voxel")]
    GridTooLarge {
        /// The voxel edge asked for, millimetres.
        voxel_mm: f64,
        /// Samples the grid would need.
        samples: usize,
        /// The limit, [`MAX_GRID_SAMPLES`].
        limit: usize,
    },
}
