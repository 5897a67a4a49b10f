//! Motion cues (Bouvier-Zappa, Ostromoukhov and Poulin, NPAR 2007; seed 002): one still
//! picture that explains a skeletal motion, with arrows where parts translate or rotate,
//! noise waves where they jiggle, stroboscopic ghosts, key poses joined by arrows and
//! numbered footsteps.
//!
//! The flow: the motion hierarchy of the mapped skeleton ([`Hierarchy`]) -> a motion curve
//! per node at `gamma` in local and global space ([`MotionCurve`]) -> per node of the chosen
//! level a translation arrow, a rotation arrow, a noise wave or nothing ([`analyse`]) ->
//! ghosts, key poses and footsteps -> view-facing ribbons for a camera ([`CueCamera`]) ->
//! an SVG picture ([`svg`]) or 3D solids for a scene ([`cue_scene`]).
//!
//! Files, one concept each: `hierarchy`, `curves`, `quadratic` (the least-squares arrow
//! curve), `translation_arrows`, `rotation_arrows`, `noise_waves`, `strobe`, `keyposes`,
//! `footsteps`, `ribbons` (view-facing arrow geometry), `camera`, `geometry` (solids),
//! `body_drawing` (the character), `svg`, `options`, `analysis`, `error`.
//!
//! Imports `motion`, `mesh`, `body` and `units`.

mod analysis;
mod body_drawing;
mod camera;
mod curves;
mod error;
mod footsteps;
mod geometry;
mod hierarchy;
mod keyposes;
mod noise_waves;
mod options;
mod quadratic;
mod ribbons;
mod rotation_arrows;
mod strobe;
pub mod svg;
#[cfg(test)]
mod test_rig;
mod translation_arrows;

pub use analysis::{analyse, Cues, NodeCue, NodeVerdict};
pub use body_drawing::{body_mesh, body_outline};
pub use camera::CueCamera;
pub use curves::MotionCurve;
pub use error::CueError;
pub use footsteps::{detect_footsteps, Footprint};
pub use geometry::{cue_scene, foot_colour};
pub use hierarchy::{Hierarchy, SkeletalNode};
pub use keyposes::{choose_key_poses, key_pose_arrows};
pub use noise_waves::NoiseWave;
pub use options::{ChosenParameters, CueOptions, Show};
pub use quadratic::QuadraticArc;
pub use ribbons::{arrow_ribbon, Ribbon};
pub use rotation_arrows::RotationArrow;
pub use strobe::{ghosts, Ghost};
pub use translation_arrows::TranslationArrow;
