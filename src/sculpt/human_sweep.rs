//! Sculptures of the human body (issue 21, item 5): the CC0 MakeHuman body, shaped to the
//! motion's bone lengths and driven by it ([`HumanModel::drive`]), skinned at poses sampled
//! so that no joint moves more than a voxel between two, and every posed surface written
//! into one labelled field ([`super::LabelledField::add_closed_surfaces`]); the chosen parts are
//! the body's regions of those parts (each skin triangle belongs to the part of its
//! vertices' heaviest joint). Keyframe figures are posed bodies, meshed the same way.

use nalgebra::{Isometry3, Point3};
use rayon::prelude::*;

use super::closed_surface_field::ClosedSurface;
use super::colours::{part_colour, time_colour, NEUTRAL};
use super::options::{ColourMode, SculptOptions, Surface, DEFAULT_VOXELS_ALONG_LONGEST_SIDE};
use super::sculpture::{
    close, figure_frames, figure_part, joint_bounds, labelled_mesh, new_field, parts_label,
    validate, Sculpture,
};
use super::time_samples::sample_poses;
use super::SculptError;
use crate::body::human::{DrivenBody, HumanBody, HumanModel};
use crate::mesh::{Aabb, Part, PartKind, PartRole, Scene};
use crate::motion::{BodyPart, Motion, Pose, RetargetOptions};

/// Poses skinned at once: enough for both cores, few enough to keep memory small (each
/// posed body is about 0.5 MB).
const POSES_PER_BATCH: usize = 32;

/// Sculpts `motion` with the human body (`options.surface` is [`Surface::Human`]).
pub(super) fn sculpt_human(
    motion: &Motion,
    options: &SculptOptions,
) -> Result<Sculpture, SculptError> {
    validate(options)?;
    if motion.frame_count() == 0 {
        return Err(SculptError::EmptyMotion(motion.source().to_string()));
    }
    let shape = match options.surface {
        Surface::Human { shape } => shape,
        Surface::Mannequin => None,
    };
    let driven = HumanModel::bundled()
        .drive(motion, shape, &RetargetOptions::default())
        .map_err(|e| SculptError::Human(e.to_string()))?;
    let prepared = PreparedBody::new(&driven, &options.parts);
    let poses = driven.motion.all_joint_transforms();
    let frames: Vec<Vec<Point3<f64>>> = poses
        .iter()
        .map(|p| {
            p.iter()
                .map(|t| Point3::from(t.translation.vector))
                .collect()
        })
        .collect();
    let all_joints: Vec<usize> = (0..prepared.joint_count).collect();
    let bounds = joint_bounds(&frames, &all_joints, prepared.reach);
    let voxel = options
        .voxel
        .unwrap_or_else(|| bounds.size().max() / DEFAULT_VOXELS_ALONG_LONGEST_SIDE);
    let frame_time = motion.frame_time();
    let duration = (motion.frame_count() - 1) as f64 * frame_time;
    let relative = |t: f64| if duration > 0.0 { t / duration } else { 0.0 };
    let samples = sample_poses(&frames, frame_time, &all_joints, voxel);

    let mut field = new_field(&bounds, voxel, options.closing_radius)?;
    for batch in samples.chunks(POSES_PER_BATCH) {
        let skins: Vec<Vec<Point3<f64>>> = batch
            .par_iter()
            .map(|s| prepared.skin(&pose_at(&poses, s.time / frame_time)))
            .collect();
        let surfaces: Vec<ClosedSurface> = skins
            .iter()
            .zip(batch)
            .map(|(vertices, s)| prepared.surface(vertices, s.time as f32))
            .collect();
        field.add_closed_surfaces(&surfaces, &prepared.kept);
    }
    close(&mut field, options.closing_radius);
    let colour_of = |time: f32, part: u16| match options.colour {
        ColourMode::Time => time_colour(relative(time as f64)),
        ColourMode::Part => part_colour(part as usize),
    };
    let mut scene = Scene::default();
    scene.parts.push(Part {
        name: format!("sculpture ({}, human body)", parts_label(&options.parts)),
        mesh: labelled_mesh(&field, &colour_of, &options.smoothing),
        colour: NEUTRAL,
        role: PartRole::new(PartKind::Sculpture),
    });
    for (k, frame) in figure_frames(motion.frame_count(), options.figures)
        .into_iter()
        .enumerate()
    {
        let time = frame as f64 * frame_time;
        let vertices = prepared.skin(&poses[frame]);
        let figure_bounds = Aabb::from_points(&vertices).expect("the body has vertices");
        let mut figure_field = new_field(&figure_bounds, voxel, options.closing_radius)?;
        figure_field
            .add_closed_surfaces(&[prepared.surface(&vertices, time as f32)], &prepared.kept);
        close(&mut figure_field, options.closing_radius);
        let mesh = labelled_mesh(&figure_field, &colour_of, &options.smoothing);
        scene.parts.push(figure_part(
            k,
            frame,
            time,
            mesh,
            time_colour(relative(time)),
        ));
    }
    Ok(Sculpture {
        scene,
        voxel,
        frames: motion.frame_count(),
        samples: samples.len(),
        notes: driven_notes(&driven),
    })
}

/// The driven body ready to be posed: its skin's triangles and their part labels.
struct PreparedBody<'a> {
    body: &'a HumanBody<'a>,
    /// Per triangle: the body part (as `BodyPart as u16`) of its vertices' heaviest joint.
    triangle_parts: Vec<u16>,
    /// Per part label: whether it was chosen.
    kept: Vec<bool>,
    /// Joints of the body's rig.
    joint_count: usize,
    /// Farthest any skin vertex lies from its heaviest joint at rest, metres: how far the
    /// body reaches beyond its joints' box.
    reach: f64,
}

impl<'a> PreparedBody<'a> {
    fn new(driven: &'a DrivenBody<'a>, parts: &[BodyPart]) -> Self {
        let body = &driven.body;
        let map = body.skeleton().map();
        let vertex_parts = body.vertex_parts(&map);
        let dominant = body.dominant_joints();
        let triangle_parts = body
            .model()
            .triangles()
            .iter()
            .map(|t| {
                // The part most of its corners belong to (the first corner's on a tie);
                // skin with no part (none is expected) counts as the torso.
                let of = |i: u32| vertex_parts[i as usize].unwrap_or(BodyPart::Torso);
                let [a, b, c] = t.map(of);
                let part = if b == c { b } else { a };
                part as u16
            })
            .collect();
        let mut kept = vec![false; BodyPart::ALL.len()];
        for &p in parts {
            kept[p as usize] = true;
        }
        let joints = body.joints();
        let reach = body
            .vertices()
            .iter()
            .zip(&dominant)
            .map(|(v, &j)| (v - joints[j]).norm())
            .fold(0.0, f64::max);
        PreparedBody {
            body,
            triangle_parts,
            kept,
            joint_count: joints.len(),
            reach,
        }
    }

    fn skin(&self, pose: &[Isometry3<f64>]) -> Vec<Point3<f64>> {
        self.body
            .skin(pose)
            .expect("poses come from the body's own rig")
    }

    fn surface<'s>(&'s self, vertices: &'s [Point3<f64>], time: f32) -> ClosedSurface<'s> {
        ClosedSurface {
            vertices,
            triangles: self.body.model().triangles(),
            triangle_parts: &self.triangle_parts,
            time,
        }
    }
}

/// The pose at fractional frame `at`: joint by joint, translation interpolated linearly and
/// rotation spherically between the two frames around it.
fn pose_at(poses: &[Pose], at: f64) -> Pose {
    let last = poses.len() - 1;
    let at = at.clamp(0.0, last as f64);
    let f = (at.floor() as usize).min(last);
    let w = at - f as f64;
    if w < 1e-9 || f == last {
        return poses[f].clone();
    }
    poses[f]
        .iter()
        .zip(&poses[f + 1])
        .map(|(a, b)| a.lerp_slerp(b, w))
        .collect()
}

/// What the sculpture's notes say of the body: its fitted shape and how closely it follows.
fn driven_notes(driven: &DrivenBody) -> Vec<String> {
    let mut notes = Vec::new();
    if let Some(fit) = &driven.fit {
        notes.push(format!(
            "human body shaped to the skeleton's bone lengths (rms difference {:.1} mm over {} parts)",
            crate::units::m_to_mm(fit.rms),
            fit.residuals.len()
        ));
    }
    notes.push(format!(
        "the body's joints follow the motion's within {:.1} mm on average, {:.1} mm at worst",
        crate::units::m_to_mm(driven.report.mean_error_m),
        crate::units::m_to_mm(driven.report.worst_error_m)
    ));
    notes
}
