//! Repeat segmentation for any motion form ([`segment_form`]): the takes of one long motion
//! are the repeats of the action of one body part, the carrier (found by
//! [`choose_carrier`](super::choose_carrier) or given). Jumps are cut by the pelvis height as before
//! ([`segment_repeats`]), then the rests at either end of each take are left out; other
//! forms are cut into bursts of the carrier's speed ([`action_bursts`]), and of those the
//! largest group of mutual repeats ([`repeat_group`]) are the takes.
//!
//! # One rule for a single take
//!
//! A motion with exactly one action of its carrier gives that action as its one take; with
//! no action, or with several of which no two are alike, it gives
//! [`VolumeError::NoRepeats`].

use std::ops::Range;

use crate::motion::{BodyPart, Motion};

use super::action_bursts::{action_bursts, rest_point, BurstOptions};
use super::carrier::{choose_carrier_in, quantile, CarrierTrack, FormKind};
use super::error::VolumeError;
use super::repeat_motifs::repeat_group;
use super::takes::{segment_repeats, SegmentOptions};

/// Parameters of [`segment_form`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FormSegmentOptions {
    /// The carrying part; `None` (the default) finds it ([`choose_carrier`](super::choose_carrier)).
    pub part: Option<BodyPart>,
    /// How bursts of speed are found (all forms but jumps; for jumps, the rest trimming).
    pub bursts: BurstOptions,
    /// How jumps are found (the pelvis height); its `part` is replaced by the carrier.
    pub jumps: SegmentOptions,
}

/// What [`segment_form`] found in one motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// The part that carries the action.
    pub carrier: BodyPart,
    /// How its action is seen.
    pub kind: FormKind,
    /// The repeats, half-open frame ranges in time order, rests left out.
    pub takes: Vec<Range<usize>>,
    /// Actions of the carrier that are not repeats of the others, left out.
    pub left_out: Vec<Range<usize>>,
}

/// Finds the repeats of one motion's action (see the [module docs](self)).
///
/// # Errors
/// [`VolumeError::NoRepeats`] when there are none; [`VolumeError::Part`] when the skeleton
/// lacks the part (or the pelvis); [`VolumeError::BadOption`] from the jump options.
pub fn segment_form(
    motion: &Motion,
    options: &FormSegmentOptions,
) -> Result<Segmentation, VolumeError> {
    let all = motion.all_joint_positions();
    let fps = motion.frame_rate();
    let carrier = match options.part {
        Some(p) => p,
        None => choose_carrier_in(motion.skeleton(), &all, fps)?,
    };
    let kind = FormKind::of_part(carrier);
    let track = CarrierTrack::from_joints(motion.skeleton(), &all, fps, carrier)?;
    let none = |message: String| VolumeError::NoRepeats {
        source_name: motion.source().to_string(),
        message,
    };
    if kind == FormKind::Jump {
        let jumps = SegmentOptions {
            part: carrier,
            ..options.jumps.clone()
        };
        let takes: Vec<Range<usize>> = segment_repeats(motion, &jumps)?
            .into_iter()
            .map(|r| trim_rests(&track.speed, r, options.bursts.low))
            .collect();
        if takes.is_empty() {
            return Err(none(format!(
                "the {} never rises {:.2} m above its median height",
                carrier, jumps.min_rise
            )));
        }
        return Ok(Segmentation {
            carrier,
            kind,
            takes,
            left_out: Vec::new(),
        });
    }
    let bursts = action_bursts(&track, fps, &options.bursts);
    if bursts.is_empty() {
        return Err(none(format!("the {carrier} does not move")));
    }
    let rest = rest_point(&track.points, &bursts);
    let group = repeat_group(&track, &bursts, &rest);
    if group.len() < 2 && bursts.len() > 1 {
        return Err(none(format!(
            "{} actions of the {carrier}, no two alike",
            bursts.len()
        )));
    }
    let (takes, left_out) = bursts
        .into_iter()
        .enumerate()
        .partition::<Vec<_>, _>(|(i, _)| group.contains(i));
    Ok(Segmentation {
        carrier,
        kind,
        takes: takes.into_iter().map(|(_, r)| r).collect(),
        left_out: left_out.into_iter().map(|(_, r)| r).collect(),
    })
}

/// `take` without the still frames at its ends: those where `speed` is at most `low` times
/// the take's 99 % quantile of speed (the take unchanged when that would leave under 2
/// frames).
fn trim_rests(speed: &[f64], take: Range<usize>, low: f64) -> Range<usize> {
    let floor = low * quantile(&speed[take.clone()], 0.99);
    let mut s = take.start;
    let mut e = take.end;
    while s < e && speed[s] <= floor {
        s += 1;
    }
    while e > s && speed[e - 1] <= floor {
        e -= 1;
    }
    if e >= s + 2 {
        s.saturating_sub(1).max(take.start)..(e + 1).min(take.end)
    } else {
        take
    }
}
