//! A whole video to keypoints: decode, follow the person, smooth and repair; and the
//! overlay that draws the result back over the frames.

use std::path::{Path, PathBuf};

use opencv::prelude::*;

use super::decode::VideoReader;
use super::error::VideoError;
use super::joints::{JOINT_NAMES, SKELETON};
use super::keypoints::{
    read_labels, Keypoints, Smoothing, Stabilisation, KEYPOINTS_FORMAT, KEYPOINTS_VERSION,
};
use super::models::PoseModels;
use super::overlay::{draw_keypoints, encode_png, OverlayVideo};
use super::smooth::{smooth_poses, SmoothOptions};
use super::stabilise::{apply, Stabiliser};
use super::tracker::{PersonChoice, Tracker};

/// The model named in every keypoints file.
pub const MODEL_NAME: &str =
    "MediaPipe BlazePose: pose_detection + pose_landmark_full (mediapipe 0.10.21), as ONNX";

/// How to track a video.
#[derive(Debug, Clone)]
pub struct TrackOptions {
    /// The folder with the ONNX models and ONNX Runtime ([`super::default_models_dir`]).
    pub models_dir: PathBuf,
    /// Threads per model run.
    pub threads: usize,
    /// Whom to follow.
    pub person: PersonChoice,
    /// Temporal smoothing and left/right repair (its labels from `labels_file`).
    pub smooth: SmoothOptions,
    /// The user's left/right labels (`--labels`).
    pub labels_file: Option<PathBuf>,
    /// Stop after this many frames.
    pub max_frames: Option<usize>,
    /// Register every frame to the first (a moving camera): keypoints also in the
    /// stabilised frame.
    pub stabilise: bool,
}

/// A tracked video.
#[derive(Debug, Clone)]
pub struct TrackOutcome {
    /// What goes into the keypoints file.
    pub keypoints: Keypoints,
    /// Things the user should know (a truncated file, no person found).
    pub warnings: Vec<String>,
    /// Landmark model runs and detector runs.
    pub runs: (usize, usize),
}

/// Tracks the video at `path`; `progress(done, total)` is called after each frame (`total`
/// is the container's frame count, 0 if unknown).
///
/// # Errors
/// [`VideoError`]: not a video, no frames, models missing, a frame that fails, bad labels.
pub fn track_video(
    path: &Path,
    options: &TrackOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<TrackOutcome, VideoError> {
    if options.threads == 0
        || !options.smooth.sigma_px.is_finite()
        || options.smooth.sigma_px <= 0.0
    {
        return Err(VideoError::InvalidOption(format!(
            "threads {} and HMM sigma {} px must be positive",
            options.threads, options.smooth.sigma_px
        )));
    }
    let mut reader = VideoReader::open(path)?;
    let info = reader.info().clone();
    let models = PoseModels::load(&options.models_dir, options.threads)?;
    let mut tracker = Tracker::new(models, options.person);
    let (mut poses, mut times, mut homographies) = (Vec::new(), Vec::new(), Vec::new());
    let mut stabiliser = if options.stabilise {
        Some(Stabiliser::new().map_err(|reason| VideoError::Frame {
            path: path.to_path_buf(),
            frame: 0,
            reason,
        })?)
    } else {
        None
    };
    let (mut width, mut height) = (0, 0);
    let limit = options.max_frames.unwrap_or(usize::MAX);
    while poses.len() < limit {
        let Some(frame) = reader.next_frame()? else {
            break;
        };
        (width, height) = (
            frame.image.cols().max(0) as u32,
            frame.image.rows().max(0) as u32,
        );
        let frame_error = |reason| VideoError::Frame {
            path: path.to_path_buf(),
            frame: frame.index,
            reason,
        };
        let pose = tracker.step(&frame.image).map_err(frame_error)?;
        if let Some(s) = stabiliser.as_mut() {
            let person = pose.as_ref().map(person_box);
            homographies.push(s.register(&frame.image, person).map_err(frame_error)?);
        }
        poses.push(pose);
        times.push(frame.time);
        progress(poses.len(), info.frame_count);
    }
    if poses.is_empty() {
        return Err(VideoError::NoFrames {
            path: path.to_path_buf(),
        });
    }
    let mut warnings = Vec::new();
    if options.max_frames.is_none() && info.frame_count > poses.len() + 1 {
        warnings.push(format!(
            "{}: only {} of the {} frames the container announces could be decoded (truncated?)",
            path.display(),
            poses.len(),
            info.frame_count
        ));
    }
    let people = poses.iter().filter(|p| p.is_some()).count();
    if people == 0 {
        warnings.push(format!(
            "{}: no person found in any frame; the keypoints are empty",
            path.display()
        ));
    }
    let mut smooth = options.smooth.clone();
    if let Some(labels) = &options.labels_file {
        smooth.labels = read_labels(labels, poses.len())?;
    }
    let mut frames = smooth_poses(&poses, &times, &smooth);
    for (f, h) in frames.iter_mut().zip(&homographies) {
        f.stable_points = f.points.iter().map(|p| apply(h, [p[0], p[1]])).collect();
        f.homography = Some(*h);
    }
    let stabilisation = stabiliser.map(|s| Stabilisation {
        reference_frame: 0,
        method: "ORB features away from the person, cross-checked Hamming matches, RANSAC \
                 homography (3 px), chained frame to frame"
            .into(),
        failed_frames: s.failed,
    });
    let keypoints = Keypoints {
        format: KEYPOINTS_FORMAT.into(),
        version: KEYPOINTS_VERSION,
        source: path.display().to_string(),
        width,
        height,
        fps: info.fps,
        rotation_deg: info.rotation_deg,
        model: MODEL_NAME.into(),
        joints: JOINT_NAMES.iter().map(|s| s.to_string()).collect(),
        skeleton: SKELETON.iter().map(|&(a, b)| [a, b]).collect(),
        smoothing: Smoothing {
            hmm_sigma_px: smooth.sigma_px,
            flip_repair: smooth.flip_repair,
            labels: smooth.labels.len(),
        },
        stabilisation,
        frames,
    };
    Ok(TrackOutcome {
        keypoints,
        warnings,
        runs: tracker.runs,
    })
}

/// The box around a pose's joints, a tenth of its size larger on each side (pixels).
fn person_box(pose: &super::landmarks::Pose) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for j in &pose.joints {
        b = [b[0].min(j.x), b[1].min(j.y), b[2].max(j.x), b[3].max(j.y)];
    }
    let m = 0.1 * (b[2] - b[0]).max(b[3] - b[1]);
    [b[0] - m, b[1] - m, b[2] + m, b[3] + m]
}

/// The frame an overlay PNG shows: the one with the most confident keypoints.
pub fn overlay_frame(keypoints: &Keypoints) -> usize {
    let total = |f: &super::keypoints::FrameKeypoints| f.points.iter().map(|p| p[2]).sum::<f64>();
    keypoints
        .frames
        .iter()
        .max_by(|a, b| total(a).total_cmp(&total(b)))
        .map_or(0, |f| f.index)
}

/// Where an overlay goes.
#[derive(Debug, Clone, Copy)]
pub enum OverlayTarget<'a> {
    /// One frame (`overlay_frame`) as PNG bytes (returned).
    Png,
    /// Every frame, as a video written to this (temporary) path.
    Video(&'a Path),
}

/// Decodes `video` again and draws `keypoints` over it.
///
/// # Errors
/// [`VideoError`] from decoding, [`VideoError::Write`] from drawing or encoding.
pub fn render_overlay(
    video: &Path,
    keypoints: &Keypoints,
    target: OverlayTarget<'_>,
) -> Result<Vec<u8>, VideoError> {
    let mut reader = VideoReader::open(video)?;
    let write_err = |path: &Path, reason: String| VideoError::Write {
        path: path.to_path_buf(),
        reason,
    };
    let wanted = overlay_frame(keypoints);
    let mut writer = None;
    while let Some(mut frame) = reader.next_frame()? {
        let Some(k) = keypoints.frames.get(frame.index) else {
            break;
        };
        match target {
            OverlayTarget::Png if frame.index < wanted => continue,
            OverlayTarget::Png => {
                draw_keypoints(&mut frame.image, k).map_err(|e| write_err(video, e))?;
                return encode_png(&frame.image).map_err(|e| write_err(video, e));
            }
            OverlayTarget::Video(out) => {
                draw_keypoints(&mut frame.image, k).map_err(|e| write_err(out, e))?;
                if writer.is_none() {
                    let (w, h) = (frame.image.cols(), frame.image.rows());
                    writer = Some(
                        OverlayVideo::create(out, keypoints.fps, w, h)
                            .map_err(|e| write_err(out, e))?,
                    );
                }
                if let Some(w) = writer.as_mut() {
                    w.write(&frame.image).map_err(|e| write_err(out, e))?;
                }
            }
        }
    }
    match (target, writer) {
        (OverlayTarget::Video(out), Some(w)) => {
            w.finish().map_err(|e| write_err(out, e))?;
            Ok(Vec::new())
        }
        _ => Err(VideoError::NoFrames {
            path: video.to_path_buf(),
        }),
    }
}
