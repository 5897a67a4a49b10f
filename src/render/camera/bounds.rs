//! Box, centre and bounding radius of a point set: what framing, lighting and the floor are
//! sized by.

use nalgebra::Point3;

/// Box, centre and bounding radius of a scene (metres).
#[derive(Clone, Copy, Debug)]
pub(crate) struct SceneBounds {
    /// Lowest corner of the axis-aligned box.
    pub lo: Point3<f64>,
    /// Highest corner of the axis-aligned box.
    pub hi: Point3<f64>,
    /// Centre of the box.
    pub centre: Point3<f64>,
    /// Largest distance of a point from `centre` (at least a micrometre).
    pub radius: f64,
}

impl SceneBounds {
    /// The bounds of a non-empty point set.
    pub(crate) fn of(points: &[Point3<f64>]) -> SceneBounds {
        let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
        let mut hi = Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in points {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let centre = nalgebra::center(&lo, &hi);
        let radius = points
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.0, f64::max)
            .max(1e-6);
        SceneBounds {
            lo,
            hi,
            centre,
            radius,
        }
    }
}
