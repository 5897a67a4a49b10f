//! Which actions are repeats of one another ([`repeat_group`]): every pair of actions of
//! similar duration (within [`REPEAT_DURATION_RATIO`]) is compared by dynamic time warping
//! of the carrier's path (resampled to a fixed count of samples, so a slow repeat matches a
//! quick one), and the repeats are the largest group of actions close to one of them (the
//! motif) with those close to any of these, everything else (a turn, a wave, a fidget) left
//! out.

use std::ops::Range;

use nalgebra::Vector3;

use super::carrier::{quantile, CarrierTrack, FormKind};
use super::dtw::{dtw, row_distance};

/// Two actions are repeats only when the longer lasts at most this many times the shorter.
pub const REPEAT_DURATION_RATIO: f64 = 1.6;

/// Samples per action in the comparison.
const SAMPLES: usize = 32;

/// Two actions are repeats when their mean warped distance is under this fraction of the
/// typical action's size (the median over the actions of the carrier's farthest excursion).
pub const REPEAT_TOLERANCE: f64 = 0.25;

/// The carrier's path over `burst` as [`SAMPLES`] rows of 3 numbers: a reach relative to
/// `rest` (body frame); a step as its horizontal distance from and rise above its first
/// point (so steps in any direction compare alike); a jump as its rise.
pub(crate) fn action_features(
    track: &CarrierTrack,
    burst: &Range<usize>,
    rest: &Vector3<f64>,
    samples: usize,
) -> Vec<f64> {
    let p = &track.points[burst.clone()];
    let origin = match track.kind {
        FormKind::Reach => *rest,
        FormKind::Step | FormKind::Jump => p[0],
    };
    let feature = |v: Vector3<f64>| -> [f64; 3] {
        let d = v - origin;
        match track.kind {
            FormKind::Reach => [d.x, d.y, d.z],
            FormKind::Step | FormKind::Jump => [d.x.hypot(d.y), d.z, 0.0],
        }
    };
    let mut out = Vec::with_capacity(samples * 3);
    for s in 0..samples {
        let t = s as f64 * (p.len() - 1) as f64 / (samples - 1).max(1) as f64;
        let (i, f) = (t.floor() as usize, t.fract());
        let j = (i + 1).min(p.len() - 1);
        out.extend(feature(p[i].lerp(&p[j], f)));
    }
    out
}

/// The repeats among `bursts` of `track` (indices into `bursts`, increasing): the burst with
/// the most others within [`REPEAT_TOLERANCE`] and those others (fewest summed distance on
/// a tie), grown once by the bursts within the tolerance of any of them (so the repeats at
/// either end of the form's range join). One burst is its own group; no bursts give none.
pub fn repeat_group(
    track: &CarrierTrack,
    bursts: &[Range<usize>],
    rest: &Vector3<f64>,
) -> Vec<usize> {
    let b = bursts.len();
    if b <= 1 {
        return (0..b).collect();
    }
    let feats: Vec<Vec<f64>> = bursts
        .iter()
        .map(|r| action_features(track, r, rest, SAMPLES))
        .collect();
    let sizes: Vec<f64> = feats
        .iter()
        .map(|f| {
            f.chunks(3)
                .map(|c| (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt())
                .fold(0.0, f64::max)
        })
        .collect();
    let tolerance = REPEAT_TOLERANCE * quantile(&sizes, 0.5);
    let mut d = vec![vec![0.0; b]; b];
    for i in 0..b {
        for j in i + 1..b {
            let (li, lj) = (bursts[i].len() as f64, bursts[j].len() as f64);
            if li.max(lj) > REPEAT_DURATION_RATIO * li.min(lj) {
                d[i][j] = f64::INFINITY;
                d[j][i] = f64::INFINITY;
                continue;
            }
            let w = dtw(SAMPLES, SAMPLES, |x, y| {
                row_distance(&feats[i], &feats[j], 3, x, y)
            });
            let v = w.map_or(f64::INFINITY, |w| w.mean_cost());
            d[i][j] = v;
            d[j][i] = v;
        }
    }
    let group = |i: usize| -> Vec<usize> { (0..b).filter(|&j| d[i][j] <= tolerance).collect() };
    let grown = |g: Vec<usize>| -> Vec<usize> {
        (0..b)
            .filter(|&j| g.iter().any(|&k| k == j || d[k][j] <= tolerance))
            .collect()
    };
    let best = (0..b)
        .map(|i| {
            let g = group(i);
            let total: f64 = g.iter().map(|&j| d[i][j]).sum();
            (g.len(), total, i)
        })
        .max_by(|x, y| x.0.cmp(&y.0).then(y.1.total_cmp(&x.1)).then(y.2.cmp(&x.2)))
        .map_or(0, |(_, _, i)| i);
    grown(group(best))
}
