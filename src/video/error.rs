//! The errors of the video path, each naming the file (and frame) it is about.

use std::path::PathBuf;

/// What can go wrong between a video file and its keypoints.
#[derive(Debug, thiserror::Error)]
pub enum VideoError {
    /// The file is missing or unreadable.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// OpenCV cannot open the file as a video (not a video, or a codec it lacks).
    #[error("{path}: not a video that OpenCV can decode ({reason})")]
    NotAVideo {
        /// The file.
        path: PathBuf,
        /// What OpenCV said, or what was missing.
        reason: String,
    },
    /// The video has no frames to read.
    #[error("{path}: the video has no frames")]
    NoFrames {
        /// The file.
        path: PathBuf,
    },
    /// A frame could not be read or converted.
    #[error("{path}, frame {frame}: {reason}")]
    Frame {
        /// The file.
        path: PathBuf,
        /// The frame's index (from 0).
        frame: usize,
        /// What failed.
        reason: String,
    },
    /// The pose models or ONNX Runtime are missing or fail to load (`.ci/install-video.sh`
    /// sets them up).
    #[error("pose model {path}: {reason}")]
    Model {
        /// The model or library file.
        path: PathBuf,
        /// What failed.
        reason: String,
    },
    /// A user label file is malformed or names frames the video does not have.
    #[error("{path}: {reason}")]
    Labels {
        /// The labels file.
        path: PathBuf,
        /// What is wrong, and where.
        reason: String,
    },
    /// An option is out of range (named with its value).
    #[error("invalid option: {0}")]
    InvalidOption(String),
    /// Writing an overlay picture or video failed.
    #[error("{path}: {reason}")]
    Write {
        /// The output.
        path: PathBuf,
        /// What failed.
        reason: String,
    },
}
