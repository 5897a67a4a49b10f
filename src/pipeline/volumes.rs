//! Takes of one motion made into motion volumes (Oshita et al.), optionally compared with
//! other takes, in one scene: the takes cut ([`cut_takes`]: ranges, or the repeats of the
//! action found by [`segment_form`]), their key timings chosen ([`resolve_keys`]: given,
//! the jump detector, or the significant points of any form), the takes put on one body
//! ([`onto_body`]: takes of other rigs or people retargeted onto the set's), then the volumes and the
//! comparison ([`volumes_of_takes`]), and for the coach one picture per key timing
//! ([`key_scene`], [`write_key_pictures`]).

use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::mesh::{PartKind, PartSet, Scene};
use crate::motion::{retarget, BodyPart, Motion, RetargetOptions, TargetRig};
use crate::volumes::{
    carry_form_keys, choose_carrier, compare, form_keys, motion_volumes, segment_form,
    takes_from_ranges, Comparison, FormKeyOptions, FormKeys, FormSegmentOptions, KeySource,
    MotionVolumes, Segmentation, VolumeOptions,
};

use super::preview::{write_preview, PreviewOptions};
use super::PipelineError;

/// Where the takes of one long file start and end.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TakeCuts {
    /// The repeats of the motion's action, the carrying part found ([`segment_form`]).
    Segmented,
    /// The repeats of the action of this part ([`segment_form`]).
    SegmentedBy(BodyPart),
    /// Frame ranges, half-open.
    Ranges(Vec<Range<usize>>),
}

/// The takes cut from one long motion, and how.
#[derive(Clone, Debug)]
pub struct CutTakes {
    /// The takes, in time order.
    pub takes: Vec<Motion>,
    /// Their frame ranges in the long motion (half-open).
    pub ranges: Vec<Range<usize>>,
    /// What segmentation found (carrier, form, left-out actions); `None` for given ranges.
    pub segmentation: Option<Segmentation>,
}

/// How the key timings of a set are chosen.
#[derive(Clone, Debug, PartialEq)]
pub enum KeyChoice {
    /// By the form: the jump detector for jumps (carried by the pelvis), else every
    /// significant point of the carrier's motion curve ([`form_keys`]).
    Auto,
    /// This many significant points of the carrier's motion curve ([`form_keys`]).
    Count(usize),
    /// As given (explicit frames or a detector).
    Given(KeySource),
}

/// The key source of a set and, when found by [`form_keys`], what it found.
#[derive(Clone, Debug)]
pub struct ResolvedKeys {
    /// What the volumes use.
    pub source: KeySource,
    /// The part whose motion the keys follow; `None` for given keys.
    pub carrier: Option<BodyPart>,
    /// The significant points and their alignment, for keys found by [`form_keys`].
    pub form: Option<FormKeys>,
}

/// A take as it enters the volumes: put on the set's body, and whether that needed
/// retargeting.
#[derive(Clone, Debug)]
pub struct BodyTake {
    /// The take.
    pub motion: Motion,
    /// Whether it was retargeted onto the set's body (its skeleton differed).
    pub retargeted: bool,
}

/// Motion volumes of a set of takes and, where other takes were compared, the comparison.
#[derive(Clone, Debug)]
pub struct VolumesRun {
    /// The volumes of the takes.
    pub volumes: MotionVolumes,
    /// The comparison of the other takes with them.
    pub comparison: Option<Comparison>,
    /// Per compared take, whether it was retargeted onto the set's body.
    pub retargeted: Vec<bool>,
    /// The volumes' parts, then the comparison's.
    pub scene: Scene,
}

/// The takes of one long `motion`, cut as `cuts` says, with their ranges and what the
/// segmentation found.
///
/// # Errors
/// [`PipelineError::Volumes`] when segmenting finds no repeats or a range is out of the
/// motion.
pub fn cut_takes(motion: &Motion, cuts: &TakeCuts) -> Result<CutTakes, PipelineError> {
    let segment = |part: Option<BodyPart>| {
        segment_form(
            motion,
            &FormSegmentOptions {
                part,
                ..FormSegmentOptions::default()
            },
        )
        .map_err(|cause| PipelineError::Volumes {
            doing: format!("segmenting the repeats of {}", motion.source()),
            cause,
        })
    };
    let segmentation = match cuts {
        TakeCuts::Ranges(_) => None,
        TakeCuts::Segmented => Some(segment(None)?),
        TakeCuts::SegmentedBy(part) => Some(segment(Some(*part))?),
    };
    let ranges = match (cuts, &segmentation) {
        (TakeCuts::Ranges(ranges), _) => ranges.clone(),
        (_, Some(s)) => s.takes.clone(),
        (_, None) => Vec::new(),
    };
    let takes = takes_from_ranges(motion, &ranges).map_err(|cause| PipelineError::Volumes {
        doing: format!("cutting takes from {}", motion.source()),
        cause,
    })?;
    Ok(CutTakes {
        takes,
        ranges,
        segmentation,
    })
}

/// The takes of one long `motion`, cut as `cuts` says.
///
/// # Errors
/// As [`cut_takes`].
pub fn takes_of_one_motion(motion: &Motion, cuts: &TakeCuts) -> Result<Vec<Motion>, PipelineError> {
    cut_takes(motion, cuts).map(|c| c.takes)
}

/// The key timings of `takes` as `choice` says; `carrier` is the part that carries their
/// action (found from the first take when `None`).
///
/// # Errors
/// [`PipelineError::Volumes`] when the carrier cannot be found or the keys cannot be.
pub fn resolve_keys(
    takes: &[Motion],
    carrier: Option<BodyPart>,
    choice: &KeyChoice,
) -> Result<ResolvedKeys, PipelineError> {
    let wrap = |cause| PipelineError::Volumes {
        doing: "finding the key timings".to_owned(),
        cause,
    };
    let count = match choice {
        KeyChoice::Given(source) => {
            return Ok(ResolvedKeys {
                source: source.clone(),
                carrier: None,
                form: None,
            })
        }
        KeyChoice::Auto => None,
        KeyChoice::Count(n) => Some(*n),
    };
    let first = takes
        .first()
        .ok_or_else(|| wrap(crate::volumes::VolumeError::NoTakes))?;
    let part = match carrier {
        Some(p) => p,
        None => choose_carrier(first).map_err(wrap)?,
    };
    if part == BodyPart::Pelvis && count.is_none() {
        return Ok(ResolvedKeys {
            source: KeySource::default(),
            carrier: Some(part),
            form: None,
        });
    }
    let form = form_keys(
        takes,
        &FormKeyOptions {
            count,
            ..FormKeyOptions::new(part)
        },
    )
    .map_err(wrap)?;
    Ok(ResolvedKeys {
        source: KeySource::Explicit(form.frames.clone()),
        carrier: Some(part),
        form: Some(form),
    })
}

/// `takes` put on the body of the set's `reference` take (issue 18, item 3): a take whose
/// skeleton differs from the reference's (other joints, or bones more than a millimetre
/// longer or shorter: another rig or another person) is retargeted onto it
/// ([`crate::motion::retarget`]) and marked `retargeted`; a take of the same skeleton is
/// kept as recorded.
///
/// # Errors
/// [`PipelineError::Retarget`] naming the take that cannot be retargeted (not a human rig).
pub fn onto_body(reference: &Motion, takes: &[Motion]) -> Result<Vec<BodyTake>, PipelineError> {
    let rig = TargetRig::of(reference);
    takes
        .iter()
        .map(|t| {
            if same_body(reference, t) {
                return Ok(BodyTake {
                    motion: t.clone(),
                    retargeted: false,
                });
            }
            let moved = retarget(t, &rig, &RetargetOptions::default()).map_err(|cause| {
                PipelineError::Retarget {
                    source_name: t.source().to_string(),
                    cause,
                }
            })?;
            Ok(BodyTake {
                motion: moved.motion,
                retargeted: true,
            })
        })
        .collect()
}

/// Whether two takes share a skeleton: the same joint names in the same order and rest
/// positions within a millimetre of each other (in metres, whatever their units).
fn same_body(a: &Motion, b: &Motion) -> bool {
    let names = |m: &Motion| {
        m.skeleton()
            .joints
            .iter()
            .map(|j| j.name.clone())
            .collect::<Vec<_>>()
    };
    if names(a) != names(b) {
        return false;
    }
    let (ra, rb) = (a.rest_positions(), b.rest_positions());
    let root = |r: &[nalgebra::Point3<f64>], k: usize| r[k] - r[0];
    (0..ra.len()).all(|k| (root(&ra, k) - root(&rb, k)).norm() < 1e-3)
}

/// The key source for `compared` takes that matches the set's `keys`: keys found by
/// [`form_keys`] are the reference take's carried to each compared take
/// ([`carry_form_keys`]); a detector is used as it is; explicit frames are the caller's.
///
/// # Errors
/// [`PipelineError::Volumes`] when the keys cannot be carried (a part missing, a take too
/// short).
pub fn compared_keys(
    takes: &[Motion],
    keys: &ResolvedKeys,
    compared: &[Motion],
) -> Result<KeySource, PipelineError> {
    let (Some(form), Some(part)) = (&keys.form, keys.carrier) else {
        return Ok(keys.source.clone());
    };
    let reference = &takes[form.reference];
    let frames = &form.frames[form.reference];
    carry_form_keys(
        reference,
        frames,
        &form.events,
        compared,
        &FormKeyOptions::new(part),
    )
    .map(KeySource::Explicit)
    .map_err(|cause| PipelineError::Volumes {
        doing: "carrying the key timings to the compared takes".to_owned(),
        cause,
    })
}

/// Motion volumes of `takes` with `options`, and their comparison with `compared` (put on
/// the set's body by [`onto_body`]) when it is not empty, in one scene.
///
/// # Errors
/// [`PipelineError::Volumes`] from the volumes or the comparison.
pub fn volumes_of_takes(
    takes: &[Motion],
    compared: &[Motion],
    options: &VolumeOptions,
) -> Result<VolumesRun, PipelineError> {
    volumes_of_takes_keyed(takes, compared, options, None)
}

/// [`volumes_of_takes`] with the compared takes keyed by `compared_keys` (see
/// [`compared_keys`]) instead of `options.keys`.
///
/// # Errors
/// As [`volumes_of_takes`].
pub fn volumes_of_takes_keyed(
    takes: &[Motion],
    compared: &[Motion],
    options: &VolumeOptions,
    compared_keys: Option<&KeySource>,
) -> Result<VolumesRun, PipelineError> {
    let volumes = motion_volumes(takes, options).map_err(|cause| PipelineError::Volumes {
        doing: "motion volumes".to_owned(),
        cause,
    })?;
    let mut scene = volumes.scene.clone();
    let (comparison, retargeted) = if compared.is_empty() {
        (None, Vec::new())
    } else {
        let body = onto_body(&takes[0], compared)?;
        let others: Vec<Motion> = body.iter().map(|b| b.motion.clone()).collect();
        let mut keyed = options.clone();
        if let Some(k) = compared_keys {
            keyed.keys = k.clone();
        }
        let c = compare(&volumes, &others, &keyed).map_err(|cause| PipelineError::Volumes {
            doing: "comparison".to_owned(),
            cause,
        })?;
        scene.parts.extend(c.scene.parts.iter().cloned());
        (Some(c), body.iter().map(|b| b.retargeted).collect())
    };
    Ok(VolumesRun {
        volumes,
        comparison,
        retargeted,
        scene,
    })
}

/// The part of a volumes scene that shows key timing `key` (from 0) to a coach: the set's
/// volumes, the keyposes at that key (the set's and the compared takes'), and the compared
/// takes' tubes coloured by how far they leave the volumes (the deviation heat map).
pub fn key_scene(scene: &Scene, key: usize) -> Scene {
    let parts = scene
        .parts
        .iter()
        .filter(|p| match &p.role.kind {
            PartKind::Volume { .. } => p.role.set == PartSet::Reference,
            PartKind::Keypose { key: k, .. } => *k == key,
            PartKind::Tube { .. } => p.role.set == PartSet::Compared,
            _ => false,
        })
        .cloned()
        .collect();
    Scene { parts }
}

/// One picture per key timing of a comparison, beside `output`: `<stem>_key<k>.png` (keys
/// from 1) of [`key_scene`]; none when nothing was compared or the build has no renderer.
///
/// # Errors
/// As [`write_preview`]: a picture that would overwrite an input, or rendering failed.
pub fn write_key_pictures(
    run: &VolumesRun,
    output: &Path,
    inputs: &[&Path],
    options: &PreviewOptions,
) -> Result<Vec<PathBuf>, PipelineError> {
    if run.comparison.is_none() {
        return Ok(Vec::new());
    }
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "volumes".into());
    let mut written = Vec::new();
    for k in 0..run.volumes.keyposes.len() {
        let named = output.with_file_name(format!("{stem}_key{}.glb", k + 1));
        if let Some(p) = write_preview(&key_scene(&run.scene, k), &named, inputs, options)? {
            written.push(p);
        }
    }
    Ok(written)
}
