//! Print preparation: printer profiles, boolean union of a scene into one solid, scaling and
//! placing it on the tray, minimum wall thickness, connecting floating parts, and the checks
//! of the print report.
//!
//! A [`crate::mesh::Scene`] comes in in world **metres**; a [`PrintJob`] goes out in
//! **millimetres** (see the crate conventions): every length here carries its unit in its
//! name (`_mm`), and the job's solid is `solid_mm`.
//!
//! The pipeline ([`prepare`] / [`prepare_with`]):
//! 1. every part is imported into the boolean engine (`manifold-rust`); non-manifold or
//!    self-intersecting parts are rebuilt from their winding numbers, open ones rejected;
//! 2. the parts are united as a balanced tree, in parallel ([`union_parts`]), and enclosed
//!    cavities (inner shells) are filled, so they are neither thin walls nor floating pieces;
//! 3. oriented ([`Orient`]) and scaled: an explicit `height_mm` or `scale`, or by default a
//!    longest side of 150 mm reduced to fit the tray ([`min_life_radius`] and
//!    [`wall_life_length`] tell a sculptor beforehand how thick to make things, and which
//!    gaps to close, for that scale);
//! 4. walls thinner than the profile's minimum are found by inward ray casts
//!    ([`measure_wall_thickness`]) and their medial surface is dilated to the minimum, in
//!    rounds that re-measure only the surface the last round changed;
//! 5. floating components are joined along a minimum spanning tree of struts, or with posts
//!    down to a base ([`Base`]);
//! 6. the solid is placed on the tray (`min z = 0`, centred), tiny boolean triangles are
//!    collapsed, and it is checked ([`check`]); each step's time goes into the report.
//!
//! Files: `profile.rs` (printer profiles), `manifold_io.rs` (engine bridge),
//! `union_parts.rs`, `orient_place.rs`, `print_scale.rs`, `wall_thickness.rs`,
//! `thicken_walls.rs`, `walls_after_change.rs`, `connect_parts.rs`, `tiny_triangles.rs`,
//! `self_intersections.rs`,
//! `check.rs` (report), `prepare.rs` (pipeline), `prepare_options.rs` (its options),
//! `inner_shells.rs`, `spatial_groups.rs`, `error.rs`.

mod check;
mod connect_parts;
mod error;
mod inner_shells;
mod manifold_io;
mod orient_place;
mod prepare;
mod prepare_options;
mod print_scale;
mod profile;
mod self_intersections;
mod spatial_groups;
mod thicken_walls;
mod tiny_triangles;
mod union_parts;
mod wall_thickness;
mod walls_after_change;

/// Millimetres per metre: scene geometry is in metres, print jobs in millimetres (the one
/// factor, [`crate::units::MM_PER_M`]).
pub use crate::units::MM_PER_M;
pub use check::{check, check_mesh_mm, Check, PrintReport, StageTime, DEGENERATE_AREA_MM2};
pub use error::PrepareError;
pub use orient_place::Orient;
pub use prepare::{prepare, prepare_with, PrintJob};
pub use prepare_options::{Base, PrepareOptions};
pub use print_scale::{min_life_radius, wall_life_length};
pub use profile::{ColourCapability, FileFormat, Profile, ProfileError, Technology};
pub use self_intersections::{self_intersections, SelfIntersections};
pub use union_parts::union_parts;
pub use wall_thickness::{measure_wall_thickness, SampleSite, WallThickness};
