//! Key timings: the important moments of an action (take-off, apex and landing of a jump;
//! take-back, impact and follow-through of a swing), the same count in every take.
//!
//! They are given per take ([`KeySource::Explicit`]) or detected ([`detect_keys`]): the
//! detector follows one signal of one body part's point, the height or the speed, smoothed by
//! a centred moving average, and picks one frame per entry of a pattern of extrema (e.g.
//! `min, max, min` of the pelvis height for a jump: the crouch before take-off, the apex, the
//! landing crouch). The frames are chosen together, in time order and at least
//! [`KeyOptions::min_gap`] apart, to maximise the sum of the signal at the maxima minus the
//! sum at the minima; dynamic programming finds the exact optimum in `O(keys x frames)`, the
//! earliest frames on ties.

use nalgebra::Point3;

use crate::motion::{BodyPart, Motion};

use super::error::{check_non_negative, VolumeError};
use super::part_rig::part_points;
use super::takes::moving_average;

/// The signal a key detector follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// Height of the part's point above the floor plane (world z, metres).
    Height,
    /// Speed of the part's point (metres per second, central differences).
    Speed,
}

/// Which kind of extremum a key is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extremum {
    /// A low point of the signal.
    Min,
    /// A high point of the signal.
    Max,
}

/// Parameters of [`detect_keys`].
#[derive(Clone, Debug, PartialEq)]
pub struct KeyOptions {
    /// The part whose point is followed. Default [`BodyPart::Pelvis`].
    pub part: BodyPart,
    /// The signal. Default [`Signal::Height`].
    pub signal: Signal,
    /// One extremum per key, in time order. Default `[Min, Max, Min]` (a jump).
    pub pattern: Vec<Extremum>,
    /// Least time between consecutive keys (seconds). Default 0.1 s.
    pub min_gap: f64,
    /// Width of the moving-average window applied to the signal (seconds). Default 0.05 s.
    pub smoothing: f64,
}

impl Default for KeyOptions {
    fn default() -> Self {
        KeyOptions {
            part: BodyPart::Pelvis,
            signal: Signal::Height,
            pattern: vec![Extremum::Min, Extremum::Max, Extremum::Min],
            min_gap: 0.1,
            smoothing: 0.05,
        }
    }
}

/// Where the key timings of a set come from.
#[derive(Clone, Debug, PartialEq)]
pub enum KeySource {
    /// Detected in every take with these options (the default: a jump's crouch, apex and
    /// landing from the pelvis height).
    Detect(KeyOptions),
    /// Given: one list of key frames per take (frames of the take, increasing, the same count
    /// for every take).
    Explicit(Vec<Vec<usize>>),
}

impl Default for KeySource {
    fn default() -> Self {
        KeySource::Detect(KeyOptions::default())
    }
}

/// Detects the key frames of one motion (see the [module docs](self)); one frame per entry
/// of `options.pattern`, increasing.
///
/// # Errors
/// [`VolumeError::Part`] when the part is not in the skeleton; [`VolumeError::BadOption`]
/// for an empty pattern or a negative or non-finite time; [`VolumeError::BadKeys`] (take 0)
/// when the motion is too short to hold the pattern with the gaps asked for.
pub fn detect_keys(motion: &Motion, options: &KeyOptions) -> Result<Vec<usize>, VolumeError> {
    let points = part_points(motion, options.part)
        .map_err(|source| VolumeError::Part { take: 0, source })?;
    detect_keys_in(&points, motion.frame_rate(), options).map_err(|e| match e {
        VolumeError::BadKeys { take, message, .. } => VolumeError::BadKeys {
            take,
            source_name: motion.source().to_string(),
            message,
        },
        other => other,
    })
}

/// [`detect_keys`] on a part's points sampled at `fps` frames per second (the source name
/// of a `BadKeys` error is left empty for the caller to fill in).
pub(crate) fn detect_keys_in(
    points: &[Point3<f64>],
    fps: f64,
    options: &KeyOptions,
) -> Result<Vec<usize>, VolumeError> {
    if options.pattern.is_empty() {
        return Err(VolumeError::BadOption {
            name: "pattern",
            value: "[]".into(),
            message: "at least one key is needed".into(),
        });
    }
    check_non_negative(
        &[
            ("min_gap", options.min_gap),
            ("smoothing", options.smoothing),
        ],
        "a finite number of seconds >= 0 is needed",
    )?;
    let n = points.len();
    let raw: Vec<f64> = match options.signal {
        Signal::Height => points.iter().map(|p| p.z).collect(),
        Signal::Speed => (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                if a == b {
                    0.0
                } else {
                    (points[b] - points[a]).norm() * fps / (b - a) as f64
                }
            })
            .collect(),
    };
    let x = moving_average(&raw, (options.smoothing * fps * 0.5).round() as usize);
    let gap = ((options.min_gap * fps).round() as usize).max(1);
    pick_pattern(&x, &options.pattern, gap).ok_or_else(|| VolumeError::BadKeys {
        take: 0,
        source_name: String::new(),
        message: format!(
            "{n} frames cannot hold {} keys {:.3} s apart",
            options.pattern.len(),
            options.min_gap
        ),
    })
}

/// Frames `f_1 < ... < f_K`, consecutive ones at least `gap` apart, maximising
/// `sum_j s_j x[f_j]` (`s = +1` for a maximum, `-1` for a minimum); earliest on ties.
pub(crate) fn pick_pattern(x: &[f64], pattern: &[Extremum], gap: usize) -> Option<Vec<usize>> {
    let n = x.len();
    let k = pattern.len();
    if k == 0 || n == 0 || (k - 1) * gap >= n {
        return None;
    }
    let sign = |e: Extremum| if e == Extremum::Max { 1.0 } else { -1.0 };
    // best[j][f]: best score of keys 0..=j with key j at frame f; from[j][f]: key j-1's frame.
    let mut best = vec![vec![f64::NEG_INFINITY; n]; k];
    let mut from = vec![vec![usize::MAX; n]; k];
    for f in 0..n {
        best[0][f] = sign(pattern[0]) * x[f];
    }
    for j in 1..k {
        // Running argmax of best[j-1][0..=f-gap].
        let (mut arg, mut top) = (usize::MAX, f64::NEG_INFINITY);
        for f in 0..n {
            if f >= gap {
                let g = f - gap;
                if best[j - 1][g] > top {
                    top = best[j - 1][g];
                    arg = g;
                }
            }
            if arg != usize::MAX {
                best[j][f] = top + sign(pattern[j]) * x[f];
                from[j][f] = arg;
            }
        }
    }
    let (mut f, mut top) = (usize::MAX, f64::NEG_INFINITY);
    for (g, &v) in best[k - 1].iter().enumerate() {
        if v > top {
            top = v;
            f = g;
        }
    }
    if f == usize::MAX {
        return None;
    }
    let mut out = vec![0; k];
    for j in (0..k).rev() {
        out[j] = f;
        f = from[j][f];
    }
    Some(out)
}

/// Parses a key list (`--keys`):
/// - explicit frames, one group per take separated by `;`, keys within a take by `,`
///   (`60,150,240;55,148,230`): [`KeySource::Explicit`];
/// - a detector, `<part>:<height|speed>:<pattern>` with the pattern's extrema separated by
///   `,` (`pelvis:height:min,max,min`, `right-hand:speed:max,max`): [`KeySource::Detect`]
///   with the default gap and smoothing;
/// - `auto`: the default detector.
///
/// # Errors
/// [`VolumeError::BadKeyList`] naming the offending word; explicit groups must all have the
/// same, non-zero count of increasing frames.
pub fn parse_keys(spec: &str) -> Result<KeySource, VolumeError> {
    let bad = |message: String| VolumeError::BadKeyList {
        spec: spec.to_string(),
        message,
    };
    let s = spec.trim();
    if s.is_empty() {
        return Err(bad("the list is empty".into()));
    }
    if s.eq_ignore_ascii_case("auto") {
        return Ok(KeySource::default());
    }
    if s.contains(':') {
        let fields: Vec<&str> = s.split(':').map(str::trim).collect();
        if fields.len() != 3 {
            return Err(bad(
                "a detector is <part>:<height|speed>:<min|max,...>, e.g. pelvis:height:min,max,min"
                    .into(),
            ));
        }
        let part = BodyPart::from_slug(fields[0]).ok_or_else(|| {
            bad(format!(
                "'{}' is not a body part; use one of: {}",
                fields[0],
                BodyPart::ALL.map(|p| p.slug()).join(", ")
            ))
        })?;
        let signal = match fields[1].to_ascii_lowercase().as_str() {
            "height" => Signal::Height,
            "speed" => Signal::Speed,
            other => {
                return Err(bad(format!(
                    "'{other}' is not a signal; use height or speed"
                )))
            }
        };
        let pattern = fields[2]
            .split(',')
            .map(|w| match w.trim().to_ascii_lowercase().as_str() {
                "min" => Ok(Extremum::Min),
                "max" => Ok(Extremum::Max),
                other => Err(bad(format!("'{other}' is not an extremum; use min or max"))),
            })
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(KeySource::Detect(KeyOptions {
            part,
            signal,
            pattern,
            ..KeyOptions::default()
        }));
    }
    let groups = s
        .split(';')
        .map(|g| {
            g.split(',')
                .map(|w| {
                    w.trim()
                        .parse::<usize>()
                        .map_err(|_| bad(format!("'{}' is not a frame number", w.trim())))
                })
                .collect::<Result<Vec<usize>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let count = groups[0].len();
    for (t, g) in groups.iter().enumerate() {
        if g.len() != count {
            return Err(bad(format!(
                "take {t} has {} keys but take 0 has {count}",
                g.len()
            )));
        }
        if g.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad(format!("the keys of take {t} are not increasing")));
        }
    }
    Ok(KeySource::Explicit(groups))
}

#[cfg(test)]
mod tests {
    use super::*;
    use Extremum::*;

    /// Exhaustive reference for `pick_pattern` on tiny inputs.
    fn brute(x: &[f64], pattern: &[Extremum], gap: usize) -> Option<f64> {
        fn go(x: &[f64], p: &[Extremum], gap: usize, from: usize) -> Option<f64> {
            let Some((&e, rest)) = p.split_first() else {
                return Some(0.0);
            };
            let s = if e == Max { 1.0 } else { -1.0 };
            (from..x.len())
                .filter_map(|f| go(x, rest, gap, f + gap).map(|v| v + s * x[f]))
                .reduce(f64::max)
        }
        go(x, pattern, gap, 0)
    }

    #[test]
    fn pattern_pick_is_optimal() {
        let x = [0.3, -1.0, 0.2, 2.0, 1.9, -0.5, -0.7, 0.1, 0.4];
        for (pattern, gap) in [
            (vec![Min, Max, Min], 1),
            (vec![Min, Max, Min], 2),
            (vec![Max, Max], 3),
            (vec![Max], 1),
        ] {
            let got = pick_pattern(&x, &pattern, gap).unwrap();
            assert!(got.windows(2).all(|w| w[1] >= w[0] + gap));
            let score: f64 = got
                .iter()
                .zip(&pattern)
                .map(|(&f, &e)| if e == Max { x[f] } else { -x[f] })
                .sum();
            assert!((score - brute(&x, &pattern, gap).unwrap()).abs() < 1e-12);
        }
        assert_eq!(pick_pattern(&x, &[Min, Max, Min], 1), Some(vec![1, 3, 6]));
        assert_eq!(pick_pattern(&x, &[Min, Max, Min], 5), None);
    }

    #[test]
    fn detects_a_jump_in_the_bundled_clip() {
        let m = crate::motion::default_motion();
        let keys = detect_keys(&m, &KeyOptions::default()).unwrap();
        let z: Vec<f64> = part_points(&m, BodyPart::Pelvis)
            .unwrap()
            .iter()
            .map(|p| p.z)
            .collect();
        assert_eq!(keys.len(), 3);
        // The apex is far above both crouches.
        assert!(z[keys[1]] > z[keys[0]] + 0.1 && z[keys[1]] > z[keys[2]] + 0.1);
        // And it is the highest point of the clip (within the smoothing's effect).
        let top = z.iter().copied().fold(f64::MIN, f64::max);
        assert!(top - z[keys[1]] < 0.01, "{top} {}", z[keys[1]]);
    }

    #[test]
    fn parses_key_lists() {
        assert_eq!(
            parse_keys("60,150,240; 55,148,230").unwrap(),
            KeySource::Explicit(vec![vec![60, 150, 240], vec![55, 148, 230]])
        );
        let KeySource::Detect(d) = parse_keys("right-hand:speed:max,min").unwrap() else {
            panic!("detector expected");
        };
        assert_eq!(
            (d.part, d.signal, d.pattern),
            (BodyPart::RightHand, Signal::Speed, vec![Max, Min])
        );
        assert_eq!(parse_keys("auto").unwrap(), KeySource::default());
        for bad in [
            "",
            "1,2;3",
            "3,2",
            "x",
            "pelvis:height",
            "hand:height:min",
            "pelvis:size:min",
            "pelvis:height:low",
        ] {
            assert!(parse_keys(bad).is_err(), "{bad}");
        }
    }
}
