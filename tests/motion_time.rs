//! Frame ranges and resampling on the real CMU clip and the bundled default motion.

mod common;

use common::bvh::cmu_motion;

use mosculp::motion::{default_motion, FrameSpan};

fn max_gap(a: &[Vec<nalgebra::Point3<f64>>], b: &[Vec<nalgebra::Point3<f64>>]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).norm()))
        .fold(0.0, f64::max)
}

#[test]
fn frames_and_time_ranges_agree_on_cmu() {
    // 2751 frames: the file's 2752 less its leading reference pose
    let Some(m) = cmu_motion("01_01.bvh") else {
        return;
    };
    let by_frames = m
        .slice(&FrameSpan::parse_frames("240..480").unwrap())
        .unwrap();
    let by_time = m.slice(&FrameSpan::parse_time("2s..4s").unwrap()).unwrap();
    assert_eq!(by_frames.frame_count(), 240);
    assert_eq!(by_frames.frames(), by_time.frames());
    assert_eq!(by_frames.frames()[0], m.frames()[240]);
    assert_eq!(by_frames.joint_positions(10), m.joint_positions(250));
    let tail = m
        .slice(&FrameSpan::parse_frames("2700..").unwrap())
        .unwrap();
    assert_eq!(tail.frame_count(), 51);
    let err = m
        .slice(&FrameSpan::parse_frames("2700..2800").unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("2751 frames") && err.contains("22.925 s"),
        "{err}"
    );
    let err = m
        .slice(&FrameSpan::parse_time("20s..30s").unwrap())
        .unwrap_err()
        .to_string();
    assert!(err.contains("'20s..30s'"), "{err}");
}

#[test]
fn resampling_to_the_same_rate_reproduces_positions() {
    let m = default_motion();
    let r = m.resample(m.frame_rate()).unwrap();
    assert_eq!(r.frame_count(), m.frame_count());
    let gap = max_gap(&m.all_joint_positions(), &r.all_joint_positions());
    assert!(gap < 1e-12, "{gap}");
}

#[test]
fn resampling_120_to_60_takes_every_other_frame() {
    let m = default_motion();
    assert_eq!(m.frame_rate(), 120.0);
    let r = m.resample(60.0).unwrap();
    assert_eq!(r.frame_count(), 180);
    assert!((r.frame_time() - 1.0 / 60.0).abs() < 1e-15);
    let every_other: Vec<_> = m.frames().iter().step_by(2).cloned().collect();
    assert_eq!(r.frames(), every_other);
}

#[test]
fn resampling_in_between_stays_between_neighbours() {
    let m = default_motion();
    // 240 fps: odd output frames fall halfway between source frames
    let r = m.resample(240.0).unwrap();
    assert_eq!(r.frame_count(), 2 * m.frame_count() - 1);
    let src = m.all_joint_positions();
    let out = r.all_joint_positions();
    let mut worst: f64 = 0.0;
    for i in 0..m.frame_count() - 1 {
        assert_eq!(out[2 * i], src[i]);
        for j in 0..src[i].len() {
            let mid = nalgebra::center(&src[i][j], &src[i + 1][j]);
            worst = worst.max((out[2 * i + 1][j] - mid).norm());
        }
    }
    // joints move a few millimetres per frame at 120 fps; slerp differs from the chord
    // midpoint by far less
    assert!(worst < 2e-3, "{worst} m");
    // bone lengths are kept exactly by the rotation blend
    for (j, joint) in r.skeleton().joints.iter().enumerate().skip(1) {
        let p = joint.parent.unwrap();
        if joint.channels.len() == 3 {
            let len = joint.offset.norm() * r.metres_per_unit();
            for f in out.iter().step_by(7) {
                assert!(((f[j] - f[p]).norm() - len).abs() < 1e-12);
            }
        }
    }
    // 30 fps: 3 s of motion -> frames at 0, 1/30, ... up to the last source frame time
    let r30 = m.resample(30.0).unwrap();
    assert_eq!(r30.frame_count(), 90);
    assert_eq!(r30.frames()[1], m.frames()[4]);
    // a rate that is not a divisor: 50 fps, first frames land at 0, 2.4, 4.8 source frames
    let r50 = m.resample(50.0).unwrap();
    assert_eq!(r50.frame_count(), 150);
    assert!(r50.frames().iter().flatten().all(|v| v.is_finite()));
}
