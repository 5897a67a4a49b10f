//! Rigid poses (unit quaternion and position) and their composition, for spaces and views.

use openxr_sys as sys;

/// A rigid pose: unit quaternion `(x, y, z, w)` and position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pose {
    pub(crate) q: [f32; 4],
    pub(crate) p: [f32; 3],
}

impl Pose {
    pub(crate) const IDENTITY: Pose = Pose {
        q: [0.0, 0.0, 0.0, 1.0],
        p: [0.0; 3],
    };

    pub(crate) fn from_sys(p: &sys::Posef) -> Pose {
        let o = p.orientation;
        Pose {
            q: [o.x, o.y, o.z, o.w],
            p: [p.position.x, p.position.y, p.position.z],
        }
    }

    pub(crate) fn to_sys(self) -> sys::Posef {
        sys::Posef {
            orientation: sys::Quaternionf {
                x: self.q[0],
                y: self.q[1],
                z: self.q[2],
                w: self.q[3],
            },
            position: sys::Vector3f {
                x: self.p[0],
                y: self.p[1],
                z: self.p[2],
            },
        }
    }

    pub(crate) fn rotate(q: [f32; 4], v: [f32; 3]) -> [f32; 3] {
        // v + 2 w (u x v) + 2 u x (u x v)
        let u = [q[0], q[1], q[2]];
        let cross = |a: [f32; 3], b: [f32; 3]| {
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let t = cross(u, v).map(|x| 2.0 * x);
        let ut = cross(u, t);
        [
            v[0] + q[3] * t[0] + ut[0],
            v[1] + q[3] * t[1] + ut[1],
            v[2] + q[3] * t[2] + ut[2],
        ]
    }

    /// `self * other` (other expressed in self's frame).
    pub(crate) fn then(self, other: Pose) -> Pose {
        let (a, b) = (self.q, other.q);
        let q = [
            a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
            a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
            a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
            a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
        ];
        let r = Pose::rotate(a, other.p);
        Pose {
            q,
            p: [self.p[0] + r[0], self.p[1] + r[1], self.p[2] + r[2]],
        }
    }

    pub(crate) fn inverse(self) -> Pose {
        let q = [-self.q[0], -self.q[1], -self.q[2], self.q[3]];
        let p = Pose::rotate(q, self.p).map(|x| -x);
        Pose { q, p }
    }
}

pub(crate) fn pose_of(values: &[f32]) -> Option<Pose> {
    (values.len() >= 7).then(|| {
        let q = [values[3], values[4], values[5], values[6]];
        let n = q.iter().map(|x| x * x).sum::<f32>().sqrt().max(1e-9);
        Pose {
            q: q.map(|x| x / n),
            p: [values[0], values[1], values[2]],
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_inverse_undoes() {
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let p = Pose {
            q: [0.0, h, 0.0, h],
            p: [1.0, 2.0, 3.0],
        };
        let i = p.then(p.inverse());
        assert!(i.p.iter().all(|x| x.abs() < 1e-6));
        assert!((i.q[3].abs() - 1.0).abs() < 1e-6);
    }
}
