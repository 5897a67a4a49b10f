//! The body surface used to sweep: limbs as round cones from the skeleton, and MoSculp's
//! surface contours (the skeleton projected onto the back surface of each limb); and the
//! human body ([`human`]: the MakeHuman mesh, shaped, skinned and fitted to a skeleton).
//!
//! Imports `motion` and `mesh` only.

mod contour;
pub mod human;
mod limb_model;
mod round_cone;

pub use contour::{back_contour, view_direction};
pub use limb_model::{
    default_radius_ratios, BodyModel, BodyOptions, Limb, LimbLabel, RadiusRatios,
};
pub use round_cone::RoundCone;
