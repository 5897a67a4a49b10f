//! The arrow curve (paper section 4.1): a quadratic fitted by least squares to a motion
//! curve. The curve is a quadratic Bezier whose ends are the motion curve's first and last
//! points (so an arrow starts and ends where the motion does) and whose control point is the
//! least-squares fit of the points in between, each at its time fraction along the curve.

use nalgebra::{Point3, Vector3};

/// A quadratic Bezier curve `B(s) = (1-s)^2 tail + 2 s (1-s) control + s^2 head`, `s` in
/// `[0, 1]`, world metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadraticArc {
    /// Start (where the motion starts).
    pub tail: Point3<f64>,
    /// Control point.
    pub control: Point3<f64>,
    /// End (where the motion ends; the arrow head).
    pub head: Point3<f64>,
}

impl QuadraticArc {
    /// The least-squares fit of `points` (one per frame, evenly spaced in time); `None` for
    /// fewer than two points.
    pub fn fit(points: &[Point3<f64>]) -> Option<QuadraticArc> {
        let (tail, head) = (*points.first()?, *points.last()?);
        if points.len() < 2 {
            return None;
        }
        let n = (points.len() - 1) as f64;
        let (mut num, mut den) = (Vector3::zeros(), 0.0);
        for (i, p) in points.iter().enumerate() {
            let s = i as f64 / n;
            let w = 2.0 * s * (1.0 - s);
            let rest = p.coords - tail.coords * (1.0 - s).powi(2) - head.coords * s * s;
            num += rest * w;
            den += w * w;
        }
        let control = if den > 0.0 {
            Point3::from(num / den)
        } else {
            nalgebra::center(&tail, &head)
        };
        Some(QuadraticArc {
            tail,
            control,
            head,
        })
    }

    /// The point at `s`.
    pub fn point(&self, s: f64) -> Point3<f64> {
        let u = 1.0 - s;
        Point3::from(
            self.tail.coords * (u * u)
                + self.control.coords * (2.0 * s * u)
                + self.head.coords * (s * s),
        )
    }

    /// The derivative `dB/ds` at `s` (metres per unit `s`).
    pub fn derivative(&self, s: f64) -> Vector3<f64> {
        (self.control - self.tail) * (2.0 * (1.0 - s)) + (self.head - self.control) * (2.0 * s)
    }

    /// The part of the curve between `s0` and `s1`, as a quadratic of its own.
    pub fn sub(&self, s0: f64, s1: f64) -> QuadraticArc {
        let tail = self.point(s0);
        QuadraticArc {
            tail,
            control: tail + self.derivative(s0) * ((s1 - s0) / 2.0),
            head: self.point(s1),
        }
    }

    /// `n + 1` points at even steps of `s` (`n` at least 1).
    pub fn sample(&self, n: usize) -> Vec<Point3<f64>> {
        let n = n.max(1);
        (0..=n).map(|k| self.point(k as f64 / n as f64)).collect()
    }

    /// Length, metres (sum of 64 chords).
    pub fn length(&self) -> f64 {
        self.sample(64)
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .sum()
    }

    /// The arc angle of the curve, radians: that of the circle through its tail, middle and
    /// head (twice the turn between the chords tail-middle and middle-head). 0 for a straight
    /// arrow, pi/2 for a quarter circle.
    pub fn arc_angle(&self) -> f64 {
        let mid = self.point(0.5);
        let (a, b) = (mid - self.tail, self.head - mid);
        if a.norm() < 1e-12 || b.norm() < 1e-12 {
            return 0.0;
        }
        2.0 * a.angle(&b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_fits_exactly() {
        let pts: Vec<Point3<f64>> = (0..11)
            .map(|i| Point3::new(0.1 * i as f64, 0.0, 1.0))
            .collect();
        let q = QuadraticArc::fit(&pts).unwrap();
        assert!((q.control - Point3::new(0.5, 0.0, 1.0)).norm() < 1e-12);
        assert!((q.length() - 1.0).abs() < 1e-9);
        assert!(q.arc_angle().abs() < 1e-9);
    }

    #[test]
    fn a_quarter_circle_gives_a_right_angle() {
        let pts: Vec<Point3<f64>> = (0..=60)
            .map(|i| {
                let a = std::f64::consts::FRAC_PI_2 * i as f64 / 60.0;
                Point3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let q = QuadraticArc::fit(&pts).unwrap();
        // numpy: control (0.91110, 0.91110) for 61 points.
        assert!((q.control.x - 0.911097).abs() < 1e-5, "{}", q.control);
        assert!((q.arc_angle().to_degrees() - 90.0).abs() < 1.0);
        let half = q.sub(0.25, 0.75);
        assert!((half.point(0.0) - q.point(0.25)).norm() < 1e-12);
        assert!((half.point(0.5) - q.point(0.5)).norm() < 1e-12);
        assert!((half.point(1.0) - q.point(0.75)).norm() < 1e-12);
    }
}
