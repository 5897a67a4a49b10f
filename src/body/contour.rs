//! MoSculp's surface contours for skeletal input: each limb's bone projected onto the limb's
//! back surface, the side facing away from the viewer (seed 000, section 3.2: contours, not
//! skeletons, because they follow the silhouette a viewer sees).

use nalgebra::{Point3, Vector3};

use super::round_cone::RoundCone;

/// The direction a viewer looks along (unit, horizontal, world +Z up) for a motion whose root
/// moves along `root_path` (world metres, one point per frame).
///
/// Travelling motion is seen from the side, as MoSculp's figures are: the view is
/// perpendicular to the principal horizontal direction of travel (the camera on the
/// travelling body's left). Motion that stays within 0.3 m is seen from the front:
/// the view is `-facing` when `facing` (the body's forward direction) is given, else +Y.
pub fn view_direction(root_path: &[Point3<f64>], facing: Option<Vector3<f64>>) -> Vector3<f64> {
    let front_view = || {
        facing
            .map(|f| Vector3::new(-f.x, -f.y, 0.0))
            .and_then(|v| v.try_normalize(1e-9))
            .unwrap_or_else(Vector3::y)
    };
    let n = root_path.len();
    if n < 2 {
        return front_view();
    }
    // Principal horizontal axis of the root's path (2x2 covariance, closed-form eigenvector).
    let mean = root_path
        .iter()
        .fold(Vector3::zeros(), |acc, p| acc + p.coords)
        / n as f64;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in root_path {
        let (dx, dy) = (p.x - mean.x, p.y - mean.y);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let mut travel = Vector3::new(angle.cos(), angle.sin(), 0.0);
    let net = root_path[n - 1] - root_path[0];
    if travel.dot(&net) < 0.0 {
        travel = -travel;
    }
    let extent = root_path
        .iter()
        .map(|p| (p.coords - mean).dot(&travel))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    if extent.1 - extent.0 < 0.3 {
        return front_view();
    }
    // Camera on the left of the direction of travel, looking right: view = travel x up.
    travel.cross(&Vector3::z())
}

/// The back contour of one limb shape: the bone's two ends pushed onto the surface on the
/// side facing away from a viewer looking along `view` (unit). Returns the contour's two end
/// points, world metres. A sphere (the head) gives the point on its back and its centre, so
/// that the contour is a short segment and a ribbon can still be stitched.
pub fn back_contour(shape: &RoundCone, view: &Vector3<f64>) -> [Point3<f64>; 2] {
    let axis = shape.b - shape.a;
    match axis.try_normalize(1e-9) {
        None => [shape.a + view * shape.radius_a, shape.a],
        Some(u) => {
            // Component of the view direction perpendicular to the bone; when the bone points
            // along the view, any perpendicular does.
            let across = (view - u * u.dot(view))
                .try_normalize(1e-6)
                .unwrap_or_else(|| {
                    u.cross(&Vector3::x())
                        .try_normalize(1e-6)
                        .unwrap_or_else(|| u.cross(&Vector3::y()).normalize())
                });
            [
                shape.a + across * shape.radius_a,
                shape.b + across * shape.radius_b,
            ]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn travel_along_x_is_seen_from_the_side() {
        let path: Vec<_> = (0..10)
            .map(|i| Point3::new(i as f64 * 0.2, 0.01 * (i % 2) as f64, 1.0))
            .collect();
        let v = view_direction(&path, None);
        assert!((v - Vector3::new(0.0, -1.0, 0.0)).norm() < 0.05, "{v}");
    }

    #[test]
    fn motion_in_place_is_seen_from_the_front() {
        let path: Vec<_> = (0..10)
            .map(|i| Point3::new(0.01 * i as f64, 0.0, 1.0))
            .collect();
        let v = view_direction(&path, Some(Vector3::new(1.0, 0.0, 0.0)));
        assert!((v - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-9);
    }

    #[test]
    fn contour_lies_on_the_far_side_of_the_limb() {
        let limb = RoundCone {
            a: Point3::origin(),
            b: Point3::new(0.0, 0.0, 1.0),
            radius_a: 0.1,
            radius_b: 0.05,
        };
        let [p, q] = back_contour(&limb, &Vector3::new(0.0, 1.0, 0.5).normalize());
        assert!((p - Point3::new(0.0, 0.1, 0.0)).norm() < 1e-12);
        assert!((q - Point3::new(0.0, 0.05, 1.0)).norm() < 1e-12);
    }
}
