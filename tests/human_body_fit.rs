//! The shape fit: a body of known shape is recovered from its own bone lengths (within 1 mm
//! per part), and CMU 01_01's skeleton (the bundled jump) is fitted with its residual per part
//! printed (`--nocapture`).

use mosculp::body::human::{
    fit_shape, fit_to_motion, part_lengths, source_part_lengths, HumanModel, HumanShape, FIT_PARTS,
};
use mosculp::motion::default_motion;

fn lengths_of(shape: &HumanShape) -> Vec<(mosculp::motion::BodyPart, f64)> {
    let body = HumanModel::bundled().shaped(shape).unwrap();
    part_lengths(&body.skeleton(), body.joints())
}

#[test]
fn a_known_shape_is_recovered_from_its_bone_lengths() {
    let model = HumanModel::bundled();
    for known in [
        HumanShape::from_values([0.9, 0.5, 0.5, 0.8, 0.7]),
        HumanShape::from_values([0.1, 0.5, 0.5, 0.25, 0.35]),
        HumanShape::from_values([0.6, 0.3, 0.7, 0.55, 0.9]),
    ] {
        let target = lengths_of(&known);
        assert_eq!(target.len(), 16);
        let fit = fit_shape(model, &target).unwrap();
        let got = lengths_of(&fit.shape);
        for ((part, want), (_, have)) in target.iter().zip(&got) {
            assert!(
                (want - have).abs() < 1e-3,
                "{known:?} -> {:?}: {part:?} {have} m, want {want} m",
                fit.shape
            );
        }
        assert!(fit.rms < 1e-3, "{known:?}: rms {}", fit.rms);
    }
}

#[test]
fn cmu_01_01_is_fitted_with_its_residual_per_part() {
    let motion = default_motion();
    let source = source_part_lengths(&motion);
    let fit = fit_to_motion(HumanModel::bundled(), &motion).unwrap();
    println!(
        "CMU 01_01 fit on the limbs: {:?}, rms {:.4} m",
        fit.shape, fit.rms
    );
    let body = HumanModel::bundled().shaped(&fit.shape).unwrap();
    let fitted = part_lengths(&body.skeleton(), body.joints());
    for ((part, want), (_, have)) in source.iter().zip(&fitted) {
        let mark = if FIT_PARTS.contains(part) {
            "fitted"
        } else {
            ""
        };
        println!(
            "  {:<16} source {want:.4} m  body {have:.4} m  body - source {:+.4} m {mark}",
            part.name(),
            have - want
        );
    }
    assert_eq!(fit.residuals.len(), 8);
    assert!(fit.rms < 0.05, "rms {}", fit.rms);
}
