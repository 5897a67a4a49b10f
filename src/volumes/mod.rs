//! Motion volumes of a set of takes of one motion form (Oshita et al., "Visualizing the
//! manifold of human motions"): keyposes at the key timings, spatial and orientational volumes
//! of chosen body parts, centre trajectories, and the comparison of another set (or a single
//! take) against them.
//!
//! # Pipeline ([`motion_volumes`])
//!
//! 1. **Takes and keys.** Takes come as separate motions, or cut from one long motion by
//!    frame ranges ([`takes_from_ranges`], [`parse_take_ranges`]) or by finding the repeats
//!    of an action of any form ([`segment_form`]; jumps by [`segment_repeats`]). Every take
//!    has the same number of key timings, given or detected ([`KeySource`], [`detect_keys`]
//!    for jumps, [`form_keys`] for any form, [`parse_keys`]). Takes are placed by
//!    [`Alignment`] (pelvis and heading matched at the first key by default) and lined up in
//!    time piecewise linearly between their keys (see [`part_track`]'s docs below).
//! 2. **Keyposes** ([`keypose_select`]): at each key, the primary pose (eq. 1) and `m`
//!    secondary poses (eq. 3) from the pose distance of eq. 2 ([`pose_distance()`]: mean
//!    distance of the 16 canonical segments' midpoints after Kabsch alignment).
//! 3. **Spatial volumes** (eq. 4, [`mod@capsule_field`]): all points within `radius` of any
//!    take's trajectory of a part, the trajectory taken as segments between frames, sampled on
//!    a grid of `voxel` spacing, meshed by marching cubes and smoothed ([`Smoothing`]).
//! 4. **Centre trajectory** per part: the take whose part point is nearest (summed over the
//!    keys) to the part point of each key's primary keypose; shown as a tube.
//! 5. **Flat arrows and orientational volumes** ([`flat_arrow`]): at sample phases along the
//!    centre trajectory (every key, and [`VolumeOptions::arrows_between_keys`] between
//!    consecutive keys and before the first and after the last), the centre take's arrow, and
//!    the convex hull of every take's arrow at that phase placed at the centre point.
//! 6. **Output**: a [`Scene`](crate::mesh::Scene) with one [`Part`](crate::mesh::Part) per
//!    volume, keypose, tube, arrow set and hull set, each with its
//!    [`PartRole`](crate::mesh::PartRole), coloured per part and per set ([`colours`]), plus
//!    the structured results.
//!
//! Comparison ([`compare()`]) places another set like the reference, measures each of its
//! samples against the reference volume of the same part, and reports per part and key timing
//! how far outside it goes ([`ComparisonReport`]).
//!
//! # Solids
//!
//! Every mesh in the scene is a closed, edge-manifold, outward solid so that it prints:
//! volumes, tubes and stick figures are unions of capsules meshed by marching cubes from a
//! signed distance field; arrows and hulls are convex hulls. Smoothing keeps the connectivity,
//! so volumes stay watertight; it moves vertices by well under a voxel (the default Taubin
//! smoothing keeps every input sample inside; see [`SMOOTHED_TOLERANCE`]).
//!
//! # Numbering
//!
//! Indices in the structured results (takes, keys, frames) count from 0. Human-readable text
//! (part names in the scene, [`ComparisonReport`]'s `Display`) counts keys and takes from 1.
//!
//! # Part points
//!
//! See [`part_track`] for which joint stands for each part (pelvis: midpoint of the hips;
//! chest ([`BodyPart::Torso`](crate::motion::BodyPart::Torso)): base of the neck; head:
//! middle of the head bone; hands and feet: wrist and ankle) and where its orientation comes from.
//!
//! # Files
//!
//! - `options`: [`VolumeOptions`], [`Outputs`], [`DEFAULT_PARTS`], the smoothing tolerances;
//! - `results`: [`MotionVolumes`], [`PartVolume`], [`OrientationHull`], [`VolumeSummary`];
//! - `pipeline`: [`motion_volumes`]; `placed_set`: keys, kinematics and placement of a set,
//!   and its keyposes; `part_volume`: one part's volume, centre take and hulls;
//!   `scene_parts`: the scene's parts, their names and roles; `solids`: stick figures, tubes
//!   and [`spatial_volume`];
//! - segmentation of any form: [`form_segment`] ([`segment_form`]) from [`carrier`] (the
//!   part that carries the action), [`action_bursts`] (actions between rests),
//!   [`repeat_motifs`] (which actions repeat each other) and [`dtw`];
//! - key timings of any form: [`form_keys`] (significant points aligned by [`dtw`]);
//! - [`takes`], [`keys`], [`part_track`] (with `part_rig`, the joints of a part),
//!   [`pose_distance`](mod@pose_distance), [`keypose_select`],
//!   [`capsule_field`](mod@capsule_field), [`flat_arrow`], [`colours`],
//!   [`compare`](mod@compare); `error`: [`VolumeError`].

pub mod action_bursts;
pub mod capsule_field;
pub mod carrier;
pub mod colours;
pub mod compare;
pub mod dtw;
mod error;
pub mod flat_arrow;
pub mod form_keys;
pub mod form_segment;
pub mod keypose_select;
pub mod keys;
mod options;
mod part_rig;
pub mod part_track;
mod part_volume;
mod pipeline;
mod placed_set;
pub mod pose_distance;
pub mod repeat_motifs;
mod results;
mod scene_parts;
mod solids;
pub mod takes;

pub use crate::mesh::Smoothing;
pub use action_bursts::{action_bursts, BurstOptions, REACH_SLACK};
pub use capsule_field::{capsule_field, capsule_solid, Capsule, MAX_GRID_SAMPLES};
pub use carrier::{choose_carrier, holds_jumps, CarrierTrack, FormKind, CARRIER_CANDIDATES};
pub use compare::{
    compare, Comparison, ComparisonReport, Deviation, PartDeviation, REPORT_THRESHOLD,
};
pub use dtw::{dtw, Warp};
pub use error::VolumeError;
pub use flat_arrow::{arrow_corners, convex_contains, convex_hull_mesh, ArrowSize};
pub use form_keys::{carry_form_keys, form_keys, FormKeyOptions, FormKeys, KeyEvent};
pub use form_segment::{segment_form, FormSegmentOptions, Segmentation};
pub use keypose_select::{select_keyposes, KeyposeChoice, DEFAULT_BRUTE_FORCE_LIMIT};
pub use keys::{detect_keys, parse_keys, Extremum, KeyOptions, KeySource, Signal};
pub use options::{Outputs, VolumeOptions, DEFAULT_PARTS, LAPLACIAN_TOLERANCE, SMOOTHED_TOLERANCE};
pub use part_track::{Alignment, Anchor};
pub use pipeline::motion_volumes;
pub use pose_distance::{kabsch, pose_distance, pose_distance_matrix};
pub use repeat_motifs::{repeat_group, REPEAT_DURATION_RATIO, REPEAT_TOLERANCE};
pub use results::{MotionVolumes, OrientationHull, PartSummary, PartVolume, VolumeSummary};
pub use solids::{spatial_volume, SIMPLIFY_TOLERANCE};
pub use takes::{parse_take_ranges, segment_repeats, takes_from_ranges, SegmentOptions};
