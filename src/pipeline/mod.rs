//! What a run means: the policy between the stages, as plain functions with options structs,
//! so the command line, the benchmarks, the tests and the viewer all make the same thing.
//!
//! - [`print`]: motion -> sculpture made for a printer -> print job (the sculpture's limbs no
//!   thinner than the printer's wall, its gaps closed, unsmoothed), or any scene -> print job.
//! - [`volumes`]: takes of one motion (several files, or one file cut or segmented) ->
//!   motion volumes, optionally compared with other takes, in one scene.
//! - [`preview`]: the picture written beside an output, and the scene of a print job to
//!   show in it.
//!
//! This is the top floor of the library: it imports the stages, none of them imports it.

mod error;
pub mod preview;
pub mod print;
pub mod volumes;

pub use error::PipelineError;
pub use preview::{preview_path, print_preview_scene, write_preview, PreviewOptions};
pub use print::{prepare_scene, print_motion, sculpt_for_print, PrintOptions, SculptureForPrint};
pub use volumes::{
    compared_keys, cut_takes, key_scene, onto_body, resolve_keys, takes_of_one_motion,
    volumes_of_takes, volumes_of_takes_keyed, write_key_pictures, BodyTake, CutTakes, KeyChoice,
    ResolvedKeys, TakeCuts, VolumesRun,
};
