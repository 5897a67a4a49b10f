//! Shared helpers for the integration tests.
//!
//! - [`corpus`]: the reference corpus in `reference/corpus` (written by
//!   `reference/generate.py` with trimesh, libigl, manifold3d, scipy, scikit-image and lib3mf):
//!   cases, their inputs read by a plain OBJ / grid / STL reader of the tests' own, and
//!   tolerance checks that say why a tolerance is what it is.
//! - [`facts`]: mesh facts computed here, independently of the crate (edge use, boundary,
//!   orientation, signed volume, generalised winding number), and assertions on them.
//! - [`cli`]: runs the `mosculp` binary in a fresh temporary folder.
//! - [`bvh`]: the BVH fixtures and the CMU clips (skipped, or failed under
//!   `MOSCULP_REQUIRE_CLIENTS=1`, when missing).
//! - [`engine`]: meshes into and out of the boolean engine (manifold-rust).
//! - [`skipping`]: a test skips with a notice where a client is missing, or fails where
//!   `MOSCULP_REQUIRE_CLIENTS=1`.
//! - [`temp`]: files in fresh temporary folders.
//!
//! Small closed meshes (cuboid, coloured cube, tetrahedron, sphere, capsule, cylinder) are the
//! crate's own `mosculp::mesh::shapes`, shared with the unit tests and benches.
//!
//! Each test binary uses a part of this, hence `allow(dead_code)`.
#![allow(dead_code)]

pub mod bvh;
pub mod cli;
pub mod clients;
pub mod corpus;
pub mod engine;
pub mod facts;
pub mod skipping;
pub mod temp;
