//! Key timings for any motion form ([`form_keys`]): significant points of the carrier's
//! motion curve (after Assa et al. 2005: the moments where the curve's speed peaks or where
//! it reaches farthest from its rest), found in one reference take and carried to every other
//! take along a dynamic-time-warping alignment, so that key `k` is the same moment of the
//! action in every take.
//!
//! # Steps
//!
//! 1. Per take, the carrier's track ([`CarrierTrack`]): its speed, and its reach, the
//!    distance from the take's first point (for a step: from the nearer of its first and last
//!    points, where the foot rests).
//! 2. Candidates: the interior local maxima of speed and of reach, scored by their
//!    prominence as a fraction of the signal's highest value; the strongest kept, none
//!    closer than [`FormKeyOptions::min_gap`] to a stronger one. Their count (at least
//!    [`FormKeyOptions::min_prominence`]) is the automatic key count.
//! 3. The reference take is the medoid of the takes under DTW of their tracks; its `N`
//!    strongest candidates, in time order, are the keys.
//! 4. Each other take: the reference keys mapped along the DTW path, then moved to the
//!    highest value of the same signal within [`FormKeyOptions::snap`] seconds.

use crate::motion::{BodyPart, Motion};

use super::carrier::{CarrierTrack, FormKind};
use super::dtw::{dtw, row_distance, Warp};
use super::error::VolumeError;

/// What a key timing marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyEvent {
    /// A peak of the carrier's speed (the blow of a punch, the swing of a kick).
    SpeedPeak,
    /// The carrier's farthest reach from its rest (the impact, the top of a kick).
    FarthestReach,
}

impl KeyEvent {
    /// A phrase for reports: "speed peak", "farthest reach".
    pub fn words(self) -> &'static str {
        match self {
            KeyEvent::SpeedPeak => "speed peak",
            KeyEvent::FarthestReach => "farthest reach",
        }
    }
}

/// Parameters of [`form_keys`].
#[derive(Clone, Debug, PartialEq)]
pub struct FormKeyOptions {
    /// The part whose motion curve is followed.
    pub part: BodyPart,
    /// How many keys; `None` (the default) takes every significant point of the reference.
    pub count: Option<usize>,
    /// Least time between two keys (seconds). Default 0.1 s.
    pub min_gap: f64,
    /// Least prominence of an automatic key, as a fraction of its signal's highest value.
    /// Default 0.2.
    pub min_prominence: f64,
    /// How far a mapped key may move to its signal's peak (seconds). Default 0.1 s.
    pub snap: f64,
}

impl FormKeyOptions {
    /// The defaults for `part`.
    pub fn new(part: BodyPart) -> FormKeyOptions {
        FormKeyOptions {
            part,
            count: None,
            min_gap: 0.1,
            min_prominence: 0.2,
            snap: 0.1,
        }
    }
}

/// The key timings [`form_keys`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct FormKeys {
    /// The take whose significant points were carried to the others (index into the takes).
    pub reference: usize,
    /// What each key marks.
    pub events: Vec<KeyEvent>,
    /// Per take, its key frames (frames of the take, increasing).
    pub frames: Vec<Vec<usize>>,
}

/// One take's signals.
struct TakeSignals {
    speed: Vec<f64>,
    reach: Vec<f64>,
    /// DTW rows: the point relative to the first (3), and the speed times 0.1 s (1).
    rows: Vec<f64>,
}

impl TakeSignals {
    fn of(track: &CarrierTrack) -> TakeSignals {
        let p = &track.points;
        let (first, last) = (p[0], p[p.len() - 1]);
        let reach = p
            .iter()
            .map(|q| match track.kind {
                FormKind::Step => (q - first).norm().min((q - last).norm()),
                FormKind::Reach | FormKind::Jump => (q - first).norm(),
            })
            .collect();
        let rows = p
            .iter()
            .zip(&track.speed)
            .flat_map(|(q, s)| {
                let d = q - first;
                [d.x, d.y, d.z, 0.1 * s]
            })
            .collect();
        TakeSignals {
            speed: track.speed.clone(),
            reach,
            rows,
        }
    }

    fn signal(&self, e: KeyEvent) -> &[f64] {
        match e {
            KeyEvent::SpeedPeak => &self.speed,
            KeyEvent::FarthestReach => &self.reach,
        }
    }

    fn warp(&self, other: &TakeSignals) -> Option<Warp> {
        let (n, m) = (self.speed.len(), other.speed.len());
        dtw(n, m, |i, j| row_distance(&self.rows, &other.rows, 4, i, j))
    }
}

/// Interior local maxima of `x` with their prominence over `x`'s highest value.
fn peaks(x: &[f64]) -> Vec<(usize, f64)> {
    let n = x.len();
    let top = x.iter().copied().fold(0.0, f64::max);
    if n < 3 || top <= 0.0 {
        return Vec::new();
    }
    (1..n - 1)
        .filter(|&i| x[i] > x[i - 1] && x[i] >= x[i + 1])
        .map(|i| {
            let mut left = x[i];
            let mut k = i;
            while k > 0 && x[k - 1] <= x[i] {
                k -= 1;
                left = left.min(x[k]);
            }
            let mut right = x[i];
            let mut k = i;
            while k + 1 < n && x[k + 1] <= x[i] {
                k += 1;
                right = right.min(x[k]);
            }
            (i, (x[i] - left.max(right)) / top)
        })
        .collect()
}

/// The significant points of one take: up to `count` (all when `None`) candidates of at
/// least `min_prominence`, strongest first kept unless within `gap` frames of a kept one,
/// returned in time order.
fn significant_points(
    s: &TakeSignals,
    count: Option<usize>,
    min_prominence: f64,
    gap: usize,
) -> Vec<(usize, KeyEvent)> {
    let mut cands: Vec<(f64, usize, KeyEvent)> = [KeyEvent::SpeedPeak, KeyEvent::FarthestReach]
        .into_iter()
        .flat_map(|e| {
            peaks(s.signal(e))
                .into_iter()
                .filter(|&(_, p)| p >= min_prominence)
                .map(move |(i, p)| (p, i, e))
        })
        .collect();
    cands.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut kept: Vec<(usize, KeyEvent)> = Vec::new();
    for (_, i, e) in cands {
        if count.is_some_and(|c| kept.len() >= c) {
            break;
        }
        if kept.iter().all(|&(k, _)| k.abs_diff(i) >= gap) {
            kept.push((i, e));
        }
    }
    kept.sort_by_key(|&(i, _)| i);
    kept
}

/// Key timings of every take (see the [module docs](self)).
///
/// # Errors
/// [`VolumeError::NoTakes`] for no takes; [`VolumeError::Part`] when a skeleton lacks the
/// part or the pelvis; [`VolumeError::BadKeys`] when a take is too short, or when the
/// reference has fewer significant points than the count asked for;
/// [`VolumeError::BadOption`] for a zero count.
pub fn form_keys(takes: &[Motion], options: &FormKeyOptions) -> Result<FormKeys, VolumeError> {
    if takes.is_empty() {
        return Err(VolumeError::NoTakes);
    }
    if options.count == Some(0) {
        return Err(VolumeError::BadOption {
            name: "keys",
            value: "0".into(),
            message: "at least one key is needed".into(),
        });
    }
    let bad = |take: usize, message: String| VolumeError::BadKeys {
        take,
        source_name: takes[take].source().to_string(),
        message,
    };
    let signals = takes
        .iter()
        .enumerate()
        .map(|(t, m)| {
            if m.frame_count() < 3 {
                return Err(bad(
                    t,
                    "a take needs at least 3 frames for key timings".into(),
                ));
            }
            let track = CarrierTrack::new(m, options.part).map_err(|e| match e {
                VolumeError::Part { source, .. } => VolumeError::Part { take: t, source },
                other => other,
            })?;
            Ok(TakeSignals::of(&track))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let fps = takes[0].frame_rate();
    let gap = ((options.min_gap * fps).round() as usize).max(1);
    let reference = medoid(&signals);
    let r = &signals[reference];
    let mut points = significant_points(r, options.count, options.min_prominence, gap);
    if let Some(c) = options.count {
        if points.len() < c {
            points = significant_points(r, Some(c), 0.0, gap);
        }
        if points.len() < c {
            return Err(bad(
                reference,
                format!(
                    "the {} shows only {} significant points {:.2} s apart; ask for at most {} keys",
                    options.part,
                    points.len(),
                    options.min_gap,
                    points.len()
                ),
            ));
        }
    }
    if points.is_empty() {
        // A curve without an interior peak: its fastest moment is the one key.
        let i = argmax(&r.speed, 0..r.speed.len());
        points.push((i, KeyEvent::SpeedPeak));
    }
    let snap = (options.snap * fps).round() as usize;
    let frames = signals
        .iter()
        .enumerate()
        .map(|(t, s)| {
            if t == reference {
                return points.iter().map(|&(i, _)| i).collect();
            }
            let warp = r.warp(s);
            carry_keys(&points, warp.as_ref(), s, snap)
        })
        .collect();
    Ok(FormKeys {
        reference,
        events: points.iter().map(|&(_, e)| e).collect(),
        frames,
    })
}

/// The signals of take number `t`, `m`, for `part`.
fn take_signals(m: &Motion, t: usize, part: BodyPart) -> Result<TakeSignals, VolumeError> {
    if m.frame_count() < 3 {
        return Err(VolumeError::BadKeys {
            take: t,
            source_name: m.source().to_string(),
            message: "a take needs at least 3 frames for key timings".into(),
        });
    }
    let track = CarrierTrack::new(m, part).map_err(|e| match e {
        VolumeError::Part { source, .. } => VolumeError::Part { take: t, source },
        other => other,
    })?;
    Ok(TakeSignals::of(&track))
}

/// The keys `frames` (what each marks: `events`) of the take `reference` carried to each of
/// `others` as [`form_keys`] carries them (along the DTW alignment, then to the nearest peak
/// of the same signal): the keys of compared takes that mean the same moments as the set's.
///
/// # Errors
/// [`VolumeError::Part`] when a skeleton lacks the part or the pelvis; [`VolumeError::BadKeys`]
/// when a take has under 3 frames or `frames` and `events` differ in length.
pub fn carry_form_keys(
    reference: &Motion,
    frames: &[usize],
    events: &[KeyEvent],
    others: &[Motion],
    options: &FormKeyOptions,
) -> Result<Vec<Vec<usize>>, VolumeError> {
    if frames.len() != events.len() || frames.is_empty() {
        return Err(VolumeError::BadKeys {
            take: 0,
            source_name: reference.source().to_string(),
            message: format!(
                "{} key frames for {} key events",
                frames.len(),
                events.len()
            ),
        });
    }
    let r = take_signals(reference, 0, options.part)?;
    let points: Vec<(usize, KeyEvent)> =
        frames.iter().copied().zip(events.iter().copied()).collect();
    let snap = (options.snap * reference.frame_rate()).round() as usize;
    others
        .iter()
        .enumerate()
        .map(|(t, m)| {
            let s = take_signals(m, t, options.part)?;
            Ok(carry_keys(&points, r.warp(&s).as_ref(), &s, snap))
        })
        .collect()
}

/// The reference keys `points` carried to take `s` along `warp` (reference first), each
/// moved to its signal's highest value within `snap` frames, kept increasing.
fn carry_keys(
    points: &[(usize, KeyEvent)],
    warp: Option<&Warp>,
    s: &TakeSignals,
    snap: usize,
) -> Vec<usize> {
    let n = s.speed.len();
    let mut out: Vec<usize> = Vec::with_capacity(points.len());
    for (k, &(i, e)) in points.iter().enumerate() {
        let mapped = warp
            .and_then(|w| w.map_first_to_second(i))
            .unwrap_or(i)
            .min(n - 1);
        let lo = out
            .last()
            .map_or(0, |&p| p + 1)
            .max(mapped.saturating_sub(snap));
        // Leave room for the keys still to come.
        let hi = (mapped + snap + 1).min(n - (points.len() - 1 - k));
        let f = if lo < hi {
            argmax(s.signal(e), lo..hi)
        } else {
            out.last().map_or(0, |&p| p + 1).min(n - 1)
        };
        out.push(f);
    }
    out
}

/// The frame of `range` where `x` is highest (the earliest on a tie).
fn argmax(x: &[f64], range: std::ops::Range<usize>) -> usize {
    let start = range.start;
    range
        .max_by(|&a, &b| x[a].total_cmp(&x[b]).then(b.cmp(&a)))
        .unwrap_or(start)
}

/// The take with the least summed mean DTW cost to the others (the first on a tie).
fn medoid(signals: &[TakeSignals]) -> usize {
    let t = signals.len();
    let mut sums = vec![0.0; t];
    for i in 0..t {
        for j in i + 1..t {
            let c = signals[i].warp(&signals[j]).map_or(0.0, |w| w.mean_cost());
            sums[i] += c;
            sums[j] += c;
        }
    }
    (0..t)
        .min_by(|&a, &b| sums[a].total_cmp(&sums[b]).then(a.cmp(&b)))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peaks_and_prominence() {
        let x = [0.0, 2.0, 1.0, 4.0, 0.0, 1.0, 0.5];
        let p = peaks(&x);
        assert_eq!(p.iter().map(|q| q.0).collect::<Vec<_>>(), vec![1, 3, 5]);
        // 2.0 rises 1.0 above the saddle at 1.0 (the left end is lower, at 0): 1/4.
        assert!((p[0].1 - 0.25).abs() < 1e-12);
        assert!((p[1].1 - 1.0).abs() < 1e-12);
        assert!((p[2].1 - 0.125).abs() < 1e-12);
    }
}
