//! [`PipelineError`]: a stage's error with the input it was working on.

use crate::export::ExportError;
use crate::fab::PrepareError;
use crate::sculpt::SculptError;
use crate::volumes::VolumeError;

/// Why a run failed: the stage that failed, its error, and the input (file or motion name)
/// it was working on.
#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    /// Sculpting failed.
    #[error("sculpting {source_name}")]
    Sculpt {
        /// The motion's source.
        source_name: String,
        /// The sculptor's error.
        #[source]
        cause: SculptError,
    },
    /// Print preparation failed.
    #[error("preparing {source_name} for {printer}")]
    Prepare {
        /// The input's source.
        source_name: String,
        /// The printer's name.
        printer: String,
        /// The preparation's error.
        #[source]
        cause: PrepareError,
    },
    /// Motion volumes, cutting takes or the comparison failed.
    #[error("{doing}")]
    Volumes {
        /// What was being done, with the input (`segmenting the repeats of take.bvh`).
        doing: String,
        /// The volumes' error.
        #[source]
        cause: VolumeError,
    },
    /// A preview could not be rendered or written.
    #[error("preview {path}")]
    Preview {
        /// The picture's path.
        path: std::path::PathBuf,
        /// What went wrong (the renderer's or the writer's error).
        #[source]
        cause: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A file could not be written or would overwrite an input.
    #[error(transparent)]
    Export(#[from] ExportError),
    /// A compared take could not be retargeted onto the set's body.
    #[error("retargeting {source_name} onto the set's body")]
    Retarget {
        /// The take.
        source_name: String,
        /// Why.
        #[source]
        cause: crate::motion::RetargetError,
    },
}
