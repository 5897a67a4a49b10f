//! The pipeline of [`motion_volumes`] (see the [module docs](super)): place the set, choose
//! the keyposes, build each part's results, then the scene.

use rayon::prelude::*;

use crate::motion::Motion;

use super::error::VolumeError;
use super::options::VolumeOptions;
use super::part_volume::{part_volume, sample_phases};
use super::placed_set::{choose_keyposes, place_set};
use super::results::{MotionVolumes, PartVolume};
use super::scene_parts::volume_scene;

/// Builds the motion volumes of a set of takes of one motion form (see the
/// [module docs](super)).
///
/// ```no_run
/// use mosculp::motion::read_bvh;
/// use mosculp::volumes::{motion_volumes, segment_repeats, takes_from_ranges, SegmentOptions, VolumeOptions};
/// let long = read_bvh(std::path::Path::new("01_01.bvh"))?;
/// let ranges = segment_repeats(&long, &SegmentOptions::default())?;
/// let takes = takes_from_ranges(&long, &ranges)?;
/// let v = motion_volumes(&takes, &VolumeOptions::default())?;
/// println!("{} parts in the scene", v.scene.parts.len());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`VolumeError::NoTakes`] for an empty set; [`VolumeError::BadOption`] for bad options;
/// [`VolumeError::BadTake`], [`VolumeError::BadKeys`] and [`VolumeError::Part`] for takes
/// that are too short, whose keys are unusable, or whose skeleton lacks a part;
/// [`VolumeError::GridTooLarge`] when a grid would be too big for the voxel asked for;
/// [`VolumeError::Hull`] when an orientational hull cannot be built.
pub fn motion_volumes(
    takes: &[Motion],
    options: &VolumeOptions,
) -> Result<MotionVolumes, VolumeError> {
    options.validate()?;
    let parts = &options.parts;
    let set = place_set(takes, options, parts, None)?;
    let (keyposes, pose_distances) = choose_keyposes(&set, options);
    let phases = sample_phases(set.keys[0].len(), options.arrows_between_keys);

    let volumes: Vec<PartVolume> = (0..parts.len())
        .into_par_iter()
        .map(|p| part_volume(&set, &keyposes, &phases, p, parts[p], options))
        .collect::<Result<_, _>>()?;

    let scene = volume_scene(&set, &keyposes, &volumes, options)?;
    Ok(MotionVolumes {
        scene,
        take_names: takes.iter().map(|m| m.source().to_string()).collect(),
        keys: set.keys,
        keyposes,
        pose_distances,
        volumes,
        anchor: set.anchor,
        options: options.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::default_motion;
    use crate::volumes::{compare, convex_contains, Alignment, KeySource, Outputs};

    #[test]
    fn options_are_checked() {
        let mut o = VolumeOptions {
            voxel: 0.0,
            ..VolumeOptions::default()
        };
        assert!(matches!(
            o.validate(),
            Err(VolumeError::BadOption { name: "voxel", .. })
        ));
        o.voxel = 0.05;
        o.parts.clear();
        assert!(o.validate().is_err());
        assert!(matches!(
            motion_volumes(&[], &VolumeOptions::default()),
            Err(VolumeError::NoTakes)
        ));
    }

    #[test]
    fn explicit_keys_are_checked() {
        let m = default_motion();
        let takes = [m.clone(), m];
        let n = takes[0].frame_count();
        for (keys, what) in [
            (vec![vec![10, 20]], "count of lists"),
            (vec![vec![10, 20], vec![10]], "count of keys"),
            (vec![vec![10, 20], vec![20, 10]], "order"),
            (vec![vec![10, n], vec![10, 20]], "range"),
        ] {
            let o = VolumeOptions {
                keys: KeySource::Explicit(keys),
                ..VolumeOptions::default()
            };
            assert!(
                matches!(motion_volumes(&takes, &o), Err(VolumeError::BadKeys { .. })),
                "{what}"
            );
        }
    }

    /// A set compared with itself is inside everywhere, at distance 0.
    #[test]
    fn a_set_matches_itself() {
        let base = default_motion();
        let s = 1.0 / base.metres_per_unit();
        // A different start place; the alignment removes it.
        let other = base.map_rows(|row| row[2] += 0.3 * s).unwrap();
        let o = VolumeOptions {
            outputs: Outputs::volumes_only(),
            ..VolumeOptions::default()
        };
        let v = motion_volumes(&[base.clone(), other.clone()], &o).unwrap();
        let c = compare(&v, &[other, base], &o).unwrap();
        for p in &c.report.parts {
            assert!(p.overall.max_distance < 1e-9, "{}: {:?}", p.name, p.overall);
            assert_eq!(p.keys.len(), 3);
        }
        assert!(c.scene.parts.is_empty());
    }

    /// Three takes of the bundled jump, two of them shifted sideways and raised a little:
    /// every sample inside its raw volume (winding number), every hull holding its corners,
    /// every solid closed.
    #[test]
    fn small_set_is_consistent() {
        let base = default_motion();
        let mut takes = vec![base.clone()];
        for (dx, dz) in [(0.08, 0.0), (-0.05, 0.03)] {
            // Root position channels are the first three values of a CMU row (file units).
            let s = 1.0 / base.metres_per_unit();
            let m = base
                .map_rows(|row| {
                    row[0] += dx * s;
                    row[1] += dz * s;
                })
                .unwrap();
            takes.push(m);
        }
        let o = VolumeOptions {
            alignment: Alignment::None,
            ..VolumeOptions::default()
        };
        let v = motion_volumes(&takes, &o).unwrap();
        assert_eq!(v.keyposes.len(), 3);
        for c in &v.keyposes {
            assert_eq!(c.secondary.len(), 2);
        }
        for pv in &v.volumes {
            assert!(
                pv.raw_mesh.is_watertight() && pv.raw_mesh.is_outward(),
                "{}",
                pv.part
            );
            for (t, traj) in pv.trajectories.iter().enumerate() {
                for (f, p) in traj.iter().enumerate().step_by(7) {
                    let w = crate::mesh::winding_number(&pv.raw_mesh, p);
                    assert!(w > 0.5, "{} take {t} frame {f}: {w}", pv.part);
                }
            }
            for h in &pv.hulls {
                for c in h.corners.iter().flatten() {
                    assert!(convex_contains(&h.mesh, c, 1e-9));
                }
            }
        }
        for part in &v.scene.parts {
            assert!(part.mesh.is_watertight(), "{}", part.name);
            assert!(part.mesh.is_outward(), "{}", part.name);
        }
    }
}
