//! Skeletons of many rig conventions mapped to body parts by structure first, names second
//! (issue 21, item 1), with the fixtures of `tests/data/rigs` (written by `make_rigs.py`): CMU,
//! Mixamo, Blender/Rigify, 3ds Max Biped, the Unreal mannequin, Kinect v2, Perception Neuron,
//! a minimal 16-joint rig with no hand joints and the head as an End Site, three rigs of
//! unnamed joints whose sides only the rest pose tells, and a quadruped.

mod common;

use std::path::PathBuf;

use common::bvh::cmu_motion;
use common::cli::TestDir;
use common::facts::{assert_solid, components, winding_number};
use mosculp::fab::{prepare_with, PrepareOptions, Profile};
use mosculp::motion::{read_bvh, BodyPart, MapMethod, Motion, SideSource};

fn rig_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/rigs")
        .join(name)
}

fn rig(name: &str) -> Motion {
    read_bvh(&rig_path(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The joints at both ends of every part, in [`BodyPart::ALL`] order, for every human rig.
type Expected = (&'static str, [(&'static str, &'static str); 16]);

/// The bones of the two unnamed rigs written facing back and Z-up: the same joints in the
/// same order, so the same mapping, found from the rest pose in two different frames.
const UNNAMED_TURNED: [(&str, &str); 16] = [
    ("joint14", "joint14 End"),
    ("joint12", "joint14"),
    ("joint0", "joint12"),
    ("joint5", "joint1"),
    ("joint23", "joint24"),
    ("joint24", "joint25"),
    ("joint25", "joint27 End"),
    ("joint16", "joint17"),
    ("joint17", "joint18"),
    ("joint18", "joint20 End"),
    ("joint5", "joint6"),
    ("joint6", "joint7"),
    ("joint7", "joint8 End"),
    ("joint1", "joint2"),
    ("joint2", "joint3"),
    ("joint3", "joint4 End"),
];

const HUMAN_RIGS: [Expected; 11] = [
    (
        "cmu.bvh",
        [
            ("Head", "Head End"),
            ("Neck", "Head"),
            ("LowerBack", "Neck"),
            ("LeftUpLeg", "RightUpLeg"),
            ("LeftArm", "LeftForeArm"),
            ("LeftForeArm", "LeftHand"),
            ("LeftHand", "LFingers End"),
            ("RightArm", "RightForeArm"),
            ("RightForeArm", "RightHand"),
            ("RightHand", "RFingers End"),
            ("LeftUpLeg", "LeftLeg"),
            ("LeftLeg", "LeftFoot"),
            ("LeftFoot", "LeftToeBase End"),
            ("RightUpLeg", "RightLeg"),
            ("RightLeg", "RightFoot"),
            ("RightFoot", "RightToeBase End"),
        ],
    ),
    (
        "mixamo.bvh",
        [
            ("mixamorig:Head", "mixamorig:HeadTop_End End"),
            ("mixamorig:Neck", "mixamorig:Head"),
            ("mixamorig:Spine", "mixamorig:Neck"),
            ("mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"),
            ("mixamorig:LeftArm", "mixamorig:LeftForeArm"),
            ("mixamorig:LeftForeArm", "mixamorig:LeftHand"),
            ("mixamorig:LeftHand", "mixamorig:LeftHandThumb3 End"),
            ("mixamorig:RightArm", "mixamorig:RightForeArm"),
            ("mixamorig:RightForeArm", "mixamorig:RightHand"),
            ("mixamorig:RightHand", "mixamorig:RightHandThumb3 End"),
            ("mixamorig:LeftUpLeg", "mixamorig:LeftLeg"),
            ("mixamorig:LeftLeg", "mixamorig:LeftFoot"),
            ("mixamorig:LeftFoot", "mixamorig:LeftToeBase End"),
            ("mixamorig:RightUpLeg", "mixamorig:RightLeg"),
            ("mixamorig:RightLeg", "mixamorig:RightFoot"),
            ("mixamorig:RightFoot", "mixamorig:RightToeBase End"),
        ],
    ),
    (
        "rigify.bvh",
        [
            ("DEF-spine.006", "DEF-spine.006 End"),
            ("DEF-spine.004", "DEF-spine.006"),
            ("DEF-spine", "DEF-spine.004"),
            ("DEF-thigh.L", "DEF-thigh.R"),
            ("DEF-upper_arm.L", "DEF-forearm.L"),
            ("DEF-forearm.L", "DEF-hand.L"),
            ("DEF-hand.L", "DEF-f_index.02.L End"),
            ("DEF-upper_arm.R", "DEF-forearm.R"),
            ("DEF-forearm.R", "DEF-hand.R"),
            ("DEF-hand.R", "DEF-f_index.02.R End"),
            ("DEF-thigh.L", "DEF-shin.L"),
            ("DEF-shin.L", "DEF-foot.L"),
            ("DEF-foot.L", "DEF-toe.L End"),
            ("DEF-thigh.R", "DEF-shin.R"),
            ("DEF-shin.R", "DEF-foot.R"),
            ("DEF-foot.R", "DEF-toe.R End"),
        ],
    ),
    (
        "biped.bvh",
        [
            ("Bip01 Head", "Bip01 HeadNub End"),
            ("Bip01 Neck", "Bip01 Head"),
            ("Bip01 Spine", "Bip01 Neck"),
            ("Bip01 L Thigh", "Bip01 R Thigh"),
            ("Bip01 L UpperArm", "Bip01 L Forearm"),
            ("Bip01 L Forearm", "Bip01 L Hand"),
            ("Bip01 L Hand", "Bip01 L Finger01 End"),
            ("Bip01 R UpperArm", "Bip01 R Forearm"),
            ("Bip01 R Forearm", "Bip01 R Hand"),
            ("Bip01 R Hand", "Bip01 R Finger01 End"),
            ("Bip01 L Thigh", "Bip01 L Calf"),
            ("Bip01 L Calf", "Bip01 L Foot"),
            ("Bip01 L Foot", "Bip01 L Toe0 End"),
            ("Bip01 R Thigh", "Bip01 R Calf"),
            ("Bip01 R Calf", "Bip01 R Foot"),
            ("Bip01 R Foot", "Bip01 R Toe0 End"),
        ],
    ),
    (
        "unreal.bvh",
        [
            ("head", "head End"),
            ("neck_01", "head"),
            ("spine_01", "neck_01"),
            ("thigh_l", "thigh_r"),
            ("upperarm_l", "lowerarm_l"),
            ("lowerarm_l", "hand_l"),
            ("hand_l", "index_03_l End"),
            ("upperarm_r", "lowerarm_r"),
            ("lowerarm_r", "hand_r"),
            ("hand_r", "index_03_r End"),
            ("thigh_l", "calf_l"),
            ("calf_l", "foot_l"),
            ("foot_l", "ball_l End"),
            ("thigh_r", "calf_r"),
            ("calf_r", "foot_r"),
            ("foot_r", "ball_r End"),
        ],
    ),
    (
        "kinect_v2.bvh",
        [
            ("Head", "Head End"),
            ("Neck", "Head"),
            ("SpineBase", "Neck"),
            ("HipLeft", "HipRight"),
            ("ShoulderLeft", "ElbowLeft"),
            ("ElbowLeft", "WristLeft"),
            ("WristLeft", "HandTipLeft End"),
            ("ShoulderRight", "ElbowRight"),
            ("ElbowRight", "WristRight"),
            ("WristRight", "HandTipRight End"),
            ("HipLeft", "KneeLeft"),
            ("KneeLeft", "AnkleLeft"),
            ("AnkleLeft", "FootLeft End"),
            ("HipRight", "KneeRight"),
            ("KneeRight", "AnkleRight"),
            ("AnkleRight", "FootRight End"),
        ],
    ),
    (
        "neuron.bvh",
        [
            ("Head", "Head End"),
            ("Neck", "Head"),
            ("Spine", "Neck"),
            ("LeftUpLeg", "RightUpLeg"),
            ("LeftArm", "LeftForeArm"),
            ("LeftForeArm", "LeftHand"),
            ("LeftHand", "LeftHandThumb3 End"),
            ("RightArm", "RightForeArm"),
            ("RightForeArm", "RightHand"),
            ("RightHand", "RightHandThumb3 End"),
            ("LeftUpLeg", "LeftLeg"),
            ("LeftLeg", "LeftFoot"),
            ("LeftFoot", "LeftFoot End"),
            ("RightUpLeg", "RightLeg"),
            ("RightLeg", "RightFoot"),
            ("RightFoot", "RightFoot End"),
        ],
    ),
    (
        "minimal_16.bvh",
        [
            ("Neck", "Neck End"),
            ("Chest", "Neck"),
            ("Spine", "Chest"),
            ("LeftUpperLeg", "RightUpperLeg"),
            ("LeftUpperArm", "LeftLowerArm"),
            ("LeftLowerArm", "LeftLowerArm End"),
            ("LeftLowerArm End", "LeftLowerArm End"),
            ("RightUpperArm", "RightLowerArm"),
            ("RightLowerArm", "RightLowerArm End"),
            ("RightLowerArm End", "RightLowerArm End"),
            ("LeftUpperLeg", "LeftLowerLeg"),
            ("LeftLowerLeg", "LeftFoot"),
            ("LeftFoot", "LeftFoot End"),
            ("RightUpperLeg", "RightLowerLeg"),
            ("RightLowerLeg", "RightFoot"),
            ("RightFoot", "RightFoot End"),
        ],
    ),
    (
        "unnamed_y_up.bvh",
        [
            ("joint14", "joint14 End"),
            ("joint12", "joint14"),
            ("joint0", "joint12"),
            ("joint1", "joint5"),
            ("joint16", "joint17"),
            ("joint17", "joint18"),
            ("joint18", "joint20 End"),
            ("joint23", "joint24"),
            ("joint24", "joint25"),
            ("joint25", "joint27 End"),
            ("joint1", "joint2"),
            ("joint2", "joint3"),
            ("joint3", "joint4 End"),
            ("joint5", "joint6"),
            ("joint6", "joint7"),
            ("joint7", "joint8 End"),
        ],
    ),
    ("unnamed_facing_back.bvh", UNNAMED_TURNED),
    ("unnamed_z_up.bvh", UNNAMED_TURNED),
];

#[test]
fn every_rig_maps_each_part_to_its_joints() {
    for (name, expected) in HUMAN_RIGS {
        let m = rig(name);
        let map = m.skeleton().map();
        assert!(map.is_complete(), "{name}: {:?}", map.method);
        let names = m.skeleton().joint_names();
        for ((part, bone), (start, end)) in map.bones.iter().zip(expected) {
            let bone = bone.as_ref().unwrap();
            assert_eq!(bone.part, *part);
            assert_eq!(
                (names[bone.start], names[bone.end]),
                (start, end),
                "{name}: {part}"
            );
            assert_eq!(m.skeleton().bone(*part).unwrap(), *bone, "{name}: {part}");
        }
        // every joint belongs to a part: fingers, toes, twist bones and props included
        for (j, part) in map.joint_parts.iter().enumerate() {
            assert!(part.is_some(), "{name}: joint {} has no part", names[j]);
        }
    }
}

#[test]
fn sides_come_from_names_where_they_say_so_else_from_the_rest_pose() {
    for (name, _) in HUMAN_RIGS {
        let m = rig(name);
        let expected = if name.starts_with("unnamed") {
            SideSource::RestPose
        } else {
            SideSource::Names
        };
        assert_eq!(
            m.skeleton().map().method,
            MapMethod::Structure {
                leg_sides: expected,
                arm_sides: expected
            },
            "{name}"
        );
    }
    // The unnamed rigs are one skeleton, written left limbs first facing +Z (Y up), and right
    // limbs first facing -Z (Y up) and facing +Y (Z up): joint1 is the left thigh in the first
    // and the right thigh in the others.
    for (name, left_thigh) in [
        ("unnamed_y_up.bvh", "joint1"),
        ("unnamed_facing_back.bvh", "joint5"),
        ("unnamed_z_up.bvh", "joint5"),
    ] {
        let m = rig(name);
        let bone = m.skeleton().bone(BodyPart::LeftThigh).unwrap();
        assert_eq!(m.skeleton().joint_names()[bone.start], left_thigh, "{name}");
    }
}

#[test]
fn parts_of_each_rig_are_where_a_body_has_them() {
    // in the world frame (+Z up) at rest: head above the chest above the pelvis above the
    // knees above the feet; hands and feet of one side on one side of the body
    for (name, _) in HUMAN_RIGS {
        let m = rig(name);
        let rest = m.rest_positions();
        let at = |p: BodyPart| rest[m.skeleton().bone(p).unwrap().start];
        use BodyPart::*;
        assert!(
            at(Head).z > at(Neck).z && at(Neck).z > at(Pelvis).z,
            "{name}"
        );
        assert!(at(LeftShin).z < at(LeftThigh).z, "{name}");
        assert!(at(RightFoot).z < at(RightShin).z, "{name}");
        let across = at(LeftThigh) - at(RightThigh);
        let arms = at(LeftForearm) - at(RightForearm);
        assert!(
            across.dot(&arms) > 0.0,
            "{name}: arms and legs disagree on sides"
        );
    }
}

#[test]
fn every_rig_sculpts_and_prints_to_one_watertight_body() {
    let j750 = Profile::load("j750").unwrap();
    for (name, _) in HUMAN_RIGS {
        let m = rig(name);
        let sculpture = mosculp::sculpt::sculpt(&m).unwrap_or_else(|e| panic!("{name}: {e}"));
        let job = prepare_with(&sculpture.scene, &j750, &PrepareOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let solid = job.solid_mm.mesh();
        assert_solid(solid, name);
        assert_eq!(components(solid), 1, "{name}: {}", job.report);
        assert!(job.report.passes(), "{name}: {}", job.report);
    }
}

#[test]
fn a_quadruped_is_not_taken_for_a_human() {
    let m = rig("quadruped.bvh");
    let map = m.skeleton().map();
    match &map.method {
        MapMethod::Names { not_human } => assert!(not_human.contains("spine runs across")),
        other => panic!("{other:?}"),
    }
    assert!(!map.is_complete());
    let err = m
        .skeleton()
        .bone(BodyPart::LeftHand)
        .unwrap_err()
        .to_string();
    assert!(err.contains("not a human one"), "{err}");
    assert!(err.contains("need a human skeleton"), "{err}");
}

#[test]
fn a_quadruped_sculpts_and_prints_as_one_capsule_per_bone() {
    let m = rig("quadruped.bvh");
    let sculpture =
        mosculp::sculpt::sculpt(&m).expect("a skeleton that is not human still sculpts");
    assert_eq!(
        sculpture.scene.parts[0].name,
        "sculpture (one capsule per bone)"
    );
    assert!(
        sculpture.notes[0].contains("not a human skeleton"),
        "{:?}",
        sculpture.notes
    );
    // 25 joints have a parent (26 joints, one root), none of zero length.
    assert!(
        sculpture.notes[0].contains("25 bones"),
        "{:?}",
        sculpture.notes
    );
    let mesh = &sculpture.scene.parts[0].mesh;
    assert_solid(mesh, "quadruped");
    // Every joint of every frame (the bones' ends: capsule centres) lies inside the solid,
    // by the generalised winding number of the tests' own.
    for (f, frame) in m.all_joint_positions().iter().enumerate() {
        for (j, p) in frame.iter().enumerate() {
            let w = winding_number(mesh, p);
            assert!(
                w > 0.5,
                "frame {f}, joint {j} outside the sculpture (winding {w})"
            );
        }
    }
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&sculpture.scene, &j750, &PrepareOptions::default()).unwrap();
    assert_solid(job.solid_mm.mesh(), "quadruped print");
    assert_eq!(components(job.solid_mm.mesh()), 1, "{}", job.report);
    assert!(job.report.passes(), "{}", job.report);

    // Asking for human parts of it is refused, saying a human skeleton is needed.
    let options = mosculp::sculpt::SculptOptions {
        parts: vec![BodyPart::LeftHand],
        ..Default::default()
    };
    let err = mosculp::sculpt::sculpt_with(&m, &options)
        .unwrap_err()
        .to_string();
    assert!(err.contains("need a human skeleton"), "{err}");
    // So are motion volumes, which compare human body parts.
    let dir = TestDir::new();
    let path = rig_path("quadruped.bvh");
    let run = dir.run(&["volumes", path.to_str().unwrap()]);
    assert_eq!(run.code, Some(1), "{}", run.stderr);
    assert!(run.stderr.contains("human"), "{}", run.stderr);
}

#[test]
fn cmu_01_01_is_mapped_by_its_structure_and_names() {
    let Some(m) = cmu_motion("01_01.bvh") else {
        return;
    };
    let map = m.skeleton().map();
    assert!(map.is_complete());
    assert_eq!(
        map.method,
        MapMethod::Structure {
            leg_sides: SideSource::Names,
            arm_sides: SideSource::Names
        }
    );
    // the same table as the hand-written CMU-named rig
    let names = m.skeleton().joint_names();
    for ((_, bone), (start, end)) in map.bones.iter().zip(HUMAN_RIGS[0].1) {
        let bone = bone.as_ref().unwrap();
        assert_eq!((names[bone.start], names[bone.end]), (start, end));
    }
}

#[test]
fn inspect_prints_the_mapping_units_up_axis_and_timing() {
    let dir = TestDir::new();
    let minimal = rig_path("minimal_16.bvh");
    let run = dir.run(&["inspect", minimal.to_str().unwrap()]);
    run.assert_success();
    let out = &run.stdout;
    for line in [
        "16 joints and 5 end sites, 48 frames at 30 fps (1.600 s)",
        "units: cm (detected",
        "up axis: y (detected",
        "mapping: by structure",
        "left-forearm     LeftLowerArm -> LeftLowerArm End",
        "head             Neck -> Neck End",
    ] {
        assert!(out.contains(line), "'{line}' missing:\n{out}");
    }
    let run = dir.run(&["inspect", minimal.to_str().unwrap(), "--json", "--up", "y"]);
    run.assert_success();
    let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(v["frames"], 48);
    assert_eq!(v["up"]["why"], "given (--up y)");
    assert_eq!(v["mapping"]["by"], "structure");
    assert_eq!(v["parts"][5]["part"], "left-forearm");
    assert_eq!(v["parts"][5]["end"], "LeftLowerArm End");
    let joints = v["joint_parts"].as_array().unwrap();
    assert!(joints.iter().all(|j| j["part"].is_string()), "{joints:?}");

    let quadruped = rig_path("quadruped.bvh");
    let run = dir.run(&["inspect", quadruped.to_str().unwrap()]);
    run.assert_success();
    assert!(
        run.stdout
            .contains("mapping: by names (not a human structure"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("not a human skeleton"),
        "{}",
        run.stdout
    );
}

#[test]
fn inspect_takes_a_map_file_and_names_the_line_of_its_errors() {
    let dir = TestDir::new();
    let minimal = rig_path("minimal_16.bvh");
    let map = dir.join("map.toml");
    std::fs::write(
        &map,
        "units = \"mm\"\n[parts]\nleft-hand = [\"LeftLowerArm\", \"LeftLowerArm End\"]\n",
    )
    .unwrap();
    let args = [
        "inspect",
        minimal.to_str().unwrap(),
        "--map",
        map.to_str().unwrap(),
    ];
    let run = dir.run(&args);
    run.assert_success();
    assert!(run.stdout.contains("units: mm (given in"), "{}", run.stdout);
    assert!(
        run.stdout
            .contains("left-hand        LeftLowerArm -> LeftLowerArm End (map file)"),
        "{}",
        run.stdout
    );
    std::fs::write(
        &map,
        "[parts]\n\nleft-hand = [\"LeftWrist\", \"LeftLowerArm End\"]\n",
    )
    .unwrap();
    let run = dir.run(&args);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr
            .contains("map.toml, line 3: left hand: no joint called 'LeftWrist'"),
        "{}",
        run.stderr
    );
}

/// A map file reaches every command that reads a motion, not only `inspect`: its unit makes
/// the same rig's sculpture 100 times larger (cm read as m), its part bones decide what a
/// part sweeps, and its errors name the file and line in `sculpt` too.
#[test]
fn sculpt_takes_the_map_file_too() {
    let dir = TestDir::new();
    let minimal = rig_path("minimal_16.bvh");
    let size = |extra: &[&str]| -> f64 {
        let mut args = vec![
            "sculpt",
            minimal.to_str().unwrap(),
            "--parts",
            "left-arm",
            "--no-preview",
            "--json",
            "-o",
            "arm.glb",
        ];
        args.extend_from_slice(extra);
        let run = dir.run(&args);
        run.assert_success();
        let v: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        v["size_m"].as_array().unwrap()[2].as_f64().unwrap()
    };
    let plain = size(&[]);
    let map = dir.join("map.toml");
    let map_arg = map.to_str().unwrap();
    std::fs::write(&map, "units = \"m\"\n").unwrap();
    let in_m = size(&["--map", map_arg]);
    assert!(
        (in_m / plain - 100.0).abs() < 0.5,
        "cm read as m: {plain} m -> {in_m} m"
    );
    // The left arm given as the whole arm chain from the collar: a longer reach than the
    // mapped upper arm, forearm and hand, so a taller sweep.
    std::fs::write(
        &map,
        "[parts]\nleft-upper-arm = [\"LeftCollar\", \"LeftLowerArm\"]\n",
    )
    .unwrap();
    let remapped = size(&["--map", map_arg]);
    assert!(
        (remapped - plain).abs() > 1e-3,
        "the map's bone is swept: {plain} m both times"
    );
    std::fs::write(&map, "[parts]\nleft-hand = [\"LeftWrist\", \"Hips\"]\n").unwrap();
    let run = dir.run(&["sculpt", minimal.to_str().unwrap(), "--map", map_arg]);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr
            .contains("map.toml, line 2: left hand: no joint called 'LeftWrist'"),
        "{}",
        run.stderr
    );
}
