//! The error type of print preparation.

use crate::mesh::MeshError;

/// Why a scene could not be prepared.
#[derive(Debug, thiserror::Error)]
pub enum PrepareError {
    /// The scene has no parts.
    #[error("the scene has no parts to print")]
    EmptyScene,
    /// A part encloses no solid and cannot be repaired (bad input).
    #[error("part `{part}` {reason}")]
    BadPart {
        /// The part's name.
        part: String,
        /// What is wrong with it.
        reason: String,
    },
    /// An option is out of range (bad input).
    #[error("option `{option}` {reason}")]
    InvalidOption {
        /// The option's field name.
        option: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// An explicit size does not fit the tray (bad input); says by how much.
    #[error("{0}")]
    DoesNotFit(String),
    /// The boolean engine failed (internal).
    #[error("boolean engine failed during {stage}: {status}")]
    Engine {
        /// The pipeline step.
        stage: &'static str,
        /// The engine's status.
        status: String,
    },
    /// The finished mesh is not a valid solid (internal).
    #[error("the prepared mesh is not a valid solid: {0}")]
    NotSolid(#[from] MeshError),
}
