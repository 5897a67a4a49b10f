//! Views and framing: where the camera looks from, and how far it stands so the scene fits.
//!
//! Directions are given by an azimuth about +Z and an elevation above the floor plane, in
//! radians. Azimuth 0 looks from the front, the camera on the -Y side (a BVH performer facing
//! the file's +Z faces world -Y); positive azimuth turns the camera towards +X, so
//! `azimuth = pi/2` looks from the +X side. The camera's direction from its target is
//! `(sin az cos el, -cos az cos el, sin el)`; its right is `(cos az, sin az, 0)`, so +Z is up
//! in the picture (and +Y in a top view).
//!
//! Files: `view` (direction and margin as the user gives them, parsed and checked),
//! `projection` (the projection asked for, and a placed camera's matrices), `framing` (how far
//! and where the camera stands so the scene fits), `bounds` (box, centre and radius of a
//! point set).

mod bounds;
mod framing;
mod projection;
mod view;

pub(crate) use bounds::SceneBounds;
pub(crate) use framing::Fit;
pub use projection::{Camera, CameraProjection, Projection};
pub use view::{View, ViewDirection};
