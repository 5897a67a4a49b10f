//! View-facing arrow ribbons (paper section 4.1): an arrow's body is cut into short
//! segments, each widened along `tangent x view` so the ribbon is as wide as it can be seen
//! from the camera; the head is planar and built first, the body from the head back to the
//! tail. Where the cross product degenerates (the arrow runs along the view), the last good
//! width direction is kept for the rest of the arrow, as the paper does.

use nalgebra::{Point3, Vector3};

/// Below this sine between a segment and the view direction, `tangent x view` is taken as
/// degenerate.
const DEGENERATE: f64 = 1e-3;

/// An arrow as a ribbon: a body (centre line with a unit width direction per sample) and a
/// flat triangular head, world metres.
#[derive(Clone, Debug, PartialEq)]
pub struct Ribbon {
    /// Centre line of the body, tail first, ending at the head's base.
    pub centre: Vec<Point3<f64>>,
    /// Unit width direction at each centre point, perpendicular to the view (where not
    /// degenerate) and to the curve.
    pub sides: Vec<Vector3<f64>>,
    /// Unit width direction of each body segment (sample `i` to `i + 1`): `tangent x view`,
    /// the paper's construction; `sides` are their means at the samples.
    pub segment_sides: Vec<Vector3<f64>>,
    /// Shade at each centre point in `[0, 1]` (speed over the arrow's top speed).
    pub shade: Vec<f64>,
    /// Half the body width, metres.
    pub half_width: f64,
    /// The head: base left, tip, base right.
    pub head: [Point3<f64>; 3],
}

impl Ribbon {
    /// The body's left edge at sample `i`.
    pub fn left(&self, i: usize) -> Point3<f64> {
        self.centre[i] + self.sides[i] * self.half_width
    }

    /// The body's right edge at sample `i`.
    pub fn right(&self, i: usize) -> Point3<f64> {
        self.centre[i] - self.sides[i] * self.half_width
    }

    /// Unit normal of body segment `i` (from sample `i` to `i + 1`): perpendicular to its
    /// tangent and to its width direction.
    pub fn segment_normal(&self, i: usize) -> Vector3<f64> {
        let t = self.centre[i + 1] - self.centre[i];
        self.segment_sides[i].cross(&t).normalize()
    }

    /// The whole outline as one closed polygon: left edge tail to head, the head, right
    /// edge head to tail.
    pub fn outline(&self) -> Vec<Point3<f64>> {
        let n = self.centre.len();
        let mut out: Vec<Point3<f64>> = (0..n).map(|i| self.left(i)).collect();
        out.extend(self.head);
        out.extend((0..n).rev().map(|i| self.right(i)));
        out
    }
}

/// A unit vector perpendicular to `t`.
fn any_perpendicular(t: &Vector3<f64>) -> Vector3<f64> {
    let other = if t.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    t.cross(&other).normalize()
}

/// The ribbon of an arrow along `path` (tail first, at least two distinct points), of body
/// width `width` (head width `2 width`, head length `4 width`, shortened to two thirds of
/// an arrow shorter than six widths), seen along the unit `view` direction (from the camera
/// into the scene). `shade` gives one value per path point. `None` for a path of no length.
pub fn arrow_ribbon(
    path: &[Point3<f64>],
    shade: &[f64],
    width: f64,
    view: &Vector3<f64>,
) -> Option<Ribbon> {
    let mut along = vec![0.0];
    for w in path.windows(2) {
        along.push(along.last().copied().unwrap_or(0.0) + (w[1] - w[0]).norm());
    }
    let total = *along.last()?;
    if path.len() < 2 || total <= 0.0 {
        return None;
    }
    let head_length = (4.0 * width).min(total * 2.0 / 3.0);
    let base_at = total - head_length;
    // The body's samples: every path point before the head's base, then the base.
    let k = along
        .iter()
        .position(|&a| a >= base_at)
        .unwrap_or(path.len() - 1);
    let k = k.max(1);
    let f = (base_at - along[k - 1]) / (along[k] - along[k - 1]).max(1e-300);
    let base = path[k - 1] + (path[k] - path[k - 1]) * f.clamp(0.0, 1.0);
    let base_shade = shade[k - 1] + (shade[k] - shade[k - 1]) * f.clamp(0.0, 1.0);
    let mut centre: Vec<Point3<f64>> = path[..k].to_vec();
    let mut shades: Vec<f64> = shade[..k].to_vec();
    if (base - centre[k - 1]).norm() > 1e-9 {
        centre.push(base);
        shades.push(base_shade);
    }
    let tip = path[path.len() - 1];
    let head_dir = (tip - base).normalize();
    // Width directions, head first.
    let side_of = |t: &Vector3<f64>| -> Option<Vector3<f64>> {
        let c = t.normalize().cross(view);
        (c.norm() > DEGENERATE).then(|| c.normalize())
    };
    let n = centre.len();
    // Segment tangents (a body of one point has the head's direction).
    let tangents: Vec<Vector3<f64>> = if n < 2 {
        vec![head_dir]
    } else {
        centre.windows(2).map(|w| w[1] - w[0]).collect()
    };
    let mut last = side_of(&head_dir)
        .or_else(|| tangents.iter().rev().find_map(side_of))
        .unwrap_or_else(|| any_perpendicular(&head_dir));
    let head_side = last;
    let mut frozen = side_of(&head_dir).is_none();
    // Each segment's width direction, from the head back to the tail.
    let mut segment_sides = vec![Vector3::zeros(); tangents.len()];
    for i in (0..tangents.len()).rev() {
        let side = if frozen { None } else { side_of(&tangents[i]) };
        match side {
            Some(mut s) => {
                if s.dot(&last) < 0.0 {
                    s = -s;
                }
                last = s;
            }
            None => frozen = true,
        }
        // A frozen width is kept across this segment's tangent.
        let t = tangents[i].try_normalize(1e-12).unwrap_or(head_dir);
        let s = last - t * last.dot(&t);
        segment_sides[i] = s.try_normalize(1e-12).unwrap_or(last);
    }
    // A sample's width direction: the mean of its segments'.
    let sides: Vec<Vector3<f64>> = (0..n)
        .map(|i| {
            let a = segment_sides[i.saturating_sub(1).min(segment_sides.len() - 1)];
            let b = segment_sides[i.min(segment_sides.len() - 1)];
            (a + b).try_normalize(1e-12).unwrap_or(b)
        })
        .collect();
    let head = [base + head_side * width, tip, base - head_side * width];
    Some(Ribbon {
        centre,
        sides,
        shade: shades,
        segment_sides,
        half_width: width / 2.0,
        head,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random unit vector from a small linear congruential generator.
    fn unit(seed: &mut u64) -> Vector3<f64> {
        loop {
            let mut next = || {
                *seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
            };
            let v = Vector3::new(next(), next(), next());
            if v.norm() > 0.1 && v.norm() <= 1.0 {
                return v.normalize();
            }
        }
    }

    #[test]
    fn ribbons_face_a_hundred_random_cameras() {
        // A curved arrow: a half circle of radius 0.3 m tilted out of the floor plane.
        let path: Vec<Point3<f64>> = (0..=40)
            .map(|i| {
                let a = std::f64::consts::PI * i as f64 / 40.0;
                Point3::new(0.3 * a.cos(), 0.3 * a.sin(), 0.1 * a)
            })
            .collect();
        let shade = vec![1.0; path.len()];
        let mut seed = 7;
        let mut checked = 0;
        for _ in 0..100 {
            let view = unit(&mut seed);
            let r = arrow_ribbon(&path, &shade, 0.03, &view).unwrap();
            let mut frozen = false;
            for i in (0..r.centre.len() - 1).rev() {
                let t = (r.centre[i + 1] - r.centre[i]).normalize();
                if t.cross(&view).norm() < 0.01 {
                    frozen = true; // the paper's degenerate case: the width is frozen here
                }
                if frozen {
                    continue; // ... and for the rest of the arrow towards the tail
                }
                // Facing: the normal is the view direction's part across the segment.
                let across = (view - t * t.dot(&view)).normalize();
                let n = r.segment_normal(i);
                assert!(
                    n.dot(&across).abs() >= 0.99,
                    "{} at {i} of {}, sin {}, len {}",
                    n.dot(&across),
                    r.centre.len(),
                    t.cross(&view).norm(),
                    (r.centre[i + 1] - r.centre[i]).norm()
                );
                assert!(r.segment_sides[i].dot(&view).abs() < 1e-9);
                assert!(r.sides[i].dot(&view).abs() < 1e-9);
                checked += 1;
            }
            // The head is flat and its width is across the view.
            let hw = (r.head[0] - r.head[2]).normalize();
            let base = nalgebra::center(&r.head[0], &r.head[2]);
            if (r.head[1] - base).normalize().cross(&view).norm() > 0.1 {
                assert!(hw.dot(&view).abs() < 1e-6);
            }
        }
        assert!(checked > 2500, "{checked}");
    }

    #[test]
    fn a_straight_arrow_has_its_head_at_the_end() {
        let path = vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0)];
        let r = arrow_ribbon(&path, &[0.0, 1.0], 0.05, &Vector3::y()).unwrap();
        assert_eq!(r.head[1], Point3::new(1.0, 0.0, 0.0));
        assert!((r.centre.last().unwrap().x - 0.8).abs() < 1e-12);
        assert!((r.head[0] - r.head[2]).norm() - 0.1 < 1e-12);
        assert!((r.shade.last().unwrap() - 0.8).abs() < 1e-12);
    }
}
