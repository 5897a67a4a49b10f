//! The Rust skinning of the bundled human body against numpy's (reference/human_lbs.py, which
//! reads the asset file itself and runs its own shaping, forward kinematics and skinning):
//! every posed vertex and joint within 1e-9 m, on four fixed shapes and poses.

use std::path::PathBuf;

use mosculp::body::human::{HumanModel, HumanShape};
use serde_json::Value;

const TOLERANCE_M: f64 = 1e-9;

fn corpus() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("reference/corpus/human")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn check_case(name: &str) {
    let dir = corpus();
    let text = std::fs::read_to_string(dir.join(format!("{name}.json"))).unwrap();
    let case: Value = serde_json::from_str(&text).unwrap();
    let shape: [f64; 5] = floats(&case["shape"]).try_into().unwrap();
    let row = floats(&case["row"]);
    let body = HumanModel::bundled()
        .shaped(&HumanShape::from_values(shape))
        .unwrap();
    let motion = body.rest_motion().unwrap().with_frames(vec![row]).unwrap();
    let pose = motion.joint_transforms(0);

    let joints: Vec<Vec<f64>> = case["posed_joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(floats)
        .collect();
    assert_eq!(joints.len(), pose.len());
    for (j, (want, iso)) in joints.iter().zip(&pose).enumerate() {
        let have = iso.translation.vector;
        let err = (0..3)
            .map(|k| (have[k] - want[k]).abs())
            .fold(0.0, f64::max);
        assert!(err < TOLERANCE_M, "{name}: joint {j} off by {err:e} m");
    }

    let bytes = std::fs::read(dir.join(case["vertices_file"].as_str().unwrap())).unwrap();
    let want: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let have = body.skin(&pose).unwrap();
    assert_eq!(want.len(), have.len() * 3);
    let worst = have
        .iter()
        .zip(want.chunks_exact(3))
        .map(|(h, w)| (0..3).map(|k| (h[k] - w[k]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(worst < TOLERANCE_M, "{name}: a vertex off by {worst:e} m");
    println!("{name}: worst vertex difference {worst:e} m");
}

#[test]
fn rest_pose_matches_numpy() {
    check_case("lbs_average_rest");
}

#[test]
fn bent_pose_matches_numpy() {
    check_case("lbs_average_bent");
}

#[test]
fn wild_pose_of_a_tall_male_matches_numpy() {
    check_case("lbs_tall_male_wild");
}

#[test]
fn bent_pose_of_a_small_female_matches_numpy() {
    check_case("lbs_small_female_bent");
}
