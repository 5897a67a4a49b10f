//! The options of print preparation ([`PrepareOptions`], [`Base`]), their check, and what
//! follows from them and the printer alone (the base used, its plate's size): shared by the
//! pipeline (`prepare.rs`) and the scale (`print_scale.rs`).

use super::orient_place::Orient;
use super::{PrepareError, Profile};
use crate::units::is_positive_finite;
use serde::{Deserialize, Serialize};

/// What to put under the sculpture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Base {
    /// No base where the printer does not need one (its profile's `needs_flat_base` is
    /// false), otherwise a [`Base::Plate`] (default). Floating parts are joined by struts
    /// either way.
    #[default]
    Auto,
    /// No base: floating components are joined to the main body by struts.
    None,
    /// A rectangular plate under the footprint; every component gets a post down to it.
    Plate,
    /// A round disc under the footprint; every component gets a post down to it.
    Disc,
}

/// Options of [`super::prepare_with`]; [`Default`] gives the documented defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrepareOptions {
    /// Height of the print after orienting, mm. Default `None`. At most one of `height_mm`
    /// and `scale` may be given.
    pub height_mm: Option<f64>,
    /// Print size as a fraction of life size (`0.1` is 1:10; a metre becomes 100 mm).
    /// Default `None`.
    pub scale: Option<f64>,
    /// Longest side of the print when neither `height_mm` nor `scale` is given, mm; reduced
    /// (with a note) if the tray is smaller. Default 150.
    pub longest_side_mm: f64,
    /// Print at the scene's own size (1:1, a life-size metre is 1000 mm) when neither
    /// `height_mm` nor `scale` is given, instead of at `longest_side_mm`; reduced (with a
    /// note) if the tray is smaller. For a mesh whose file gives its size (STL, 3MF and OBJ
    /// are in millimetres). Default `false`.
    #[serde(default)]
    pub keep_size: bool,
    /// Orientation on the tray. Default [`Orient::AsIs`].
    pub orient: Orient,
    /// Base under the sculpture. Default [`Base::Auto`].
    pub base: Base,
    /// Thicken walls thinner than the profile's `min_wall_mm`. Default `true`.
    pub thicken_walls: bool,
    /// Thin walls are grown to `min_wall_mm * wall_margin` (>= 1), so that they stay above
    /// the minimum after tessellation and printing tolerance. Default 1.1.
    pub wall_margin: f64,
    /// Thickening rounds at most (each re-measures the surface its pieces changed and
    /// dilates what is still thin). Default 5.
    pub max_thicken_rounds: usize,
    /// Join floating components (struts, or posts to a base). Default `true`.
    pub connect_floating: bool,
    /// Diameter of struts and posts, mm. Default `None`: 1.5 x max(min wall, min feature).
    pub strut_diameter_mm: Option<f64>,
}

impl Default for PrepareOptions {
    fn default() -> Self {
        PrepareOptions {
            height_mm: None,
            scale: None,
            longest_side_mm: 150.0,
            keep_size: false,
            orient: Orient::AsIs,
            base: Base::Auto,
            thicken_walls: true,
            wall_margin: 1.1,
            max_thicken_rounds: 5,
            connect_floating: true,
            strut_diameter_mm: None,
        }
    }
}

/// Checks `o`: sizes positive and finite, `wall_margin` at least 1, and at most one of
/// `height_mm` and `scale`.
pub(crate) fn check_options(o: &PrepareOptions) -> Result<(), PrepareError> {
    let positive = |option: &'static str, v: f64| {
        if is_positive_finite(v) {
            Ok(())
        } else {
            Err(PrepareError::InvalidOption {
                option,
                reason: format!("must be positive, got {v}"),
            })
        }
    };
    if o.height_mm.is_some() && o.scale.is_some() {
        return Err(PrepareError::InvalidOption {
            option: "height_mm",
            reason: "and `scale` cannot both be given".into(),
        });
    }
    if let Some(h) = o.height_mm {
        positive("height_mm", h)?;
    }
    if let Some(s) = o.scale {
        positive("scale", s)?;
    }
    positive("longest_side_mm", o.longest_side_mm)?;
    if !(o.wall_margin.is_finite() && o.wall_margin >= 1.0) {
        return Err(PrepareError::InvalidOption {
            option: "wall_margin",
            reason: format!("must be at least 1, got {}", o.wall_margin),
        });
    }
    if let Some(d) = o.strut_diameter_mm {
        positive("strut_diameter_mm", d)?;
    }
    Ok(())
}

/// The base actually used.
pub(crate) fn resolve_base(base: Base, profile: &Profile) -> Base {
    match base {
        Base::Auto if profile.needs_flat_base => Base::Plate,
        Base::Auto => Base::None,
        b => b,
    }
}

/// Plate thickness and margin around the footprint, mm.
pub(crate) fn base_dims(profile: &Profile) -> (f64, f64) {
    (
        (2.0 * profile.min_wall_mm).max(2.0),
        (2.0 * profile.min_wall_mm).max(3.0),
    )
}
