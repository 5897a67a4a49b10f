//! Small rotation helpers of retargeting: orthonormal frames from a direction and a reference
//! axis, the shortest rotation between two directions and the file-to-world axis matrix.

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::UpAxis;

/// The orthonormal frame whose first column is `d` (normalised) and whose second is the part
/// of `r` perpendicular to it; `None` when `d` is (nearly) zero or `r` (nearly) parallel to it.
pub(super) fn frame(d: &Vector3<f64>, r: &Vector3<f64>) -> Option<Matrix3<f64>> {
    let d = d.try_normalize(1e-12)?;
    let u = (r - d * r.dot(&d)).try_normalize(1e-6 * r.norm().max(1e-300))?;
    Some(Matrix3::from_columns(&[d, u, d.cross(&u)]))
}

/// The shortest rotation taking the direction of `a` to that of `b` (a half turn about an axis
/// perpendicular to `a` when they are opposite; the identity when either is zero).
pub(super) fn rotation_between(a: &Vector3<f64>, b: &Vector3<f64>) -> Matrix3<f64> {
    let (Some(a), Some(b)) = (a.try_normalize(1e-300), b.try_normalize(1e-300)) else {
        return Matrix3::identity();
    };
    let axis = a.cross(&b);
    let (sin, cos) = (axis.norm(), a.dot(&b));
    if sin > 1e-15 {
        // atan2 keeps the angle exact near 0 and 180 degrees (acos of a rounded dot is not)
        let axis = Unit::new_unchecked(axis / sin);
        return Rotation3::from_axis_angle(&axis, sin.atan2(cos)).into_inner();
    }
    if cos > 0.0 {
        return Matrix3::identity();
    }
    let side = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let axis = Unit::new_normalize(a.cross(&side));
    Rotation3::from_axis_angle(&axis, std::f64::consts::PI).into_inner()
}

/// The matrix `C` that maps file axes to world axes (+Z up) for files whose up axis is `up`:
/// a world rotation `W` (relative to rest) is `C R C^T` of the file rotation `R`.
pub(super) fn file_to_world(up: UpAxis) -> Matrix3<f64> {
    Matrix3::from_columns(&[
        up.to_world(Vector3::x()),
        up.to_world(Vector3::y()),
        up.to_world(Vector3::z()),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_rotations_with_the_direction_first() {
        let f = frame(&Vector3::new(0.0, 0.0, 2.0), &Vector3::new(1.0, 0.0, 1.0)).unwrap();
        assert!((f * f.transpose() - Matrix3::identity()).norm() < 1e-12);
        assert!((f.determinant() - 1.0).abs() < 1e-12);
        assert!((f.column(0) - Vector3::z()).norm() < 1e-12);
        assert!((f.column(1) - Vector3::x()).norm() < 1e-12);
        assert!(frame(&Vector3::z(), &Vector3::z()).is_none());
        assert!(frame(&Vector3::zeros(), &Vector3::x()).is_none());
    }

    #[test]
    fn shortest_rotation_maps_a_to_b() {
        let (a, b) = (Vector3::new(1.0, 2.0, 0.5), Vector3::new(-0.3, 0.1, 2.0));
        let r = rotation_between(&a, &b);
        assert!((r * a.normalize() - b.normalize()).norm() < 1e-12);
        let r = rotation_between(&a, &(-a));
        assert!((r * a + a).norm() < 1e-12);
        // nearly parallel: no NaN from a rounded cosine
        let c = Vector3::new(0.1, 0.2, 0.3);
        let r = rotation_between(&c, &(c * 3.0 + Vector3::new(1e-17, 0.0, 0.0)));
        assert!(r.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn file_axes_map_like_up_axis() {
        let v = Vector3::new(0.3, -1.2, 2.5);
        for up in [UpAxis::Y, UpAxis::Z] {
            assert_eq!(file_to_world(up) * v, up.to_world(v));
        }
    }
}
