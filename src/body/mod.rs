//! The body surface used to sweep: limbs as round cones from the skeleton, and MoSculp's
//! surface contours (the skeleton projected onto the back surface of each limb).
//!
//! Imports `motion` and `mesh` (the ground floor).

mod contour;
mod limb_model;
mod round_cone;

pub use contour::{back_contour, view_direction};
pub use limb_model::{
    default_radius_ratios, BodyModel, BodyOptions, Limb, LimbLabel, RadiusRatios,
};
pub use round_cone::RoundCone;
