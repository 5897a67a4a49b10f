//! The human body: the CC0 MakeHuman mesh with its CMU-named `cmu_mb` rig, skin weights and
//! macro morph targets, bundled as `assets/human/makehuman_cmu_mb.bin` (made by
//! `assets/human/make_asset.py` from PyPI `anny` 0.6.2; see `assets/human/SOURCE.md`).
//!
//! - [`HumanModel`]: the parsed asset ([`HumanModel::bundled`], [`HumanModel::parse`]);
//! - [`HumanShape`]: macro parameters (gender, muscle, weight, height, proportions);
//! - [`HumanBody`]: the model at a shape in its rest pose ([`HumanModel::shaped`]), its rig as
//!   a [`Skeleton`](crate::motion::Skeleton) ([`HumanBody::skeleton`]), linear blend skinning
//!   from per-joint world transforms ([`HumanBody::skin_into`]) and per-vertex regions
//!   ([`HumanBody::vertex_parts`]);
//! - [`fit_shape`]: the shape whose bone lengths best match a source skeleton's;
//! - [`HumanModel::drive`]: the fitted body playing any mapped motion ([`DrivenBody`]).
//!
//! Metres, +Z up, the body facing -Y (like a Y-up BVH file mapped to the world). Imports
//! `motion` and `mesh` only.

mod asset;
mod byte_reader;
mod driven;
mod error;
mod fit;
mod model;
mod regions;
mod shape;
mod shaped_body;
mod skeleton;
mod skinning;

pub use asset::{BUNDLED_ASSET, BUNDLED_ASSET_SOURCE};
pub use driven::{DriveError, DrivenBody};
pub use error::HumanError;
pub use fit::{fit_shape, fit_to_motion, part_lengths, source_part_lengths, ShapeFit, FIT_PARTS};
pub use model::{HumanJoint, HumanModel};
pub use shape::HumanShape;
pub use shaped_body::HumanBody;
pub use skeleton::HUMAN_SKELETON_SOURCE;
