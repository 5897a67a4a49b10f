//! BVH reading, writing and forward kinematics against closed forms, hand-written fixtures and
//! the real CMU clips (skipped with a notice when `assimp-testmodels` is not installed).

mod common;

use common::bvh::{cmu_path, fixture};

use mosculp::motion::{
    default_motion, parse_bvh, read_bvh, read_bvh_with, write_bvh, write_bvh_file, BvhOptions,
    Channel, LengthUnit, Motion, Skeleton, UpAxis, DEFAULT_MOTION_BVH,
};
use nalgebra::{Point3, Rotation3, Unit, Vector3};

fn close(a: &Point3<f64>, b: &Point3<f64>, tol: f64) -> bool {
    (a - b).norm() <= tol
}

/// File (x, y, z) of a Y-up file in world axes.
fn yup(x: f64, y: f64, z: f64) -> Point3<f64> {
    Point3::new(x, -z, y)
}

fn axis(c: char) -> Unit<Vector3<f64>> {
    match c {
        'X' => Vector3::x_axis(),
        'Y' => Vector3::y_axis(),
        _ => Vector3::z_axis(),
    }
}

/// Independent reference: the rotation of angles (degrees, in channel order) built from
/// nalgebra's axis-angle rotations, leftmost channel outermost.
fn reference_rotation(order: &str, angles: [f64; 3]) -> Rotation3<f64> {
    order
        .chars()
        .zip(angles)
        .fold(Rotation3::identity(), |r, (c, a)| {
            r * Rotation3::from_axis_angle(&axis(c), a.to_radians())
        })
}

#[test]
fn forward_kinematics_closed_form_every_rotation_order() {
    // frame 1: root at (1,2,3), rotated 90 degrees about the first and second channel axes.
    // Hand-derived knee = R (0,1,0) and tip = R (0,1,1), file axes, before the root offset.
    let by_hand: [(&str, [f64; 3], [f64; 3]); 6] = [
        ("XYZ", [0.0, 0.0, 1.0], [1.0, 0.0, 1.0]),
        ("XZY", [-1.0, 0.0, 0.0], [-1.0, -1.0, 0.0]),
        ("YXZ", [1.0, 0.0, 0.0], [1.0, -1.0, 0.0]),
        ("YZX", [0.0, 0.0, 1.0], [1.0, 0.0, 1.0]),
        ("ZXY", [0.0, 0.0, 1.0], [1.0, 0.0, 1.0]),
        ("ZYX", [-1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]),
    ];
    for (order, knee, tip) in by_hand {
        let path = fixture(&format!("fk_{}.bvh", order.to_lowercase()));
        let m = read_bvh(&path).unwrap();
        assert_eq!(m.unit(), LengthUnit::Metre, "{order}");
        assert_eq!(m.up(), UpAxis::Y, "{order}");
        assert_eq!(m.frame_count(), 4);

        // rest: root at origin, knee one up, tip one forward of the knee
        let p = m.joint_positions(0);
        assert!(
            close(&p[1], &yup(0.0, 1.0, 0.0), 1e-12) && close(&p[2], &yup(0.0, 1.0, 1.0), 1e-12)
        );

        let p = m.joint_positions(1);
        assert!(
            close(&p[0], &yup(1.0, 2.0, 3.0), 1e-12),
            "{order} root {:?}",
            p[0]
        );
        let k = yup(1.0 + knee[0], 2.0 + knee[1], 3.0 + knee[2]);
        let t = yup(1.0 + tip[0], 2.0 + tip[1], 3.0 + tip[2]);
        assert!(close(&p[1], &k, 1e-12), "{order} knee {:?} vs {k:?}", p[1]);
        assert!(close(&p[2], &t, 1e-12), "{order} tip {:?} vs {t:?}", p[2]);

        // frame 2: arbitrary angles on both joints, against the axis-angle reference
        let r0 = reference_rotation(order, [30.0, -45.0, 60.0]);
        let r1 = reference_rotation(order, [10.0, 20.0, -30.0]);
        let knee = r0 * Vector3::new(0.0, 1.0, 0.0);
        let tip = knee + r0 * r1 * Vector3::new(0.0, 0.0, 1.0);
        let p = m.joint_positions(2);
        assert!(close(&p[1], &yup(knee.x, knee.y, knee.z), 1e-12), "{order}");
        assert!(close(&p[2], &yup(tip.x, tip.y, tip.z), 1e-12), "{order}");

        // frame 3: only the child turns; the knee stays put
        let r1 = reference_rotation(order, [90.0, 90.0, 0.0]);
        let tip = Vector3::new(0.0, 1.0, 0.0) + r1 * Vector3::new(0.0, 0.0, 1.0);
        let p = m.joint_positions(3);
        assert!(close(&p[1], &yup(0.0, 1.0, 0.0), 1e-12));
        assert!(close(&p[2], &yup(tip.x, tip.y, tip.z), 1e-12), "{order}");

        // world transforms: rotation is relative to rest, in world axes
        let pose = m.joint_transforms(2);
        let rest = m.rest_positions();
        let moved = pose[1] * Point3::from(rest[2] - rest[1]);
        assert!(close(&moved, &m.joint_positions(2)[2], 1e-12), "{order}");
    }
}

#[test]
fn z_up_option_keeps_file_axes() {
    let opts = BvhOptions {
        up: Some(UpAxis::Z),
        ..BvhOptions::default()
    };
    let m = read_bvh_with(&fixture("fk_zyx.bvh"), &opts).unwrap();
    assert_eq!(m.up(), UpAxis::Z);
    let p = m.joint_positions(1);
    assert!(close(&p[0], &Point3::new(1.0, 2.0, 3.0), 1e-12));
    assert!(
        close(&p[2], &Point3::new(0.0, 3.0, 3.0), 1e-12),
        "{:?}",
        p[2]
    );
}

#[test]
fn unit_option_scales_everything() {
    let opts = BvhOptions {
        unit: Some(LengthUnit::Centimetre),
        ..BvhOptions::default()
    };
    let m = read_bvh_with(&fixture("fk_zyx.bvh"), &opts).unwrap();
    assert_eq!(m.metres_per_unit(), 0.01);
    let p = m.joint_positions(1);
    assert!(close(&p[0], &yup(0.01, 0.02, 0.03), 1e-14));
    assert!(close(&p[2], &yup(0.0, 0.03, 0.03), 1e-14), "{:?}", p[2]);
}

#[test]
fn six_channels_below_the_root_in_any_order() {
    let m = read_bvh(&fixture("six_channels_below_root.bvh")).unwrap();
    assert_eq!(m.skeleton().joints[1].channels.len(), 6);
    assert_eq!(m.skeleton().joints[1].channels[0], Channel::Yrotation);
    let p = m.joint_positions(0);
    // slider at offset (0,1,0) + position channels (0.5, 0.75, 0.25); Ry(90) takes the end
    // site offset (1,0,0) to (0,0,-1)
    assert!(close(&p[1], &yup(0.5, 1.75, 0.25), 1e-12), "{:?}", p[1]);
    assert!(close(&p[2], &yup(0.5, 1.75, -0.75), 1e-12), "{:?}", p[2]);
}

#[test]
fn crlf_tabs_odd_spacing_and_trailing_blank_lines() {
    let bytes = std::fs::read(fixture("crlf_tabs.bvh")).unwrap();
    assert!(
        bytes.windows(2).any(|w| w == b"\r\n"),
        "fixture lost its CRLF line ends"
    );
    let m = read_bvh(&fixture("crlf_tabs.bvh")).unwrap();
    let names: Vec<&str> = m.skeleton().joint_names();
    assert_eq!(
        names,
        [
            "Hips",
            "Left Up Leg",
            "Left Up Leg End",
            "Chest",
            "Chest End"
        ]
    );
    assert_eq!(m.frame_count(), 2);
    assert_eq!(m.frame_time(), 0.5);
    assert_eq!(m.unit(), LengthUnit::Metre);
    let p = m.joint_positions(0);
    assert!(close(&p[3], &yup(-0.5, 1.0, 0.0), 1e-12), "{:?}", p[3]);
    let p = m.joint_positions(1);
    assert!(close(&p[3], &yup(0.5, 1.5, 0.0), 1e-12));
    assert!(close(&p[4], &yup(0.2, 1.5, 0.0), 1e-12), "{:?}", p[4]);
    // the same text with LF line ends reads identically
    let lf = String::from_utf8(bytes).unwrap().replace("\r\n", "\n");
    let m2 = parse_bvh(
        &lf,
        &fixture("crlf_tabs.bvh").display().to_string(),
        &BvhOptions::default(),
    )
    .unwrap();
    assert_eq!(m, m2);
}

/// Maximum distance between corresponding joints of two motions over all frames.
fn max_gap(a: &Motion, b: &Motion) -> f64 {
    assert_eq!(a.frame_count(), b.frame_count());
    let (pa, pb) = (a.all_joint_positions(), b.all_joint_positions());
    let mut worst: f64 = 0.0;
    for (fa, fb) in pa.iter().zip(&pb) {
        assert_eq!(fa.len(), fb.len());
        for (x, y) in fa.iter().zip(fb) {
            worst = worst.max((x - y).norm());
        }
    }
    worst
}

#[test]
fn round_trip_cmu_clips_to_a_nanometre() {
    for name in ["01_01.bvh", "01_03.bvh"] {
        let Some(path) = cmu_path(name) else { continue };
        let m = read_bvh(&path).unwrap();
        assert_eq!(m.unit(), LengthUnit::Cmu, "{name}");
        assert_eq!(m.up(), UpAxis::Y, "{name}");
        assert_eq!(
            m.skeleton().joints.len(),
            38,
            "{name}: 31 joints and 7 end sites"
        );
        assert_eq!(m.skeleton().channel_count(), 96);
        assert_eq!(m.frame_rate(), 120.0);
        let mut text = Vec::new();
        write_bvh(&m, &mut text).unwrap();
        let back = parse_bvh(
            std::str::from_utf8(&text).unwrap(),
            "round trip",
            &BvhOptions::default(),
        )
        .unwrap();
        assert_eq!(back.unit(), m.unit());
        assert_eq!(back.skeleton().joint_names(), m.skeleton().joint_names());
        let gap = max_gap(&m, &back);
        assert!(gap <= 1e-9, "{name}: {gap} m");
        // and through a file, atomically written
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("copy.bvh");
        write_bvh_file(&m, &out).unwrap();
        let again = read_bvh(&out).unwrap();
        assert!(max_gap(&m, &again) <= 1e-9);
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "temporary file left behind"
        );
    }
}

#[test]
fn cmu_frame_counts_and_hips_height() {
    let Some(path) = cmu_path("01_01.bvh") else {
        return;
    };
    let keep = BvhOptions {
        keep_reference_frame: true,
        ..BvhOptions::default()
    };
    let m = read_bvh_with(&path, &keep).unwrap();
    assert_eq!(m.frame_count(), 2752);
    assert!((m.duration() - 2752.0 / 120.0).abs() < 1e-9);
    // first frame: hips at file (9.3722, 17.8693, -17.3198) CMU units
    let s = LengthUnit::Cmu.metres();
    let p = m.joint_positions(0);
    assert!(close(
        &p[0],
        &yup(9.3722 * s, 17.8693 * s, -17.3198 * s),
        1e-12
    ));
    // bone lengths are rigid: every 3-channel joint stays |offset| from its parent
    let all = m.all_joint_positions();
    for (j, joint) in m.skeleton().joints.iter().enumerate().skip(1) {
        let parent = joint.parent.unwrap();
        let len = joint.offset.norm() * s;
        for frame in all.iter().step_by(97) {
            assert!(
                ((frame[j] - frame[parent]).norm() - len).abs() < 1e-12,
                "{}",
                joint.name
            );
        }
    }
    // the performer stands: in the first frame the head is above the feet by 1.2-1.9 m
    let head = m.skeleton().find_joint("Head").unwrap();
    let toe = m.skeleton().find_joint("LeftToeBase").unwrap();
    let h = p[head].z - p[toe].z;
    assert!(h > 1.2 && h < 1.9, "{h}");
}

/// Rewrites a motion in another length unit (offsets and position channels scaled).
fn rescaled(m: &Motion, unit: LengthUnit) -> Motion {
    let k = m.unit().metres() / unit.metres();
    let mut skeleton = m.skeleton().clone();
    let mut idx = 0;
    let mut is_pos = Vec::new();
    for j in &mut skeleton.joints {
        j.offset *= k;
        for c in &j.channels {
            is_pos.push(c.rotation_axis().is_none());
            idx += 1;
        }
    }
    assert_eq!(idx, m.skeleton().channel_count());
    let mut frames = m.frames().to_vec();
    for row in &mut frames {
        for (v, p) in row.iter_mut().zip(&is_pos) {
            if *p {
                *v *= k;
            }
        }
    }
    Motion::new(skeleton, frames, m.frame_time(), unit, m.up(), m.source()).unwrap()
}

/// Rewrites a Y-up motion as a Z-up file: file (x, y, z) -> (x, -z, y) for offsets and
/// positions; rotations about Y become rotations about Z, those about Z rotations about -Y.
fn to_z_up(m: &Motion) -> Motion {
    let mut skeleton = m.skeleton().clone();
    let mut map = Vec::new();
    for j in &mut skeleton.joints {
        j.offset = Vector3::new(j.offset.x, -j.offset.z, j.offset.y);
        for c in &mut j.channels {
            let (nc, sign) = match *c {
                Channel::Xposition => (Channel::Xposition, 1.0),
                Channel::Yposition => (Channel::Zposition, 1.0),
                Channel::Zposition => (Channel::Yposition, -1.0),
                Channel::Xrotation => (Channel::Xrotation, 1.0),
                Channel::Yrotation => (Channel::Zrotation, 1.0),
                Channel::Zrotation => (Channel::Yrotation, -1.0),
            };
            *c = nc;
            map.push(sign);
        }
    }
    let mut frames = m.frames().to_vec();
    for row in &mut frames {
        for (v, s) in row.iter_mut().zip(&map) {
            *v *= s;
        }
    }
    let (time, unit) = (m.frame_time(), m.unit());
    Motion::new(skeleton, frames, time, unit, UpAxis::Z, m.source()).unwrap()
}

fn reread(m: &Motion) -> Motion {
    let mut text = Vec::new();
    write_bvh(m, &mut text).unwrap();
    parse_bvh(
        std::str::from_utf8(&text).unwrap(),
        "rewritten",
        &BvhOptions::default(),
    )
    .unwrap()
}

#[test]
fn detects_units_of_the_cmu_skeleton_in_other_units() {
    let Some(path) = cmu_path("01_01.bvh") else {
        return;
    };
    let m = read_bvh(&path)
        .unwrap()
        .slice(&mosculp::motion::FrameSpan::parse_frames("0..300").unwrap())
        .unwrap();
    for unit in [
        LengthUnit::Metre,
        LengthUnit::Centimetre,
        LengthUnit::Inch,
        LengthUnit::Millimetre,
    ] {
        let back = reread(&rescaled(&m, unit));
        assert_eq!(back.unit(), unit);
        let gap = max_gap(&m, &back);
        assert!(gap < 1e-9, "{unit}: {gap}");
    }
}

#[test]
fn detects_z_up_and_gives_the_same_world_positions() {
    let Some(path) = cmu_path("01_01.bvh") else {
        return;
    };
    let m = read_bvh(&path)
        .unwrap()
        .slice(&mosculp::motion::FrameSpan::parse_frames("200..400").unwrap())
        .unwrap();
    let z = reread(&to_z_up(&m));
    assert_eq!(z.up(), UpAxis::Z);
    assert_eq!(z.unit(), LengthUnit::Cmu);
    let gap = max_gap(&m, &z);
    assert!(gap < 1e-9, "{gap}");
    // Z-up in centimetres too
    let zc = reread(&rescaled(&to_z_up(&m), LengthUnit::Centimetre));
    assert_eq!((zc.up(), zc.unit()), (UpAxis::Z, LengthUnit::Centimetre));
    assert!(max_gap(&m, &zc) < 1e-9);
}

#[test]
fn hand_written_skeletons_detect_unit_and_up() {
    let cases = [
        ("mixamo_tpose.bvh", LengthUnit::Centimetre, UpAxis::Y),
        ("bip01_zup_inches.bvh", LengthUnit::Inch, UpAxis::Z),
        ("daz_cm.bvh", LengthUnit::Centimetre, UpAxis::Y),
        ("unreal_zup_cm.bvh", LengthUnit::Centimetre, UpAxis::Z),
        ("smpl_m.bvh", LengthUnit::Metre, UpAxis::Y),
    ];
    for (name, unit, up) in cases {
        let m = read_bvh(&fixture(name)).unwrap();
        assert_eq!((m.unit(), m.up()), (unit, up), "{name}");
        // all stand 1.75 m tall, feet on the floor, in world metres with +Z up
        let p = m.joint_positions(0);
        let top = p.iter().map(|q| q.z).fold(f64::MIN, f64::max);
        let bottom = p.iter().map(|q| q.z).fold(f64::MAX, f64::min);
        assert!(
            (top - 1.75).abs() < 1e-6 && bottom.abs() < 1e-6,
            "{name}: {bottom}..{top}"
        );
    }
}

#[test]
fn boxing_file_frame_count_off_by_one_is_reported() {
    // A real exporter's file: 'Frames: 3069' but 3070 frame lines. All are read, with a
    // warning naming the first extra line; with the count corrected there is no warning.
    let Some(path) = cmu_path("Boxing_Toes.bvh") else {
        return;
    };
    let lenient = read_bvh(&path).unwrap();
    assert_eq!(lenient.frame_count(), 3070);
    let msg = lenient.warnings().join("\n");
    assert!(
        msg.starts_with(&format!("{}:3199: ", path.display())),
        "{msg}"
    );
    assert!(
        msg.contains("3070 frame lines, more than the 3069 declared by 'Frames:' on line 128"),
        "{msg}"
    );
    let text =
        std::fs::read_to_string(&path)
            .unwrap()
            .replacen("Frames:    3069", "Frames: 3070", 1);
    let m = parse_bvh(&text, "boxing", &BvhOptions::default()).unwrap();
    assert_eq!((m.unit(), m.up()), (LengthUnit::Centimetre, UpAxis::Y));
    assert_eq!(m.frame_count(), 3070);
    assert_eq!(m.frame_rate(), 100.0);
    assert!(m.warnings().is_empty(), "{:?}", m.warnings());
    assert_eq!(m.frames(), lenient.frames());
}

#[test]
fn writer_output_reads_back_identically_for_fixtures() {
    for name in [
        "crlf_tabs.bvh",
        "six_channels_below_root.bvh",
        "mixamo_tpose.bvh",
        "bip01_zup_inches.bvh",
        "fk_yxz.bvh",
    ] {
        let m = read_bvh(&fixture(name)).unwrap();
        let back = reread(&m);
        assert_eq!(back.frames(), m.frames(), "{name}");
        assert_eq!(back.skeleton(), m.skeleton(), "{name}");
        assert_eq!(back.frame_time(), m.frame_time());
    }
}

#[test]
fn writer_reorders_a_breadth_first_skeleton() {
    // joints in breadth-first order: root, a, b, a1 (child of a)
    let text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\nJOINT a\n{\nOFFSET 1 0 0\nCHANNELS 1 Zrotation\nJOINT a1\n{\nOFFSET 1 0 0\nCHANNELS 1 Zrotation\nEnd Site\n{\nOFFSET 1 0 0\n}\n}\n}\nJOINT b\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0.5 10 20 30\n";
    let m = parse_bvh(text, "t", &BvhOptions::default()).unwrap();
    let dfs = m.skeleton().joint_names();
    assert_eq!(dfs, ["r", "a", "a1", "a1 End", "b", "b End"]);
    // build a breadth-first copy: r, a, b, a1, a1 End, b End
    let order = [0usize, 1, 4, 2, 3, 5];
    let mut inv = [0usize; 6];
    for (new, &old) in order.iter().enumerate() {
        inv[old] = new;
    }
    let joints = order
        .iter()
        .map(|&old| {
            let mut j = m.skeleton().joints[old].clone();
            j.parent = j.parent.map(|p| inv[p]);
            j
        })
        .collect();
    let bfs = Motion::new(
        Skeleton {
            joints,
            part_overrides: Vec::new(),
        },
        vec![vec![0.5, 10.0, 30.0, 20.0]],
        m.frame_time(),
        m.unit(),
        m.up(),
        m.source(),
    )
    .unwrap();
    let expected = m.joint_positions(0);
    let got = bfs.joint_positions(0);
    for (new, &old) in order.iter().enumerate() {
        assert!(close(&got[new], &expected[old], 1e-12));
    }
    let back = reread(&bfs);
    assert_eq!(back.skeleton().joint_names(), dfs);
    assert_eq!(back.frames(), m.frames());
}

#[test]
fn default_motion_is_one_cmu_jump() {
    let m = default_motion();
    assert_eq!(m.source(), "assets/01_01_jump.bvh");
    assert_eq!((m.unit(), m.up()), (LengthUnit::Cmu, UpAxis::Y));
    assert_eq!(m.frame_count(), 360);
    assert!((m.duration() - 3.0).abs() < 1e-9);
    assert!(DEFAULT_MOTION_BVH.len() < 300_000);
    // the hips rise well above standing height during the jump and come back down
    let hips: Vec<f64> = m.all_joint_positions().iter().map(|p| p[0].z).collect();
    let stand = hips[0];
    let peak = hips.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak - stand > 0.15, "jump height {}", peak - stand);
    assert!((hips[hips.len() - 1] - stand).abs() < 0.1);
    // cut from the real file unchanged
    if let Some(path) = cmu_path("01_01.bvh") {
        // the file's frames 20..380; frame 0 of the file is a reference pose, left out
        let full = read_bvh(&path).unwrap();
        assert_eq!(m.frames()[..], full.frames()[19..379]);
        assert!(m.warnings().is_empty(), "{:?}", m.warnings());
        assert_eq!(m.skeleton(), full.skeleton());
    }
}

#[test]
fn a_leading_reference_frame_is_left_out_with_a_note() {
    // the first 40 frames of CMU 01_01: a T-pose frame, then the take
    let with = read_bvh(&fixture("cmu_reference_frame.bvh")).unwrap();
    assert_eq!(with.frame_count(), 39);
    assert_eq!(with.warnings().len(), 1, "{:?}", with.warnings());
    let note = &with.warnings()[0];
    assert!(
        note.contains("cmu_reference_frame.bvh: frame 0 is a reference pose")
            && note.contains("--keep-reference-frame"),
        "{note}"
    );
    let keep = BvhOptions {
        keep_reference_frame: true,
        ..BvhOptions::default()
    };
    let kept = read_bvh_with(&fixture("cmu_reference_frame.bvh"), &keep).unwrap();
    assert_eq!(kept.frame_count(), 40);
    assert!(kept.warnings().is_empty());
    assert_eq!(kept.frames()[1..], with.frames()[..]);
    let check = kept.reference_frame_check().unwrap();
    assert!(check.is_reference(), "{check:?}");
    // the same take without its reference frame loses no frame
    let without = read_bvh(&fixture("cmu_no_reference_frame.bvh")).unwrap();
    assert_eq!(without.frame_count(), 39);
    assert!(without.warnings().is_empty(), "{:?}", without.warnings());
    assert_eq!(without.frames(), with.frames());
}

#[test]
fn takes_without_a_reference_frame_lose_no_frame() {
    let m = default_motion();
    assert_eq!(m.frame_count(), 360);
    assert!(m.warnings().is_empty(), "{:?}", m.warnings());
    for name in [
        "fk_xyz.bvh",
        "fk_zyx.bvh",
        "crlf_tabs.bvh",
        "mixamo_tpose.bvh",
    ] {
        let m = read_bvh(&fixture(name)).unwrap();
        let text = std::fs::read_to_string(fixture(name)).unwrap();
        let declared: usize = text
            .lines()
            .find_map(|l| l.trim().strip_prefix("Frames:"))
            .unwrap()
            .trim()
            .parse()
            .unwrap();
        assert_eq!(m.frame_count(), declared, "{name}");
        assert!(m.warnings().is_empty(), "{name}: {:?}", m.warnings());
    }
}

#[test]
fn full_cmu_clips_start_at_the_first_real_frame() {
    for (name, declared) in [("01_01.bvh", 2752), ("01_03.bvh", 4511)] {
        let Some(path) = cmu_path(name) else { continue };
        let m = read_bvh(&path).unwrap();
        assert_eq!(m.frame_count(), declared - 1, "{name}");
        assert_eq!(m.warnings().len(), 1, "{name}: {:?}", m.warnings());
        let keep = BvhOptions {
            keep_reference_frame: true,
            ..BvhOptions::default()
        };
        let kept = read_bvh_with(&path, &keep).unwrap();
        assert_eq!(kept.frame_count(), declared, "{name}");
        assert_eq!(kept.frames()[1..], m.frames()[..], "{name}");
        let check = kept.reference_frame_check().unwrap();
        eprintln!("{name}: {check:?}");
        assert!(check.is_reference(), "{name}: {check:?}");
        // the take proper has no second reference frame
        assert!(!m.reference_frame_check().unwrap().is_reference(), "{name}");
    }
}
