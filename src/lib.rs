//! # mosculp: motion in, sculptures, motion volumes and printable solids out
//!
//! The library is a pipeline of stages, each a module that imports only the ones before it
//! (`ARCHITECTURE.md` in the repository is the map):
//!
//! ```text
//! units (m <-> mm)
//! motion (BVH, forward kinematics, body parts)  mesh (triangle meshes, metrics, marching cubes)
//!        \                                        /
//!         body (limb capsules) -> sculpt (one motion) / volumes (a set of takes)
//!                                   -> fab (print preparation) -> export (STL, 3MF, GLB)
//!                                   -> render (previews)
//! video (feature `video`: frames -> 2D body keypoints, MoSculp's HMM)
//! pipeline: what a run means (motion -> print job, takes -> volumes, previews)
//! ```
//!
//! The `mosculp` command line is a binary of glue over [`pipeline`] (cargo feature `cli`); the
//! library has no command-line types.
//!
//! ## Conventions (stated once, linked from items)
//! - World geometry is in **metres**, time in **seconds**, angles in **radians**.
//! - **+Z is up** inside the library. BVH files (usually Y-up) are converted on read; glTF
//!   (Y-up) is converted on write.
//! - From [`fab`] on, a print job is in **millimetres**, and its type says so.
//! - Signed distance fields are **negative inside**.
//! - Triangles wind **counter-clockwise seen from outside** (outward normals).
//! - Colours are linear RGBA in `[0, 1]`; writers convert to sRGB where a format asks for it.
//! - `f64` throughout the geometry core; `f32` only at the GPU and glTF edges.
#![warn(missing_docs)]

pub mod body;
pub mod cues;
pub mod export;
pub mod fab;
pub mod mesh;
pub mod motion;
pub mod pipeline;
#[cfg(feature = "render")]
pub mod render;
pub mod sculpt;
pub mod units;
#[cfg(feature = "video")]
pub mod video;
pub mod volumes;
