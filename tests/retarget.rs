//! Retargeting a motion onto another skeleton (issue 21, item 4), checked against the
//! source's own forward kinematics: identity, a uniformly scaled skeleton, T-pose versus
//! A-pose sources and targets, every pair of the rig fixtures of `tests/data/rigs` (world
//! directions of the mapped bones, feet on the ground), the BVH round trip, and a report on
//! the full CMU clips 01_01 and 01_03.

mod common;

use std::path::PathBuf;
use std::time::Instant;

use common::bvh::cmu_motion;
use common::cli::TestDir;
use mosculp::motion::rotation::{euler_to_matrix, matrix_to_euler, Axis};
use mosculp::motion::{
    parse_bvh, read_bvh, retarget, write_bvh, BodyPart, BvhOptions, Motion, RetargetOptions,
    Retargeted, Skeleton, TargetRig,
};
use mosculp::units::m_to_mm;
use nalgebra::{Matrix3, Vector3};

/// The human rigs of `tests/data/rigs` (all but the quadruped).
const RIGS: [&str; 11] = [
    "cmu.bvh",
    "mixamo.bvh",
    "rigify.bvh",
    "biped.bvh",
    "unreal.bvh",
    "kinect_v2.bvh",
    "neuron.bvh",
    "minimal_16.bvh",
    "unnamed_y_up.bvh",
    "unnamed_facing_back.bvh",
    "unnamed_z_up.bvh",
];

fn rig(name: &str) -> Motion {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/rigs")
        .join(name);
    read_bvh(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn onto(source: &Motion, target: &Motion) -> Retargeted {
    retarget(source, &TargetRig::of(target), &RetargetOptions::default())
        .unwrap_or_else(|e| panic!("{} onto {}: {e}", source.source(), target.source()))
}

/// Largest distance between the world joint positions of two motions of the same joints,
/// every frame, with `b`'s scaled by `scale`.
fn max_gap(a: &Motion, b: &Motion, scale: f64) -> f64 {
    let (pa, pb) = (a.all_joint_positions(), b.all_joint_positions());
    assert_eq!(pa.len(), pb.len());
    pa.iter()
        .zip(&pb)
        .flat_map(|(fa, fb)| {
            fa.iter()
                .zip(fb)
                .map(|(x, y)| (x.coords - y.coords * scale).norm())
        })
        .fold(0.0, f64::max)
}

/// The first `n` frames of a motion (short clips keep CI fast).
fn first_frames(m: &Motion, n: usize) -> Motion {
    m.with_frames(m.frames()[..n.min(m.frame_count())].to_vec())
        .unwrap()
}

#[test]
fn identity_gives_the_same_world_joint_positions() {
    for name in RIGS {
        let m = rig(name);
        let out = onto(&m, &m);
        assert_eq!(out.motion.frame_count(), m.frame_count());
        assert_eq!(out.motion.frame_time(), m.frame_time());
        let gap = max_gap(&out.motion, &m, 1.0);
        assert!(gap < 1e-9, "{name}: {gap} m");
    }
    if let Some(walk) = cmu_motion("01_03.bvh") {
        let walk = first_frames(&walk, 90);
        let out = onto(&walk, &walk);
        let (a, b) = (walk.all_joint_positions(), out.motion.all_joint_positions());
        let mut worst = 0.0_f64;
        for (t, s) in &out.report.mapped_joints {
            assert_eq!(t, s);
            for (f, (fa, fb)) in a.iter().zip(&b).enumerate() {
                let d = (fa[*s] - fb[*t]).norm();
                assert!(
                    d < 1e-9,
                    "{} frame {f}: {d} m",
                    walk.skeleton().joints[*t].name
                );
                worst = worst.max(d);
            }
        }
        assert!(worst < 1e-9, "{worst}");
    }
}

#[test]
fn a_skeleton_scaled_by_1_3_moves_scaled() {
    for name in ["cmu.bvh", "mixamo.bvh", "minimal_16.bvh", "unreal.bvh"] {
        let m = rig(name);
        let mut big = m.skeleton().clone();
        for j in &mut big.joints {
            j.offset *= 1.3;
        }
        let big = m.with_skeleton(big).unwrap();
        let out = onto(&m, &big);
        assert!((out.report.leg_ratio - 1.3).abs() < 1e-12);
        let gap = max_gap(&out.motion, &m, 1.3);
        assert!(gap < 1e-9, "{name}: {gap} m");
    }
}

/// The joints strictly below `j`.
fn below(s: &Skeleton, j: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for k in j + 1..s.joints.len() {
        let p = s.joints[k].parent.unwrap();
        if p == j || out.contains(&p) {
            out.push(k);
        }
    }
    out
}

/// The rotation channels of joint `j`: axes and row indices.
fn rotation_slots(s: &Skeleton, j: usize) -> Vec<(Axis, usize)> {
    let (starts, _) = s.channel_layout();
    s.joints[j]
        .channels
        .iter()
        .enumerate()
        .filter_map(|(k, c)| c.rotation_axis().map(|a| (a, starts[j] + k)))
        .collect()
}

/// The same motion in an A-pose: the rest offsets below each upper arm turned `degrees`
/// down about the file axis `forward`, the channels compensated so that every world pose is
/// unchanged (the upper arm's local rotation L G^-1, those below it G L G^-1).
fn a_pose(m: &Motion, forward: Vector3<f64>, degrees: f64) -> Motion {
    let mut s = m.skeleton().clone();
    let mut turns: Vec<Option<Matrix3<f64>>> = vec![None; s.joints.len()];
    let map = m.skeleton().map();
    for (part, sign) in [
        (BodyPart::LeftUpperArm, -1.0),
        (BodyPart::RightUpperArm, 1.0),
    ] {
        let bone = map
            .bones
            .iter()
            .find(|(p, _)| *p == part)
            .unwrap()
            .1
            .clone()
            .unwrap();
        let axis = nalgebra::Unit::new_normalize(forward);
        let g = *nalgebra::Rotation3::from_axis_angle(&axis, sign * degrees.to_radians()).matrix();
        turns[bone.start] = Some(g);
        for k in below(&s, bone.start) {
            s.joints[k].offset = g * s.joints[k].offset;
            turns[k] = Some(g);
        }
    }
    let frames: Vec<Vec<f64>> = m
        .frames()
        .iter()
        .map(|row| {
            let mut out = row.clone();
            for (j, turn) in turns.iter().enumerate() {
                let Some(g) = turn else { continue };
                let slots = rotation_slots(&s, j);
                if slots.len() != 3 {
                    continue;
                }
                let l =
                    euler_to_matrix(&slots.iter().map(|&(a, i)| (a, row[i])).collect::<Vec<_>>());
                let parent_turned = turns[s.joints[j].parent.unwrap()].is_some();
                let l = if parent_turned {
                    g * l * g.transpose()
                } else {
                    l * g.transpose()
                };
                let axes = [slots[0].0, slots[1].0, slots[2].0];
                let reference = [row[slots[0].1], row[slots[1].1], row[slots[2].1]];
                let angles = matrix_to_euler(&l, axes, reference);
                for (k, &(_, i)) in slots.iter().enumerate() {
                    out[i] = angles[k];
                }
            }
            out
        })
        .collect();
    Motion::new(s, frames, m.frame_time(), m.unit(), m.up(), "a-pose").unwrap()
}

#[test]
fn t_pose_and_a_pose_sources_and_targets_give_the_same_result() {
    // the fixtures face file +Z (Y up); CMU's clips face file +Z at rest too
    let mut sources = vec![rig("cmu.bvh"), rig("mixamo.bvh")];
    if let Some(jump) = cmu_motion("01_01.bvh") {
        sources.push(first_frames(&jump, 120));
    }
    let targets = [rig("mixamo.bvh"), rig("minimal_16.bvh"), rig("cmu.bvh")];
    for t_source in &sources {
        let a_source = a_pose(t_source, Vector3::z(), 45.0);
        let same = max_gap(t_source, &a_source, 1.0);
        assert!(same < 1e-9, "the A-pose source moves alike: {same}");
        for target in &targets {
            let from_t = onto(t_source, target);
            let a_target = a_pose(target, Vector3::z(), 40.0);
            let others = [
                ("", onto(&a_source, target)),
                ("A-pose ", onto(t_source, &a_target)),
            ];
            for (what, other) in others {
                let gap = max_gap(&from_t.motion, &other.motion, 1.0);
                let pair = format!("{} onto {what}{}", t_source.source(), target.source());
                assert!(gap < 1e-6, "{pair}: {gap} m");
            }
        }
    }
}

/// The parts of a skeleton with a direction (start above end, apart), as joint pairs.
fn part_ends(m: &Motion) -> Vec<(BodyPart, usize, usize)> {
    m.skeleton()
        .map()
        .bones
        .iter()
        .filter_map(|(p, b)| b.as_ref().ok().map(|b| (*p, b.start, b.end)))
        .filter(|&(p, s, e)| p != BodyPart::Pelvis && s != e)
        .collect()
}

/// Height of the lowest joint of a foot (the path from its start up from its end).
fn foot_height(m: &Motion, pos: &[nalgebra::Point3<f64>], part: BodyPart) -> f64 {
    let bone = m.skeleton().bone(part).unwrap();
    let mut j = bone.end;
    let mut low = pos[j].z;
    while j != bone.start {
        j = m.skeleton().joints[j].parent.unwrap();
        low = low.min(pos[j].z);
    }
    low
}

#[test]
fn every_pair_of_rigs_follows_bone_directions_and_keeps_the_feet_down() {
    let rigs: Vec<Motion> = RIGS.iter().map(|n| rig(n)).collect();
    let mut contacts = 0;
    for source in &rigs {
        let s_pos = source.all_joint_positions();
        let s_parts = part_ends(source);
        for target in &rigs {
            let out = onto(source, target);
            let t_pos = out.motion.all_joint_positions();
            let pair = format!("{} onto {}", source.source(), target.source());
            for (part, ts, te) in part_ends(target) {
                let Some(&(_, ss, se)) = s_parts.iter().find(|(p, _, _)| *p == part) else {
                    continue;
                };
                for (f, (sp, tp)) in s_pos.iter().zip(&t_pos).enumerate() {
                    let angle = (se_minus(sp, se, ss))
                        .angle(&se_minus(tp, te, ts))
                        .to_degrees();
                    assert!(angle < 0.5, "{pair}: {part} at frame {f}: {angle} deg");
                }
            }
            let k = out.report.leg_ratio;
            for (f, touch) in out.report.contacts.iter().enumerate() {
                for (side, foot) in [(0, BodyPart::LeftFoot), (1, BodyPart::RightFoot)] {
                    if touch[side] {
                        contacts += 1;
                        let want = k * foot_height(source, &s_pos[f], foot);
                        let got = foot_height(&out.motion, &t_pos[f], foot);
                        assert!(
                            (got - want).abs() < 0.01,
                            "{pair}: {foot} at {f}: {got} / {want}"
                        );
                    }
                }
            }
        }
    }
    assert!(contacts > 0, "the fixtures' walk has foot contacts");
}

fn se_minus(p: &[nalgebra::Point3<f64>], end: usize, start: usize) -> Vector3<f64> {
    p[end] - p[start]
}

#[test]
fn the_retargeted_motion_writes_as_bvh_and_reads_back_the_same() {
    let out = onto(&rig("cmu.bvh"), &rig("unreal.bvh"));
    let mut text = Vec::new();
    write_bvh(&out.motion, &mut text).unwrap();
    let text = String::from_utf8(text).unwrap();
    let back = parse_bvh(&text, "back.bvh", &BvhOptions::default()).unwrap();
    assert_eq!(back.frames(), out.motion.frames());
    assert_eq!(back.unit(), out.motion.unit());
    assert_eq!(back.up(), out.motion.up());
    assert_eq!(
        back.skeleton().joints.len(),
        out.motion.skeleton().joints.len()
    );
    assert!(max_gap(&back, &out.motion, 1.0) < 1e-12);
}

/// The report asked for by issue 21: full CMU 01_01 and 01_03 onto the Mixamo and minimal
/// rigs, mean and worst joint-position error and runtime (printed; run with --nocapture).
#[test]
fn full_cmu_clips_onto_mixamo_and_minimal_rigs_report() {
    let targets = [rig("mixamo.bvh"), rig("minimal_16.bvh")];
    for clip in ["01_01.bvh", "01_03.bvh"] {
        let Some(source) = cmu_motion(clip) else {
            return;
        };
        for target in &targets {
            let start = Instant::now();
            let out = onto(&source, target);
            let took = start.elapsed().as_secs_f64();
            let r = &out.report;
            println!(
                "{clip} ({} frames) onto {}: mean {:.1} mm, worst {:.1} mm (frame {}), ratio {:.3}, {:.3} s",
                source.frame_count(),
                target.source(),
                m_to_mm(r.mean_error_m),
                m_to_mm(r.worst_error_m),
                r.worst_frame,
                r.leg_ratio,
                took
            );
            for line in r.summary() {
                println!("    {line}");
            }
            assert_eq!(out.motion.frame_count(), source.frame_count());
            assert!(r.mean_error_m.is_finite() && r.worst_error_m < 1.0);
        }
    }
}

#[test]
fn the_retarget_command_writes_bvh_and_reports_and_refuses_a_quadruped() {
    let dir = TestDir::new();
    let rigs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/rigs");
    let (src, onto_rig) = (rigs.join("cmu.bvh"), rigs.join("minimal_16.bvh"));
    let command = |onto: &std::path::Path, out: &std::path::Path| {
        let words = ["retarget", src.to_str().unwrap(), "--onto"];
        let mut args: Vec<&str> = words.to_vec();
        args.extend([onto.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        dir.run(&args)
    };
    let out = dir.join("walk.bvh");
    let run = command(&onto_rig, &out);
    run.assert_success();
    assert!(
        run.stdout.contains("joint-position error"),
        "{}",
        run.stdout
    );
    let back = read_bvh(&out).unwrap();
    assert_eq!(back.frame_count(), 48);
    let joints = rig("minimal_16.bvh").skeleton().joints.len();
    assert_eq!(back.skeleton().joints.len(), joints);
    let bad = command(&rigs.join("quadruped.bvh"), &dir.join("no.bvh"));
    assert_eq!(bad.code, Some(1), "{}", bad.stderr);
    assert!(bad.stderr.contains("quadruped.bvh"), "{}", bad.stderr);
    assert!(!dir.join("no.bvh").exists());
}

/// Issue 18, item 3: a compared take of another rig is put on the set's body before the
/// comparison; one of the set's own skeleton is kept as recorded.
#[test]
fn compared_takes_of_other_rigs_are_put_on_the_sets_body() {
    let set = mosculp::motion::default_motion();
    let mixamo_take = onto(&set, &rig("mixamo.bvh")).motion;
    let body = mosculp::pipeline::onto_body(&set, &[set.clone(), mixamo_take.clone()]).unwrap();
    assert!(!body[0].retargeted, "the set's own skeleton is kept");
    assert_eq!(body[0].motion.frames(), set.frames());
    assert!(body[1].retargeted, "another rig is retargeted");
    assert_eq!(
        body[1].motion.skeleton().joints.len(),
        set.skeleton().joints.len()
    );
    // Back on the set's skeleton, the round trip CMU -> Mixamo -> CMU moves the mapped
    // joints little: bone directions are kept both ways and the bones are the set's again.
    let back = body[1].motion.all_joint_positions();
    let original = set.all_joint_positions();
    let map = set.skeleton().map();
    let mut worst: f64 = 0.0;
    for (part, bone) in &map.bones {
        let bone = bone.as_ref().unwrap_or_else(|e| panic!("{part:?}: {e}"));
        for (a, b) in back.iter().zip(&original) {
            worst = worst.max((a[bone.end] - b[bone.end]).norm());
        }
    }
    println!(
        "CMU -> Mixamo -> CMU: mapped joints within {:.1} mm",
        m_to_mm(worst)
    );
    assert!(worst < 0.15, "{worst} m");
    // A take that is not a human rig is refused, naming it.
    let err = mosculp::pipeline::onto_body(&set, &[rig("quadruped.bvh")]).unwrap_err();
    assert!(err.to_string().contains("quadruped.bvh"), "{err}");
}
