//! Actions as bursts of a carrier's speed between rests ([`action_bursts`]): the frames where
//! the speed rises above a high threshold, widened while it stays above a low one (so a burst
//! starts where the part leaves its rest), bursts closer than a short gap joined, and, for a
//! reach, a burst that returns near the rest pose between two strong reaches split there (two
//! punches thrown without a pause).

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
    /// A reach splits where its distance from the rest falls below this fraction of the
    /// smaller of the two reaches around it. Default 0.5.
    pub split_depth: f64,
}

impl Default for BurstOptions {
    fn default() -> Self {
        BurstOptions {
            high: 0.2,
            low: 0.05,
            join_gap: 0.1,
            min_duration: 0.15,
            split_depth: 0.5,
        }
    }
}

/// The bursts of `track` sampled at `fps`, in time order, as half-open frame ranges (see
/// the [module docs](self)). A still track has none.
pub fn action_bursts(track: &CarrierTrack, fps: f64, options: &BurstOptions) -> Vec<Range<usize>> {
    let a = &track.speed;
    let n = a.len();
    let peak = quantile(a, 0.99);
    if n < 3 || !(peak > 1e-6) {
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
        out = out
            .into_iter()
            .flat_map(|r| split_reaches(&reach, r, options.split_depth))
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

/// Splits one burst at the deepest returns towards the rest between strong reaches: a local
/// minimum of `reach` below `depth` times the smaller of the highest reaches before and after
/// it (within the burst), where both of those are at least half the burst's highest.
fn split_reaches(reach: &[f64], burst: Range<usize>, depth: f64) -> Vec<Range<usize>> {
    let top = burst.clone().map(|i| reach[i]).fold(0.0, f64::max);
    if burst.len() < 5 || top <= 0.0 {
        return vec![burst];
    }
    let mut cuts = Vec::new();
    let mut start = burst.start;
    let mut i = burst.start + 1;
    while i + 1 < burst.end {
        let is_min = reach[i] < reach[i - 1] && reach[i] <= reach[i + 1];
        if is_min {
            let before = (start..i).map(|k| reach[k]).fold(0.0, f64::max);
            let after = (i..burst.end).map(|k| reach[k]).fold(0.0, f64::max);
            let strong = before >= 0.5 * top && after >= 0.5 * top;
            if strong && reach[i] < depth * before.min(after) {
                cuts.push(i);
                start = i;
            }
        }
        i += 1;
    }
    let mut out = Vec::with_capacity(cuts.len() + 1);
    let mut s = burst.start;
    for c in cuts {
        out.push(s..c);
        s = c;
    }
    out.push(s..burst.end);
    out
}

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
    fn splits_two_reaches_without_a_pause() {
        // Out, back near the rest, out again: one burst of speed, two reaches.
        let reach: Vec<f64> = (0..100)
            .map(|f| (std::f64::consts::TAU * f as f64 / 100.0).sin().abs())
            .collect();
        let parts = split_reaches(&reach, 1..99, 0.5);
        assert_eq!(parts.len(), 2, "{parts:?}");
        assert!(parts[0].end.abs_diff(50) <= 1, "{parts:?}");
    }
}
