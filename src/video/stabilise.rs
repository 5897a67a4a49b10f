//! Moving cameras: each frame registered to the first by a homography, so that keypoints
//! can be given in one fixed (stabilised) frame as well as in the image. Consecutive frames
//! are matched by ORB features (Hamming distance, cross-checked) away from the person, the
//! homography is fitted by RANSAC (3 px), and the frame-to-frame homographies are chained.

use opencv::core::{self, KeyPoint, Mat, Point2f, Scalar, Vector, CV_8UC1};
use opencv::features2d::{BFMatcher, ORB};
use opencv::prelude::*;
use opencv::{calib3d, imgproc};

/// A 3 x 3 homography, row-major: `[x', y', w'] = H [x, y, 1]`.
pub type Homography = [[f64; 3]; 3];

/// The identity homography.
pub const IDENTITY: Homography = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// Matches fewer than this are no registration.
const MIN_MATCHES: usize = 12;

/// `h` applied to the point `p` (pixels).
pub fn apply(h: &Homography, p: [f64; 2]) -> [f64; 2] {
    let w = h[2][0] * p[0] + h[2][1] * p[1] + h[2][2];
    let x = h[0][0] * p[0] + h[0][1] * p[1] + h[0][2];
    let y = h[1][0] * p[0] + h[1][1] * p[1] + h[1][2];
    [x / w, y / w]
}

fn multiply(a: &Homography, b: &Homography) -> Homography {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// ORB features of one frame.
struct Features {
    points: Vector<KeyPoint>,
    descriptors: Mat,
}

/// Registers each frame to the first.
pub struct Stabiliser {
    orb: core::Ptr<ORB>,
    matcher: BFMatcher,
    previous: Option<Features>,
    to_reference: Homography,
    /// Frames that could not be registered to the one before (taken as not moved).
    pub failed: usize,
}

impl std::fmt::Debug for Stabiliser {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stabiliser")
            .field("failed", &self.failed)
            .finish()
    }
}

impl Stabiliser {
    /// A stabiliser whose reference is the first frame it sees.
    ///
    /// # Errors
    /// OpenCV's message.
    pub fn new() -> Result<Stabiliser, String> {
        Ok(Stabiliser {
            orb: ORB::create_def().map_err(|e| e.message)?,
            matcher: BFMatcher::new(core::NORM_HAMMING, true).map_err(|e| e.message)?,
            previous: None,
            to_reference: IDENTITY,
            failed: 0,
        })
    }

    fn features(&mut self, frame: &Mat, person: Option<[f64; 4]>) -> Result<Features, String> {
        let e = |e: opencv::Error| e.message;
        let mut gray = Mat::default();
        if frame.channels() == 3 {
            imgproc::cvt_color_def(frame, &mut gray, imgproc::COLOR_BGR2GRAY).map_err(e)?;
        } else {
            gray = frame.clone();
        }
        // features on the person move with the person, not with the camera
        let mut mask =
            Mat::new_rows_cols_with_default(gray.rows(), gray.cols(), CV_8UC1, Scalar::all(255.0))
                .map_err(e)?;
        if let Some([x0, y0, x1, y1]) = person {
            let rect = core::Rect::new(
                x0.floor() as i32,
                y0.floor() as i32,
                (x1 - x0).max(0.0).ceil() as i32,
                (y1 - y0).max(0.0).ceil() as i32,
            );
            imgproc::rectangle(&mut mask, rect, Scalar::all(0.0), -1, imgproc::LINE_8, 0)
                .map_err(e)?;
        }
        let mut points = Vector::new();
        let mut descriptors = Mat::default();
        self.orb
            .detect_and_compute_def(&gray, &mask, &mut points, &mut descriptors)
            .map_err(e)?;
        if person.is_some() && points.len() < 4 * MIN_MATCHES {
            // the person fills the frame: too little background, so match everything
            // (RANSAC keeps the majority motion)
            self.orb
                .detect_and_compute_def(&gray, &core::no_array(), &mut points, &mut descriptors)
                .map_err(e)?;
        }
        Ok(Features {
            points,
            descriptors,
        })
    }

    /// The homography from `frame` to the reference frame; `person` is the box
    /// `[xmin, ymin, xmax, ymax]` (pixels) to leave out of the matching.
    ///
    /// # Errors
    /// OpenCV's message when it fails outright (too few matches is not an error: the frame
    /// is taken as not moved and counted in `failed`).
    pub fn register(
        &mut self,
        frame: &Mat,
        person: Option<[f64; 4]>,
    ) -> Result<Homography, String> {
        let current = self.features(frame, person)?;
        if let Some(prev) = &self.previous {
            match self.to_previous(prev, &current)? {
                Some(h) => self.to_reference = multiply(&self.to_reference, &h),
                None => self.failed += 1,
            }
        }
        self.previous = Some(current);
        Ok(self.to_reference)
    }

    /// The homography from `current` to `prev`, if enough features match.
    fn to_previous(
        &self,
        prev: &Features,
        current: &Features,
    ) -> Result<Option<Homography>, String> {
        let e = |e: opencv::Error| e.message;
        if prev.descriptors.empty() || current.descriptors.empty() {
            return Ok(None);
        }
        let mut matches = Vector::new();
        self.matcher
            .train_match_def(&current.descriptors, &prev.descriptors, &mut matches)
            .map_err(e)?;
        if matches.len() < MIN_MATCHES {
            return Ok(None);
        }
        let mut src = Vector::<Point2f>::new();
        let mut dst = Vector::<Point2f>::new();
        for m in &matches {
            let a = current.points.get(m.query_idx as usize).map_err(e)?;
            let b = prev.points.get(m.train_idx as usize).map_err(e)?;
            src.push(a.pt());
            dst.push(b.pt());
        }
        let mut inliers = Mat::default();
        let h =
            calib3d::find_homography(&src, &dst, &mut inliers, calib3d::RANSAC, 3.0).map_err(e)?;
        if h.rows() != 3 || h.cols() != 3 {
            return Ok(None);
        }
        let inlier_count = core::count_non_zero(&inliers).map_err(e)? as usize;
        if inlier_count < MIN_MATCHES {
            return Ok(None);
        }
        // OpenCV's pixel centres are at integers, ours at half-integers: conjugate by the
        // half-pixel shift
        let mut out = IDENTITY;
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = *h.at_2d::<f64>(i as i32, j as i32).map_err(e)?;
            }
        }
        let shift = [[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [0.0, 0.0, 1.0]];
        let unshift = [[1.0, 0.0, -0.5], [0.0, 1.0, -0.5], [0.0, 0.0, 1.0]];
        Ok(Some(multiply(&shift, &multiply(&out, &unshift))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use opencv::core::{Size, CV_8UC3};

    /// A textured frame: blurred noise, the same for every seed-free call.
    fn texture() -> Mat {
        let mut noise =
            Mat::new_rows_cols_with_default(240, 320, CV_8UC3, Scalar::all(0.0)).unwrap();
        core::set_rng_seed(5).unwrap();
        core::randu(&mut noise, &Scalar::all(0.0), &Scalar::all(255.0)).unwrap();
        let mut smooth = Mat::default();
        imgproc::gaussian_blur_def(&noise, &mut smooth, Size::new(5, 5), 1.5).unwrap();
        smooth
    }

    fn shifted(img: &Mat, dx: f64, dy: f64) -> Mat {
        let m = Mat::from_slice_2d(&[[1.0, 0.0, dx], [0.0, 1.0, dy]]).unwrap();
        let mut out = Mat::default();
        imgproc::warp_affine_def(img, &mut out, &m, img.size().unwrap()).unwrap();
        out
    }

    #[test]
    fn a_panning_camera_is_undone() {
        let base = texture();
        let mut s = Stabiliser::new().unwrap();
        assert_eq!(s.register(&base, None).unwrap(), IDENTITY);
        // the camera pans: the scene moves 6 px left and 2 px down a frame
        let mut h = IDENTITY;
        for k in 1..=3 {
            let frame = shifted(&base, -6.0 * k as f64, 2.0 * k as f64);
            h = s.register(&frame, None).unwrap();
        }
        assert_eq!(s.failed, 0);
        // a point of frame 3 is in the reference 18 px right and 6 px up
        let p = apply(&h, [150.0, 100.0]);
        assert!(
            (p[0] - 168.0).abs() < 0.5 && (p[1] - 94.0).abs() < 0.5,
            "{p:?}"
        );
    }

    #[test]
    fn a_blank_frame_counts_as_not_moved() {
        let mut s = Stabiliser::new().unwrap();
        let blank = Mat::new_rows_cols_with_default(120, 160, CV_8UC3, Scalar::all(90.0)).unwrap();
        s.register(&blank, None).unwrap();
        assert_eq!(s.register(&blank, None).unwrap(), IDENTITY);
        assert_eq!(s.failed, 1);
    }
}
