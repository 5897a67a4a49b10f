//! Elementary rotations about the file axes and Euler-angle conversions in any of the BVH
//! channel orders, shared by forward kinematics and resampling.
//!
//! Convention: for rotation channels listed `A B C` the local rotation is
//! `R = R_A(a) * R_B(b) * R_C(c)` acting on column vectors (the first channel is outermost).

use nalgebra::Matrix3;

use super::Channel;

/// A coordinate axis of the file frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The file X axis.
    X,
    /// The file Y axis.
    Y,
    /// The file Z axis.
    Z,
}

impl Axis {
    /// Index of the axis: X = 0, Y = 1, Z = 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

impl Channel {
    /// The axis of a rotation channel; `None` for position channels.
    pub fn rotation_axis(self) -> Option<Axis> {
        match self {
            Channel::Xrotation => Some(Axis::X),
            Channel::Yrotation => Some(Axis::Y),
            Channel::Zrotation => Some(Axis::Z),
            _ => None,
        }
    }

    /// The axis of a position channel; `None` for rotation channels.
    pub fn position_axis(self) -> Option<Axis> {
        match self {
            Channel::Xposition => Some(Axis::X),
            Channel::Yposition => Some(Axis::Y),
            Channel::Zposition => Some(Axis::Z),
            _ => None,
        }
    }

    /// The name as BVH writes it ("Xposition", ..., "Zrotation").
    pub fn bvh_name(self) -> &'static str {
        match self {
            Channel::Xposition => "Xposition",
            Channel::Yposition => "Yposition",
            Channel::Zposition => "Zposition",
            Channel::Xrotation => "Xrotation",
            Channel::Yrotation => "Yrotation",
            Channel::Zrotation => "Zrotation",
        }
    }

    /// Parses a BVH channel name, case-insensitively; `None` when it is not one of the six.
    pub fn from_bvh_name(word: &str) -> Option<Channel> {
        const ALL: [Channel; 6] = [
            Channel::Xposition,
            Channel::Yposition,
            Channel::Zposition,
            Channel::Xrotation,
            Channel::Yrotation,
            Channel::Zrotation,
        ];
        ALL.into_iter()
            .find(|c| c.bvh_name().eq_ignore_ascii_case(word))
    }
}

/// Rotation by `radians` about a file axis, right-handed, as a matrix acting on column vectors.
#[inline]
pub fn axis_rotation(axis: Axis, radians: f64) -> Matrix3<f64> {
    let (s, c) = radians.sin_cos();
    match axis {
        Axis::X => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        Axis::Y => Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
        Axis::Z => Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

/// The rotation of a sequence of (axis, degrees) channels: the product of the elementary
/// rotations in the given order (first outermost).
pub fn euler_to_matrix(channels: &[(Axis, f64)]) -> Matrix3<f64> {
    let mut r = Matrix3::identity();
    for &(axis, deg) in channels {
        r *= axis_rotation(axis, deg.to_radians());
    }
    r
}

/// Wraps an angle difference in degrees into `[-180, 180)`.
pub fn wrap_degrees(d: f64) -> f64 {
    (d + 180.0).rem_euclid(360.0) - 180.0
}

/// The angle equal to `angle` modulo 360 degrees that is nearest to `reference`.
fn nearest_turn(angle: f64, reference: f64) -> f64 {
    reference + wrap_degrees(angle - reference)
}

/// Decomposes a rotation matrix into Euler angles (degrees) for three distinct axes
/// `axes = [A, B, C]` so that `R = R_A(a) R_B(b) R_C(c)`.
///
/// Of the two solution families and all 360-degree turns, the one nearest to `reference`
/// (degrees, same order) is returned, which keeps angle tracks continuous. At gimbal lock
/// (middle angle at +-90 degrees, where only a combination of the outer two is determined)
/// the first angle is taken from `reference` and the last solved for.
///
/// # Panics
/// Never for distinct axes; `axes` with repeats are a programming error and give unspecified
/// angles.
pub fn matrix_to_euler(r: &Matrix3<f64>, axes: [Axis; 3], reference: [f64; 3]) -> [f64; 3] {
    let (i, j, k) = (axes[0].index(), axes[1].index(), axes[2].index());
    // +1 for cyclic orders (XYZ, YZX, ZXY), -1 for the others.
    let s = if (j + 3 - i) % 3 == 1 { 1.0 } else { -1.0 };
    let sin_b = (s * r[(i, k)]).clamp(-1.0, 1.0);
    let cos_b = (r[(i, i)].powi(2) + r[(i, j)].powi(2)).sqrt();
    let b = sin_b.atan2(cos_b);

    let solve_c = |a_deg: f64, b_deg: f64| -> f64 {
        // R_C(c) = R_B(b)^T R_A(a)^T R
        let m = axis_rotation(axes[1], b_deg.to_radians()).transpose()
            * axis_rotation(axes[0], a_deg.to_radians()).transpose()
            * r;
        let p = (k + 1) % 3;
        let q = (k + 2) % 3;
        m[(q, p)].atan2(m[(p, p)]).to_degrees()
    };

    if cos_b < 1e-9 {
        let a = reference[0];
        let b_deg = b.to_degrees();
        let c = solve_c(a, b_deg);
        return [
            a,
            nearest_turn(b_deg, reference[1]),
            nearest_turn(c, reference[2]),
        ];
    }
    let a = (-s * r[(j, k)]).atan2(r[(k, k)]).to_degrees();
    let b_deg = b.to_degrees();
    let c = solve_c(a, b_deg);
    let first = [
        nearest_turn(a, reference[0]),
        nearest_turn(b_deg, reference[1]),
        nearest_turn(c, reference[2]),
    ];
    let second = [
        nearest_turn(a + 180.0, reference[0]),
        nearest_turn(180.0 - b_deg, reference[1]),
        nearest_turn(c + 180.0, reference[2]),
    ];
    let dist =
        |x: &[f64; 3]| -> f64 { x.iter().zip(&reference).map(|(u, v)| (u - v).powi(2)).sum() };
    if dist(&second) < dist(&first) {
        second
    } else {
        first
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    const ORDERS: [[Axis; 3]; 6] = [
        [Axis::X, Axis::Y, Axis::Z],
        [Axis::X, Axis::Z, Axis::Y],
        [Axis::Y, Axis::X, Axis::Z],
        [Axis::Y, Axis::Z, Axis::X],
        [Axis::Z, Axis::X, Axis::Y],
        [Axis::Z, Axis::Y, Axis::X],
    ];

    fn unit(axis: Axis) -> Vector3<f64> {
        match axis {
            Axis::X => Vector3::x(),
            Axis::Y => Vector3::y(),
            Axis::Z => Vector3::z(),
        }
    }

    #[test]
    fn elementary_rotations_match_axis_angle() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            for deg in [-170.0, -33.0, 0.0, 10.0, 90.0, 123.0] {
                let a = axis_rotation(axis, f64::to_radians(deg));
                let b = Rotation3::from_axis_angle(
                    &nalgebra::Unit::new_normalize(unit(axis)),
                    f64::to_radians(deg),
                );
                assert!((a - b.matrix()).norm() < 1e-12);
            }
        }
        // right-handed: +90 about Z takes X to Y
        let v = axis_rotation(Axis::Z, std::f64::consts::FRAC_PI_2) * Vector3::x();
        assert!((v - Vector3::y()).norm() < 1e-12);
    }

    #[test]
    fn euler_round_trip_every_order() {
        let samples = [
            [10.0, 20.0, 30.0],
            [-120.0, 45.0, 170.0],
            [5.0, -80.0, -60.0],
            [179.0, 1.0, -179.0],
            [0.0, 0.0, 0.0],
        ];
        for axes in ORDERS {
            for angles in samples {
                let ch: Vec<(Axis, f64)> = axes.iter().copied().zip(angles).collect();
                let r = euler_to_matrix(&ch);
                let back = matrix_to_euler(&r, axes, angles);
                for (u, v) in back.iter().zip(angles) {
                    assert!((u - v).abs() < 1e-8, "{axes:?} {angles:?} -> {back:?}");
                }
                // from a far reference the rotation must still be reproduced
                let back = matrix_to_euler(&r, axes, [0.0, 0.0, 0.0]);
                let ch2: Vec<(Axis, f64)> = axes.iter().copied().zip(back).collect();
                assert!((euler_to_matrix(&ch2) - r).norm() < 1e-9);
            }
        }
    }

    #[test]
    fn euler_gimbal_lock_reproduces_the_rotation() {
        for axes in ORDERS {
            for mid in [90.0, -90.0] {
                let angles = [30.0, mid, -20.0];
                let ch: Vec<(Axis, f64)> = axes.iter().copied().zip(angles).collect();
                let r = euler_to_matrix(&ch);
                let back = matrix_to_euler(&r, axes, [30.0, mid, 0.0]);
                let ch2: Vec<(Axis, f64)> = axes.iter().copied().zip(back).collect();
                assert!(
                    (euler_to_matrix(&ch2) - r).norm() < 1e-9,
                    "{axes:?} {back:?}"
                );
                assert!((back[0] - 30.0).abs() < 1e-9);
                assert!(back.iter().all(|x| x.is_finite()));
            }
        }
    }

    #[test]
    fn wraps_degrees() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-190.0), 170.0);
        assert_eq!(wrap_degrees(10.0), 10.0);
        assert_eq!(nearest_turn(-179.0, 179.0), 181.0);
    }
}
