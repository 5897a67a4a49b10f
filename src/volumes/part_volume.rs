//! One body part's results: its spatial volume, centre trajectory and the orientational
//! hulls at the sample phases.

use nalgebra::Point3;

use crate::mesh::Mesh;
use crate::motion::BodyPart;

use super::error::VolumeError;
use super::flat_arrow::{arrow_corners, convex_hull_mesh};
use super::keypose_select::KeyposeChoice;
use super::options::VolumeOptions;
use super::placed_set::PlacedSet;
use super::results::{OrientationHull, PartVolume};
use super::scene_parts::part_label;
use super::solids::spatial_volume;

/// Phases of the arrow and hull samples for `key_count` keys (see [`VolumeOptions`]).
pub(crate) fn sample_phases(key_count: usize, between: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for j in 0..=key_count {
        if j > 0 {
            out.push(j as f64);
        }
        for i in 1..=between {
            out.push(j as f64 + i as f64 / (between + 1) as f64);
        }
    }
    out
}

/// Spatial volume, centre trajectory and orientational hulls of part number `p`.
pub(crate) fn part_volume(
    set: &PlacedSet,
    keyposes: &[KeyposeChoice],
    phases: &[f64],
    p: usize,
    part: BodyPart,
    options: &VolumeOptions,
) -> Result<PartVolume, VolumeError> {
    let tracks = &set.tracks;
    let trajectories: Vec<Vec<Point3<f64>>> = tracks.iter().map(|t| t.points[p].clone()).collect();
    let (raw_mesh, mesh) = if options.outputs.volumes {
        spatial_volume(
            &trajectories,
            options.radius,
            options.voxel,
            &options.smoothing,
            &format!("{} volume", part_label(part)),
        )?
    } else {
        (Mesh::default(), Mesh::default())
    };
    // Centre trajectory: least summed distance to the primary keyposes' part points.
    let centre_costs: Vec<f64> = tracks
        .iter()
        .map(|t| {
            keyposes
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    let prim = &tracks[c.primary];
                    (t.points[p][t.keys[k]] - prim.points[p][prim.keys[k]]).norm()
                })
                .sum()
        })
        .collect();
    let centre_take = centre_costs
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |(bi, bv), (i, &v)| {
                if v < bv {
                    (i, v)
                } else {
                    (bi, bv)
                }
            },
        )
        .0;
    let centre = &tracks[centre_take];
    let want_hulls = options.outputs.hulls;
    let hulls = phases
        .iter()
        .enumerate()
        .map(|(s, &u)| {
            let (point, rot) = centre.part_at(p, centre.frame_at(u));
            let corners: Vec<[Point3<f64>; 8]> = tracks
                .iter()
                .map(|t| {
                    let (_, r) = t.part_at(p, t.frame_at(u));
                    arrow_corners(&point, &r, &t.forward, &t.up, &options.arrow)
                })
                .collect();
            let hull_err = |message: String| VolumeError::Hull {
                part,
                sample: s,
                message,
            };
            let own = arrow_corners(&point, &rot, &centre.forward, &centre.up, &options.arrow);
            let arrow = convex_hull_mesh(&own).map_err(hull_err)?;
            let mesh = if want_hulls {
                let all: Vec<Point3<f64>> = corners.iter().flatten().copied().collect();
                convex_hull_mesh(&all).map_err(hull_err)?
            } else {
                Mesh::default()
            };
            Ok(OrientationHull {
                phase: u,
                point,
                corners,
                arrow,
                mesh,
            })
        })
        .collect::<Result<Vec<_>, VolumeError>>()?;
    Ok(PartVolume {
        part,
        trajectories,
        raw_mesh,
        mesh,
        centre_take,
        centre_costs,
        hulls,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_phases_hit_every_key() {
        assert_eq!(sample_phases(3, 1), vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]);
        assert_eq!(sample_phases(2, 0), vec![1.0, 2.0]);
    }
}
