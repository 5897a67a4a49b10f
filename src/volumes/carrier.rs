//! The body part that carries an action and how its motion is seen ([`CarrierTrack`]): a
//! hand in the body's own frame (a punch or a swing is made relative to the trunk), a foot in
//! the world (it rests on the floor between kicks and strides), the pelvis by its height (a
//! jump). [`choose_carrier`] finds the part of a motion: the pelvis when the motion holds
//! jumps (both feet off the floor together for a short flight), else the hand or foot that
//! moves fastest.

use nalgebra::Vector3;

use crate::motion::{BodyPart, JointPositions, Motion, Skeleton};

use super::error::VolumeError;
use super::part_rig::PartRig;
use super::takes::moving_average;

/// How an action is seen, by the part that carries it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormKind {
    /// A jump: the pelvis height (world z).
    Jump,
    /// A reach (punch, swing, throw): a hand or another upper part in the body frame (origin
    /// at the pelvis point, x along the hips, z up).
    Reach,
    /// A step or kick: a foot (or shin) in the world.
    Step,
}

impl FormKind {
    /// The kind for a carrying part: the pelvis jumps, feet and shins step, all else reaches.
    pub fn of_part(part: BodyPart) -> FormKind {
        match part {
            BodyPart::Pelvis => FormKind::Jump,
            BodyPart::LeftFoot | BodyPart::RightFoot | BodyPart::LeftShin | BodyPart::RightShin => {
                FormKind::Step
            }
            _ => FormKind::Reach,
        }
    }

    /// A word for reports: "jump", "reach", "step".
    pub fn word(self) -> &'static str {
        match self {
            FormKind::Jump => "jump",
            FormKind::Reach => "reach",
            FormKind::Step => "step",
        }
    }

    /// The word's plural: "jumps", "reaches", "steps".
    pub fn plural(self) -> &'static str {
        match self {
            FormKind::Jump => "jumps",
            FormKind::Reach => "reaches",
            FormKind::Step => "steps",
        }
    }
}

/// Width of the moving average applied to a carrier's speed (seconds).
pub(crate) const SPEED_SMOOTHING: f64 = 0.03;

/// How high (metres) both feet must be above their standing height for a flight.
const FLIGHT_HEIGHT: f64 = 0.10;

/// Longest flight of a jump (seconds); longer ones (hanging, climbing) are not jumps.
const MAX_FLIGHT: f64 = 1.0;

/// Shortest flight of a jump (seconds).
const MIN_FLIGHT: f64 = 0.05;

/// The parts [`choose_carrier`] considers besides the pelvis.
pub const CARRIER_CANDIDATES: [BodyPart; 4] = [
    BodyPart::RightHand,
    BodyPart::LeftHand,
    BodyPart::RightFoot,
    BodyPart::LeftFoot,
];

/// One part's motion as its [`FormKind`] sees it: points in metres, one per frame, and their
/// smoothed speed in metres per second.
#[derive(Clone, Debug, PartialEq)]
pub struct CarrierTrack {
    /// The part.
    pub part: BodyPart,
    /// How it is seen.
    pub kind: FormKind,
    /// Its point per frame: body frame (reach), world (step), or `(0, 0, height)` (jump).
    pub points: Vec<Vector3<f64>>,
    /// Speed of `points` (central differences, smoothed over [`SPEED_SMOOTHING`]), m/s.
    pub speed: Vec<f64>,
}

impl CarrierTrack {
    /// The track of `part` over all of `motion`.
    ///
    /// # Errors
    /// [`VolumeError::Part`] (take 0) when the skeleton lacks the part or the pelvis.
    pub fn new(motion: &Motion, part: BodyPart) -> Result<CarrierTrack, VolumeError> {
        let all = motion.all_joint_positions();
        CarrierTrack::from_joints(motion.skeleton(), &all, motion.frame_rate(), part)
    }

    /// The track of `part` from the joint positions of every frame (world metres, as
    /// [`Motion::all_joint_positions`] gives them), sampled at `fps`.
    ///
    /// # Errors
    /// As [`CarrierTrack::new`].
    pub fn from_joints(
        skeleton: &Skeleton,
        all: &[JointPositions],
        fps: f64,
        part: BodyPart,
    ) -> Result<CarrierTrack, VolumeError> {
        let rig =
            PartRig::new(skeleton, part).map_err(|source| VolumeError::Part { take: 0, source })?;
        let hips = skeleton
            .bone(BodyPart::Pelvis)
            .map_err(|source| VolumeError::Part { take: 0, source })?;
        let kind = FormKind::of_part(part);
        let mut heading = Vector3::x();
        let points = all
            .iter()
            .map(|joints| {
                let p = rig.point(joints).coords;
                match kind {
                    FormKind::Jump => Vector3::new(0.0, 0.0, p.z),
                    FormKind::Step => p,
                    FormKind::Reach => {
                        let (l, r) = (joints[hips.start].coords, joints[hips.end].coords);
                        let across = Vector3::new(l.x - r.x, l.y - r.y, 0.0);
                        if across.norm() > 1e-9 {
                            heading = across.normalize();
                        }
                        let rel = p - (l + r) * 0.5;
                        let side = Vector3::new(-heading.y, heading.x, 0.0);
                        Vector3::new(rel.dot(&heading), rel.dot(&side), rel.z)
                    }
                }
            })
            .collect::<Vec<_>>();
        let speed = moving_average(
            &speeds(&points, fps),
            (SPEED_SMOOTHING * fps * 0.5).round() as usize,
        );
        Ok(CarrierTrack {
            part,
            kind,
            points,
            speed,
        })
    }
}

/// Speed of a point track sampled at `fps` (central differences, one-sided at the ends).
pub(crate) fn speeds(points: &[Vector3<f64>], fps: f64) -> Vec<f64> {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n.saturating_sub(1)));
            if a >= b {
                0.0
            } else {
                (points[b] - points[a]).norm() * fps / (b - a) as f64
            }
        })
        .collect()
}

/// The `q`-quantile (0..=1) of `x` by the nearest rank; 0 for an empty slice.
pub(crate) fn quantile(x: &[f64], q: f64) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize]
}

/// Whether `motion` holds jumps: at least one flight (both feet at least 0.10 m above their
/// standing height, the median of each foot's height) of 0.05 to 1 s, and no flight
/// longer than 1 s (a motion that hangs or climbs is not a set of jumps). False when the
/// skeleton lacks a foot.
pub fn holds_jumps(motion: &Motion) -> bool {
    let all = motion.all_joint_positions();
    holds_jumps_in(motion.skeleton(), &all, motion.frame_rate())
}

/// [`holds_jumps`] from the joint positions of every frame, sampled at `fps`.
pub(crate) fn holds_jumps_in(skeleton: &Skeleton, all: &[JointPositions], fps: f64) -> bool {
    let rigs = [BodyPart::LeftFoot, BodyPart::RightFoot].map(|p| PartRig::new(skeleton, p));
    let [Ok(l), Ok(r)] = rigs else {
        return false;
    };
    let heights = |rig: &PartRig| -> Vec<f64> { all.iter().map(|j| rig.point(j).z).collect() };
    let (hl, hr) = (heights(&l), heights(&r));
    let (sl, sr) = (quantile(&hl, 0.5), quantile(&hr, 0.5));
    let (mut short, mut long, mut run) = (0, 0, 0usize);
    let mut close = |run: usize| {
        let t = run as f64 / fps;
        if t > MAX_FLIGHT {
            long += 1;
        } else if t >= MIN_FLIGHT {
            short += 1;
        }
    };
    for (a, b) in hl.iter().zip(&hr) {
        if a - sl >= FLIGHT_HEIGHT && b - sr >= FLIGHT_HEIGHT {
            run += 1;
        } else if run > 0 {
            close(run);
            run = 0;
        }
    }
    if run > 0 {
        close(run);
    }
    short > 0 && long == 0
}

/// The part that carries the action of `motion`: [`BodyPart::Pelvis`] when it
/// [`holds_jumps`], else the one of [`CARRIER_CANDIDATES`] in the skeleton whose
/// [`CarrierTrack`] speed has the highest 99 % quantile.
///
/// # Errors
/// [`VolumeError::Part`] when the skeleton has none of the candidates (or no pelvis).
pub fn choose_carrier(motion: &Motion) -> Result<BodyPart, VolumeError> {
    let all = motion.all_joint_positions();
    choose_carrier_in(motion.skeleton(), &all, motion.frame_rate())
}

/// [`choose_carrier`] from the joint positions of every frame, sampled at `fps`.
///
/// # Errors
/// As [`choose_carrier`].
pub(crate) fn choose_carrier_in(
    skeleton: &Skeleton,
    all: &[JointPositions],
    fps: f64,
) -> Result<BodyPart, VolumeError> {
    if holds_jumps_in(skeleton, all, fps) {
        return Ok(BodyPart::Pelvis);
    }
    let mut best: Option<(f64, BodyPart)> = None;
    let mut first_error = None;
    for part in CARRIER_CANDIDATES {
        match CarrierTrack::from_joints(skeleton, all, fps, part) {
            Ok(t) => {
                let q = quantile(&t.speed, 0.99);
                if best.is_none_or(|(b, _)| q > b) {
                    best = Some((q, part));
                }
            }
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    match (best, first_error) {
        (Some((_, part)), _) => Ok(part),
        (None, Some(e)) => Err(e),
        (None, None) => Err(VolumeError::NoTakes),
    }
}
