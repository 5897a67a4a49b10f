//! The cue analysis of one motion (paper sections 4.1-4.5): every node of the chosen level
//! gets a translation arrow, a rotation arrow, a noise wave or nothing; the pose gets its
//! stroboscopic ghosts; the take its key poses with arrows between and its footsteps.
//!
//! The decision per node, in the paper's order: a translation arrow when the local motion
//! curve spans at least `th_max` (translation is tried first, as it is predominant); else a
//! rotation arrow when the node rolls by at least `roll_min`; else a noise wave when the
//! global curve's amplitude lies between `th_min` and `th_max`; else nothing.

use nalgebra::{Point3, Vector3};
use serde::Serialize;

use super::curves::{point_at_gamma, MotionCurve};
use super::error::CueError;
use super::footsteps::{detect_footsteps, Footprint};
use super::hierarchy::{Hierarchy, SkeletalNode};
use super::keyposes::{choose_key_poses, key_pose_arrows};
use super::noise_waves::NoiseWave;
use super::options::{ChosenParameters, CueOptions};
use super::quadratic::QuadraticArc;
use super::rotation_arrows::{measure_roll, RotationArrow};
use super::strobe::{ghosts, spread_step, Ghost};
use super::translation_arrows::TranslationArrow;
use crate::body::BodyModel;
use crate::motion::{BodyPart, JointPositions, Motion, Pose, Side};

/// The base arrow width as a fraction of the body's size (`w_c = 1`).
const BASE_WIDTH: f64 = 0.04;
/// Key-pose arrows shorter than this fraction of the body's size are dropped.
const KEY_ARROW_MIN_LENGTH: f64 = 0.1;
/// Key-pose arrows slower than this (metres per second, on average) are dropped.
const KEY_ARROW_MIN_SPEED: f64 = 0.1;

/// What a node got.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeVerdict {
    /// A translation arrow.
    Translation,
    /// A rotation arrow.
    Rotation,
    /// A noise wave.
    NoiseWave,
    /// Nothing (still, or moving only with the body above it).
    None,
}

/// The analysis of one node of the chosen level.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NodeCue {
    /// The node's name.
    pub node: String,
    /// What it got.
    pub verdict: NodeVerdict,
    /// Amplitude of its local curve, metres.
    pub local_amplitude_m: f64,
    /// Amplitude of its global curve, metres.
    pub global_amplitude_m: f64,
    /// Its roll, degrees.
    pub roll_deg: f64,
}

/// Every cue of one motion.
#[derive(Clone, Debug, PartialEq)]
pub struct Cues {
    /// The parameters used.
    pub chosen: ChosenParameters,
    /// The motion hierarchy.
    pub hierarchy: Hierarchy,
    /// The nodes of the chosen level and what each got.
    pub nodes: Vec<NodeCue>,
    /// Translation arrows of the pose's sequence.
    pub translation_arrows: Vec<TranslationArrow>,
    /// Rotation arrows.
    pub rotation_arrows: Vec<RotationArrow>,
    /// Noise waves.
    pub noise_waves: Vec<NoiseWave>,
    /// Stroboscopic ghosts, nearest first.
    pub ghosts: Vec<Ghost>,
    /// Key poses (frames).
    pub key_poses: Vec<usize>,
    /// Arrows between key poses.
    pub key_arrows: Vec<TranslationArrow>,
    /// Footprints, numbered.
    pub footprints: Vec<Footprint>,
    /// Arrows from each footprint to the same foot's next.
    pub foot_arrows: Vec<TranslationArrow>,
    /// Unit horizontal direction of the body's main travel (its root's principal
    /// horizontal axis, pointing the way it goes); `None` when it travels less than 0.3 m.
    pub travel: Option<Vector3<f64>>,
    /// Unit horizontal direction the body faces at the pose.
    pub facing: Vector3<f64>,
    /// World joint positions of every frame.
    pub positions: Vec<JointPositions>,
    /// Seconds between frames.
    pub frame_time: f64,
}

/// The largest side of the box of `points`, metres.
fn largest_side(points: &[Point3<f64>]) -> f64 {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = -lo;
    for p in points {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    (hi - lo).max().max(0.0)
}

/// The median length of the joints' second differences over the take, metres.
fn jitter(positions: &[JointPositions]) -> f64 {
    let mut d: Vec<f64> = positions
        .windows(3)
        .flat_map(|w| {
            (0..w[0].len())
                .map(move |j| (w[2][j].coords - w[1][j].coords * 2.0 + w[0][j].coords).norm())
        })
        .collect();
    if d.is_empty() {
        return 0.0;
    }
    let mid = d.len() / 2;
    *d.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// The limb radius of a node (its largest), or 3 % of the body's size when its parts have
/// no limbs.
fn node_radius(motion: &Motion, node: &SkeletalNode, size: f64) -> f64 {
    BodyModel::new(motion, &node.parts)
        .map(|m| m.max_radius())
        .ok()
        .filter(|r| *r > 0.0)
        .unwrap_or(0.03 * size)
}

/// The horizontal direction the body faces at `pose`: left hip to right hip crossed with up.
fn facing(motion: &Motion, pose: &JointPositions) -> Vector3<f64> {
    let sk = motion.skeleton();
    let (l, r) = (sk.bone(BodyPart::LeftThigh), sk.bone(BodyPart::RightThigh));
    let f = match (l, r) {
        (Ok(l), Ok(r)) => (pose[l.start] - pose[r.start]).cross(&Vector3::z()),
        _ => -Vector3::y(),
    };
    let f = Vector3::new(f.x, f.y, 0.0);
    if f.norm() > 1e-9 {
        f.normalize()
    } else {
        -Vector3::y()
    }
}

/// The root's main horizontal travel (see [`Cues::travel`]).
fn travel(positions: &[JointPositions]) -> Option<Vector3<f64>> {
    let first = positions.first()?[0];
    let last = positions.last()?[0];
    let pts: Vec<Point3<f64>> = positions
        .iter()
        .map(|p| Point3::new(p[0].x, p[0].y, 0.0))
        .collect();
    if largest_side(&pts) < 0.3 {
        return None;
    }
    let n = pts.len() as f64;
    let mean = pts.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
    let (mut xx, mut xy, mut yy) = (0.0, 0.0, 0.0);
    for p in &pts {
        let d = p.coords - mean;
        xx += d.x * d.x;
        xy += d.x * d.y;
        yy += d.y * d.y;
    }
    let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
    let mut axis = Vector3::new(angle.cos(), angle.sin(), 0.0);
    if axis.dot(&(last - first)) < 0.0 {
        axis = -axis;
    }
    Some(axis)
}

/// Resolves the options for `motion` (see [`ChosenParameters`]).
fn choose(
    options: &CueOptions,
    motion: &Motion,
    positions: &[JointPositions],
    size: f64,
    keys: usize,
) -> Result<ChosenParameters, CueError> {
    let n = motion.frame_count();
    let pose = options.pose.unwrap_or(n / 2);
    if pose >= n {
        return Err(CueError::BadPose {
            source_name: motion.source().to_owned(),
            frame: pose,
            frame_count: n,
        });
    }
    let jitter = jitter(positions);
    let th_min = options.th_min.unwrap_or((4.0 * jitter).max(0.01));
    let th_max = options.th_max.unwrap_or((0.08 * size).max(2.0 * th_min));
    if th_min >= th_max {
        return Err(CueError::BadOption {
            name: "th_min",
            value: format!("{th_min}"),
            message: format!("must be below th_max ({th_max} m)"),
        });
    }
    Ok(ChosenParameters {
        level: options.level,
        gamma: options.gamma,
        w_c: options.width,
        arrow_width_m: options.width * BASE_WIDTH * size,
        phi_deg: options.phi.map(f64::to_degrees),
        roll_min_deg: options.roll_min.to_degrees(),
        n_w: options.n_w,
        epsilon: options.epsilon,
        n_s: options.n_s,
        alpha_0: options.alpha_0,
        strobe_step: options
            .strobe_step
            .unwrap_or_else(|| spread_step(pose, 0, options.n_s)),
        th_min_m: th_min,
        th_max_m: th_max,
        pose,
        key_poses: keys,
        body_size_m: size,
        jitter_m: jitter,
    })
}

/// The arrows between consecutive prints of the same foot: straight, 1 mm above the
/// ground, the middle 70 % of the way.
fn foot_arrows(prints: &[Footprint], width: f64, frame_time: f64) -> Vec<TranslationArrow> {
    let mut out = Vec::new();
    for side in [Side::Left, Side::Right] {
        let own: Vec<&Footprint> = prints.iter().filter(|p| p.side == side).collect();
        for w in own.windows(2) {
            let lift = Vector3::new(0.0, 0.0, 0.001);
            let (a, b) = (w[0].centre() + lift, w[1].centre() + lift);
            let frames = w[0].end.min(w[1].onset)..w[1].onset.max(w[0].end) + 1;
            let seconds = (frames.len().max(2) - 1) as f64 * frame_time;
            let arrow = TranslationArrow {
                node: format!("steps {}-{}", w[0].number, w[1].number),
                arc: QuadraticArc {
                    tail: a,
                    control: nalgebra::center(&a, &b),
                    head: b,
                },
                speeds: vec![(b - a).norm() / seconds; frames.len()],
                frames,
                width,
            };
            out.push(arrow.part(0.15, 0.85));
        }
    }
    out
}

/// Analyses `motion` for cues with `options` (see the module doc).
///
/// # Errors
/// [`CueError::BadOption`] for an option out of range, [`CueError::BadPose`] for a pose
/// outside the motion, [`CueError::TooShort`] for a motion of one frame.
pub fn analyse(motion: &Motion, options: &CueOptions) -> Result<Cues, CueError> {
    options.validate()?;
    let n = motion.frame_count();
    if n < 2 {
        return Err(CueError::TooShort {
            source_name: motion.source().to_owned(),
            frame_count: n,
        });
    }
    let poses: Vec<Pose> = motion.all_joint_transforms();
    let positions: Vec<JointPositions> = poses
        .iter()
        .map(|p| {
            p.iter()
                .map(|t| Point3::from(t.translation.vector))
                .collect()
        })
        .collect();
    let size = largest_side(&motion.rest_positions()).max(1e-3);
    let key_poses = choose_key_poses(&positions, options.key_poses, size);
    let chosen = choose(options, motion, &positions, size, key_poses.len())?;
    let hierarchy = Hierarchy::new(motion.skeleton());
    let width = chosen.arrow_width_m;
    let (pose, dt) = (chosen.pose, motion.frame_time());
    let mut cues = Cues {
        nodes: Vec::new(),
        translation_arrows: Vec::new(),
        rotation_arrows: Vec::new(),
        noise_waves: Vec::new(),
        ghosts: ghosts(pose, 0, chosen.n_s, chosen.strobe_step, chosen.alpha_0),
        key_poses,
        key_arrows: Vec::new(),
        footprints: Vec::new(),
        foot_arrows: Vec::new(),
        travel: travel(&positions),
        facing: facing(motion, &positions[pose]),
        positions: Vec::new(),
        frame_time: dt,
        hierarchy: hierarchy.clone(),
        chosen,
    };
    let c = cues.chosen.clone();
    for node in hierarchy.level(c.level) {
        let curve = MotionCurve::new(node, &poses, 0..n, c.gamma, dt);
        let (local, global) = (curve.local_amplitude(), curve.global_amplitude());
        let roll = measure_roll(node, &poses, 0..n);
        let radius = node_radius(motion, node, c.body_size_m);
        let mut verdict = NodeVerdict::None;
        if local >= c.th_max_m {
            if let Some(arrow) = TranslationArrow::from_curve(&node.name, &curve, width) {
                cues.translation_arrows.push(arrow);
                verdict = NodeVerdict::Translation;
            }
        } else if roll.angle >= options.roll_min && roll.angle > 0.0 {
            let centre = if node.path.len() > 1 {
                point_at_gamma(&node.path, &poses[pose], c.gamma)
            } else {
                nalgebra::center(
                    &positions[pose][node.pivot],
                    &positions[pose][node.axis_tip],
                )
            };
            let phi = options.phi;
            let arrow =
                RotationArrow::new(node, roll, &poses[pose], centre, 1.3 * radius, phi, width);
            cues.rotation_arrows.push(arrow);
            verdict = NodeVerdict::Rotation;
        } else if global > c.th_min_m && global < c.th_max_m {
            let wave = NoiseWave::from_curve(&node.name, &curve, pose, radius, c.n_w, c.epsilon);
            cues.noise_waves.push(wave);
            verdict = NodeVerdict::NoiseWave;
        }
        cues.nodes.push(NodeCue {
            node: node.name.clone(),
            verdict,
            local_amplitude_m: local,
            global_amplitude_m: global,
            roll_deg: roll.angle.to_degrees(),
        });
    }
    if let Some(whole) = hierarchy.level(1).next() {
        let size = c.body_size_m;
        cues.key_arrows = key_pose_arrows(
            whole,
            &poses,
            &cues.key_poses,
            dt,
            width,
            KEY_ARROW_MIN_LENGTH * size,
            KEY_ARROW_MIN_SPEED,
        );
    }
    let sk = motion.skeleton();
    let feet: Vec<(Side, crate::motion::Bone)> = [
        (Side::Left, BodyPart::LeftFoot),
        (Side::Right, BodyPart::RightFoot),
    ]
    .into_iter()
    .filter_map(|(s, p)| sk.bone(p).ok().map(|b| (s, b)))
    .collect();
    cues.footprints = detect_footsteps(&positions, &feet, dt);
    cues.foot_arrows = foot_arrows(&cues.footprints, 0.5 * width, dt);
    cues.positions = positions;
    Ok(cues)
}

#[cfg(test)]
mod tests {
    use super::super::test_rig::Rig;
    use super::*;

    fn options(level: usize) -> CueOptions {
        CueOptions {
            level,
            th_min: Some(0.02),
            th_max: Some(0.15),
            ..CueOptions::default()
        }
    }

    fn verdict(cues: &Cues, node: &str) -> NodeVerdict {
        cues.nodes
            .iter()
            .find(|n| n.node == node)
            .expect(node)
            .verdict
    }

    #[test]
    fn a_straight_hand_translation_gives_one_arrow() {
        // The left arm slides 0.5 m along (1, 2, 0.5) from its shoulder, eased.
        let dir = Vector3::new(1.0, 2.0, 0.5).normalize();
        let mut rig = Rig::new(61);
        for f in 0..61 {
            let s = 0.5 * (1.0 - (std::f64::consts::PI * f as f64 / 60.0).cos()) / 2.0;
            let p = dir * s;
            rig.set_position(f, "LeftArm", [p.x, p.y, p.z]);
        }
        let m = rig.motion();
        let cues = analyse(&m, &options(3)).unwrap();
        assert_eq!(cues.translation_arrows.len(), 1, "{:?}", cues.nodes);
        assert!(cues.rotation_arrows.is_empty() && cues.noise_waves.is_empty());
        let a = &cues.translation_arrows[0];
        assert_eq!(a.node, "left arm");
        assert!(a.direction().angle(&dir).to_degrees() < 1.0);
        // The true ends: the point at gamma 0.75 of the 0.63 m arm from the shoulder (0.2 m).
        let start = Point3::new(0.2 + 0.75 * 0.63, 0.0, 1.5);
        assert!((a.arc.tail - start).norm() < 0.01, "{}", a.arc.tail);
        assert!(
            (a.arc.head - (start + dir * 0.5)).norm() < 0.01,
            "{}",
            a.arc.head
        );
        assert!(a.arc.arc_angle().to_degrees() < 1.0);
        // Eased motion: slow at the ends, fastest in the middle.
        assert!(a.saturation(0.5) > 0.99 && a.saturation(0.0) < 0.1);
    }

    #[test]
    fn a_quarter_forearm_arc_gives_its_sweep_and_curvature() {
        // The left forearm turns 90 degrees about Z at the elbow.
        let mut rig = Rig::new(61);
        for f in 0..61 {
            rig.set_rotation(f, "LeftForeArm", [1.5 * f as f64, 0.0, 0.0]);
        }
        let m = rig.motion();
        let cues = analyse(&m, &options(4)).unwrap();
        assert_eq!(cues.translation_arrows.len(), 1, "{:?}", cues.nodes);
        let a = &cues.translation_arrows[0];
        assert_eq!(a.node, "left forearm");
        let elbow = Point3::new(0.48, 0.0, 1.5);
        assert!((a.sweep_about(&elbow).to_degrees() - 90.0).abs() < 2.0);
        assert!(
            (a.arc.arc_angle().to_degrees() - 90.0).abs() < 2.0,
            "{}",
            a.arc.arc_angle().to_degrees()
        );
        assert_eq!(verdict(&cues, "left upper arm"), NodeVerdict::None);
        assert!(cues.rotation_arrows.is_empty());
    }

    #[test]
    fn a_sixty_degree_roll_gives_a_rotation_arrow_only() {
        // The left forearm rolls 60 degrees about its own axis (X).
        let mut rig = Rig::new(61);
        for f in 0..61 {
            rig.set_rotation(f, "LeftForeArm", [0.0, f as f64, 0.0]);
        }
        let m = rig.motion();
        for level in [3, 4] {
            let cues = analyse(&m, &options(level)).unwrap();
            assert!(cues.translation_arrows.is_empty(), "{:?}", cues.nodes);
            if level == 4 {
                assert_eq!(cues.rotation_arrows.len(), 1, "{:?}", cues.nodes);
                let r = &cues.rotation_arrows[0];
                assert_eq!(r.node, "left forearm");
                assert!((r.roll.angle.to_degrees() - 60.0).abs() < 2.0);
                assert!((r.arc - r.roll.angle).abs() < 1e-12);
                assert!(r.axis.x > 0.999);
                assert!(r.roll.from_frame == 0 && r.roll.to_frame == 60);
            }
        }
    }

    /// The rig with its left arm oscillating along X with box diagonal `d` (two cycles),
    /// or creeping one way by `d` when `creep`.
    fn wiggle(d: f64, creep: bool) -> Motion {
        let mut rig = Rig::new(121);
        for f in 0..121 {
            let t = f as f64 / 120.0;
            let x = if creep {
                d * t
            } else {
                0.5 * d * (2.0 * std::f64::consts::TAU * t).sin()
            };
            rig.set_position(f, "LeftArm", [x, 0.0, 0.0]);
        }
        rig.motion()
    }

    #[test]
    fn amplitudes_around_the_thresholds_are_classified() {
        let (lo, hi) = (0.02, 0.15);
        let grid = [
            (0.5 * lo, NodeVerdict::None),
            (0.9 * lo, NodeVerdict::None),
            (1.1 * lo, NodeVerdict::NoiseWave),
            (0.5 * (lo + hi), NodeVerdict::NoiseWave),
            (0.95 * hi, NodeVerdict::NoiseWave),
            (1.05 * hi, NodeVerdict::Translation),
            (2.0 * hi, NodeVerdict::Translation),
        ];
        for (d, want) in grid {
            for creep in [false, true] {
                let cues = analyse(&wiggle(d, creep), &options(3)).unwrap();
                assert_eq!(verdict(&cues, "left arm"), want, "d = {d}, creep {creep}");
                for other in ["right arm", "left leg", "torso", "head"] {
                    assert_eq!(verdict(&cues, other), NodeVerdict::None, "{other}");
                }
                if want == NodeVerdict::NoiseWave {
                    let w = &cues.noise_waves[0];
                    assert_eq!(w.bidirectional, !creep, "d = {d}");
                    assert_eq!(w.directions.len(), if creep { 1 } else { 2 });
                    assert!(w.directions[0].x.abs() > 0.999);
                    assert_eq!(w.count, 3);
                    let outlines = w.outlines(&Vector3::y());
                    assert_eq!(outlines.len(), 3 * w.directions.len());
                    assert!(outlines.iter().all(|(_, a)| (a - 1.0).abs() < 1e-12));
                    // Seen along the motion, the waves fade out.
                    assert!(NoiseWave::visibility(&w.directions[0], &Vector3::x()) < 1e-12);
                }
            }
        }
    }

    #[test]
    fn the_chosen_parameters_come_from_the_motion() {
        let m = wiggle(0.0, false);
        let cues = analyse(&m, &CueOptions::default()).unwrap();
        let c = &cues.chosen;
        assert_eq!(c.pose, 60);
        assert!((c.body_size_m - 1.81).abs() < 0.01, "{}", c.body_size_m);
        assert!((c.th_min_m - 0.01).abs() < 1e-12);
        assert!((c.th_max_m - 0.08 * c.body_size_m).abs() < 1e-12);
        assert_eq!(cues.ghosts.len(), 4);
        assert_eq!(c.strobe_step, 15);
        let bad = CueOptions {
            gamma: 1.5,
            ..CueOptions::default()
        };
        assert!(matches!(
            analyse(&m, &bad),
            Err(CueError::BadOption { name: "gamma", .. })
        ));
        let late = CueOptions {
            pose: Some(500),
            ..CueOptions::default()
        };
        assert!(matches!(analyse(&m, &late), Err(CueError::BadPose { .. })));
    }
}
