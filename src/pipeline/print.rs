//! A motion made into a print job, and any scene prepared for a printer.
//!
//! A sculpture made for a printer differs from one made to look at: no limb thinner than the
//! printer's wall at the print's scale, no gap or neck narrower than two walls (closed by a
//! ball of the printer's wall; [`PrintOptions::keep_gaps`] keeps them), and meshed unsmoothed
//! (the field is a true distance field, so its surface is accurate to the voxel already,
//! while smoothing can fold the two sides of a narrow gap through each other, which then
//! costs a slow repair and leaves slivers to thicken). Preparation then has little to
//! thicken.

use crate::fab::{
    min_life_radius, prepare_with, wall_life_length, PrepareOptions, PrintJob, Profile,
};
use crate::mesh::{Scene, Smoothing};
use crate::motion::Motion;
use crate::sculpt::{sculpt_with, sculpture_bounds, SculptOptions, Sculpture};

use super::PipelineError;

/// How a motion is made into a print job.
#[derive(Clone, Debug)]
pub struct PrintOptions {
    /// The sculpture. Default: [`SculptOptions::default`] but unsmoothed ([`Smoothing::None`]; see the
    /// module doc). Its `min_radius` is raised to the printer's and its `closing_radius` set
    /// by [`sculpt_for_print`].
    pub sculpture: SculptOptions,
    /// Scale, base and orientation on the printer. Default [`PrepareOptions::default`].
    pub prepare: PrepareOptions,
    /// Keep the sculpture's gaps and necks narrower than two printer walls instead of closing
    /// them. Default `false`.
    pub keep_gaps: bool,
}

impl Default for PrintOptions {
    fn default() -> Self {
        PrintOptions {
            sculpture: SculptOptions {
                smoothing: Smoothing::None,
                ..SculptOptions::default()
            },
            prepare: PrepareOptions::default(),
            keep_gaps: false,
        }
    }
}

/// A sculpture made for a printer, with what was done for it (for the print report).
#[derive(Clone, Debug)]
pub struct SculptureForPrint {
    /// The sculpture.
    pub sculpture: Sculpture,
    /// Notes for the print report, e.g. the gaps closed.
    pub notes: Vec<String>,
}

/// Sculpts `motion` for `profile`: [`PrintOptions::sculpture`] with its limbs no thinner
/// than the printer's wall at the print's scale and, unless [`PrintOptions::keep_gaps`], its
/// gaps and necks under two walls closed.
///
/// # Errors
/// [`PipelineError::Sculpt`] when the sculptor refuses the motion or the options.
pub fn sculpt_for_print(
    motion: &Motion,
    profile: &Profile,
    options: &PrintOptions,
) -> Result<SculptureForPrint, PipelineError> {
    let sculpt_error = |cause| PipelineError::Sculpt {
        source_name: motion.source().to_string(),
        cause,
    };
    let mut sculpting = options.sculpture.clone();
    let size = sculpture_bounds(motion, &sculpting)
        .map_err(sculpt_error)?
        .size();
    let min_radius = min_life_radius(&size, profile, &options.prepare);
    sculpting.min_radius = Some(
        sculpting
            .min_radius
            .map_or(min_radius, |r| r.max(min_radius)),
    );
    let mut notes = Vec::new();
    if !options.keep_gaps {
        sculpting.closing_radius = Some(wall_life_length(&size, profile, &options.prepare));
        notes.push(format!(
            "sculpted with gaps and necks under {:.1} mm closed (--keep-gaps keeps them)",
            2.0 * profile.min_wall_mm * options.prepare.wall_margin
        ));
    }
    let sculpture = sculpt_with(motion, &sculpting).map_err(sculpt_error)?;
    notes.splice(0..0, sculpture.notes.iter().cloned());
    Ok(SculptureForPrint { sculpture, notes })
}

/// Prepares `scene` (metres) for `profile`; `source` names the input in errors.
///
/// # Errors
/// [`PipelineError::Prepare`] with the preparation's error.
pub fn prepare_scene(
    scene: &Scene,
    source: &str,
    profile: &Profile,
    options: &PrepareOptions,
) -> Result<PrintJob, PipelineError> {
    prepare_with(scene, profile, options).map_err(|cause| PipelineError::Prepare {
        source_name: source.to_owned(),
        printer: profile.name.clone(),
        cause,
    })
}

/// `motion` as a print job for `profile`: [`sculpt_for_print`], then [`prepare_scene`], the
/// sculpting notes first in the report.
///
/// # Errors
/// The first stage's [`PipelineError`].
pub fn print_motion(
    motion: &Motion,
    profile: &Profile,
    options: &PrintOptions,
) -> Result<PrintJob, PipelineError> {
    let made = sculpt_for_print(motion, profile, options)?;
    let mut job = prepare_scene(
        &made.sculpture.scene,
        motion.source(),
        profile,
        &options.prepare,
    )?;
    job.report.notes.splice(0..0, made.notes);
    Ok(job)
}
