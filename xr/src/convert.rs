//! OpenXR stage space (metres, +Y up, -Z forward) to the library's convention (metres, +Z
//! up), the same proper rotation the glTF reader uses: `(x, y, z) -> (x, -z, y)`.
//!
//! A converted pose keeps its local axes in the library's convention too (poses are
//! conjugated, `C * P * C⁻¹`), so a view pose with identity rotation looks along +Y with +Z
//! up, and a hand's motion converts to the same rigid motion of the stage.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// The rotation `C` taking OpenXR stage axes to Z-up axes (+90° about X).
pub fn stage_to_world() -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)
}

/// An OpenXR pose (position, unit quaternion x y z w) in Z-up stage coordinates.
pub fn pose_from_xr(position: [f32; 3], orientation: [f32; 4]) -> Isometry3<f64> {
    let c = stage_to_world();
    let p = Vector3::new(position[0], position[1], position[2]).cast::<f64>();
    let [x, y, z, w] = orientation.map(f64::from);
    let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
    Isometry3::from_parts(Translation3::from(c * p), c * q * c.inverse())
}

/// An OpenXR pose converted by [`pose_from_xr`].
pub fn pose_from_sys(pose: &openxr::Posef) -> Isometry3<f64> {
    let (p, o) = (pose.position, pose.orientation);
    pose_from_xr([p.x, p.y, p.z], [o.x, o.y, o.z, o.w])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_map_like_gltf() {
        let p = pose_from_xr([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0]);
        assert!((p.translation.vector - Vector3::new(1.0, -3.0, 2.0)).norm() < 1e-12);
        // 90 degrees about OpenXR's +Y (up) is 90 degrees about +Z (up) here.
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let r = pose_from_xr([0.0; 3], [0.0, h, 0.0, h]);
        let want = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        assert!(r.rotation.angle_to(&want) < 1e-6);
    }
}
