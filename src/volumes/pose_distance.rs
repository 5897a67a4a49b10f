//! The distance between two poses (Oshita et al., eq. 2): the mean distance between
//! corresponding body points after the second pose is rigidly aligned to the first by the
//! rotation and translation that minimise the summed squared distances (Kabsch's method, via
//! the SVD of the 3x3 cross-covariance, with the reflection case turned into a proper
//! rotation).
//!
//! The distance is symmetric, zero for a pose and any rigid motion of it, and in metres.

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// The proper rigid motion `T` minimising `sum_k |a_k - T b_k|^2` (Kabsch). For fewer than
/// three points or collinear points the rotation is one of the minimisers. Returns the
/// identity for empty input.
pub fn kabsch(a: &[Point3<f64>], b: &[Point3<f64>]) -> Isometry3<f64> {
    let n = a.len().min(b.len());
    if n == 0 {
        return Isometry3::identity();
    }
    let ca = a[..n].iter().map(|p| p.coords).sum::<Vector3<f64>>() / n as f64;
    let cb = b[..n].iter().map(|p| p.coords).sum::<Vector3<f64>>() / n as f64;
    let mut h = Matrix3::zeros();
    for k in 0..n {
        h += (b[k].coords - cb) * (a[k].coords - ca).transpose();
    }
    let svd = h.svd(true, true);
    let rot = match (svd.u, svd.v_t) {
        (Some(u), Some(v_t)) => {
            let v = v_t.transpose();
            let d = (v * u.transpose()).determinant().signum();
            let d = if d == 0.0 { 1.0 } else { d };
            v * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * u.transpose()
        }
        _ => Matrix3::identity(),
    };
    let rot = Rotation3::from_matrix_unchecked(rot);
    let t = ca - rot * cb;
    Isometry3::from_parts(
        Translation3::from(t),
        UnitQuaternion::from_rotation_matrix(&rot),
    )
}

/// `D(a, b)` of eq. 2: the mean of `|a_k - T b_k|` over corresponding points, `T` from
/// [`kabsch`]. Metres. Zero for empty input; only the first `min(len)` points are used.
pub fn pose_distance(a: &[Point3<f64>], b: &[Point3<f64>]) -> f64 {
    let n = a.len().min(b.len());
    if n == 0 {
        return 0.0;
    }
    let t = kabsch(a, b);
    a[..n]
        .iter()
        .zip(&b[..n])
        .map(|(p, q)| (p - t * q).norm())
        .sum::<f64>()
        / n as f64
}

/// The symmetric matrix of [`pose_distance`] between all poses (upper triangle computed,
/// mirrored; zero diagonal).
pub fn pose_distance_matrix(poses: &[Vec<Point3<f64>>]) -> Vec<Vec<f64>> {
    let n = poses.len();
    let mut d = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in i + 1..n {
            let v = pose_distance(&poses[i], &poses[j]);
            d[i][j] = v;
            d[j][i] = v;
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud() -> Vec<Point3<f64>> {
        (0..9)
            .map(|i| {
                let t = i as f64;
                Point3::new(t.sin() * 0.4, (t * 1.7).cos() * 0.3, 0.1 * t)
            })
            .collect()
    }

    #[test]
    fn recovers_a_rigid_motion() {
        let a = cloud();
        let t = Isometry3::new(Vector3::new(0.3, -1.0, 2.0), Vector3::new(0.4, -0.9, 1.3));
        let b: Vec<_> = a.iter().map(|p| t * p).collect();
        let k = kabsch(&a, &b);
        for (p, q) in a.iter().zip(&b) {
            assert!((p - k * q).norm() < 1e-9);
        }
        assert!(pose_distance(&a, &b) < 1e-9);
    }

    #[test]
    fn never_reflects() {
        // b is a mirror image of a: the best proper rotation leaves a residual.
        let a = cloud();
        let b: Vec<_> = a.iter().map(|p| Point3::new(-p.x, p.y, p.z)).collect();
        let k = kabsch(&a, &b);
        assert!((k.rotation.to_rotation_matrix().matrix().determinant() - 1.0).abs() < 1e-9);
        assert!(pose_distance(&a, &b) > 0.01);
    }

    #[test]
    fn translation_only_gives_the_mean_offset_residual() {
        // Two points 1 m apart, the second pose with them 3 m apart on the same line:
        // best alignment centres them, each point is 1 m off.
        let a = [Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 0.0, 0.0)];
        let b = [Point3::new(5.0, 0.0, 0.0), Point3::new(8.0, 0.0, 0.0)];
        assert!((pose_distance(&a, &b) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn matrix_is_symmetric() {
        let a = cloud();
        let b: Vec<_> = a
            .iter()
            .map(|p| p + Vector3::new(p.z * 0.2, 0.0, 0.0))
            .collect();
        let c: Vec<_> = a.iter().map(|p| Point3::new(p.y, p.x * 1.1, p.z)).collect();
        let d = pose_distance_matrix(&[a.clone(), b.clone(), c.clone()]);
        assert_eq!(d[0][1], d[1][0]);
        assert!((pose_distance(&b, &a) - d[0][1]).abs() < 1e-9);
        assert!((pose_distance(&c, &a) - d[0][2]).abs() < 1e-9);
    }
}
