//! Axis-aligned bounding boxes.

use nalgebra::{Point3, Vector3};

/// An axis-aligned box given by its two extreme corners, in the units of the geometry it
/// bounds (metres, or millimetres in a print job).
///
/// Invariant for a box made by this module: `min <= max` on every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Corner with the smallest coordinates.
    pub min: Point3<f64>,
    /// Corner with the largest coordinates.
    pub max: Point3<f64>,
}

impl Aabb {
    /// The box with the given corners (the caller keeps `min <= max`).
    pub fn new(min: Point3<f64>, max: Point3<f64>) -> Self {
        Aabb { min, max }
    }

    /// The smallest box containing all `points`, or `None` when there are none.
    ///
    /// NaN coordinates are ignored.
    pub fn from_points<'a>(points: impl IntoIterator<Item = &'a Point3<f64>>) -> Option<Self> {
        let mut it = points.into_iter();
        let first = it.next()?;
        let mut b = Aabb::new(*first, *first);
        for p in it {
            b.include(p);
        }
        Some(b)
    }

    /// The box of the triangle with corners `a`, `b`, `c`, from nalgebra's componentwise
    /// `inf` and `sup` (`a.inf(b).inf(c)`, `a.sup(b).sup(c)`, in that order).
    pub fn of_triangle(a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> Self {
        Aabb::new(a.inf(b).inf(c), a.sup(b).sup(c))
    }

    /// Grows the box to contain `p`.
    pub fn include(&mut self, p: &Point3<f64>) {
        for k in 0..3 {
            self.min[k] = self.min[k].min(p[k]);
            self.max[k] = self.max[k].max(p[k]);
        }
    }

    /// Edge lengths (`max - min`).
    pub fn size(&self) -> Vector3<f64> {
        self.max - self.min
    }

    /// The centre point.
    pub fn center(&self) -> Point3<f64> {
        nalgebra::center(&self.min, &self.max)
    }

    /// Length of the main diagonal.
    pub fn diagonal(&self) -> f64 {
        self.size().norm()
    }

    /// The smallest box containing both boxes.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: self.min.inf(&other.min),
            max: self.max.sup(&other.max),
        }
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }

    /// Whether `other` lies entirely in this closed box.
    pub fn contains_box(&self, other: &Aabb) -> bool {
        self.contains(&other.min) && self.contains(&other.max)
    }

    /// Whether `p` lies in this closed box grown by `margin` on every side (in the box's
    /// units; the grown faces are `min - margin` and `max + margin`, not clamped).
    pub fn contains_within(&self, p: &Point3<f64>, margin: f64) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] - margin && p[k] <= self.max[k] + margin)
    }

    /// Whether the closed box `other` meets this closed box grown by `margin` on every side
    /// (in the box's units; compares `other.min <= max + margin` and
    /// `other.max >= min - margin` on each axis).
    pub fn overlaps_within(&self, other: &Aabb, margin: f64) -> bool {
        (0..3).all(|k| other.min[k] <= self.max[k] + margin && other.max[k] >= self.min[k] - margin)
    }

    /// The box grown by `margin` on every side (a negative margin shrinks it; each axis is
    /// clamped so it never inverts, collapsing to its centre instead).
    pub fn expand(&self, margin: f64) -> Aabb {
        let mut b = Aabb {
            min: self.min - Vector3::repeat(margin),
            max: self.max + Vector3::repeat(margin),
        };
        for k in 0..3 {
            if b.min[k] > b.max[k] {
                let c = 0.5 * (self.min[k] + self.max[k]);
                b.min[k] = c;
                b.max[k] = c;
            }
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_operations() {
        let b = Aabb::from_points(&[
            Point3::new(1.0, -2.0, 0.5),
            Point3::new(-1.0, 3.0, 0.0),
            Point3::new(0.0, 0.0, 2.0),
        ])
        .unwrap();
        assert_eq!(b.min, Point3::new(-1.0, -2.0, 0.0));
        assert_eq!(b.max, Point3::new(1.0, 3.0, 2.0));
        assert_eq!(b.size(), Vector3::new(2.0, 5.0, 2.0));
        assert_eq!(b.center(), Point3::new(0.0, 0.5, 1.0));
        assert!(b.contains(&Point3::new(1.0, 3.0, 2.0)));
        assert!(!b.contains(&Point3::new(1.0001, 0.0, 0.0)));
        let e = b.expand(1.0);
        assert_eq!(e.min, Point3::new(-2.0, -3.0, -1.0));
        assert!(e.contains_box(&b) && !b.contains_box(&e));
        let s = b.expand(-1.5);
        assert_eq!(s.min.x, 0.0);
        assert_eq!(s.max.x, 0.0);
        assert_eq!(s.min.y, -0.5);
        let u = b.union(&Aabb::new(
            Point3::new(5.0, 5.0, 5.0),
            Point3::new(6.0, 6.0, 6.0),
        ));
        assert_eq!(u.max, Point3::new(6.0, 6.0, 6.0));
        assert_eq!(u.min, b.min);
        assert!(Aabb::from_points(&[]).is_none());
    }

    #[test]
    fn a_triangle_box_holds_its_corners() {
        let (a, b, c) = (
            Point3::new(1.0, -2.0, 0.5),
            Point3::new(-1.0, 3.0, 0.0),
            Point3::new(0.0, 0.0, 2.0),
        );
        let t = Aabb::of_triangle(&a, &b, &c);
        assert_eq!(t.min, Point3::new(-1.0, -2.0, 0.0));
        assert_eq!(t.max, Point3::new(1.0, 3.0, 2.0));
    }

    #[test]
    fn nearness_within_a_margin() {
        let b = Aabb::new(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0));
        let p = Point3::new(1.5, 0.5, 0.5);
        assert!(!b.contains_within(&p, 0.25));
        assert!(b.contains_within(&p, 0.5));
        assert!(b.contains_within(&Point3::new(0.5, 0.5, 0.5), 0.0));
        let far = Aabb::new(Point3::new(2.0, 0.0, 0.0), Point3::new(3.0, 1.0, 1.0));
        assert!(!b.overlaps_within(&far, 0.5));
        assert!(b.overlaps_within(&far, 1.0));
        assert!(far.overlaps_within(&b, 1.0));
        let touching = Aabb::new(Point3::new(1.0, 1.0, 1.0), Point3::new(2.0, 2.0, 2.0));
        assert!(b.overlaps_within(&touching, 0.0));
        assert!(!b.overlaps_within(&touching, -0.1));
    }
}
