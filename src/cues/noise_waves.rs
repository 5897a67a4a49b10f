//! Noise waves (paper section 4.2, Figure 5): a node whose global motion curve has an
//! amplitude (box diagonal `d`) with `th_min < d < th_max` jiggles: it gets `n_w` outlines
//! spaced by `epsilon` on the side it moves to (unidirectional, when the least-squares
//! directions before and after the pose agree) or on both sides (bidirectional), faded as
//! the direction turns along the view.

use nalgebra::{Matrix3, Point3, Vector3};

use super::curves::{box_diagonal, MotionCurve};

/// Half the angle each outline spans about its direction, radians (50 degrees).
const HALF_SPAN: f64 = 0.872_664_625_997_164_8;

/// Samples along one outline.
const OUTLINE_SAMPLES: usize = 16;

/// A noise wave of one node at the pose.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseWave {
    /// The node.
    pub node: String,
    /// Where the node's `gamma` point is at the pose, world metres.
    pub centre: Point3<f64>,
    /// Radius of the innermost outline (the limb's radius), metres.
    pub radius: f64,
    /// Unit world directions of the waves: one (unidirectional) or two opposite ones.
    pub directions: Vec<Vector3<f64>>,
    /// Whether the motion goes both ways.
    pub bidirectional: bool,
    /// The motion's amplitude `d`, metres.
    pub amplitude: f64,
    /// `n_w`.
    pub count: usize,
    /// Spacing between outlines, metres (`epsilon` times the radius).
    pub spacing: f64,
}

/// The principal direction of `points` (unit; x when they do not spread).
fn principal_direction(points: &[Point3<f64>]) -> Vector3<f64> {
    let n = points.len().max(1) as f64;
    let mean = points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
    let mut cov = Matrix3::zeros();
    for p in points {
        let d = p.coords - mean;
        cov += d * d.transpose();
    }
    let eig = cov.symmetric_eigen();
    let k = eig.eigenvalues.imax();
    let v: Vector3<f64> = eig.eigenvectors.column(k).into();
    if v.norm() > 0.0 {
        v.normalize()
    } else {
        Vector3::x()
    }
}

/// Whether the points `range` of `curve` travel one way: from the first to the last they
/// move at least half their extent, the way their least-squares velocity goes. Returns the
/// displacement when they do.
fn one_way(curve: &MotionCurve, range: std::ops::Range<usize>) -> Option<Vector3<f64>> {
    if range.len() < 3 {
        return None;
    }
    let pts = &curve.global[range.clone()];
    let net = pts[pts.len() - 1] - pts[0];
    let fitted = curve.fitted_velocity(range);
    let extent = box_diagonal(pts);
    (extent > 0.0 && net.norm() >= 0.5 * extent && fitted.dot(&net) > 0.0).then_some(net)
}

impl NoiseWave {
    /// The wave of `curve` at its point `at` (index into the curve, the pose) with an inner
    /// `radius`, `count` outlines `epsilon` radii apart.
    pub fn from_curve(
        node: &str,
        curve: &MotionCurve,
        at: usize,
        radius: f64,
        count: usize,
        epsilon: f64,
    ) -> NoiseWave {
        let n = curve.global.len();
        let at = at.min(n - 1);
        let before = one_way(curve, 0..at + 1);
        let after = one_way(curve, at..n);
        let agree = |a: &Vector3<f64>, b: &Vector3<f64>| a.normalize().dot(&b.normalize()) >= 0.7;
        let uni = match (before, after) {
            (Some(a), Some(b)) if agree(&a, &b) => Some((a + b).normalize()),
            (Some(a), None) if n - at < 3 => Some(a.normalize()),
            (None, Some(b)) if at < 2 => Some(b.normalize()),
            _ => None,
        };
        let (directions, bidirectional) = match uni {
            Some(d) => (vec![d], false),
            None => {
                let d = principal_direction(&curve.global);
                (vec![d, -d], true)
            }
        };
        NoiseWave {
            node: node.to_owned(),
            centre: curve.global[at],
            radius,
            directions,
            bidirectional,
            amplitude: curve.global_amplitude(),
            count,
            spacing: epsilon * radius,
        }
    }

    /// Opacity of the wave in direction `d` seen along the unit `view`: 1 across the view,
    /// fading to 0 as `d` turns along it.
    pub fn visibility(d: &Vector3<f64>, view: &Vector3<f64>) -> f64 {
        (1.0 - d.dot(view).abs()).clamp(0.0, 1.0)
    }

    /// The outlines, each a polyline (world metres) with its opacity: `count` arcs per
    /// direction in the plane across the view, about the centre, of radii `radius + k
    /// spacing`, spanning 100 degrees about the direction's part across the view.
    pub fn outlines(&self, view: &Vector3<f64>) -> Vec<(Vec<Point3<f64>>, f64)> {
        let mut out = Vec::new();
        for d in &self.directions {
            let across = d - view * d.dot(view);
            if across.norm() < 1e-9 {
                continue;
            }
            let u = across.normalize();
            let w = view.cross(&u);
            let alpha = Self::visibility(d, view);
            for k in 1..=self.count {
                let r = self.radius + k as f64 * self.spacing;
                let line = (0..=OUTLINE_SAMPLES)
                    .map(|i| {
                        let th = HALF_SPAN * (2.0 * i as f64 / OUTLINE_SAMPLES as f64 - 1.0);
                        self.centre + (u * th.cos() + w * th.sin()) * r
                    })
                    .collect();
                out.push((line, alpha));
            }
        }
        out
    }
}
