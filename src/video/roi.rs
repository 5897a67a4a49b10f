//! The region of interest a model looks at: a square in the image, rotated so that the body
//! stands upright in it, and the affine map between it and the image.
//!
//! Coordinates are continuous image pixels (pixel `i` covers `[i, i + 1)`, x right, y down);
//! a region's own coordinates are normalised to `[0, 1]` across its side.

/// MediaPipe's enlargement of the box given by the two alignment points (its
/// `RectTransformationCalculator`, scale 1.25, for the detector's and the landmarks' ROI).
pub const ROI_SCALE: f64 = 1.25;

/// A rotated square in the image, pixels and radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roi {
    /// Centre, x (pixels).
    pub cx: f64,
    /// Centre, y (pixels).
    pub cy: f64,
    /// Side (pixels).
    pub size: f64,
    /// Rotation of the region's axes against the image's, radians (clockwise on the
    /// screen, as image y points down).
    pub rotation: f64,
}

impl Roi {
    /// The whole frame, letterboxed: centred, the side of the longer edge, unrotated (how
    /// the person detector sees a frame).
    pub fn letterbox(width: usize, height: usize) -> Roi {
        Roi {
            cx: width as f64 / 2.0,
            cy: height as f64 / 2.0,
            size: width.max(height) as f64,
            rotation: 0.0,
        }
    }

    /// MediaPipe's alignment ROI: centred on `center`, its up direction towards `scale`,
    /// side `2 |scale - center|` times [`ROI_SCALE`]. BlazePose gives the two points (the
    /// detector's keypoints 0 and 1, the landmark model's auxiliary landmarks 33 and 34):
    /// the middle of the hips and a point on the circle around the whole body.
    pub fn from_alignment(center: [f64; 2], scale: [f64; 2]) -> Roi {
        let (dx, dy) = (scale[0] - center[0], scale[1] - center[1]);
        let rotation = normalize_radians(std::f64::consts::FRAC_PI_2 - (-dy).atan2(dx));
        Roi {
            cx: center[0],
            cy: center[1],
            size: 2.0 * dx.hypot(dy) * ROI_SCALE,
            rotation,
        }
    }

    /// The image point at normalised region coordinates `(u, v)`.
    pub fn to_image(&self, u: f64, v: f64) -> [f64; 2] {
        let (s, c) = self.rotation.sin_cos();
        let (x, y) = ((u - 0.5) * self.size, (v - 0.5) * self.size);
        [self.cx + c * x - s * y, self.cy + s * x + c * y]
    }

    /// The 2 x 3 affine matrix that maps a pixel `(u, v)` of an `n` x `n` crop of this
    /// region to the OpenCV sample position in the image (pixel centres at integers): the
    /// matrix for `warpAffine` with `WARP_INVERSE_MAP`.
    pub fn crop_to_image(&self, n: usize) -> [[f64; 3]; 2] {
        let (s, c) = self.rotation.sin_cos();
        let k = self.size / n as f64;
        // the crop pixel centre u + 1/2 at normalised (u + 1/2) / n; OpenCV's positions are
        // half a pixel before the continuous ones
        let o = self.size * (0.5 / n as f64 - 0.5);
        [
            [c * k, -s * k, self.cx - 0.5 + c * o - s * o],
            [s * k, c * k, self.cy - 0.5 + s * o + c * o],
        ]
    }

    /// Whether the region is usable: finite, with a side of at least `min_size` pixels.
    pub fn is_valid(&self, min_size: f64) -> bool {
        self.cx.is_finite()
            && self.cy.is_finite()
            && self.rotation.is_finite()
            && self.size >= min_size
    }
}

/// `angle` brought into `[-pi, pi)`.
fn normalize_radians(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    angle - TAU * ((angle + PI) / TAU).floor()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn upright_body_has_no_rotation() {
        let roi = Roi::from_alignment([100.0, 200.0], [100.0, 120.0]);
        assert!(roi.rotation.abs() < 1e-12);
        assert!((roi.size - 2.0 * 80.0 * 1.25).abs() < 1e-9);
        // the region's top centre is straight above the hips
        let top = roi.to_image(0.5, 0.0);
        assert!((top[0] - 100.0).abs() < 1e-9 && (top[1] - 100.0).abs() < 1e-9);
    }

    #[test]
    fn leaning_body_turns_the_region() {
        // scale point up and to the right at 45 degrees
        let roi = Roi::from_alignment([0.0, 0.0], [10.0, -10.0]);
        assert!((roi.rotation - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        let up = roi.to_image(0.5, 0.0);
        assert!(up[0] > 0.0 && up[1] < 0.0 && (up[0] + up[1]).abs() < 1e-9);
    }

    #[test]
    fn crop_matrix_agrees_with_to_image() {
        let roi = Roi {
            cx: 320.0,
            cy: 240.0,
            size: 300.0,
            rotation: 0.7,
        };
        let m = roi.crop_to_image(256);
        for (u, v) in [(0.0, 0.0), (255.0, 0.0), (17.0, 200.0)] {
            let p = roi.to_image((u + 0.5) / 256.0, (v + 0.5) / 256.0);
            let x = m[0][0] * u + m[0][1] * v + m[0][2] + 0.5;
            let y = m[1][0] * u + m[1][1] * v + m[1][2] + 0.5;
            assert!((x - p[0]).abs() < 1e-9 && (y - p[1]).abs() < 1e-9);
        }
    }

    #[test]
    fn letterbox_covers_the_frame() {
        let roi = Roi::letterbox(640, 480);
        assert_eq!(roi.to_image(0.0, 0.0), [0.0, -80.0]);
        assert_eq!(roi.to_image(1.0, 1.0), [640.0, 560.0]);
    }
}
