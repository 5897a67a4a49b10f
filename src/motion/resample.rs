//! Resampling a motion to another frame rate.
//!
//! Output frame `k` lies at time `k / fps`; frames run while that time is within the source's
//! last frame time. At each output time the two neighbouring source frames are blended:
//! position channels linearly, and each joint's rotation (when it has three rotation channels)
//! by spherical linear interpolation of quaternions, written back as Euler angles in the
//! joint's declared channel order. Of the equivalent Euler triples the one nearest the linear
//! blend of the neighbours' angles is chosen, so angle tracks stay continuous, and gimbal lock
//! (middle angle at +-90 degrees) keeps the first angle from that blend. Joints with one or two
//! rotation channels blend each angle along its shorter way round. An output time that falls
//! on a source frame (to 1e-9 of a frame) copies that frame exactly.

use nalgebra::{Unit, UnitQuaternion, Vector3};
use rayon::prelude::*;

use super::rotation::{matrix_to_euler, wrap_degrees, Axis};
use super::{Motion, MotionError};
use crate::units::is_positive_finite;

/// Where one joint's channels sit in a frame row.
struct JointChannels {
    /// Row indices of position channels.
    positions: Vec<usize>,
    /// Rotation channels: axis and row index, in file order.
    rotations: Vec<(Axis, usize)>,
}

fn axis_unit(axis: Axis) -> Unit<Vector3<f64>> {
    match axis {
        Axis::X => Vector3::x_axis(),
        Axis::Y => Vector3::y_axis(),
        Axis::Z => Vector3::z_axis(),
    }
}

fn quaternion(row: &[f64], rotations: &[(Axis, usize)]) -> UnitQuaternion<f64> {
    let mut q = UnitQuaternion::identity();
    for &(axis, idx) in rotations {
        q *= UnitQuaternion::from_axis_angle(&axis_unit(axis), row[idx].to_radians());
    }
    q
}

/// Spherical linear interpolation along the shorter arc; never fails.
fn slerp(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>, t: f64) -> UnitQuaternion<f64> {
    let (qa, mut qb) = (a.into_inner(), b.into_inner());
    let mut dot = qa.dot(&qb);
    if dot < 0.0 {
        qb = -qb;
        dot = -dot;
    }
    if dot > 0.9995 {
        return UnitQuaternion::new_normalize(qa * (1.0 - t) + qb * t);
    }
    let theta = dot.clamp(-1.0, 1.0).acos();
    let s = theta.sin();
    let wa = ((1.0 - t) * theta).sin() / s;
    let wb = (t * theta).sin() / s;
    UnitQuaternion::new_normalize(qa * wa + qb * wb)
}

impl Motion {
    /// The motion resampled to `fps` frames per second (see the docs atop `resample.rs`).
    ///
    /// # Errors
    /// [`MotionError::BadRate`] when `fps` is not finite and positive.
    pub fn resample(&self, fps: f64) -> Result<Motion, MotionError> {
        if !is_positive_finite(fps) {
            return Err(MotionError::BadRate { fps });
        }
        let mut layout = Vec::with_capacity(self.skeleton().joints.len());
        let mut next = 0;
        for joint in &self.skeleton().joints {
            let mut jc = JointChannels {
                positions: Vec::new(),
                rotations: Vec::new(),
            };
            for ch in &joint.channels {
                if let Some(axis) = ch.rotation_axis() {
                    jc.rotations.push((axis, next));
                } else {
                    jc.positions.push(next);
                }
                next += 1;
            }
            layout.push(jc);
        }
        let n = self.frame_count();
        let step = self.frame_rate() / fps; // source frames per output frame
        let count = (((n - 1) as f64) / step + 1e-9).floor() as usize + 1;

        let frames: Vec<Vec<f64>> = (0..count)
            .into_par_iter()
            .map(|k| {
                let u = k as f64 * step;
                let i = (u.floor() as usize).min(n - 1);
                let t = u - i as f64;
                if t < 1e-9 || i + 1 >= n {
                    return self.frames()[i].clone();
                }
                if 1.0 - t < 1e-9 {
                    return self.frames()[i + 1].clone();
                }
                let (a, b) = (&self.frames()[i], &self.frames()[i + 1]);
                let mut row = a.clone();
                for jc in &layout {
                    for &p in &jc.positions {
                        row[p] = a[p] + t * (b[p] - a[p]);
                    }
                    let rots = &jc.rotations;
                    let blend = |idx: usize| a[idx] + t * wrap_degrees(b[idx] - a[idx]);
                    let distinct = rots.len() == 3
                        && rots[0].0 != rots[1].0
                        && rots[1].0 != rots[2].0
                        && rots[0].0 != rots[2].0;
                    if distinct {
                        let q = slerp(&quaternion(a, rots), &quaternion(b, rots), t);
                        let m = q.to_rotation_matrix().into_inner();
                        let reference = [blend(rots[0].1), blend(rots[1].1), blend(rots[2].1)];
                        let axes = [rots[0].0, rots[1].0, rots[2].0];
                        let angles = matrix_to_euler(&m, axes, reference);
                        for (&(_, idx), v) in rots.iter().zip(angles) {
                            row[idx] = v;
                        }
                    } else {
                        for &(_, idx) in rots {
                            row[idx] = blend(idx);
                        }
                    }
                }
                row
            })
            .collect();
        let mut out = Motion::new(
            self.skeleton().clone(),
            frames,
            1.0 / fps,
            self.unit(),
            self.up(),
            self.source(),
        )?;
        for w in self.warnings() {
            out = out.with_warning(w.clone());
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::test_motion::root_and_tip;
    use crate::motion::{Channel, UpAxis};
    use nalgebra::Point3;

    fn arm(rows: Vec<Vec<f64>>, frame_time: f64) -> Motion {
        let channels = vec![
            Channel::Xposition,
            Channel::Yposition,
            Channel::Zposition,
            Channel::Zrotation,
            Channel::Xrotation,
            Channel::Yrotation,
        ];
        root_and_tip(channels, Vector3::y(), rows, frame_time, UpAxis::Y, "arm")
    }

    #[test]
    fn midpoint_of_a_single_axis_turn_is_half_the_angle() {
        // 0 -> 90 degrees about file Z; halfway the tip is at 45 degrees
        let m = arm(
            vec![
                vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                vec![2.0, 0.0, 0.0, 90.0, 0.0, 0.0],
            ],
            0.5,
        );
        let r = m.resample(4.0).unwrap();
        assert_eq!(r.frame_count(), 3);
        let p = r.joint_positions(1);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        // root at x = 1; tip offset (0,1,0) turned 45 deg about Z -> (-h, h, 0) in file axes
        let expect = Point3::new(1.0 - h, 0.0, h);
        assert!((p[1] - expect).norm() < 1e-12, "{p:?}");
        assert!((r.frames()[1][3] - 45.0).abs() < 1e-9);
    }

    #[test]
    fn wraps_across_180_the_short_way() {
        let m = arm(
            vec![
                vec![0.0, 0.0, 0.0, 170.0, 0.0, 0.0],
                vec![0.0, 0.0, 0.0, -170.0, 0.0, 0.0],
            ],
            0.5,
        );
        let r = m.resample(4.0).unwrap();
        // halfway is 180 degrees, not 0
        let tip = r.joint_positions(1)[1];
        assert!((tip - Point3::new(0.0, 0.0, -1.0)).norm() < 1e-9, "{tip:?}");
    }

    #[test]
    fn blends_through_gimbal_lock_like_a_quaternion_slerp() {
        // ZXY with the middle (X) angle passing through 90 degrees
        let a = [20.0, 80.0, -30.0];
        let b = [-40.0, 100.0, 50.0];
        let row = |e: [f64; 3]| vec![0.0, 0.0, 0.0, e[0], e[1], e[2]];
        let m = arm(vec![row(a), row(b)], 1.0);
        let r = m.resample(8.0).unwrap();
        assert_eq!(r.frame_count(), 9);
        let q = |e: [f64; 3]| {
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), e[0].to_radians())
                * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), e[1].to_radians())
                * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), e[2].to_radians())
        };
        let (qa, qb) = (q(a), q(b));
        for k in 0..9 {
            let t = k as f64 / 8.0;
            let expect = qa.try_slerp(&qb, t, 1e-12).unwrap();
            let tip = expect * Vector3::new(0.0, 1.0, 0.0);
            let got = r.joint_positions(k)[1];
            let want = Point3::new(tip.x, -tip.z, tip.y);
            assert!((got - want).norm() < 1e-9, "t = {t}: {got:?} vs {want:?}");
            let angles = &r.frames()[k][3..6];
            assert!(angles.iter().all(|v| v.is_finite()));
            // the full rotation, not just the tip, matches
            let got_q = q([angles[0], angles[1], angles[2]]);
            assert!(got_q.angle_to(&expect) < 1e-9, "t = {t}");
        }
    }

    #[test]
    fn rejects_bad_rates() {
        let m = arm(vec![vec![0.0; 6]], 0.5);
        for fps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(m.resample(fps), Err(MotionError::BadRate { .. })));
        }
    }
}
