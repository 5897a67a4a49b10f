//! The takes of a set after keys, forward kinematics and placement ([`PlacedSet`]), and
//! the keyposes chosen among them: the first steps shared by
//! [`motion_volumes`](super::motion_volumes) and [`compare()`](super::compare()).

use nalgebra::Point3;
use rayon::prelude::*;

use crate::motion::{BodyPart, Motion};

use super::error::VolumeError;
use super::keypose_select::{select_keyposes, KeyposeChoice};
use super::keys::KeySource;
use super::options::VolumeOptions;
use super::part_track::{self, Alignment, Anchor, TakeTracks};
use super::pose_distance::pose_distance_matrix;

/// The takes of a set after keys and placement.
pub(crate) struct PlacedSet {
    pub tracks: Vec<TakeTracks>,
    pub keys: Vec<Vec<usize>>,
    pub anchor: Anchor,
}

/// Keys, forward kinematics and placement of a set. With `anchor` the takes are placed on
/// it (comparison); without, on the first take's own stance.
pub(crate) fn place_set(
    takes: &[Motion],
    options: &VolumeOptions,
    parts: &[BodyPart],
    anchor: Option<&Anchor>,
) -> Result<PlacedSet, VolumeError> {
    if takes.is_empty() {
        return Err(VolumeError::NoTakes);
    }
    if let KeySource::Explicit(k) = &options.keys {
        if k.len() != takes.len() {
            return Err(VolumeError::BadKeys {
                take: 0,
                source_name: takes[0].source().to_string(),
                message: format!("{} key lists given for {} takes", k.len(), takes.len()),
            });
        }
    }
    let build = |i: usize, a: Option<&Anchor>| {
        part_track::take_tracks(&takes[i], i, parts, &options.keys, a)
    };
    let aligned = options.alignment == Alignment::FirstKey;
    let (anchor, first) = match anchor {
        Some(a) => (*a, None),
        None => {
            let (t, own) = build(0, None)?;
            (own, Some(t))
        }
    };
    let target = aligned.then_some(&anchor);
    let skip = usize::from(first.is_some());
    let rest: Vec<TakeTracks> = (skip..takes.len())
        .into_par_iter()
        .map(|i| build(i, target).map(|(t, _)| t))
        .collect::<Result<_, _>>()?;
    let tracks: Vec<TakeTracks> = first.into_iter().chain(rest).collect();
    let count = tracks[0].keys.len();
    if let Some((i, t)) = tracks
        .iter()
        .enumerate()
        .find(|(_, t)| t.keys.len() != count)
    {
        return Err(VolumeError::BadKeys {
            take: i,
            source_name: takes[i].source().to_string(),
            message: format!("{} keys, but take 0 has {count}", t.keys.len()),
        });
    }
    let keys = tracks.iter().map(|t| t.keys.clone()).collect();
    Ok(PlacedSet {
        tracks,
        keys,
        anchor,
    })
}

/// Keypose choice at every key timing, with the distance matrices.
pub(crate) fn choose_keyposes(
    set: &PlacedSet,
    options: &VolumeOptions,
) -> (Vec<KeyposeChoice>, Vec<Vec<Vec<f64>>>) {
    let key_count = set.keys[0].len();
    (0..key_count)
        .into_par_iter()
        .map(|k| {
            let poses: Vec<Vec<Point3<f64>>> = set
                .tracks
                .iter()
                .map(|t| t.pose_points(t.keys[k]))
                .collect();
            let d = pose_distance_matrix(&poses);
            let choice = select_keyposes(&d, options.secondary_count, options.brute_force_limit)
                .unwrap_or(KeyposeChoice {
                    primary: 0,
                    secondary: Vec::new(),
                    score: 0.0,
                    exact: true,
                });
            (choice, d)
        })
        .unzip()
}
