//! The bundled human body: the asset parses (and bad bytes give errors, not panics), the rest
//! body is a closed outward solid at several shapes, its rig maps like a CMU skeleton, and
//! skinning at rest or under a rigid motion is exact.

use mosculp::body::human::{HumanError, HumanModel, HumanShape, BUNDLED_ASSET};
use mosculp::mesh::Solid;
use mosculp::motion::{BodyPart, Side};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

fn shapes() -> Vec<HumanShape> {
    vec![
        HumanShape::default(),
        HumanShape::from_values([0.0, 0.0, 0.0, 0.0, 0.0]),
        HumanShape::from_values([1.0, 1.0, 1.0, 1.0, 1.0]),
        HumanShape::from_values([1.0, 0.3, 0.8, 0.7, 0.2]),
    ]
}

#[test]
fn bundled_asset_parses_with_the_expected_counts() {
    let model = HumanModel::bundled();
    assert_eq!(model.base_vertices().len(), 13380);
    assert_eq!(model.triangles().len(), 26756);
    assert_eq!(model.joints().len(), 38);
    assert_eq!(model.joints()[0].name, "Hips");
    assert_eq!(model.target_count(), 96);
    for (_, ws) in model.skin_weights() {
        assert!((ws.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn rest_body_is_a_closed_outward_solid_at_every_shape() {
    for shape in shapes() {
        let body = HumanModel::bundled().shaped(&shape).unwrap();
        Solid::new(body.rest_mesh()).unwrap_or_else(|e| panic!("{shape:?}: {e}"));
    }
}

#[test]
fn average_body_is_an_adult_standing_on_its_feet_facing_minus_y() {
    let body = HumanModel::bundled()
        .shaped(&HumanShape::default())
        .unwrap();
    let (lo, hi) = body.vertices().iter().fold(
        (Vector3::repeat(f64::MAX), Vector3::repeat(f64::MIN)),
        |(lo, hi), p| (lo.inf(&p.coords), hi.sup(&p.coords)),
    );
    let height = hi.z - lo.z;
    assert!((1.55..1.90).contains(&height), "height {height} m");
    let skeleton = body.skeleton();
    let toe = body.joints()[skeleton.find_joint("LeftToeBase").unwrap()];
    let ankle = body.joints()[skeleton.find_joint("LeftFoot").unwrap()];
    assert!(toe.y < ankle.y - 0.05, "toes point to -Y");
    let left_hip = body.joints()[skeleton.find_joint("LeftUpLeg").unwrap()];
    assert!(left_hip.x > 0.05, "the left leg is on +X when facing -Y");
}

#[test]
fn the_rig_maps_like_a_cmu_skeleton() {
    let body = HumanModel::bundled()
        .shaped(&HumanShape::default())
        .unwrap();
    let skeleton = body.skeleton();
    let map = skeleton.map();
    assert!(map.is_complete(), "{:?}", map.bones);
    let name = |j: usize| skeleton.joints[j].name.as_str();
    let expect = [
        (BodyPart::Head, "Head", "Head End"),
        (BodyPart::LeftUpperArm, "LeftArm", "LeftForeArm"),
        (BodyPart::LeftForearm, "LeftForeArm", "LeftHand"),
        (BodyPart::RightUpperArm, "RightArm", "RightForeArm"),
        (BodyPart::RightForearm, "RightForeArm", "RightHand"),
        (BodyPart::LeftThigh, "LeftUpLeg", "LeftLeg"),
        (BodyPart::LeftShin, "LeftLeg", "LeftFoot"),
        (BodyPart::RightThigh, "RightUpLeg", "RightLeg"),
        (BodyPart::RightShin, "RightLeg", "RightFoot"),
    ];
    for (part, start, end) in expect {
        let bone = skeleton.bone(part).unwrap();
        assert_eq!((name(bone.start), name(bone.end)), (start, end), "{part:?}");
    }
    // Every skin vertex gets a part, and the left hand's vertices lie on the left (+X).
    let parts = body.vertex_parts(&map);
    assert!(parts.iter().all(Option::is_some));
    for (p, v) in parts.iter().zip(body.vertices()) {
        let part = p.unwrap();
        if part.side() == Some(Side::Left) && part != BodyPart::LeftFoot {
            assert!(v.x > 0.0, "{part:?} vertex at {v}");
        }
    }
}

#[test]
fn skinning_at_rest_and_under_one_rigid_motion_is_exact() {
    let body = HumanModel::bundled()
        .shaped(&HumanShape::from_values([0.2, 0.6, 0.4, 0.7, 0.9]))
        .unwrap();
    let motion = body.rest_motion().unwrap();
    let rest = body.skin(&motion.joint_transforms(0)).unwrap();
    for (a, b) in rest.iter().zip(body.vertices()) {
        assert!((a - b).norm() < 1e-12);
    }
    // The same rigid motion on every joint moves the skin rigidly.
    let rigid = Isometry3::from_parts(
        Translation3::new(0.3, -1.2, 0.5),
        UnitQuaternion::from_euler_angles(0.4, -0.2, 1.1),
    );
    let pose: Vec<_> = body
        .joints()
        .iter()
        .map(|j| rigid * Translation3::from(j.coords))
        .collect();
    let moved = body.skin(&pose).unwrap();
    for (a, b) in moved.iter().zip(body.vertices()) {
        assert!((a - rigid * b).norm() < 1e-12);
    }
    assert!(matches!(
        body.skin(&pose[1..]),
        Err(HumanError::PoseLength {
            given: 37,
            expected: 38
        })
    ));
}

#[test]
fn shapes_out_of_range_are_errors() {
    let model = HumanModel::bundled();
    let bad = HumanShape {
        height: 1.5,
        ..HumanShape::default()
    };
    assert!(matches!(
        model.shaped(&bad),
        Err(HumanError::ShapeOutOfRange { name: "height", .. })
    ));
    let nan = HumanShape {
        gender: f64::NAN,
        ..HumanShape::default()
    };
    assert!(model.shaped(&nan).is_err());
}

#[test]
fn bad_asset_bytes_are_errors_naming_the_place() {
    // Every truncation and a flipped byte in each section: an error (or, for a flip that
    // keeps the data valid, a model), never a panic.
    let n = BUNDLED_ASSET.len();
    for cut in [0, 7, 8, 12, 40, 1000, 200_000, n / 2, n - 5, n - 1] {
        let e = HumanModel::parse(&BUNDLED_ASSET[..cut], "cut.bin").unwrap_err();
        assert!(
            e.to_string().starts_with("cut.bin: bad body asset at byte"),
            "{e}"
        );
    }
    let mut extra = BUNDLED_ASSET.to_vec();
    extra.push(0);
    assert!(HumanModel::parse(&extra, "extra.bin").is_err());
    let mut bytes = BUNDLED_ASSET.to_vec();
    bytes[0] = b'X';
    let e = HumanModel::parse(&bytes, "magic.bin").unwrap_err();
    assert!(e.to_string().contains("magic"), "{e}");
    for at in (8..n).step_by(n / 23) {
        let mut bytes = BUNDLED_ASSET.to_vec();
        bytes[at] ^= 0xff;
        let _ = HumanModel::parse(&bytes, "flip.bin");
    }
}
