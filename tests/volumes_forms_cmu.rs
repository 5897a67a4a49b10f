//! Repeat segmentation and key timings for any form (issue 18) on the real clips of Debian's
//! `assimp-testmodels`: CMU 01_01 still gives its jumps with the same key frames as the
//! pelvis-height segmenter and jump detector give (the behaviour before issue 18), Boxing_Toes
//! gives its right-hand punches, counted here independently, and CMU 01_03 (climb, hang,
//! swing) is not taken for a set of jumps. Without the clips the tests print a notice and
//! pass, unless `MOSCULP_REQUIRE_CLIENTS=1`.

mod common;

use common::bvh::cmu_motion;
use mosculp::motion::{BodyPart, Motion};
use mosculp::pipeline::{resolve_keys, KeyChoice};
use mosculp::volumes::{
    detect_keys, holds_jumps, segment_form, segment_repeats, takes_from_ranges, FormSegmentOptions,
    KeyOptions, KeySource, SegmentOptions,
};

/// Key frames in the file of each take cut at `ranges`, by the jump detector.
fn jump_keys_in_file(m: &Motion, ranges: &[std::ops::Range<usize>]) -> Vec<Vec<usize>> {
    takes_from_ranges(m, ranges)
        .unwrap()
        .iter()
        .zip(ranges)
        .map(|(t, r)| {
            detect_keys(t, &KeyOptions::default())
                .unwrap()
                .iter()
                .map(|k| k + r.start)
                .collect()
        })
        .collect()
}

#[test]
fn cmu_01_01_keeps_its_jumps_and_keys() {
    let Some(m) = cmu_motion("01_01.bvh") else {
        return;
    };
    let before = segment_repeats(&m, &SegmentOptions::default()).unwrap();
    let seg = segment_form(&m, &FormSegmentOptions::default()).unwrap();
    eprintln!("jumps: {:?}", seg.takes);
    assert_eq!(seg.carrier, BodyPart::Pelvis);
    assert!((8..=10).contains(&seg.takes.len()), "{:?}", seg.takes);
    assert_eq!(seg.takes.len(), before.len());
    // The rests are left out: each take lies within the one before.
    for (a, b) in seg.takes.iter().zip(&before) {
        assert!(a.start >= b.start && a.end <= b.end, "{a:?} in {b:?}");
    }
    let takes = takes_from_ranges(&m, &seg.takes).unwrap();
    let keys = resolve_keys(&takes, Some(seg.carrier), &KeyChoice::Auto).unwrap();
    assert_eq!(keys.source, KeySource::default());
    assert_eq!(
        jump_keys_in_file(&m, &seg.takes),
        jump_keys_in_file(&m, &before)
    );
}

/// Right-hand punches counted from the clip alone: the wrist's distance from the base of the
/// neck rises above 0.6 m and falls back below 0.5 m within a second (longer excursions are
/// the arms held out, as in the T-pose at the start).
fn count_punches(m: &Motion) -> Vec<usize> {
    let sk = m.skeleton();
    let wrist = sk.bone(BodyPart::RightHand).unwrap().start;
    let neck = sk.bone(BodyPart::Torso).unwrap().end;
    let fps = m.frame_rate();
    let d: Vec<f64> = m
        .all_joint_positions()
        .iter()
        .map(|j| (j[wrist] - j[neck]).norm())
        .collect();
    let mut out = Vec::new();
    let mut start = None;
    for (f, &x) in d.iter().enumerate() {
        match start {
            None if x > 0.6 => start = Some(f),
            Some(s) if x < 0.5 => {
                if ((f - s) as f64) < fps {
                    out.push(s);
                }
                start = None;
            }
            _ => {}
        }
    }
    out
}

#[test]
fn boxing_gives_its_punches() {
    let Some(m) = cmu_motion("Boxing_Toes.bvh") else {
        return;
    };
    let seg = segment_form(&m, &FormSegmentOptions::default()).unwrap();
    let punches = count_punches(&m);
    eprintln!(
        "carrier {}, takes {:?}, left out {:?}, punches at {punches:?}",
        seg.carrier, seg.takes, seg.left_out
    );
    assert_eq!(seg.carrier, BodyPart::RightHand);
    assert_eq!(punches.len(), 8, "{punches:?}");
    // Every punch is in a take of its own.
    for p in &punches {
        let holding: Vec<_> = seg.takes.iter().filter(|r| r.contains(p)).collect();
        assert_eq!(holding.len(), 1, "punch at {p}");
        let others = punches.iter().filter(|q| holding[0].contains(q)).count();
        assert_eq!(others, 1, "{:?} holds several punches", holding[0]);
    }
    // At most two takes are reaches of the same shape that stop short of the counter's
    // 0.6 m (hooks or short punches); the T-pose and the stretches are left out.
    let short = seg
        .takes
        .iter()
        .filter(|r| !punches.iter().any(|p| r.contains(p)))
        .count();
    assert!(short <= 2, "{:?}", seg.takes);
}

#[test]
fn boxing_on_the_command_line() {
    let Some(path) = common::bvh::cmu_path("Boxing_Toes.bvh") else {
        return;
    };
    let dir = common::cli::TestDir::new();
    let clip = path.to_str().unwrap();
    let run = dir.run(&["volumes", clip, "--json", "--no-preview", "-o", "box.glb"]);
    run.assert_success();
    let json: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(json["form"]["carrier"], "right-hand", "{json}");
    assert_eq!(json["form"]["kind"], "reach", "{json}");
    assert_eq!(
        json["form"]["key_events"],
        serde_json::json!(["speed peak", "farthest reach", "speed peak"]),
        "{json}"
    );
    let two = dir.run(&[
        "volumes",
        clip,
        "--keys",
        "2",
        "--json",
        "--no-preview",
        "-o",
        "two.glb",
    ]);
    two.assert_success();
    let json: serde_json::Value = serde_json::from_str(&two.stdout).unwrap();
    assert_eq!(json["summary"]["keyposes"].as_array().unwrap().len(), 2);
    let none = dir.run(&[
        "volumes",
        clip,
        "--segment-by",
        "head",
        "--takes",
        "0..10",
        "-o",
        "x.glb",
    ]);
    assert_eq!(none.code, Some(2), "{}", none.stderr);
}

#[test]
fn cmu_01_03_is_not_a_set_of_jumps() {
    let Some(m) = cmu_motion("01_03.bvh") else {
        return;
    };
    assert!(!holds_jumps(&m));
    let seg = segment_form(&m, &FormSegmentOptions::default());
    eprintln!("01_03: {seg:?}");
}
