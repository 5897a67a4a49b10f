//! Repairs of meshes from elsewhere, as a slicer makes them before printing: duplicates
//! dropped, triangles oriented, holes filled, and for a soup that still encloses nothing, a
//! solid rebuilt from its generalized winding number.
//!
//! Each repair returns what it did, so that a print report can name it ("filled 3 holes
//! (largest 41 edges)", "rebuilt from the winding number at 0.20 mm").
//!
//! Files, one repair each:
//! - `duplicates`: coincident vertices merged, repeated and collapsed triangles dropped
//!   ([`drop_duplicates`]);
//! - `orientation`: triangles turned to agree with their neighbours, shells turned outward
//!   ([`orient`]);
//! - `holes`: boundary loops closed by triangles ([`fill_holes`], [`boundary_loops`]);
//! - `winding_solid`: the solid where the winding number exceeds 1/2
//!   ([`solid_from_winding`]);
//! - `for_print`: all of them in order ([`repair_for_print`], [`repair_topology`],
//!   [`rebuild_from_winding`]).

mod duplicates;
mod for_print;
mod holes;
mod orientation;
mod winding_solid;

pub use duplicates::{drop_duplicates, Duplicates};
pub use for_print::{
    rebuild_from_winding, repair_for_print, repair_topology, Repaired, PRINT_RESOLUTION_MM,
};
pub use holes::{boundary_loops, fill_holes, Holes};
pub use orientation::{orient, orient_consistently, Orientation};
pub use winding_solid::{solid_from_winding, WindingSolid, MAX_EVALUATIONS};
