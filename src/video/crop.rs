//! A model's input from a frame: the region of interest resampled (bilinear, zero outside
//! the frame) to the model's square, as RGB `f32` in the model's value range.

use opencv::core::{self, Mat, Scalar, Size};
use opencv::imgproc;
use opencv::prelude::*;

use super::roi::Roi;

/// The model input (NHWC, RGB) of side `n` for `roi` of the BGR `frame`, each value mapped
/// from `[0, 255]` to `[lo, hi]`.
///
/// # Errors
/// OpenCV's message when resampling fails.
pub fn crop(frame: &Mat, roi: &Roi, n: usize, lo: f32, hi: f32) -> Result<Vec<f32>, String> {
    let m = roi.crop_to_image(n);
    let matrix = Mat::from_slice_2d(&m).map_err(|e| e.message)?;
    let mut out = Mat::default();
    let side = n as i32;
    imgproc::warp_affine(
        frame,
        &mut out,
        &matrix,
        Size::new(side, side),
        imgproc::INTER_LINEAR | imgproc::WARP_INVERSE_MAP,
        core::BORDER_CONSTANT,
        Scalar::all(0.0),
    )
    .map_err(|e| e.message)?;
    let bytes = out.data_bytes().map_err(|e| e.message)?;
    if bytes.len() != n * n * 3 {
        return Err(format!(
            "expected an 8-bit BGR frame, got {} bytes for {n} x {n}",
            bytes.len()
        ));
    }
    let k = (hi - lo) / 255.0;
    let mut input = Vec::with_capacity(n * n * 3);
    for px in bytes.chunks_exact(3) {
        input.extend([px[2], px[1], px[0]].map(|v| lo + k * v as f32));
    }
    Ok(input)
}
