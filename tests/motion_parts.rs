//! Canonical body parts found in real and hand-written skeletons with different naming.

mod common;

use common::bvh::{cmu_path, fixture};

use mosculp::motion::{parse_bvh, read_bvh, BodyPart, BvhOptions, Motion};

/// Asserts the joint names at both ends of every part.
fn check_names(m: &Motion, expected: &[(BodyPart, &str, &str)]) {
    let names = m.skeleton().joint_names();
    for &(part, start, end) in expected {
        let bone = m
            .skeleton()
            .bone(part)
            .unwrap_or_else(|e| panic!("{}: {e}", m.source()));
        assert_eq!(bone.part, part);
        assert_eq!(
            (names[bone.start], names[bone.end]),
            (start, end),
            "{}: {}",
            m.source(),
            part.name()
        );
    }
    let all = m.skeleton().bones(&BodyPart::ALL).unwrap();
    assert_eq!(all.len(), 16);
}

#[test]
fn every_part_on_the_cmu_skeleton() {
    let Some(path) = cmu_path("01_01.bvh") else {
        return;
    };
    let m = read_bvh(&path).unwrap();
    use BodyPart::*;
    check_names(
        &m,
        &[
            (Head, "Head", "Head End"),
            (Neck, "Neck", "Head"),
            (Torso, "LowerBack", "Neck"),
            (Pelvis, "LeftUpLeg", "RightUpLeg"),
            (LeftUpperArm, "LeftArm", "LeftForeArm"),
            (LeftForearm, "LeftForeArm", "LeftHand"),
            (LeftHand, "LeftHand", "LFingers End"),
            (RightUpperArm, "RightArm", "RightForeArm"),
            (RightForearm, "RightForeArm", "RightHand"),
            (RightHand, "RightHand", "RFingers End"),
            (LeftThigh, "LeftUpLeg", "LeftLeg"),
            (LeftShin, "LeftLeg", "LeftFoot"),
            (LeftFoot, "LeftFoot", "LeftToeBase End"),
            (RightThigh, "RightUpLeg", "RightLeg"),
            (RightShin, "RightLeg", "RightFoot"),
            (RightFoot, "RightFoot", "RightToeBase End"),
        ],
    );
    // left is the performer's left: at rest the left hand is on the +X side of the file
    let rest = m.rest_positions();
    let l = m.skeleton().bone(LeftHand).unwrap().start;
    let r = m.skeleton().bone(RightHand).unwrap().start;
    assert!(rest[l].x > 0.5 && rest[r].x < -0.5);
}

#[test]
fn every_part_on_the_boxing_skeleton() {
    let Some(path) = cmu_path("Boxing_Toes.bvh") else {
        return;
    };
    // the file declares one frame fewer than it holds; correct the count to read it
    let text =
        std::fs::read_to_string(&path)
            .unwrap()
            .replacen("Frames:    3069", "Frames: 3070", 1);
    let m = parse_bvh(&text, "Boxing_Toes.bvh", &BvhOptions::default()).unwrap();
    use BodyPart::*;
    check_names(
        &m,
        &[
            (Head, "Head", "Head End"),
            (Neck, "Neck", "Head"),
            (Torso, "Ab", "Neck"),
            (Pelvis, "LeftHip", "RightHip"),
            (LeftUpperArm, "LeftShoulder", "LeftElbow"),
            (LeftForearm, "LeftElbow", "LeftWrist"),
            (LeftHand, "LeftWrist", "LeftWrist End"),
            (RightThigh, "RightHip", "RightKnee"),
            (RightShin, "RightKnee", "RightAnkle"),
            (RightFoot, "RightAnkle", "RightToes End"),
        ],
    );
}

/// Template lengths of the hand-written skeletons, metres.
fn template_length(part: BodyPart) -> f64 {
    use BodyPart::*;
    match part {
        Head => 0.15,
        Neck => 0.1,
        Pelvis => 0.2,
        LeftUpperArm | RightUpperArm => 0.27,
        LeftForearm | RightForearm => 0.25,
        LeftHand | RightHand => 0.18,
        LeftThigh | RightThigh => 0.43,
        LeftShin | RightShin => 0.44,
        LeftFoot | RightFoot => (0.08f64 * 0.08 + 0.2 * 0.2).sqrt(),
        Torso => 0.4,
    }
}

fn check_lengths(m: &Motion) {
    let rest = m.rest_positions();
    for part in BodyPart::ALL {
        let b = m.skeleton().bone(part).unwrap();
        let len = (rest[b.end] - rest[b.start]).norm();
        assert!(
            (len - template_length(part)).abs() < 1e-6,
            "{}: {part} is {len} m",
            m.source()
        );
    }
}

#[test]
fn every_part_on_a_mixamo_skeleton() {
    let m = read_bvh(&fixture("mixamo_tpose.bvh")).unwrap();
    use BodyPart::*;
    check_names(
        &m,
        &[
            (Head, "mixamorig:Head", "mixamorig:Head End"),
            (Neck, "mixamorig:Neck", "mixamorig:Head"),
            (Torso, "mixamorig:Spine", "mixamorig:Neck"),
            (Pelvis, "mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"),
            (LeftUpperArm, "mixamorig:LeftArm", "mixamorig:LeftForeArm"),
            (LeftForearm, "mixamorig:LeftForeArm", "mixamorig:LeftHand"),
            (
                LeftHand,
                "mixamorig:LeftHand",
                "mixamorig:LeftHandIndex1 End",
            ),
            (RightShin, "mixamorig:RightLeg", "mixamorig:RightFoot"),
            (
                RightFoot,
                "mixamorig:RightFoot",
                "mixamorig:RightToeBase End",
            ),
        ],
    );
    check_lengths(&m);
    assert_eq!(
        m.skeleton().find_joint("LeftArm"),
        m.skeleton().find_joint("mixamorig:LeftArm")
    );
    assert_eq!(
        m.skeleton().find_joint("left_forearm"),
        m.skeleton().find_joint("mixamorig:LeftForeArm")
    );
    assert!(m.skeleton().find_joint("LeftArm").is_some());
    assert_eq!(m.skeleton().find_joint("Tail"), None);
}

#[test]
fn every_part_on_a_3ds_max_biped_skeleton() {
    let m = read_bvh(&fixture("bip01_zup_inches.bvh")).unwrap();
    use BodyPart::*;
    check_names(
        &m,
        &[
            (Head, "Bip01 Head", "Bip01 Head End"),
            (Neck, "Bip01 Neck", "Bip01 Head"),
            (Torso, "Bip01 Spine", "Bip01 Neck"),
            (Pelvis, "Bip01 L Thigh", "Bip01 R Thigh"),
            (LeftUpperArm, "Bip01 L UpperArm", "Bip01 L Forearm"),
            (RightForearm, "Bip01 R Forearm", "Bip01 R Hand"),
            (RightHand, "Bip01 R Hand", "Bip01 R Finger1 End"),
            (LeftShin, "Bip01 L Calf", "Bip01 L Foot"),
            (LeftFoot, "Bip01 L Foot", "Bip01 L Toe0 End"),
        ],
    );
    check_lengths(&m);
}

#[test]
fn every_part_on_daz_unreal_and_smpl_skeletons() {
    use BodyPart::*;
    let daz = read_bvh(&fixture("daz_cm.bvh")).unwrap();
    check_names(
        &daz,
        &[
            (Torso, "abdomen", "neck"),
            (LeftUpperArm, "lShldr", "lForeArm"),
            (LeftForearm, "lForeArm", "lHand"),
            (RightThigh, "rThigh", "rShin"),
            (RightShin, "rShin", "rFoot"),
        ],
    );
    check_lengths(&daz);

    let ue = read_bvh(&fixture("unreal_zup_cm.bvh")).unwrap();
    check_names(
        &ue,
        &[
            (Head, "head", "head End"),
            (Neck, "neck_01", "head"),
            (Torso, "spine_01", "neck_01"),
            (LeftUpperArm, "upperarm_l", "lowerarm_l"),
            (LeftForearm, "lowerarm_l", "hand_l"),
            (LeftThigh, "thigh_l", "calf_l"),
            (RightShin, "calf_r", "foot_r"),
            (RightFoot, "foot_r", "ball_r End"),
        ],
    );
    check_lengths(&ue);

    let smpl = read_bvh(&fixture("smpl_m.bvh")).unwrap();
    check_names(
        &smpl,
        &[
            (Torso, "Spine1", "Neck"),
            (LeftUpperArm, "L_Shoulder", "L_Elbow"),
            (LeftHand, "L_Wrist", "L_Hand End"),
            (LeftFoot, "L_Ankle", "L_Foot End"),
            (Pelvis, "L_Hip", "R_Hip"),
        ],
    );
    check_lengths(&smpl);
}

#[test]
fn missing_parts_name_the_part_and_list_joints() {
    let m = read_bvh(&fixture("crlf_tabs.bvh")).unwrap();
    let err = m
        .skeleton()
        .bone(BodyPart::RightFoot)
        .unwrap_err()
        .to_string();
    assert!(err.contains("right foot"), "{err}");
    assert!(
        err.contains("Hips, Left Up Leg, Left Up Leg End, Chest, Chest End"),
        "{err}"
    );
    let err = m
        .skeleton()
        .bones(&[BodyPart::Head])
        .unwrap_err()
        .to_string();
    assert!(err.contains("head"), "{err}");
}
