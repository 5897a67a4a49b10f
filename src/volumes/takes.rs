//! Take selection: cutting one long motion into takes, by explicit frame ranges
//! (`--takes 0..300,310..620`) or by finding the repeats of an action automatically
//! (`--segment`, e.g. the jumps of CMU 01_01 found from the pelvis height).
//!
//! # Segmentation
//!
//! [`segment_repeats`] follows the height of one body part's point (the pelvis by default),
//! smoothed by a centred moving average. Every local maximum that rises at least
//! [`SegmentOptions::min_rise`] above the clip's median height is a candidate apex; of two
//! candidates closer than [`SegmentOptions::min_period`] the lower one is dropped. Each
//! surviving apex gives one take. Between two apexes the split is the highest point between
//! the lowest point of the first half (the landing) and the lowest point of the second half
//! (the next take-off crouch), so a take holds its whole preparation and landing; a take
//! reaches at most [`SegmentOptions::max_half`] seconds to either side of its apex.

use std::ops::Range;

use crate::motion::{BodyPart, Motion};

use super::error::{check_non_negative, VolumeError};
use super::part_rig::part_points;

/// Cuts takes out of one motion by frame ranges (half-open, frames of `motion`). Each take
/// keeps the skeleton, rate, unit and axes; its source is `"<source>[start..end]"`.
///
/// # Errors
/// [`VolumeError::NoTakes`] for an empty list; [`VolumeError::BadTakeRange`] for a range
/// that reaches past the motion or has fewer than 2 frames.
pub fn takes_from_ranges(
    motion: &Motion,
    ranges: &[Range<usize>],
) -> Result<Vec<Motion>, VolumeError> {
    if ranges.is_empty() {
        return Err(VolumeError::NoTakes);
    }
    let n = motion.frame_count();
    ranges
        .iter()
        .enumerate()
        .map(|(take, r)| {
            if r.end > n || r.start + 2 > r.end {
                return Err(VolumeError::BadTakeRange {
                    take,
                    start: r.start,
                    end: r.end,
                    source_name: motion.source().to_string(),
                    frame_count: n,
                });
            }
            let take = motion
                .with_frames(motion.frames()[r.clone()].to_vec())
                .map_err(|source| VolumeError::Part { take, source })?;
            Ok(take.with_source(format!("{}[{}..{}]", motion.source(), r.start, r.end)))
        })
        .collect()
}

/// Parses a take list such as `0..300,310..620` (half-open frame ranges, comma-separated;
/// spaces allowed).
///
/// # Errors
/// [`VolumeError::BadTakeList`] for an empty list, a range without `..`, a missing or
/// non-numeric bound, or a range whose end is not after its start.
pub fn parse_take_ranges(spec: &str) -> Result<Vec<Range<usize>>, VolumeError> {
    let bad = |message: String| VolumeError::BadTakeList {
        spec: spec.to_string(),
        message,
    };
    if spec.trim().is_empty() {
        return Err(bad("the list is empty".into()));
    }
    spec.split(',')
        .map(|item| {
            let item = item.trim();
            let (a, b) = item
                .split_once("..")
                .ok_or_else(|| bad(format!("'{item}' is not a range start..end")))?;
            let parse = |s: &str, which: &str| {
                s.trim().parse::<usize>().map_err(|_| {
                    bad(format!(
                        "'{item}' has no {which} frame (a whole number is needed)"
                    ))
                })
            };
            let (start, end) = (parse(a, "start")?, parse(b, "end")?);
            if end <= start {
                return Err(bad(format!("'{item}' selects no frames")));
            }
            Ok(start..end)
        })
        .collect()
}

/// Parameters of [`segment_repeats`].
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentOptions {
    /// The body part whose height is followed. Default [`BodyPart::Pelvis`].
    pub part: BodyPart,
    /// How far (metres) an apex must rise above the clip's median height. Default 0.10 m.
    pub min_rise: f64,
    /// Shortest time between two apexes (seconds); the lower of two closer ones is dropped.
    /// Default 0.8 s.
    pub min_period: f64,
    /// Longest stretch (seconds) a take reaches before and after its apex. Default 1.5 s.
    pub max_half: f64,
    /// Width of the moving-average window applied to the height (seconds). Default 0.1 s.
    pub smoothing: f64,
}

impl Default for SegmentOptions {
    fn default() -> Self {
        SegmentOptions {
            part: BodyPart::Pelvis,
            min_rise: 0.10,
            min_period: 0.8,
            max_half: 1.5,
            smoothing: 0.1,
        }
    }
}

/// Finds the repeats of an action in one long motion (see the [module docs](self)) and
/// returns one half-open frame range per repeat, in time order, for [`takes_from_ranges`].
/// A motion without a qualifying apex gives an empty list.
///
/// # Errors
/// [`VolumeError::Part`] when the part is not in the skeleton; [`VolumeError::BadOption`]
/// for non-finite or negative options.
pub fn segment_repeats(
    motion: &Motion,
    options: &SegmentOptions,
) -> Result<Vec<Range<usize>>, VolumeError> {
    check_non_negative(
        &[
            ("min_rise", options.min_rise),
            ("min_period", options.min_period),
            ("max_half", options.max_half),
            ("smoothing", options.smoothing),
        ],
        "a finite number >= 0 is needed",
    )?;
    let n = motion.frame_count();
    if n < 3 {
        return Ok(Vec::new());
    }
    let fps = motion.frame_rate();
    let points = part_points(motion, options.part)
        .map_err(|source| VolumeError::Part { take: 0, source })?;
    let height: Vec<f64> = points.iter().map(|p| p.z).collect();
    let h = moving_average(&height, (options.smoothing * fps * 0.5).round() as usize);
    let mut sorted = h.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[n / 2];
    // Candidate apexes: local maxima (plateaus count once, at their first frame).
    let mut cands: Vec<usize> = (1..n - 1)
        .filter(|&i| h[i] > h[i - 1] && h[i] >= h[i + 1] && h[i] - median >= options.min_rise)
        .collect();
    // Highest first; keep one unless a kept apex is nearer than min_period.
    cands.sort_by(|&a, &b| h[b].total_cmp(&h[a]).then(a.cmp(&b)));
    let gap = (options.min_period * fps).round() as usize;
    let mut apexes: Vec<usize> = Vec::new();
    for c in cands {
        if apexes.iter().all(|&a| a.abs_diff(c) >= gap.max(1)) {
            apexes.push(c);
        }
    }
    apexes.sort_unstable();
    let max_half = (options.max_half * fps).round() as usize;
    // Split between consecutive apexes at the highest point between the lowest point of the
    // first half (the landing) and that of the second half (the next take-off crouch).
    let argmin = |r: Range<usize>| r.min_by(|&i, &j| h[i].total_cmp(&h[j]).then(i.cmp(&j)));
    let splits: Vec<usize> = apexes
        .windows(2)
        .map(|w| {
            let mid = w[0] + (w[1] - w[0]) / 2;
            let lo = argmin(w[0]..mid + 1).unwrap_or(mid);
            let hi = argmin(mid..w[1] + 1).unwrap_or(mid);
            (lo..hi + 1)
                .max_by(|&i, &j| h[i].total_cmp(&h[j]).then(j.cmp(&i)))
                .unwrap_or(mid)
        })
        .collect();
    let mut out = Vec::with_capacity(apexes.len());
    for (k, &a) in apexes.iter().enumerate() {
        let start = if k == 0 { 0 } else { splits[k - 1] };
        let end = if k + 1 == apexes.len() { n } else { splits[k] };
        let start = start.max(a.saturating_sub(max_half));
        let end = end.min(a + max_half + 1).min(n);
        if end >= start + 2 {
            out.push(start..end);
        }
    }
    Ok(out)
}

/// Centred moving average over `2 * half + 1` samples (fewer at the ends).
pub(crate) fn moving_average(x: &[f64], half: usize) -> Vec<f64> {
    if half == 0 || x.is_empty() {
        return x.to_vec();
    }
    let mut prefix = Vec::with_capacity(x.len() + 1);
    prefix.push(0.0);
    for v in x {
        prefix.push(prefix.last().copied().unwrap_or(0.0) + v);
    }
    (0..x.len())
        .map(|i| {
            let a = i.saturating_sub(half);
            let b = (i + half + 1).min(x.len());
            (prefix[b] - prefix[a]) / (b - a) as f64
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_take_lists() {
        assert_eq!(
            parse_take_ranges("0..300, 310..620").unwrap(),
            vec![0..300, 310..620]
        );
        for bad in ["", "0..", "..5", "5..5", "7..3", "a..b", "0-300", "0..300,"] {
            assert!(parse_take_ranges(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn moving_average_is_centred() {
        let x = [0.0, 0.0, 3.0, 0.0, 0.0];
        assert_eq!(moving_average(&x, 1), vec![0.0, 1.0, 1.0, 1.0, 0.0]);
        assert_eq!(moving_average(&x, 0), x.to_vec());
    }

    #[test]
    fn segments_a_clip_of_three_jumps() {
        // The bundled jump three times over: three takes, one jump each, in order.
        let one = crate::motion::default_motion();
        let n = one.frame_count();
        let m = one
            .with_frames(one.frames().iter().cycle().take(3 * n).cloned().collect())
            .unwrap();
        let ranges = segment_repeats(&m, &SegmentOptions::default()).unwrap();
        assert_eq!(ranges.len(), 3, "{ranges:?}");
        let z: Vec<f64> = part_points(&m, BodyPart::Pelvis)
            .unwrap()
            .iter()
            .map(|p| p.z)
            .collect();
        let apex = (0..n).max_by(|&a, &b| z[a].total_cmp(&z[b])).unwrap();
        for (k, r) in ranges.iter().enumerate() {
            assert!(
                r.contains(&(apex + k * n)),
                "{k}: {r:?} misses {}",
                apex + k * n
            );
        }
        assert!(ranges.windows(2).all(|w| w[0].end <= w[1].start));
        // A still clip has no repeats.
        let still = one.with_frames(vec![one.frames()[0].clone(); 200]).unwrap();
        assert!(segment_repeats(&still, &SegmentOptions::default())
            .unwrap()
            .is_empty());
    }

    #[test]
    fn slices_takes_and_checks_ranges() {
        let m = crate::motion::default_motion();
        let takes = takes_from_ranges(&m, &[0..10, 100..150]).unwrap();
        assert_eq!(takes[0].frame_count(), 10);
        assert_eq!(takes[1].frames()[0], m.frames()[100]);
        assert!(takes[1].source().ends_with("[100..150]"));
        let n = m.frame_count();
        assert!(matches!(
            takes_from_ranges(&m, &[0..10, 0..n + 1]),
            Err(VolumeError::BadTakeRange { take: 1, .. })
        ));
        assert!(takes_from_ranges(&m, &[0..10, 3..4]).is_err());
        assert!(matches!(
            takes_from_ranges(&m, &[]),
            Err(VolumeError::NoTakes)
        ));
    }
}
