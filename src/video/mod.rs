//! Video in, 2D body keypoints out: the first half of MoSculp's video path (thesis 3.1),
//! behind the cargo feature `video` (`mosculp track`).
//!
//! Frames are decoded by OpenCV ([`decode`]); MediaPipe BlazePose's person detector and
//! full landmark model, converted to ONNX at set-up (`.ci/install-video.sh`), run through
//! ONNX Runtime ([`models`]); the person is followed from frame to frame as MediaPipe does
//! ([`tracker`]); each joint's track is chosen by MoSculp's HMM among the heatmap's peaks
//! ([`hmm`], after [`interpolate`] fills undetected joints), and left and right are
//! repaired, with the user's sparse labels where given ([`flip`]); a moving camera's frames
//! can be registered to the first ([`stabilise`]). [`track_video`] runs it
//! all and gives a [`Keypoints`] file ([`keypoints`], README "The keypoints file").
//!
//! Image coordinates are pixels of the upright frame, x right, y down, from the top-left
//! corner (continuous: pixel `i` covers `[i, i + 1)`); times are seconds.

pub mod anchors;
mod crop;
pub mod decode;
pub mod detect;
mod error;
pub mod flip;
pub mod hmm;
pub mod interpolate;
pub mod joints;
pub mod keypoints;
pub mod landmarks;
pub mod models;
pub mod overlay;
pub mod roi;
pub mod smooth;
pub mod stabilise;
mod track;
pub mod tracker;

pub use error::VideoError;
pub use flip::FlipLabel;
pub use keypoints::{FrameKeypoints, Keypoints};
pub use models::{default_models_dir, PoseModels};
pub use smooth::SmoothOptions;
pub use track::{
    overlay_frame, render_overlay, track_video, OverlayTarget, TrackOptions, TrackOutcome,
    MODEL_NAME,
};
pub use tracker::PersonChoice;
