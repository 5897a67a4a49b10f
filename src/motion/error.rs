//! The error type of the `motion` module.
//!
//! Errors keep bad input (a malformed file, an unknown word on the command line) apart from
//! I/O failures, and every variant names the file and place (a line number for parse errors)
//! or the argument that was at fault.

use std::path::PathBuf;

use super::BodyPart;

/// Everything that can go wrong while reading, writing or selecting parts of a motion.
#[derive(Debug, thiserror::Error)]
pub enum MotionError {
    /// The file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file that failed.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },

    /// The BVH text is malformed at a given line.
    #[error("{source_name}:{line}: {message}")]
    Parse {
        /// File name (or description) of the text being parsed.
        source_name: String,
        /// 1-based line number where the problem was found.
        line: usize,
        /// What was expected and what was found, e.g. "expected 62 channel values, found 61".
        message: String,
    },

    /// The file declares or holds no frames.
    #[error("{source_name}:{line}: empty motion: the file has no frames")]
    EmptyMotion {
        /// File name (or description) of the motion.
        source_name: String,
        /// 1-based line of the `Frames:` declaration.
        line: usize,
    },

    /// A requested body part could not be located in the skeleton.
    #[error(
        "cannot find the {part} in the skeleton ({missing}); its joints are: {}",
        joints.join(", ")
    )]
    UnknownPart {
        /// The part that was requested.
        part: BodyPart,
        /// Which joint was missing, e.g. "no joint named like a left hand or wrist".
        missing: String,
        /// The names of all joints of the skeleton, in file order.
        joints: Vec<String>,
    },

    /// A word of a body-part list (`--parts`) is not a part or group name.
    #[error("unknown body part '{word}' in '{spec}'; valid words are: {valid}")]
    UnknownPartName {
        /// The offending word.
        word: String,
        /// The whole list as given.
        spec: String,
        /// The accepted words, comma-separated.
        valid: String,
    },

    /// A frame or time range (`--frames`, `--time`) could not be parsed or selects nothing.
    #[error("bad range '{spec}': {message}")]
    BadSpan {
        /// The range as given (or as displayed).
        spec: String,
        /// What is wrong with it.
        message: String,
    },

    /// A frame or time range reaches outside the clip.
    #[error(
        "range '{spec}' is outside the clip {source_name}, which has {frame_count} frames \
         (0..{frame_count}, {duration:.3} s)"
    )]
    SpanOutOfRange {
        /// The range as given (or as displayed).
        spec: String,
        /// The motion's source name.
        source_name: String,
        /// Number of frames in the clip.
        frame_count: usize,
        /// Length of the clip in seconds.
        duration: f64,
    },

    /// A length unit word (`--units`) is not known.
    #[error("unknown length unit '{word}'; valid units are: m, cm, mm, in, cmu")]
    UnknownUnit {
        /// The offending word.
        word: String,
    },

    /// An up-axis word (`--up`) is not known.
    #[error("unknown up axis '{word}'; valid axes are: y, z")]
    UnknownUpAxis {
        /// The offending word.
        word: String,
    },

    /// A resampling rate is not a finite positive number of frames per second.
    #[error("bad frame rate {fps}: it must be a finite number of frames per second above 0")]
    BadRate {
        /// The rate that was asked for.
        fps: f64,
    },

    /// A motion held in memory is inconsistent (for example a frame with the wrong number of
    /// channel values); reported when writing or transforming it.
    #[error("{source_name}: invalid motion: {message}")]
    InvalidMotion {
        /// The motion's source name.
        source_name: String,
        /// What is inconsistent.
        message: String,
    },
}
