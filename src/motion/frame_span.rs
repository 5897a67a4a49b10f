//! Timing of a motion (frame count, rate, duration) and frame ranges: `--frames 240..480`
//! (frame indices) and `--time 2s..4s` (seconds), both half-open, and slicing a motion by them.
//!
//! BVH writes `Frame Time` with few digits (`.0083333` for 120 fps). [`Motion::frame_rate`]
//! therefore snaps `1 / frame_time` to the nearest whole rate when it is within 0.01% of it,
//! and all time computations use [`Motion::frame_period`] = `1 / frame_rate()`. Frame `i` is
//! at time `i * frame_period()`; a clip of `n` frames lasts `n * frame_period()` seconds.

use std::fmt;
use std::ops::Range;

use super::{Motion, MotionError};

/// A half-open range of frames, by index or by time; open ends run to the clip's ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FrameSpan {
    /// Frame indices `start..end` (0-based, `end` excluded).
    Frames {
        /// First frame; `None` is frame 0.
        start: Option<usize>,
        /// One past the last frame; `None` is the clip's frame count.
        end: Option<usize>,
    },
    /// Seconds `start..end` from the first frame; each bound goes to the nearest frame.
    Seconds {
        /// Start time in seconds; `None` is 0.
        start: Option<f64>,
        /// End time in seconds (excluded); `None` is the clip's duration.
        end: Option<f64>,
    },
}

impl FrameSpan {
    /// The whole clip.
    pub const ALL: FrameSpan = FrameSpan::Frames {
        start: None,
        end: None,
    };

    /// Parses a `--frames` value: `240..480`, `240..`, `..480` or `..`.
    ///
    /// # Errors
    /// [`MotionError::BadSpan`] naming the value when it is not of that form or `start >= end`.
    pub fn parse_frames(spec: &str) -> Result<FrameSpan, MotionError> {
        let (start, end) = parse_bounds(
            spec,
            "expected START..END in frames, e.g. 240..480 (either end may be left out)",
            "the start must be below the end (the end frame is excluded)",
            |s| s.parse::<usize>().ok(),
            |s| format!("'{s}' is not a frame number (a whole number from 0)"),
        )?;
        Ok(FrameSpan::Frames { start, end })
    }

    /// Parses a `--time` value in seconds: `2s..4s`, `2..4`, `1.5s..`, `..3s`.
    ///
    /// # Errors
    /// [`MotionError::BadSpan`] naming the value when it is not of that form, a time is negative
    /// or not finite, or `start >= end`.
    pub fn parse_time(spec: &str) -> Result<FrameSpan, MotionError> {
        let (start, end) = parse_bounds(
            spec,
            "expected START..END in seconds, e.g. 2s..4s (either end may be left out)",
            "the start must be below the end",
            |s| {
                let num = s.strip_suffix(['s', 'S']).unwrap_or(s).trim();
                num.parse::<f64>()
                    .ok()
                    .filter(|t| t.is_finite() && *t >= 0.0)
            },
            |s| format!("'{s}' is not a time in seconds (a number from 0)"),
        )?;
        Ok(FrameSpan::Seconds { start, end })
    }
}

/// Parses `START..END` (either end may be empty) with `bound` for each end given: `form` says
/// what was expected when the shape is wrong, `bad_bound` what is wrong with an end `bound`
/// refuses, and `order` what is wrong when the start is not below the end.
fn parse_bounds<T: PartialOrd + Copy>(
    spec: &str,
    form: &str,
    order: &str,
    bound: impl Fn(&str) -> Option<T>,
    bad_bound: impl Fn(&str) -> String,
) -> Result<(Option<T>, Option<T>), MotionError> {
    let bad = |message: &str| MotionError::BadSpan {
        spec: spec.to_string(),
        message: message.to_string(),
    };
    let (a, b) = split_range(spec).ok_or_else(|| bad(form))?;
    let parse = |s: &str| -> Result<Option<T>, MotionError> {
        if s.is_empty() {
            return Ok(None);
        }
        bound(s).map(Some).ok_or_else(|| bad(&bad_bound(s)))
    };
    let (start, end) = (parse(a)?, parse(b)?);
    if let (Some(s), Some(e)) = (start, end) {
        if s >= e {
            return Err(bad(order));
        }
    }
    Ok((start, end))
}

/// Splits `a..b` into trimmed `a` and `b`; `None` without exactly one `..`.
fn split_range(spec: &str) -> Option<(&str, &str)> {
    let (a, b) = spec.trim().split_once("..")?;
    if b.contains("..") {
        return None;
    }
    Some((a.trim(), b.trim()))
}

impl fmt::Display for FrameSpan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            FrameSpan::Frames { start, end } => write_range(f, start, end, ""),
            FrameSpan::Seconds { start, end } => write_range(f, start, end, "s"),
        }
    }
}

/// Writes `start..end` with `unit` after each bound given (a range as the user writes it).
fn write_range<T: fmt::Display>(
    f: &mut fmt::Formatter<'_>,
    start: Option<T>,
    end: Option<T>,
    unit: &str,
) -> fmt::Result {
    if let Some(s) = start {
        write!(f, "{s}{unit}")?;
    }
    f.write_str("..")?;
    if let Some(e) = end {
        write!(f, "{e}{unit}")?;
    }
    Ok(())
}

impl Motion {
    /// Number of frames.
    pub fn frame_count(&self) -> usize {
        self.frames().len()
    }

    /// Frames per second: `1 / frame_time`, snapped to a whole rate when within 0.01% of one
    /// (see the docs atop `frame_span.rs`).
    pub fn frame_rate(&self) -> f64 {
        let raw = 1.0 / self.frame_time();
        let whole = raw.round();
        if whole >= 1.0 && (raw - whole).abs() <= 1e-4 * raw {
            whole
        } else {
            raw
        }
    }

    /// Seconds between frames as used for all timing: `1 / frame_rate()`.
    pub fn frame_period(&self) -> f64 {
        1.0 / self.frame_rate()
    }

    /// Length of the clip in seconds: `frame_count() * frame_period()`.
    pub fn duration(&self) -> f64 {
        self.frame_count() as f64 * self.frame_period()
    }

    /// Time of frame `frame` in seconds from the first frame.
    pub fn frame_time_of(&self, frame: usize) -> f64 {
        frame as f64 * self.frame_period()
    }

    /// The frame indices a span selects, as a half-open range.
    ///
    /// # Errors
    /// [`MotionError::SpanOutOfRange`] (naming the clip's length) when the span reaches past
    /// the clip; [`MotionError::BadSpan`] when it selects no frame.
    pub fn span_frames(&self, span: &FrameSpan) -> Result<Range<usize>, MotionError> {
        let n = self.frame_count();
        let out_of_range = || MotionError::SpanOutOfRange {
            spec: span.to_string(),
            source_name: self.source().to_string(),
            frame_count: n,
            duration: self.duration(),
        };
        let (start, end) = match *span {
            FrameSpan::Frames { start, end } => {
                let (s, e) = (start.unwrap_or(0), end.unwrap_or(n));
                if s >= n || e > n {
                    return Err(out_of_range());
                }
                (s, e)
            }
            FrameSpan::Seconds { start, end } => {
                let period = self.frame_period();
                let to_frame = |t: f64| (t / period).round();
                let s = start.map_or(0.0, to_frame);
                let e = end.map_or(n as f64, to_frame);
                if !(s.is_finite() && e.is_finite()) || s >= n as f64 || e > n as f64 {
                    return Err(out_of_range());
                }
                (s as usize, e as usize)
            }
        };
        if start >= end {
            return Err(MotionError::BadSpan {
                spec: span.to_string(),
                message: format!(
                    "it selects no frames of {} (frames {start}..{end})",
                    self.source()
                ),
            });
        }
        Ok(start..end)
    }

    /// The part of the motion a span selects (half-open), with the same skeleton, rate, unit,
    /// axes and source.
    ///
    /// # Errors
    /// As [`Motion::span_frames`].
    pub fn slice(&self, span: &FrameSpan) -> Result<Motion, MotionError> {
        let range = self.span_frames(span)?;
        self.with_frames(self.frames()[range].to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::test_motion::{joint, metre_motion};
    use crate::motion::{Channel, UpAxis};
    use nalgebra::Vector3;

    fn clip(n: usize, frame_time: f64) -> Motion {
        let joints = vec![joint(
            "root",
            None,
            Vector3::zeros(),
            vec![Channel::Xposition],
        )];
        let frames = (0..n).map(|i| vec![i as f64]).collect();
        metre_motion(joints, frames, frame_time, UpAxis::Y, "clip.bvh").unwrap()
    }

    #[test]
    fn parses_frame_ranges() {
        assert_eq!(
            FrameSpan::parse_frames("240..480").unwrap(),
            FrameSpan::Frames {
                start: Some(240),
                end: Some(480)
            }
        );
        assert_eq!(
            FrameSpan::parse_frames(" 240 .. ").unwrap(),
            FrameSpan::Frames {
                start: Some(240),
                end: None
            }
        );
        assert_eq!(FrameSpan::parse_frames("..").unwrap(), FrameSpan::ALL);
        for bad in ["240", "480..240", "a..b", "-3..5", "1..2..3", "5..5"] {
            let e = FrameSpan::parse_frames(bad).unwrap_err().to_string();
            assert!(e.contains(bad), "{e}");
        }
    }

    #[test]
    fn parses_time_ranges() {
        assert_eq!(
            FrameSpan::parse_time("2s..4s").unwrap(),
            FrameSpan::Seconds {
                start: Some(2.0),
                end: Some(4.0)
            }
        );
        assert_eq!(
            FrameSpan::parse_time("2..4").unwrap(),
            FrameSpan::Seconds {
                start: Some(2.0),
                end: Some(4.0)
            }
        );
        assert_eq!(
            FrameSpan::parse_time("1.5s..").unwrap(),
            FrameSpan::Seconds {
                start: Some(1.5),
                end: None
            }
        );
        assert_eq!(
            FrameSpan::parse_time("..3s").unwrap(),
            FrameSpan::Seconds {
                start: None,
                end: Some(3.0)
            }
        );
        for bad in ["2s", "4s..2s", "xs..", "nan..1", "-1..2"] {
            assert!(FrameSpan::parse_time(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn frame_rate_snaps_rounded_frame_times() {
        assert_eq!(clip(1, 0.0083333).frame_rate(), 120.0);
        assert_eq!(clip(1, 0.033333).frame_rate(), 30.0);
        assert_eq!(clip(1, 0.01).frame_rate(), 100.0);
        // 0.0123 s is 81.30 fps: not near a whole rate, kept
        assert!((clip(1, 0.0123).frame_rate() - 1.0 / 0.0123).abs() < 1e-9);
        assert!((clip(2752, 0.0083333).duration() - 2752.0 / 120.0).abs() < 1e-12);
    }

    #[test]
    fn slices_are_half_open() {
        let m = clip(600, 1.0 / 120.0);
        let s = m
            .slice(&FrameSpan::parse_frames("240..480").unwrap())
            .unwrap();
        assert_eq!(s.frame_count(), 240);
        assert_eq!(s.frames()[0][0], 240.0);
        assert_eq!(s.frames()[239][0], 479.0);
        let t = m.slice(&FrameSpan::parse_time("2s..4s").unwrap()).unwrap();
        assert_eq!(t.frames(), s.frames());
        let tail = m.slice(&FrameSpan::parse_time("4.5s..").unwrap()).unwrap();
        assert_eq!(tail.frames()[0][0], 540.0);
        assert_eq!(tail.frame_count(), 60);
        // rounded frame time of the CMU files still lands on whole frames
        let cmu = clip(600, 0.0083333);
        let c = cmu
            .slice(&FrameSpan::parse_time("2s..4s").unwrap())
            .unwrap();
        assert_eq!(c.frames()[0][0], 240.0);
        assert_eq!(c.frame_count(), 240);
    }

    #[test]
    fn out_of_range_names_the_clip_length() {
        let m = clip(600, 1.0 / 120.0);
        for spec in ["500..700", "600..", "700..800"] {
            let e = m
                .slice(&FrameSpan::parse_frames(spec).unwrap())
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("600 frames") && e.contains("clip.bvh") && e.contains(spec),
                "{e}"
            );
        }
        let e = m
            .slice(&FrameSpan::parse_time("4s..6s").unwrap())
            .unwrap_err()
            .to_string();
        assert!(e.contains("5.000 s"), "{e}");
        assert!(m
            .slice(&FrameSpan::parse_time("0s..0.001s").unwrap())
            .is_err());
    }
}
