//! Checking a track by eye: the keypoints and the skeleton drawn over the frames, as one
//! PNG (one frame) or a video (every frame).

use std::path::Path;

use opencv::core::{Mat, Point, Scalar, Size, Vector};
use opencv::prelude::*;
use opencv::videoio::VideoWriter;
use opencv::{imgcodecs, imgproc};

use super::joints::{mirror_joint, SKELETON};
use super::keypoints::FrameKeypoints;

/// BGR colours: joints on the person's left orange, right blue, the middle white.
fn side_colour(joint: usize) -> Scalar {
    match mirror_joint(joint) {
        m if m == joint => Scalar::new(255.0, 255.0, 255.0, 0.0),
        m if m > joint => Scalar::new(0.0, 140.0, 255.0, 0.0),
        _ => Scalar::new(255.0, 120.0, 0.0, 0.0),
    }
}

/// Draws `frame`'s keypoints over `image` (BGR): bones as lines, joints as dots, an
/// interpolated or unconfident joint as a ring.
///
/// # Errors
/// OpenCV's message.
pub fn draw_keypoints(image: &mut Mat, frame: &FrameKeypoints) -> Result<(), String> {
    let p = &frame.points;
    if p.is_empty() {
        return Ok(());
    }
    let scale = (image.cols().max(image.rows()) as f64 / 480.0).max(1.0);
    let px = |q: &[f64; 3]| Point::new((q[0] - 0.5).round() as i32, (q[1] - 0.5).round() as i32);
    let thick = (2.0 * scale).round() as i32;
    for &(a, b) in &SKELETON {
        if let (Some(qa), Some(qb)) = (p.get(a), p.get(b)) {
            let colour = if mirror_joint(a) == a {
                side_colour(b)
            } else {
                side_colour(a)
            };
            imgproc::line(image, px(qa), px(qb), colour, thick, imgproc::LINE_AA, 0)
                .map_err(|e| e.message)?;
        }
    }
    for (j, q) in p.iter().enumerate() {
        let weak = q[2] < 0.3 || frame.interpolated.contains(&j);
        let fill = if weak { thick } else { -1 };
        imgproc::circle(
            image,
            px(q),
            (3.0 * scale).round() as i32,
            side_colour(j),
            fill,
            imgproc::LINE_AA,
            0,
        )
        .map_err(|e| e.message)?;
    }
    Ok(())
}

/// `image` as PNG bytes.
///
/// # Errors
/// OpenCV's message.
pub fn encode_png(image: &Mat) -> Result<Vec<u8>, String> {
    let mut buf = Vector::<u8>::new();
    imgcodecs::imencode(".png", image, &mut buf, &Vector::new()).map_err(|e| e.message)?;
    Ok(buf.to_vec())
}

/// An overlay video being written (MPEG-4 Part 2 through FFmpeg, any container FFmpeg
/// picks from the file name).
#[derive(Debug)]
pub struct OverlayVideo {
    writer: VideoWriter,
}

impl OverlayVideo {
    /// Starts writing `path` at `fps` frames per second, `width` x `height` pixels.
    ///
    /// # Errors
    /// A message when FFmpeg cannot write there.
    pub fn create(path: &Path, fps: f64, width: i32, height: i32) -> Result<OverlayVideo, String> {
        let name = path.to_str().ok_or("the path is not valid UTF-8")?;
        let fourcc = VideoWriter::fourcc('m', 'p', '4', 'v').map_err(|e| e.message)?;
        let writer = VideoWriter::new(name, fourcc, fps, Size::new(width, height), true)
            .map_err(|e| e.message)?;
        if !writer.is_opened().unwrap_or(false) {
            return Err("FFmpeg cannot write a video there".into());
        }
        Ok(OverlayVideo { writer })
    }

    /// Appends one frame.
    ///
    /// # Errors
    /// OpenCV's message.
    pub fn write(&mut self, image: &Mat) -> Result<(), String> {
        self.writer.write(image).map_err(|e| e.message)
    }

    /// Finishes the file.
    ///
    /// # Errors
    /// OpenCV's message.
    pub fn finish(mut self) -> Result<(), String> {
        self.writer.release().map_err(|e| e.message)
    }
}
