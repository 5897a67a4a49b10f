//! The parts of the scene of [`motion_volumes`](super::motion_volumes): names (counting
//! from 1), colours and roles of the volumes, keyposes, tubes, arrow sets and hull sets.

use rayon::prelude::*;

use crate::mesh::{Mesh, Part, PartKind, PartRole, Scene};
use crate::motion::BodyPart;

use super::colours;
use super::error::VolumeError;
use super::keypose_select::KeyposeChoice;
use super::options::VolumeOptions;
use super::placed_set::PlacedSet;
use super::results::{OrientationHull, PartVolume};
use super::solids::{stick_figure, tube};

/// Human name of a part in scene names ("chest" for the torso, as in the paper).
pub(crate) fn part_label(part: BodyPart) -> &'static str {
    if part == BodyPart::Torso {
        "chest"
    } else {
        part.name()
    }
}

/// The slug of a body part, as roles name it.
fn slug(part: BodyPart) -> String {
    part.slug().to_owned()
}

/// Whether a set of orientational meshes is wanted, its name, which mesh of each sample,
/// its alpha and its kind of part (see [`hull_set`]).
type HullSet = (
    bool,
    &'static str,
    fn(&OrientationHull) -> &Mesh,
    f32,
    fn(String) -> PartKind,
);

/// The scene: volumes, then keyposes (key by key, primary first), tubes, arrow sets and
/// hull sets, each kind as [`VolumeOptions::outputs`] asks.
///
/// # Errors
/// As [`stick_figure`] and [`tube`].
pub(crate) fn volume_scene(
    set: &PlacedSet,
    keyposes: &[KeyposeChoice],
    volumes: &[PartVolume],
    options: &VolumeOptions,
) -> Result<Scene, VolumeError> {
    let out = &options.outputs;
    let mut scene = Scene::default();
    if out.volumes {
        for v in volumes {
            scene.parts.push(
                Part::new(
                    format!("volume {}", part_label(v.part)),
                    v.mesh.clone(),
                    colours::part_colour(v.part, 0, 0.45),
                )
                .with_role(PartRole::new(PartKind::Volume { part: slug(v.part) })),
            );
        }
    }
    if out.keyposes {
        scene.parts.extend(keypose_parts(set, keyposes, options)?);
    }
    if out.tubes {
        scene.parts.extend(tube_parts(volumes, options)?);
    }
    let hull_sets: [HullSet; 2] = [
        (
            out.arrows,
            "arrows",
            |h| &h.arrow,
            1.0,
            |part| PartKind::Arrows { part },
        ),
        (
            out.hulls,
            "orientation volumes",
            |h| &h.mesh,
            0.6,
            |part| PartKind::OrientationVolumes { part },
        ),
    ];
    for (wanted, what, mesh_of, alpha, kind) in hull_sets {
        if wanted {
            let sets = volumes
                .iter()
                .map(|v| hull_set(v, what, mesh_of, alpha, kind));
            scene.parts.extend(sets);
        }
    }
    Ok(scene)
}

/// The primary and secondary keyposes of every key, as stick figures.
fn keypose_parts(
    set: &PlacedSet,
    keyposes: &[KeyposeChoice],
    options: &VolumeOptions,
) -> Result<Vec<Part>, VolumeError> {
    let jobs: Vec<(usize, usize, bool)> = keyposes
        .iter()
        .enumerate()
        .flat_map(|(k, c)| {
            std::iter::once((k, c.primary, true))
                .chain(c.secondary.iter().map(move |&s| (k, s, false)))
        })
        .collect();
    jobs.par_iter()
        .map(|&(k, take, primary)| {
            let name = format!(
                "key {} {} take {}",
                k + 1,
                if primary { "primary" } else { "secondary" },
                take + 1
            );
            let t = &set.tracks[take];
            let role = PartRole::new(PartKind::Keypose {
                key: k,
                primary,
                take,
            });
            stick_figure(t, t.keys[k], options, &name)
                .map(|m| Part::new(name, m, colours::pose_colour(0, primary)).with_role(role))
        })
        .collect()
}

/// A tube along every part's centre trajectory.
fn tube_parts(volumes: &[PartVolume], options: &VolumeOptions) -> Result<Vec<Part>, VolumeError> {
    volumes
        .par_iter()
        .map(|v| {
            let name = format!("tube {} take {}", part_label(v.part), v.centre_take + 1);
            let role = PartRole::new(PartKind::Tube {
                part: slug(v.part),
                take: v.centre_take,
            });
            tube(
                &v.trajectories[v.centre_take],
                options.tube_radius,
                options.tube_voxel,
                &name,
            )
            .map(|m| Part::new(name, m, colours::part_colour(v.part, 0, 1.0)).with_role(role))
        })
        .collect()
}

/// One part joining a mesh of each orientational sample of `v` (its arrows, or its hulls),
/// named `<what> <part>`.
fn hull_set(
    v: &PartVolume,
    what: &str,
    mesh_of: fn(&OrientationHull) -> &Mesh,
    alpha: f32,
    kind: fn(String) -> PartKind,
) -> Part {
    let mut m = Mesh::default();
    for h in &v.hulls {
        m.append(mesh_of(h));
    }
    Part::new(
        format!("{what} {}", part_label(v.part)),
        m,
        colours::part_colour(v.part, 0, alpha),
    )
    .with_role(PartRole::new(kind(slug(v.part))))
}
