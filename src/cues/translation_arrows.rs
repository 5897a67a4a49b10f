//! Translation arrows (paper section 4.1, Figure 4a): a node whose local motion curve spans
//! at least `th_max` gets an arrow along the quadratic fitted to its global curve, coloured
//! by speed (full saturation at the node's top speed), with the width `w_c`.

use std::ops::Range;

use nalgebra::{Point3, Vector3};

use super::curves::MotionCurve;
use super::quadratic::QuadraticArc;
use super::ribbons::{arrow_ribbon, Ribbon};

/// Sample points of an arrow's body and head along its curve.
pub const ARROW_SAMPLES: usize = 32;

/// A translation arrow of one node over one sequence of frames.
#[derive(Clone, Debug, PartialEq)]
pub struct TranslationArrow {
    /// The node (or what the arrow joins, e.g. `"key poses 1-2"`).
    pub node: String,
    /// The fitted curve, world metres (tail where the motion starts).
    pub arc: QuadraticArc,
    /// The frames of the motion the arrow spans, half-open.
    pub frames: Range<usize>,
    /// Speed of the motion at each of those frames, metres per second.
    pub speeds: Vec<f64>,
    /// Body width, metres.
    pub width: f64,
}

impl TranslationArrow {
    /// The arrow of a motion curve (its global points), `None` for a curve of fewer than two
    /// frames or no extent.
    pub fn from_curve(node: &str, curve: &MotionCurve, width: f64) -> Option<TranslationArrow> {
        let arc = QuadraticArc::fit(&curve.global)?;
        if (arc.head - arc.tail).norm() <= 0.0 && arc.length() <= 0.0 {
            return None;
        }
        Some(TranslationArrow {
            node: node.to_owned(),
            arc,
            frames: curve.frames.clone(),
            speeds: curve.speeds(),
            width,
        })
    }

    /// Unit direction from tail to head (zero for a closed curve).
    pub fn direction(&self) -> Vector3<f64> {
        let d = self.arc.head - self.arc.tail;
        if d.norm() > 0.0 {
            d.normalize()
        } else {
            d
        }
    }

    /// Top speed over the arrow's frames, metres per second.
    pub fn top_speed(&self) -> f64 {
        self.speeds.iter().copied().fold(0.0, f64::max)
    }

    /// Mean speed over the arrow's frames, metres per second.
    pub fn mean_speed(&self) -> f64 {
        self.speeds.iter().sum::<f64>() / self.speeds.len().max(1) as f64
    }

    /// The speed at curve parameter `s` over the top speed, in `[0, 1]` (the colour
    /// saturation there).
    pub fn saturation(&self, s: f64) -> f64 {
        let top = self.top_speed();
        if top <= 0.0 || self.speeds.is_empty() {
            return 0.0;
        }
        let x = s.clamp(0.0, 1.0) * (self.speeds.len() - 1) as f64;
        let i = (x.floor() as usize).min(self.speeds.len() - 1);
        let j = (i + 1).min(self.speeds.len() - 1);
        let v = self.speeds[i] + (self.speeds[j] - self.speeds[i]) * (x - i as f64);
        (v / top).clamp(0.0, 1.0)
    }

    /// The angle the arrow sweeps about `centre` (tail to head), radians.
    pub fn sweep_about(&self, centre: &Point3<f64>) -> f64 {
        (self.arc.tail - centre).angle(&(self.arc.head - centre))
    }

    /// The arrow's part between curve parameters `s0` and `s1` (speeds kept for that part).
    pub fn part(&self, s0: f64, s1: f64) -> TranslationArrow {
        let n = self.speeds.len();
        let cut = |s: f64| ((s * n as f64).round() as usize).min(n);
        let (a, b) = (cut(s0), cut(s1).max(cut(s0) + 1).min(n));
        let first = self.frames.start;
        TranslationArrow {
            node: self.node.clone(),
            arc: self.arc.sub(s0, s1),
            frames: first + a..first + b,
            speeds: self.speeds[a.min(n.saturating_sub(1))..b].to_vec(),
            width: self.width,
        }
    }

    /// The view-facing ribbon for the unit `view` direction.
    pub fn ribbon(&self, view: &Vector3<f64>) -> Option<Ribbon> {
        let path = self.arc.sample(ARROW_SAMPLES);
        let shade: Vec<f64> = (0..=ARROW_SAMPLES)
            .map(|k| self.saturation(k as f64 / ARROW_SAMPLES as f64))
            .collect();
        arrow_ribbon(&path, &shade, self.width, view)
    }
}

/// The colour of arrow number `index` where its speed saturation is `saturation` in
/// `[0, 1]`: a hue per arrow (golden-angle steps from orange), saturation from 0.2 (still)
/// to 1 (top speed), full value; sRGB components in `[0, 1]`.
pub fn speed_colour(index: usize, saturation: f64) -> [f64; 3] {
    let hue = (30.0 + 137.508 * index as f64).rem_euclid(360.0) / 60.0;
    let s = 0.2 + 0.8 * saturation.clamp(0.0, 1.0);
    let (v, c) = (0.95, 0.95 * s);
    let x = c * (1.0 - (hue.rem_euclid(2.0) - 1.0).abs());
    let (r, g, b) = match hue as usize {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    [r + m, g + m, b + m]
}
