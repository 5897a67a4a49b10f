//! The print's scale (millimetres of print per metre of scene) from its life size, the
//! printer's tray and the preparation options; and, from it, how thick a sculpture must be at
//! life size for its print to meet the printer's minimum wall.
//!
//! [`super::prepare_with`] scales with [`scale_for`]; a caller that makes the geometry (a
//! sculpture) can ask [`min_life_radius`] first and make nothing thinner, so that prepare has
//! little or nothing to thicken.

use super::orient_place::shrink_to_fit;
use super::prepare_options::{base_dims, resolve_base, Base, PrepareOptions};
use super::Profile;
use crate::units;
use nalgebra::Vector3;

/// Extra allowance over the target wall for a surface meshed from a sampled distance field
/// (marching cubes cuts chords across a round limb): 15 %.
const MESHING_ALLOWANCE: f64 = 1.15;

/// The scale (mm per metre) and, when the default size had to shrink to fit the tray, the
/// factor it shrank by.
pub(crate) struct Scale {
    /// Millimetres of print per metre of scene.
    pub mm_per_m: f64,
    /// `Some(f < 1)` when the default longest side was reduced by `f` to fit.
    pub shrunk: Option<f64>,
}

/// The room (mm) the tray leaves for the solid once the base and thickening are allowed for.
pub(crate) fn room(profile: &Profile, options: &PrepareOptions) -> Vector3<f64> {
    let (plate_t, plate_margin) = base_dims(profile);
    let target_wall = profile.min_wall_mm * options.wall_margin;
    let reserve = match resolve_base(options.base, profile) {
        Base::Plate | Base::Disc => Vector3::new(2.0 * plate_margin, 2.0 * plate_margin, plate_t),
        _ => Vector3::from_element(target_wall),
    };
    (profile.tray() - reserve).map(|v| v.max(0.0))
}

/// The scale for a solid whose oriented life-size bounding box is `size_m` (metres): the
/// explicit `scale`, or `height_mm` over the height, or by default a longest side of
/// `longest_side_mm` shrunk to fit the tray's room.
pub(crate) fn scale_for(
    size_m: &Vector3<f64>,
    profile: &Profile,
    options: &PrepareOptions,
) -> Scale {
    if let Some(s) = options.scale {
        return Scale {
            mm_per_m: units::m_to_mm(s),
            shrunk: None,
        };
    }
    if let Some(h) = options.height_mm {
        return Scale {
            mm_per_m: h / size_m.z.max(f64::MIN_POSITIVE),
            shrunk: None,
        };
    }
    let k = if options.keep_size {
        units::m_to_mm(1.0)
    } else {
        options.longest_side_mm / size_m.max().max(f64::MIN_POSITIVE)
    };
    let shrink = shrink_to_fit(&(size_m * k), &room(profile, options));
    Scale {
        mm_per_m: k * shrink,
        shrunk: (shrink < 1.0).then_some(shrink),
    }
}

/// The smallest radius (metres, life size) that a round part of a scene must have for its
/// print on `profile` with `options` to meet the minimum wall, given an upper bound
/// `size_m` (metres) of the scene's bounding box: half the target wall
/// (`min_wall_mm * wall_margin`, plus 15 % for meshing) over the smallest scale the scene
/// can be printed at. With an orientation other than [`super::Orient::AsIs`] the height is
/// not known beforehand, so a `height_mm` is taken over the longest side.
///
/// A sculptor that makes nothing thinner than twice this leaves prepare little to thicken.
pub fn min_life_radius(size_m: &Vector3<f64>, profile: &Profile, options: &PrepareOptions) -> f64 {
    0.5 * MESHING_ALLOWANCE * wall_life_length(size_m, profile, options)
}

/// The target wall (`min_wall_mm * wall_margin`) at life size (metres), over the smallest
/// scale a scene whose bounding box is at most `size_m` (metres) can be printed at with
/// `options` (see [`min_life_radius`]). A sculptor that closes its solid by a ball of this
/// radius leaves no gap, slit or neck that the print would need to thicken.
pub fn wall_life_length(size_m: &Vector3<f64>, profile: &Profile, options: &PrepareOptions) -> f64 {
    let mut bound = *size_m;
    if options.height_mm.is_some() && options.orient != super::Orient::AsIs {
        bound.z = size_m.max();
    }
    let k = scale_for(&bound, profile, options).mm_per_m;
    profile.min_wall_mm * options.wall_margin / k.max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_scale_is_the_longest_side_and_the_radius_follows() {
        let j750 = Profile::builtin("j750").unwrap();
        let o = PrepareOptions::default();
        let size = Vector3::new(1.0, 2.0, 3.0);
        let s = scale_for(&size, &j750, &o);
        assert!((s.mm_per_m - 50.0).abs() < 1e-12);
        assert!(s.shrunk.is_none());
        // 1.0 mm wall x 1.1 margin x 1.15 / 2 at 50 mm per metre.
        let r = min_life_radius(&size, &j750, &o);
        assert!((r - 0.5 * 1.1 * 1.15 / 50.0).abs() < 1e-12, "{r}");
        let wall = wall_life_length(&size, &j750, &o);
        assert!((wall - 1.1 / 50.0).abs() < 1e-12, "{wall}");
        let o = PrepareOptions {
            scale: Some(0.1),
            ..PrepareOptions::default()
        };
        assert!((scale_for(&size, &j750, &o).mm_per_m - 100.0).abs() < 1e-12);
    }
}
