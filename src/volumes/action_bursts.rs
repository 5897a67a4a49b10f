//! Actions as bursts of a carrier's speed between rests ([`action_bursts`]): the frames where
//! the speed rises above a high threshold, widened while it stays above a low one (so a burst
//! starts where the part leaves its rest), bursts closer than a short gap joined. A reach
//! (a hand, which seldom stands still) is then found by its distance from the rest pose
//! instead: the frames far from it, widened back to the rest or to the valley between two
//! reaches thrown without a pause (see `reach_runs`).

use std::ops::Range;

use nalgebra::Vector3;

use super::carrier::{quantile, CarrierTrack, FormKind};

/// Thresholds of [`action_bursts`], as fractions of the speed's 99 % quantile, and times in
/// seconds.
#[derive(Clone, Debug, PartialEq)]
pub struct BurstOptions {
    /// A burst holds a frame above this fraction of the peak speed. Default 0.2.
    pub high: f64,
    /// A burst reaches out while the speed stays above this fraction. Default 0.05.
    pub low: f64,
    /// Bursts closer than this are one (seconds). Default 0.1 s.
    pub join_gap: f64,
    /// Shorter bursts are dropped (seconds). Default 0.15 s.
    pub min_duration: f64,
    /// A reach holds a frame farther from the rest than this fraction of the 99 % quantile
    /// of that distance. Default 0.6.
    pub reach_high: f64,
}

impl Default for BurstOptions {
    fn default() -> Self {
        BurstOptions {
            high: 0.2,
            low: 0.05,
            join_gap: 0.1,
            min_duration: 0.15,
            reach_high: 0.6,
        }
    }
}

/// The bursts of `track` sampled at `fps`, in time order, as half-open frame ranges (see
/// the [module docs](self)). A still track has none.
pub fn action_bursts(track: &CarrierTrack, fps: f64, options: &BurstOptions) -> Vec<Range<usize>> {
    let a = &track.speed;
    let n = a.len();
    let peak = quantile(a, 0.99);
    if n < 3 || peak.is_nan() || peak <= 1e-6 {
        return Vec::new();
    }
    let (hi, lo) = (options.high * peak, options.low * peak);
    let mut runs: Vec<Range<usize>> = Vec::new();
    let mut i = 0;
    while i < n {
        if a[i] <= hi {
            i += 1;
            continue;
        }
        let (mut s, mut e) = (i, i + 1);
        while s > 0 && a[s - 1] > lo {
            s -= 1;
        }
        while e < n && a[e] > lo {
            e += 1;
        }
        match runs.last_mut() {
            Some(last) if s <= last.end => last.end = last.end.max(e),
            _ => runs.push(s..e),
        }
        i = e;
    }
    let gap = (options.join_gap * fps).round() as usize;
    let mut joined: Vec<Range<usize>> = Vec::new();
    for r in runs {
        match joined.last_mut() {
            Some(last) if r.start <= last.end + gap => last.end = r.end,
            _ => joined.push(r),
        }
    }
    let min_len = ((options.min_duration * fps).round() as usize).max(2);
    let mut out: Vec<Range<usize>> = joined.into_iter().filter(|r| r.len() >= min_len).collect();
    if track.kind == FormKind::Reach {
        let rest = rest_point(&track.points, &out);
        let reach: Vec<f64> = track.points.iter().map(|p| (p - rest).norm()).collect();
        out = reach_runs(&reach, a, options.reach_high, lo)
            .into_iter()
            .filter(|r| r.len() >= min_len)
            .collect();
    }
    out
}

/// The rest pose of a reach: the component-wise median of the points outside every burst
/// (of all points when every frame is in one).
pub(crate) fn rest_point(points: &[Vector3<f64>], bursts: &[Range<usize>]) -> Vector3<f64> {
    let outside: Vec<&Vector3<f64>> = points
        .iter()
        .enumerate()
        .filter(|(i, _)| !bursts.iter().any(|r| r.contains(i)))
        .map(|(_, p)| p)
        .collect();
    let pick: Vec<&Vector3<f64>> = if outside.is_empty() {
        points.iter().collect()
    } else {
        outside
    };
    let median = |c: usize| quantile(&pick.iter().map(|p| p[c]).collect::<Vec<_>>(), 0.5);
    Vector3::new(median(0), median(1), median(2))
}

/// The reaches of a reach track: runs where `reach` (the distance from the rest) is above
/// `high` times its 99 % quantile, each widened while the reach keeps falling (by at most
/// [`REACH_SLACK`] m on the way) and the speed stays above `low_speed`: from the last rest
/// before to the first rest after, or to the valley between two reaches thrown without a
/// pause. Consecutive reaches do not overlap.
fn reach_runs(reach: &[f64], speed: &[f64], high: f64, low_speed: f64) -> Vec<Range<usize>> {
    let n = reach.len();
    let top = quantile(reach, 0.99);
    if n < 3 || top.is_nan() || top <= 1e-6 {
        return Vec::new();
    }
    let hi = high * top;
    let mut out: Vec<Range<usize>> = Vec::new();
    let mut i = 0;
    while i < n {
        if reach[i] <= hi {
            i += 1;
            continue;
        }
        let mut e = i + 1;
        while e < n && reach[e] > hi {
            e += 1;
        }
        let mut s = i;
        let floor = out.last().map_or(0, |r| r.end);
        while s > floor && speed[s - 1] > low_speed && reach[s - 1] <= reach[s] + REACH_SLACK {
            s -= 1;
        }
        while e < n && speed[e] > low_speed && reach[e] <= reach[e - 1] + REACH_SLACK {
            e += 1;
        }
        out.push(s.max(floor)..e);
        i = e;
    }
    out
}

/// How far (metres) the reach may rise again while a reach is widened towards its rest.
pub const REACH_SLACK: f64 = 0.001;

#[cfg(test)]
mod tests {
    use super::*;

    fn track(kind: FormKind, points: Vec<Vector3<f64>>, fps: f64) -> CarrierTrack {
        let speed = super::super::carrier::speeds(&points, fps);
        CarrierTrack {
            part: crate::motion::BodyPart::RightHand,
            kind,
            points,
            speed,
        }
    }

    #[test]
    fn finds_bumps_between_rests() {
        // Two raised-cosine bumps of 60 frames, at 100..160 and 300..360, on a still line.
        let fps = 100.0;
        let x = |f: usize| {
            [100usize, 300]
                .iter()
                .map(|&s| {
                    if f >= s && f <= s + 60 {
                        let u = (f - s) as f64 / 60.0;
                        0.3 * (1.0 - (std::f64::consts::TAU * u).cos()) / 2.0
                    } else {
                        0.0
                    }
                })
                .sum::<f64>()
        };
        let pts: Vec<Vector3<f64>> = (0..500).map(|f| Vector3::new(x(f), 0.0, 0.0)).collect();
        let b = action_bursts(
            &track(FormKind::Reach, pts, fps),
            fps,
            &BurstOptions::default(),
        );
        assert_eq!(b.len(), 2, "{b:?}");
        for (r, s) in b.iter().zip([100usize, 300]) {
            assert!(
                r.start.abs_diff(s) <= 2 && r.end.abs_diff(s + 61) <= 2,
                "{r:?}"
            );
        }
    }

    #[test]
    fn two_reaches_without_a_pause_are_two() {
        // Out, back to the rest, out again at once: two reaches meeting at the valley.
        let reach: Vec<f64> = (0..=100)
            .map(|f| (std::f64::consts::TAU * f as f64 / 100.0).sin().abs())
            .collect();
        let speed: Vec<f64> = (0..=100)
            .map(|f| (std::f64::consts::TAU * f as f64 / 100.0).cos().abs() + 0.1)
            .collect();
        let parts = reach_runs(&reach, &speed, 0.5, 0.05);
        assert_eq!(parts.len(), 2, "{parts:?}");
        assert_eq!(parts[0].start, 0);
        assert!(
            parts[0].end.abs_diff(50) <= 1 && parts[1].start.abs_diff(50) <= 1,
            "{parts:?}"
        );
        assert_eq!(parts[1].end, 101);
    }
}
