//! One motion in, one sculpture out (MoSculp, seed 000, chapter 3, for skeletal input).
//!
//! The flow: forward kinematics of every frame -> the limb model of the chosen parts ->
//! poses sampled so no joint moves more than a voxel between two of them -> primitives
//! (round cones for the swept style, thick contour strips for the ribbon style) written into
//! one labelled distance field -> closed by a ball, for prints -> marching cubes -> vertex
//! colours from the labels -> Taubin smoothing. Keyframe figures are meshed the same way, one field each.
//!
//! Imports `motion`, `mesh` and `body`.

mod closed_surface_field;
mod colours;
mod error;
mod human_sweep;
mod labelled_field;
mod options;
mod primitive;
mod sculpture;
mod time_samples;

pub use closed_surface_field::ClosedSurface;
pub use colours::{part_colour, time_colour, NEUTRAL};
pub use error::{SculptError, MAX_GRID_SAMPLES};
pub use labelled_field::{Labelled, LabelledField};
pub use options::{ColourMode, SculptOptions, Style, Surface, DEFAULT_VOXELS_ALONG_LONGEST_SIDE};
pub use primitive::{closest_point_on_triangle, PreparedCone, Primitive, ThickTriangle};
pub use sculpture::{sculpt, sculpt_with, sculpture_bounds, Sculpture};
pub use time_samples::{sample_poses, TimeSample};
