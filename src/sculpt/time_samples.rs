//! Choosing the poses to sweep: enough that consecutive poses never move any joint by more
//! than a step (so fast motion leaves no gaps), no more than that (so still poses are not
//! swept a hundred times over).

use nalgebra::Point3;

/// A pose to sweep: its time and the joint positions (world metres).
#[derive(Clone, Debug, PartialEq)]
pub struct TimeSample {
    /// Seconds from the first frame.
    pub time: f64,
    /// Joint positions, indexed like the skeleton's joints.
    pub joints: Vec<Point3<f64>>,
}

/// Largest displacement of any of `joints` between two poses, metres.
fn max_displacement(a: &[Point3<f64>], b: &[Point3<f64>], joints: &[usize]) -> f64 {
    joints
        .iter()
        .map(|&j| (a[j] - b[j]).norm())
        .fold(0.0, f64::max)
}

/// Samples `frames` (joint positions per frame, `frame_time` seconds apart) so that the
/// joints in `joints` move at most `step` metres between consecutive samples.
///
/// Frames within `step` of the last kept sample are skipped; where one frame moves a joint
/// further than `step`, poses are interpolated linearly between the two frames (linear in
/// joint positions, which over 1/120 s is indistinguishable from the rotation path).
/// The first and last frames are always kept.
pub fn sample_poses(
    frames: &[Vec<Point3<f64>>],
    frame_time: f64,
    joints: &[usize],
    step: f64,
) -> Vec<TimeSample> {
    let Some(first) = frames.first() else {
        return Vec::new();
    };
    let mut out = vec![TimeSample {
        time: 0.0,
        joints: first.clone(),
    }];
    let mut last_kept = 0usize;
    for f in 1..frames.len() {
        let is_last = f + 1 == frames.len();
        let from_kept =
            max_displacement(&out.last().expect("non-empty").joints, &frames[f], joints);
        if from_kept < step && !is_last {
            continue;
        }
        // Keep the previous frame if it was skipped, so the gap to bridge is one frame.
        if last_kept + 1 < f && from_kept > step {
            out.push(TimeSample {
                time: (f - 1) as f64 * frame_time,
                joints: frames[f - 1].clone(),
            });
        }
        let prev = &out.last().expect("non-empty").joints.clone();
        let prev_time = out.last().expect("non-empty").time;
        let gap = max_displacement(prev, &frames[f], joints);
        let pieces = (gap / step).ceil().max(1.0) as usize;
        let t_f = f as f64 * frame_time;
        for k in 1..pieces {
            let w = k as f64 / pieces as f64;
            let interpolated = prev
                .iter()
                .zip(&frames[f])
                .map(|(a, b)| a + (b - a) * w)
                .collect();
            out.push(TimeSample {
                time: prev_time + (t_f - prev_time) * w,
                joints: interpolated,
            });
        }
        out.push(TimeSample {
            time: t_f,
            joints: frames[f].clone(),
        });
        last_kept = f;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(xs: &[f64]) -> Vec<Vec<Point3<f64>>> {
        xs.iter().map(|&x| vec![Point3::new(x, 0.0, 0.0)]).collect()
    }

    #[test]
    fn still_frames_are_skipped_and_fast_ones_filled() {
        let frames = line(&[0.0, 0.001, 0.002, 0.003, 1.0]);
        let s = sample_poses(&frames, 0.1, &[0], 0.25);
        // 0 kept, 0.001..0.002 skipped, 0.003 kept before the jump, then 3 fills and 1.0.
        let xs: Vec<f64> = s.iter().map(|t| t.joints[0].x).collect();
        assert_eq!(xs.len(), 6, "{xs:?}");
        for w in xs.windows(2) {
            assert!((w[1] - w[0]).abs() <= 0.25 + 1e-12);
        }
        assert_eq!(*xs.last().unwrap(), 1.0);
        assert!((s.last().unwrap().time - 0.4).abs() < 1e-12);
    }

    #[test]
    fn every_frame_is_within_a_step_of_a_sample() {
        let xs: Vec<f64> = (0..200).map(|i| (i as f64 * 0.13).sin() * 0.5).collect();
        let frames = line(&xs);
        let s = sample_poses(&frames, 0.01, &[0], 0.05);
        for f in &frames {
            let near = s
                .iter()
                .map(|t| (t.joints[0] - f[0]).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(near <= 0.05 + 1e-12);
        }
        assert!(s.len() < frames.len());
    }
}
