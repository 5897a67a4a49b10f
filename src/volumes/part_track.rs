//! Where a body part is and how it is turned, frame by frame: the point and the orientation
//! joint of each part, the rigid placement that lines takes up, and the piecewise-linear time
//! warp that lines them up at their key timings.
//!
//! # Part points
//!
//! From the part's [`Bone`] (`start`, `end` joints):
//!
//! | part | point | orientation joint |
//! |---|---|---|
//! | pelvis | midpoint of the two hip joints | their nearest common ancestor (the root) |
//! | torso ("chest") | the torso's end (base of the neck) | that joint's parent (upper spine) |
//! | head | midpoint of the head bone | the head joint |
//! | neck | midpoint of the neck bone | the neck's start |
//! | hands, feet and every limb segment | the bone's start (wrist, ankle, elbow...) | the same joint |
//!
//! A part's orientation is the joint's rotation relative to the rest pose in world axes
//! ([`Pose`](crate::motion::Pose)); its forward and up axes are the body's forward and up in
//! the rest pose (a T-stance): up is +Z, left is the horizontal direction from the right hip
//! to the left hip, forward is `left x up`.
//!
//! # Placement
//!
//! With [`Alignment::FirstKey`] every take is turned about +Z and moved horizontally so that
//! at its first key its pelvis point (x, y) and heading (the horizontal right-to-left hip
//! direction) match those of the anchor (the first take of the reference set). Heights are
//! kept.
//!
//! # Time warp
//!
//! A phase `u` in `[0, K + 1]` (for `K` keys) maps to a frame of a take piecewise linearly
//! through the knots `0, key_1, ..., key_K, last frame`: `u = j` is knot `j`. Takes sampled at
//! one phase are therefore at the same moment of the action.

use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::motion::{BodyPart, Bone, Motion, MotionError};

use super::keys::{detect_keys_in, KeySource};
use super::part_rig::PartRig;
use super::VolumeError;

/// How the takes of a set are placed relative to each other before volumes are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Alignment {
    /// Every take as recorded.
    None,
    /// Pelvis position (horizontal) and heading matched at the first key (see the
    /// [module docs](self)). The default: repeats of an action recorded one after another
    /// (the jumps of CMU 01_01) start at different places.
    #[default]
    FirstKey,
}

/// Where and which way a set's first take stands at its first key: the target of
/// [`Alignment::FirstKey`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anchor {
    /// Pelvis point (world metres).
    pub position: Point3<f64>,
    /// Heading: angle (radians) of the horizontal right-to-left hip direction from +X.
    pub heading: f64,
}

/// The body's forward and up axes in the rest pose (world axes, unit length).
#[cfg(test)]
pub(crate) fn rest_axes(motion: &Motion) -> Result<(Vector3<f64>, Vector3<f64>), MotionError> {
    Ok(rest_axes_of(
        motion,
        &motion.skeleton().bone(BodyPart::Pelvis)?,
    ))
}

fn rest_axes_of(motion: &Motion, pelvis: &Bone) -> (Vector3<f64>, Vector3<f64>) {
    let rest = motion.rest_positions();
    let up = Vector3::z();
    let mut left = rest[pelvis.start] - rest[pelvis.end];
    left.z = 0.0;
    let left = left.try_normalize(1e-12).unwrap_or_else(Vector3::y);
    (left.cross(&up), up)
}

/// One take's tracks of the chosen parts, placed by the set's alignment.
#[derive(Clone, Debug)]
pub(crate) struct TakeTracks {
    /// Joint positions per frame (placed), used for keyposes and stick figures.
    pub joints: Vec<Vec<Point3<f64>>>,
    /// Per part: point per frame (placed).
    pub points: Vec<Vec<Point3<f64>>>,
    /// Per part: orientation per frame (placed; relative to rest, world axes).
    pub rotations: Vec<Vec<UnitQuaternion<f64>>>,
    /// Key frames of the take (increasing).
    pub keys: Vec<usize>,
    /// Joint index pairs (parent, child) of the skeleton's bones, for stick figures.
    pub bones: Vec<(usize, usize)>,
    /// Joint pairs of the 16 canonical segments ([`BodyPart::ALL`] order); their midpoints
    /// are the points of the pose distance.
    pub pose_segments: Vec<(usize, usize)>,
    /// Body forward and up axes in the rest pose.
    pub forward: Vector3<f64>,
    /// See `forward`.
    pub up: Vector3<f64>,
    /// Head bone (start, end), for the stick figure's head ball.
    pub head: Option<(usize, usize)>,
}

impl TakeTracks {
    /// Frame count.
    pub fn len(&self) -> usize {
        self.joints.len()
    }

    /// Fractional frame of phase `u` (see the [module docs](self)).
    pub fn frame_at(&self, u: f64) -> f64 {
        let last = (self.len() - 1) as f64;
        let mut knots = Vec::with_capacity(self.keys.len() + 2);
        knots.push(0.0);
        knots.extend(self.keys.iter().map(|&k| k as f64));
        knots.push(last);
        let u = u.clamp(0.0, (knots.len() - 1) as f64);
        let j = (u.floor() as usize).min(knots.len() - 2);
        let t = u - j as f64;
        (knots[j] + t * (knots[j + 1] - knots[j])).clamp(0.0, last)
    }

    /// The points of the pose distance at `frame`: midpoints of the canonical segments.
    pub fn pose_points(&self, frame: usize) -> Vec<Point3<f64>> {
        let j = &self.joints[frame];
        self.pose_segments
            .iter()
            .map(|&(a, b)| Point3::from((j[a].coords + j[b].coords) * 0.5))
            .collect()
    }

    /// Part point and orientation at a fractional frame (linear and spherical
    /// interpolation between the neighbouring frames).
    pub fn part_at(&self, part: usize, frame: f64) -> (Point3<f64>, UnitQuaternion<f64>) {
        let last = self.len() - 1;
        let f0 = (frame.floor().max(0.0) as usize).min(last);
        let f1 = (f0 + 1).min(last);
        let t = (frame - f0 as f64).clamp(0.0, 1.0);
        let p = self.points[part][f0]
            .coords
            .lerp(&self.points[part][f1].coords, t);
        let r0 = self.rotations[part][f0];
        let r1 = self.rotations[part][f1];
        let r = r0.try_slerp(&r1, t, 1e-12).unwrap_or(r0);
        (Point3::from(p), r)
    }
}

/// Heading and pelvis point of a take at one frame.
fn stance(joints: &[Point3<f64>], pelvis: &PartRig) -> (Point3<f64>, f64) {
    let d = joints[pelvis.a] - joints[pelvis.b];
    (pelvis.point(joints), d.y.atan2(d.x))
}

/// Builds the tracks of take number `take`: forward kinematics (once), its key frames
/// (given or detected, checked to be in range and increasing), part points and orientations,
/// then the placement moving its stance at the first key onto `anchor` (when given).
pub(crate) fn take_tracks(
    motion: &Motion,
    take: usize,
    parts: &[BodyPart],
    key_source: &KeySource,
    anchor: Option<&Anchor>,
) -> Result<(TakeTracks, Anchor), VolumeError> {
    let skel = motion.skeleton();
    let part_err = |source: MotionError| VolumeError::Part { take, source };
    let keys_err = |message: String| VolumeError::BadKeys {
        take,
        source_name: motion.source().to_string(),
        message,
    };
    if motion.frame_count() < 2 {
        return Err(VolumeError::BadTake {
            take,
            source_name: motion.source().to_string(),
            message: format!("{} frames; a take needs at least 2", motion.frame_count()),
        });
    }
    // One search of the skeleton for all canonical parts (naming rules are not cheap).
    let all = skel.bones(&BodyPart::ALL).map_err(part_err)?;
    let bone = |p: BodyPart| all[BodyPart::ALL.iter().position(|&q| q == p).unwrap_or(0)];
    let rigs: Vec<PartRig> = parts
        .iter()
        .map(|&p| PartRig::from_bone(skel, bone(p)))
        .collect();
    let pelvis = PartRig::from_bone(skel, bone(BodyPart::Pelvis));
    let poses = motion.all_joint_transforms();
    let mut joints: Vec<Vec<Point3<f64>>> = poses
        .iter()
        .map(|pose| {
            pose.iter()
                .map(|iso| Point3::from(iso.translation.vector))
                .collect()
        })
        .collect();
    let keys = match key_source {
        KeySource::Detect(o) => {
            let rig = PartRig::from_bone(skel, bone(o.part));
            let points: Vec<Point3<f64>> = joints.iter().map(|j| rig.point(j)).collect();
            detect_keys_in(&points, motion.frame_rate(), o).map_err(|e| match e {
                VolumeError::BadKeys { message, .. } => keys_err(message),
                other => other,
            })?
        }
        KeySource::Explicit(lists) => lists.get(take).cloned().ok_or_else(|| {
            keys_err(format!("no key list for this take ({} given)", lists.len()))
        })?,
    };
    if keys.is_empty() {
        return Err(keys_err("no key timings".into()));
    }
    if let Some(&f) = keys.iter().find(|&&f| f >= motion.frame_count()) {
        return Err(keys_err(format!(
            "key frame {f} is past the take's {} frames",
            motion.frame_count()
        )));
    }
    if keys.windows(2).any(|w| w[1] <= w[0]) {
        return Err(keys_err(format!("key frames {keys:?} are not increasing")));
    }
    let key0 = keys[0];
    let own = {
        let (position, heading) = stance(&joints[key0], &pelvis);
        Anchor { position, heading }
    };
    let place: Isometry3<f64> = match anchor {
        Some(a) => {
            let turn = Rotation3::from_axis_angle(&Vector3::z_axis(), a.heading - own.heading);
            let from = own.position.coords;
            let to = Vector3::new(a.position.x, a.position.y, from.z);
            // x -> turn * (x - from) + to
            Isometry3::from_parts(
                Translation3::from(to - turn * from),
                UnitQuaternion::from_rotation_matrix(&turn),
            )
        }
        None => Isometry3::identity(),
    };
    for frame in joints.iter_mut() {
        for p in frame.iter_mut() {
            *p = place * *p;
        }
    }
    let points = rigs
        .iter()
        .map(|r| joints.iter().map(|j| r.point(j)).collect())
        .collect();
    let rotations = rigs
        .iter()
        .map(|r| {
            poses
                .iter()
                .map(|pose| place.rotation * pose[r.orient].rotation)
                .collect()
        })
        .collect();
    let bones = skel
        .joints
        .iter()
        .enumerate()
        .filter_map(|(i, j)| j.parent.map(|p| (p, i)))
        .collect();
    let pose_segments = all.iter().map(|b| (b.start, b.end)).collect();
    let head = Some(bone(BodyPart::Head)).map(|b| (b.start, b.end));
    let (forward, up) = rest_axes_of(motion, &bone(BodyPart::Pelvis));
    Ok((
        TakeTracks {
            joints,
            points,
            rotations,
            keys,
            bones,
            pose_segments,
            forward,
            up,
            head,
        },
        own,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::default_motion;

    #[test]
    fn cmu_part_rigs_use_the_documented_joints() {
        let m = default_motion();
        let s = m.skeleton();
        let name = |j: usize| s.joints[j].name.as_str();
        let pelvis = PartRig::new(s, BodyPart::Pelvis).unwrap();
        assert_eq!(name(pelvis.orient), "Hips");
        let chest = PartRig::new(s, BodyPart::Torso).unwrap();
        assert_eq!(s.joints[chest.a].parent.map(name), Some(name(chest.orient)));
        let hand = PartRig::new(s, BodyPart::RightHand).unwrap();
        assert_eq!(name(hand.a), "RightHand");
        let foot = PartRig::new(s, BodyPart::LeftFoot).unwrap();
        assert_eq!(name(foot.a), "LeftFoot");
    }

    #[test]
    fn rest_axes_face_the_cmu_forward() {
        // CMU rest pose faces file +Z, which is world -Y.
        let (f, u) = rest_axes(&default_motion()).unwrap();
        assert!((f - Vector3::new(0.0, -1.0, 0.0)).norm() < 0.1, "{f}");
        assert_eq!(u, Vector3::z());
    }

    #[test]
    fn alignment_moves_the_first_key_onto_the_anchor() {
        let m = default_motion();
        let anchor = Anchor {
            position: Point3::new(1.0, 2.0, 3.0),
            heading: 0.7,
        };
        let (t, own) = take_tracks(
            &m,
            0,
            &[BodyPart::Pelvis],
            &KeySource::Explicit(vec![vec![40]]),
            Some(&anchor),
        )
        .unwrap();
        let pelvis = PartRig::new(m.skeleton(), BodyPart::Pelvis).unwrap();
        let (p, h) = stance(&t.joints[40], &pelvis);
        assert!((p.x - 1.0).abs() < 1e-9 && (p.y - 2.0).abs() < 1e-9);
        assert!((p.z - own.position.z).abs() < 1e-9, "height kept");
        assert!((h - 0.7).abs() < 1e-9);
        // Rigid: distances between joints unchanged.
        let raw = m.joint_positions(100);
        let d0 = (raw[3] - raw[20]).norm();
        let d1 = (t.joints[100][3] - t.joints[100][20]).norm();
        assert!((d0 - d1).abs() < 1e-9);
    }

    #[test]
    fn time_warp_hits_the_knots() {
        let m = default_motion();
        let (t, _) = take_tracks(
            &m,
            0,
            &[BodyPart::Head],
            &KeySource::Explicit(vec![vec![50, 200]]),
            None,
        )
        .unwrap();
        let last = (m.frame_count() - 1) as f64;
        assert_eq!(t.frame_at(0.0), 0.0);
        assert_eq!(t.frame_at(1.0), 50.0);
        assert_eq!(t.frame_at(1.5), 125.0);
        assert_eq!(t.frame_at(2.0), 200.0);
        assert_eq!(t.frame_at(3.0), last);
        assert_eq!(t.frame_at(9.0), last);
        assert_eq!(t.frame_at(-1.0), 0.0);
    }
}
