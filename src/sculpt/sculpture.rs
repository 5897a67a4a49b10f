//! [`sculpt_with`]: the stage's flow (see the module doc of [`crate::sculpt`]), from the
//! motion's frames to the sculpture's scene, and the bounds it will fill.

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::colours::{part_colour, time_colour, NEUTRAL};
use super::labelled_field::{Labelled, LabelledField};
use super::options::{
    ColourMode, SculptOptions, Style, Surface, DEFAULT_VOXELS_ALONG_LONGEST_SIDE,
};
use super::primitive::{PreparedCone, ThickTriangle};
use super::time_samples::{sample_poses, TimeSample};
use super::{SculptError, MAX_GRID_SAMPLES};
use crate::body::{back_contour, view_direction, BodyModel};
use crate::mesh::{Aabb, Mesh, Part, PartKind, PartRole, Scene, Smoothing};
use crate::motion::{BodyPart, JointPositions, MapMethod, Motion};
use crate::units::{is_positive_finite, m_to_mm};

/// A sculpture and the facts of how it was made.
#[derive(Clone, Debug)]
pub struct Sculpture {
    /// The sculpture part first, then one part per keyframe figure.
    pub scene: Scene,
    /// Voxel edge used, metres.
    pub voxel: f64,
    /// Frames of the motion used.
    pub frames: usize,
    /// Limb poses swept, summed over limbs (each limb's still frames skipped, fast ones
    /// filled).
    pub samples: usize,
    /// What people should know of how it was made (e.g. a skeleton that is not a human one,
    /// sculpted as one capsule per bone).
    pub notes: Vec<String>,
}

/// Sculpts `motion` with default options (whole body, swept, coloured by time).
///
/// # Errors
/// See [`sculpt_with`].
pub fn sculpt(motion: &Motion) -> Result<Sculpture, SculptError> {
    sculpt_with(motion, &SculptOptions::default())
}

/// Sculpts `motion` with `options`.
///
/// ```no_run
/// let motion = mosculp::motion::default_motion();
/// let sculpture = mosculp::sculpt::sculpt(&motion).unwrap();
/// assert!(sculpture.scene.parts[0].mesh.is_watertight());
/// ```
///
/// # Errors
/// [`SculptError`] for an empty motion, a part the skeleton lacks, a bad option, or a voxel
/// too small for the sculpture's size.
pub fn sculpt_with(motion: &Motion, options: &SculptOptions) -> Result<Sculpture, SculptError> {
    // The human body needs a human skeleton; any other sweeps one capsule per bone.
    let human = matches!(options.surface, Surface::Human { .. });
    if human && options.style == Style::Swept && motion.skeleton().map().is_complete() {
        return super::human_sweep::sculpt_human(motion, options);
    }
    let Sampled {
        body,
        frames,
        used_joints,
        margin,
        bounds,
    } = sampled(motion, options)?;
    let voxel = options
        .voxel
        .unwrap_or_else(|| bounds.size().max() / DEFAULT_VOXELS_ALONG_LONGEST_SIDE);
    let duration = (motion.frame_count() - 1) as f64 * motion.frame_time();
    let relative = |t: f64| if duration > 0.0 { t / duration } else { 0.0 };
    // Each limb is sampled on its own: a slow torso needs far fewer poses than a fast hand.
    let limb_samples: Vec<Vec<TimeSample>> = body
        .limbs
        .par_iter()
        .map(|limb| sample_poses(&frames, motion.frame_time(), &[limb.start, limb.end], voxel))
        .collect();

    let mut field = new_field(&bounds, voxel, options.closing_radius)?;
    match options.style {
        Style::Swept => {
            let cones: Vec<_> = limb_samples
                .iter()
                .enumerate()
                .flat_map(|(part, samples)| {
                    let limb = &body.limbs[part];
                    samples.iter().map(move |s| Labelled {
                        shape: PreparedCone::new(limb.shape(&s.joints)),
                        time: s.time as f32,
                        part: part as u16,
                    })
                })
                .collect();
            field.add(&cones);
        }
        Style::Ribbon => {
            let thickness = options.ribbon_thickness.unwrap_or(3.0 * voxel);
            let root_path: Vec<_> = frames.iter().map(|f| f[0]).collect();
            let view = view_direction(&root_path, facing(motion, &frames[0]));
            field.add(&ribbon_strips(&body, &limb_samples, &view, thickness));
        }
    }
    close(&mut field, options.closing_radius);
    let colour_of = |time: f32, part: u16| match options.colour {
        ColourMode::Time => time_colour(relative(time as f64)),
        ColourMode::Part => part_colour(body.limbs[part as usize].colour_index()),
    };
    let mut scene = Scene::default();
    let sculpture = labelled_mesh(&field, &colour_of, &options.smoothing);
    scene.parts.push(Part {
        name: if body.is_per_bone() {
            "sculpture (one capsule per bone)".to_owned()
        } else {
            format!("sculpture ({})", parts_label(&options.parts))
        },
        mesh: sculpture,
        colour: NEUTRAL,
        role: PartRole::new(PartKind::Sculpture),
    });

    for (k, frame) in figure_frames(motion.frame_count(), options.figures)
        .into_iter()
        .enumerate()
    {
        let time = frame as f64 * motion.frame_time();
        let cones: Vec<_> = body
            .shapes(&frames[frame])
            .enumerate()
            .map(|(part, cone)| Labelled {
                shape: PreparedCone::new(cone.scaled_radii(options.figure_scale)),
                time: time as f32,
                part: part as u16,
            })
            .collect();
        let figure_bounds = joint_bounds(&frames[frame..=frame], &used_joints, margin);
        let mut figure_field = new_field(&figure_bounds, voxel, options.closing_radius)?;
        figure_field.add(&cones);
        close(&mut figure_field, options.closing_radius);
        let mesh = labelled_mesh(&figure_field, &colour_of, &options.smoothing);
        let colour = time_colour(relative(time));
        scene.parts.push(figure_part(k, frame, time, mesh, colour));
    }
    Ok(Sculpture {
        scene,
        voxel,
        frames: motion.frame_count(),
        samples: limb_samples.iter().map(Vec::len).sum(),
        notes: per_bone_note(motion, &body).into_iter().collect(),
    })
}

/// The box (metres) that [`sculpt_with`] samples for `motion` and `options`:
/// the range of the used joints over all frames grown by the largest limb radius. The
/// sculpture lies inside it (so its size is at most this box's); cheap next to sculpting,
/// for choosing options that depend on the final size (a print's scale).
///
/// # Errors
/// As [`sculpt_with`] for an empty motion, a part the skeleton lacks, or a bad option.
pub fn sculpture_bounds(motion: &Motion, options: &SculptOptions) -> Result<Aabb, SculptError> {
    Ok(sampled(motion, options)?.bounds)
}

/// What [`sculpt_with`] and [`sculpture_bounds`] both start from.
struct Sampled {
    /// The limb model of the options.
    body: BodyModel,
    /// Every frame's joint positions, metres.
    frames: Vec<JointPositions>,
    /// The joints at the ends of the model's bones.
    used_joints: Vec<usize>,
    /// The largest limb radius (times the figure scale, when over 1), metres.
    margin: f64,
    /// The used joints' range over all frames grown by `margin`, metres.
    bounds: Aabb,
}

/// Checks `options` and `motion` and finds the [`Sampled`] box of their sculpture.
fn sampled(motion: &Motion, options: &SculptOptions) -> Result<Sampled, SculptError> {
    validate(options)?;
    if motion.frame_count() == 0 {
        return Err(SculptError::EmptyMotion(motion.source().to_string()));
    }
    let body = body_model(motion, options)?;
    let frames = motion.all_joint_positions();
    let used_joints = used_joints(&body);
    let margin = body.max_radius() * options.figure_scale.max(1.0);
    let bounds = joint_bounds(&frames, &used_joints, margin);
    Ok(Sampled {
        body,
        frames,
        used_joints,
        margin,
        bounds,
    })
}

/// The limb model of `options`, with radii raised to `options.min_radius`.
/// A skeleton that is not a human one, asked for the whole body, gets one capsule per bone.
fn body_model(motion: &Motion, options: &SculptOptions) -> Result<BodyModel, SculptError> {
    let whole_body = options.parts.len() == BodyPart::ALL.len();
    let mut body = match BodyModel::with(motion, &options.parts, &options.body) {
        Ok(body) => body,
        Err(error) => match (whole_body, motion.skeleton().map().method) {
            (true, MapMethod::Names { .. }) => {
                BodyModel::per_bone(motion, &options.body).ok_or(error)?
            }
            _ => return Err(error.into()),
        },
    };
    if let Some(min) = options.min_radius {
        for limb in &mut body.limbs {
            limb.radius_start = limb.radius_start.max(min);
            limb.radius_end = limb.radius_end.max(min);
        }
    }
    Ok(body)
}

/// For a per-bone model: which skeleton it is and why it is not taken for a human one.
fn per_bone_note(motion: &Motion, body: &BodyModel) -> Option<String> {
    if !body.is_per_bone() {
        return None;
    }
    let why = match motion.skeleton().map().method {
        MapMethod::Names { not_human } => not_human,
        MapMethod::Structure { .. } => "its parts were not found".to_owned(),
    };
    Some(format!(
        "{} is not a human skeleton ({why}): sculpted as one capsule per bone ({} bones; \
         `--colour part` colours each after the joint it ends at); the human body and motion volumes need a \
         human skeleton",
        motion.source(),
        body.limbs.len()
    ))
}

/// The joints at the ends of the model's bones.
fn used_joints(body: &BodyModel) -> Vec<usize> {
    body.limbs.iter().flat_map(|l| [l.start, l.end]).collect()
}

pub(super) fn validate(options: &SculptOptions) -> Result<(), SculptError> {
    if options.parts.is_empty() {
        return Err(SculptError::NoParts);
    }
    let positive = |name: &'static str, v: Option<f64>| match v {
        Some(v) if !is_positive_finite(v) => Err(SculptError::BadOption {
            name,
            message: format!("must be a positive length, got {v}"),
        }),
        _ => Ok(()),
    };
    positive("--voxel", options.voxel)?;
    positive("--thickness", options.ribbon_thickness)?;
    positive("figure scale", Some(options.figure_scale))?;
    positive("radius scale", Some(options.body.radius_scale))?;
    positive("minimum radius", options.min_radius)?;
    positive("closing radius", options.closing_radius)?;
    Ok(())
}

/// Bounds of the used joints over `frames`, grown by `margin` metres.
pub(super) fn joint_bounds(frames: &[Vec<Point3<f64>>], joints: &[usize], margin: f64) -> Aabb {
    let mut lo = Point3::from(Vector3::repeat(f64::INFINITY));
    let mut hi = Point3::from(Vector3::repeat(f64::NEG_INFINITY));
    for frame in frames {
        for &j in joints {
            lo = lo.inf(&frame[j]);
            hi = hi.sup(&frame[j]);
        }
    }
    let m = Vector3::repeat(margin);
    Aabb::new(lo - m, hi + m)
}

/// A field covering `bounds` with a margin of three voxels (and the closing radius), so the
/// surface is inside it; exact to a voxel beyond the closing radius, when there is one.
pub(super) fn new_field(
    bounds: &Aabb,
    voxel: f64,
    closing_radius: Option<f64>,
) -> Result<LabelledField, SculptError> {
    let closing = closing_radius.unwrap_or(0.0);
    let margin = Vector3::repeat(3.0 * voxel + closing);
    let origin = bounds.min - margin;
    let size = bounds.size() + 2.0 * margin;
    let dims = [0, 1, 2].map(|a| (size[a] / voxel).ceil() as usize + 1);
    let samples = dims
        .iter()
        .try_fold(1usize, |acc, &d| acc.checked_mul(d))
        .unwrap_or(usize::MAX);
    if samples > MAX_GRID_SAMPLES {
        return Err(SculptError::GridTooLarge {
            voxel_mm: m_to_mm(voxel),
            samples,
            limit: MAX_GRID_SAMPLES,
        });
    }
    Ok(LabelledField::with_band(
        origin,
        voxel,
        dims,
        closing + voxel,
    ))
}

/// Closes `field` by `radius` metres, if given.
pub(super) fn close(field: &mut LabelledField, radius: Option<f64>) {
    if let Some(r) = radius {
        field.close(r);
    }
}

/// Meshes a field, colours its vertices from the labels, and smooths it.
pub(super) fn labelled_mesh(
    field: &LabelledField,
    colour_of: &dyn Fn(f32, u16) -> crate::mesh::Rgba,
    smoothing: &Smoothing,
) -> Mesh {
    let (surface, times, parts) = field.mesh();
    let mut mesh = surface.mesh;
    mesh.colours = Some(
        times
            .iter()
            .zip(&parts)
            .map(|(&t, &p)| colour_of(t, p))
            .collect(),
    );
    smoothing.apply(&mut mesh);
    mesh
}

/// Thick strips joining each limb's back contour at its consecutive samples (two triangles
/// per limb and pair of samples).
fn ribbon_strips(
    body: &BodyModel,
    limb_samples: &[Vec<TimeSample>],
    view: &Vector3<f64>,
    thickness: f64,
) -> Vec<Labelled<ThickTriangle>> {
    let half_thickness = thickness / 2.0;
    let mut strips = Vec::new();
    for (part, (limb, samples)) in body.limbs.iter().zip(limb_samples).enumerate() {
        let contours: Vec<[Point3<f64>; 2]> = samples
            .iter()
            .map(|s| back_contour(&limb.shape(&s.joints), view))
            .collect();
        let part = part as u16;
        if contours.len() == 1 {
            // One pose: the contour itself, as a thin strip.
            let c = contours[0];
            strips.push(Labelled {
                shape: ThickTriangle {
                    corners: [c[0], c[1], c[1]],
                    half_thickness,
                },
                time: 0.0,
                part,
            });
        }
        for (k, pair) in contours.windows(2).enumerate() {
            let time = samples[k].time as f32;
            let (c0, c1) = (pair[0], pair[1]);
            for corners in [[c0[0], c0[1], c1[1]], [c0[0], c1[1], c1[0]]] {
                strips.push(Labelled {
                    shape: ThickTriangle {
                        corners,
                        half_thickness,
                    },
                    time,
                    part,
                });
            }
        }
    }
    strips
}

/// The body's forward direction at one pose, from its hips (left to right, turned about +Z).
fn facing(motion: &Motion, joints: &[Point3<f64>]) -> Option<Vector3<f64>> {
    let pelvis = motion.skeleton().bone(BodyPart::Pelvis).ok()?;
    let right = joints[pelvis.end] - joints[pelvis.start];
    Vector3::z().cross(&right).try_normalize(1e-9)
}

/// The scene part of keyframe figure `k` (from 0): the body at `frame`, `time` seconds in.
pub(super) fn figure_part(
    k: usize,
    frame: usize,
    time: f64,
    mesh: Mesh,
    colour: crate::mesh::Rgba,
) -> Part {
    Part {
        name: format!("figure {} (frame {frame}, {time:.2} s)", k + 1),
        mesh,
        colour,
        role: PartRole::new(PartKind::Figure {
            index: k,
            frame,
            time_s: time,
        }),
    }
}

/// `count` frames evenly spaced over `frame_count`, first and last included.
pub(super) fn figure_frames(frame_count: usize, count: usize) -> Vec<usize> {
    match count {
        0 => Vec::new(),
        1 => vec![frame_count / 2],
        _ => (0..count)
            .map(|k| ((k * (frame_count - 1)) as f64 / (count - 1) as f64).round() as usize)
            .collect(),
    }
}

/// A short label of the selected parts for the sculpture's name.
pub(super) fn parts_label(parts: &[BodyPart]) -> String {
    if parts.len() == BodyPart::ALL.len() {
        "whole body".to_owned()
    } else {
        parts
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}
