//! Reading a video's frames through OpenCV's FFmpeg backend (Debian's libopencv-dev: mp4 /
//! H.264, avi, mov, webm and the rest FFmpeg knows): frame rate, rotation metadata (the
//! frames come upright), presentation times, and clear errors for what is not a video.

use std::path::{Path, PathBuf};

use opencv::core::Mat;
use opencv::prelude::*;
use opencv::videoio::{self, VideoCapture};

use super::error::VideoError;

/// What the container says about a video.
#[derive(Debug, Clone, PartialEq)]
pub struct VideoInfo {
    /// Frames per second (the container's; 30 where it gives none).
    pub fps: f64,
    /// The frame count the container gives (0 if unknown; the decoded count may be
    /// lower for a truncated file).
    pub frame_count: usize,
    /// The rotation the container asks for, degrees clockwise (already applied to the
    /// frames).
    pub rotation_deg: i32,
}

/// One decoded frame: BGR, 8 bits per channel, upright.
#[derive(Debug)]
pub struct Frame {
    /// Index in the video, from 0.
    pub index: usize,
    /// Presentation time, seconds.
    pub time: f64,
    /// The pixels.
    pub image: Mat,
}

/// An open video, read frame by frame.
#[derive(Debug)]
pub struct VideoReader {
    capture: VideoCapture,
    path: PathBuf,
    info: VideoInfo,
    next: usize,
}

/// Quiets OpenCV's own warnings on standard error (the errors here say what went wrong).
pub fn quiet_opencv() {
    let _ = opencv::core::set_log_level(opencv::core::LogLevel::LOG_LEVEL_ERROR);
}

impl VideoReader {
    /// Opens `path`.
    ///
    /// # Errors
    /// [`VideoError::Io`] if the file cannot be read, [`VideoError::NotAVideo`] if FFmpeg
    /// cannot open it as a video.
    pub fn open(path: &Path) -> Result<VideoReader, VideoError> {
        quiet_opencv();
        std::fs::File::open(path).map_err(|source| VideoError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let not_video = |reason: String| VideoError::NotAVideo {
            path: path.to_path_buf(),
            reason,
        };
        let name = path
            .to_str()
            .ok_or_else(|| not_video("the path is not valid UTF-8".into()))?;
        let capture = VideoCapture::from_file(name, videoio::CAP_FFMPEG)
            .map_err(|e| not_video(e.message.clone()))?;
        if !capture.is_opened().unwrap_or(false) {
            return Err(not_video("FFmpeg found no video stream".into()));
        }
        let prop = |p: i32| capture.get(p).unwrap_or(0.0);
        let fps = prop(videoio::CAP_PROP_FPS);
        let count = prop(videoio::CAP_PROP_FRAME_COUNT);
        let info = VideoInfo {
            fps: if fps.is_finite() && fps > 0.0 {
                fps
            } else {
                30.0
            },
            frame_count: if count.is_finite() && count > 0.0 {
                count as usize
            } else {
                0
            },
            rotation_deg: prop(videoio::CAP_PROP_ORIENTATION_META).round() as i32,
        };
        Ok(VideoReader {
            capture,
            path: path.to_path_buf(),
            info,
            next: 0,
        })
    }

    /// What the container says.
    pub fn info(&self) -> &VideoInfo {
        &self.info
    }

    /// The next frame, or `None` at the end (or where a truncated file stops).
    ///
    /// # Errors
    /// [`VideoError::Frame`] if OpenCV fails while decoding.
    pub fn next_frame(&mut self) -> Result<Option<Frame>, VideoError> {
        let mut image = Mat::default();
        let got = self
            .capture
            .read(&mut image)
            .map_err(|e| VideoError::Frame {
                path: self.path.clone(),
                frame: self.next,
                reason: e.message.clone(),
            })?;
        if !got || image.empty() {
            return Ok(None);
        }
        let index = self.next;
        self.next += 1;
        let ms = self
            .capture
            .get(videoio::CAP_PROP_POS_MSEC)
            .unwrap_or(f64::NAN);
        let time = if ms.is_finite() && ms >= 0.0 && index > 0 {
            ms / 1000.0
        } else {
            index as f64 / self.info.fps
        };
        Ok(Some(Frame { index, time, image }))
    }
}
