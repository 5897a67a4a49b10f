//! Takes of one motion made into motion volumes (Oshita et al.), optionally compared with
//! other takes, in one scene.

use std::ops::Range;

use crate::mesh::Scene;
use crate::motion::Motion;
use crate::volumes::{
    compare, motion_volumes, segment_repeats, takes_from_ranges, Comparison, MotionVolumes,
    SegmentOptions, VolumeOptions,
};

use super::PipelineError;

/// Where the takes of one long file start and end.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TakeCuts {
    /// Found by segmenting the repeats of the motion ([`segment_repeats`], default options).
    Segmented,
    /// Frame ranges, half-open.
    Ranges(Vec<Range<usize>>),
}

/// Motion volumes of a set of takes and, where other takes were compared, the comparison.
#[derive(Clone, Debug)]
pub struct VolumesRun {
    /// The volumes of the takes.
    pub volumes: MotionVolumes,
    /// The comparison of the other takes with them.
    pub comparison: Option<Comparison>,
    /// The volumes' parts, then the comparison's.
    pub scene: Scene,
}

/// The takes of one long `motion`, cut as `cuts` says.
///
/// # Errors
/// [`PipelineError::Volumes`] when segmenting finds no repeats or a range is out of the
/// motion.
pub fn takes_of_one_motion(motion: &Motion, cuts: &TakeCuts) -> Result<Vec<Motion>, PipelineError> {
    let ranges = match cuts {
        TakeCuts::Ranges(ranges) => ranges.clone(),
        TakeCuts::Segmented => {
            segment_repeats(motion, &SegmentOptions::default()).map_err(|cause| {
                PipelineError::Volumes {
                    doing: format!("segmenting the repeats of {}", motion.source()),
                    cause,
                }
            })?
        }
    };
    takes_from_ranges(motion, &ranges).map_err(|cause| PipelineError::Volumes {
        doing: format!("cutting takes from {}", motion.source()),
        cause,
    })
}

/// Motion volumes of `takes` with `options`, and their comparison with `compared` when it
/// is not empty, in one scene.
///
/// # Errors
/// [`PipelineError::Volumes`] from the volumes or the comparison.
pub fn volumes_of_takes(
    takes: &[Motion],
    compared: &[Motion],
    options: &VolumeOptions,
) -> Result<VolumesRun, PipelineError> {
    let volumes = motion_volumes(takes, options).map_err(|cause| PipelineError::Volumes {
        doing: "motion volumes".to_owned(),
        cause,
    })?;
    let mut scene = volumes.scene.clone();
    let comparison = if compared.is_empty() {
        None
    } else {
        let c = compare(&volumes, compared, options).map_err(|cause| PipelineError::Volumes {
            doing: "comparison".to_owned(),
            cause,
        })?;
        scene.parts.extend(c.scene.parts.iter().cloned());
        Some(c)
    };
    Ok(VolumesRun {
        volumes,
        comparison,
        scene,
    })
}
