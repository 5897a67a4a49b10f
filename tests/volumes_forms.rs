//! Repeat segmentation and key timings for any motion form (issue 18), on synthetic takes with
//! known answers made here: N repeats (3 to 12) of a procedural punch, kick, stride and jump
//! on the 16-joint rig of `tests/data/rigs/minimal_16.bvh`, with jittered timing, amplitude
//! and rests. The truth comes from the generator's own closed forms (a straight limb turning
//! about one joint), not from the crate: segment boundaries within 3 frames (F1 >= 0.95),
//! the carrying part, and key events (speed peaks, farthest reach; a jump's crouch, apex and
//! landing) within 2 frames and the same event in every take.

use std::f64::consts::TAU;
use std::ops::Range;
use std::path::Path;

use mosculp::motion::{read_bvh, BodyPart, Motion};
use mosculp::pipeline::{compared_keys, resolve_keys, volumes_of_takes_keyed, KeyChoice};
use mosculp::volumes::{
    detect_keys, form_keys, segment_form, takes_from_ranges, FormKeyOptions, FormSegmentOptions,
    KeyEvent, KeyOptions, KeySource, Outputs, VolumeError, VolumeOptions,
};

const FPS: f64 = 100.0;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Form {
    Punch,
    Kick,
    Stride,
    Jump,
}

/// A repeat as generated: frames `start..=start + len` move.
#[derive(Clone, Copy, Debug)]
struct Repeat {
    start: usize,
    len: usize,
    amplitude: f64,
    /// Root advance of a stride (cm).
    advance: f64,
}

/// Deterministic numbers in [-1, 1].
struct Jitter(u64);

impl Jitter {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// Raised cosine over `u` in [0, 1]: 0 at both ends, 1 in the middle.
fn bump(u: f64) -> f64 {
    if (0.0..=1.0).contains(&u) {
        (1.0 - (TAU * u).cos()) / 2.0
    } else {
        0.0
    }
}

/// Phase of frame `f` within `r` (outside 0..=1 when `f` is not in it).
fn phase(r: &Repeat, f: usize) -> f64 {
    (f as f64 - r.start as f64) / r.len as f64
}

/// Jump height profile (cm): a crouch, the flight, the landing crouch.
fn jump_height(u: f64, a: f64) -> f64 {
    -0.3 * a * bump(u / 0.3) + a * bump((u - 0.3) / 0.4) - 0.3 * a * bump((u - 0.7) / 0.3)
}

/// Root advance of a stride (cm) at phase `u`: eased from 0 to `l`.
fn advance(u: f64, l: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    l * (u - (TAU * u).sin() / TAU)
}

/// The rig, and `n` repeats of `form` with jitter from `seed`.
fn synthetic(form: Form, n: usize, seed: u64) -> (Motion, Vec<Repeat>) {
    let rig =
        read_bvh(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/rigs/minimal_16.bvh"))
            .expect("the 16-joint rig");
    let sk = rig.skeleton().clone();
    let (starts, width) = sk.channel_layout();
    let ch = |name: &str, k: usize| starts[sk.find_joint(name).expect(name)] + k;
    // Non-root joints: Zrotation, Xrotation, Yrotation.
    let (r_arm_z, r_arm_y) = (ch("RightUpperArm", 0), ch("RightUpperArm", 2));
    let l_arm_z = ch("LeftUpperArm", 0);
    let r_hip_x = ch("RightUpperLeg", 1);
    let (root_y, root_z) = (ch("Hips", 1), ch("Hips", 2));
    let (len0, amp0) = match form {
        Form::Punch => (60.0, 80.0),
        Form::Kick => (70.0, 70.0),
        Form::Stride => (80.0, 35.0),
        Form::Jump => (110.0, 40.0),
    };
    let mut j = Jitter(seed);
    let mut t = 50usize;
    let mut reps = Vec::new();
    for _ in 0..n {
        let len = (len0 * (1.0 + 0.2 * j.next())).round() as usize;
        let amplitude = amp0 * (1.0 + 0.15 * j.next());
        let advance = 40.0 * (1.0 + 0.15 * j.next());
        reps.push(Repeat {
            start: t,
            len,
            amplitude,
            advance,
        });
        t += len + 1 + (60.0 + 30.0 * j.next()).round() as usize;
    }
    let frames: Vec<Vec<f64>> = (0..t + 50)
        .map(|f| {
            let mut row = vec![0.0; width];
            row[root_y] = 100.0;
            row[l_arm_z] = -65.0;
            row[r_arm_z] = 65.0;
            for r in &reps {
                let u = phase(r, f);
                let b = r.amplitude * bump(u);
                match form {
                    Form::Punch => row[r_arm_y] += b,
                    Form::Kick => row[r_hip_x] -= b,
                    Form::Stride => {
                        row[r_hip_x] -= b;
                        if u >= 0.0 {
                            row[root_z] += advance(u, r.advance);
                        }
                    }
                    Form::Jump => row[root_y] += jump_height(u, r.amplitude),
                }
            }
            row
        })
        .collect();
    let m = Motion::new(
        sk,
        frames,
        1.0 / FPS,
        rig.unit(),
        rig.up(),
        format!("{form:?}x{n}"),
    )
    .expect("a valid synthetic motion");
    (m, reps)
}

/// The carrier's point in the generator's own terms, in the sagittal or turning plane (cm):
/// a straight limb of length `r` turned by the bump's angle about a fixed joint, plus the
/// root's advance for a stride.
fn closed_form_point(form: Form, reps: &[Repeat], f: usize) -> (f64, f64) {
    let r = match form {
        Form::Punch => 52.0,
        _ => 87.0,
    };
    let mut theta = 0.0;
    let mut x = 0.0;
    for rep in reps {
        let u = phase(rep, f);
        theta += rep.amplitude.to_radians() * bump(u);
        if form == Form::Stride && u >= 0.0 {
            x += advance(u, rep.advance);
        }
    }
    (x + r * theta.sin(), -r * theta.cos())
}

/// Interior local maxima of `x`.
fn maxima(x: &[f64]) -> Vec<usize> {
    (1..x.len().saturating_sub(1))
        .filter(|&i| x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 1e-9)
        .collect()
}

/// F1 of found ranges against the truth, a match being both ends within `tol` frames.
fn f1(found: &[Range<usize>], truth: &[Range<usize>], tol: usize) -> f64 {
    let hit = |a: &Range<usize>, b: &Range<usize>| {
        a.start.abs_diff(b.start) <= tol && a.end.abs_diff(b.end) <= tol
    };
    let tp = truth
        .iter()
        .filter(|t| found.iter().any(|f| hit(f, t)))
        .count() as f64;
    let precision = tp / found.len().max(1) as f64;
    let recall = tp / truth.len().max(1) as f64;
    if tp == 0.0 {
        0.0
    } else {
        2.0 * precision * recall / (precision + recall)
    }
}

fn carrier_of(form: Form) -> BodyPart {
    match form {
        Form::Punch => BodyPart::RightHand,
        Form::Kick | Form::Stride => BodyPart::RightFoot,
        Form::Jump => BodyPart::Pelvis,
    }
}

/// Segments `n` repeats of `form`, checks boundaries and carrier, and returns the takes.
fn check_segments(form: Form, n: usize, seed: u64) -> (Motion, Vec<Repeat>, Vec<Range<usize>>) {
    let (m, reps) = synthetic(form, n, seed);
    let seg = segment_form(&m, &FormSegmentOptions::default())
        .unwrap_or_else(|e| panic!("{form:?} x{n}: {e}"));
    assert_eq!(seg.carrier, carrier_of(form), "{form:?} x{n}");
    let truth: Vec<Range<usize>> = reps.iter().map(|r| r.start..r.start + r.len + 1).collect();
    let score = f1(&seg.takes, &truth, 3);
    assert!(
        score >= 0.95,
        "{form:?} x{n}: F1 {score}\nfound {:?}\ntruth {truth:?}",
        seg.takes
    );
    (m, reps, seg.takes)
}

/// Key events of a generic form within 2 frames of the closed form's, the same in every take.
fn check_form_keys(form: Form, n: usize, seed: u64) {
    let (m, reps, ranges) = check_segments(form, n, seed);
    let takes = takes_from_ranges(&m, &ranges).unwrap();
    let keys = form_keys(&takes, &FormKeyOptions::new(carrier_of(form))).unwrap();
    if matches!(form, Form::Punch | Form::Kick) {
        assert_eq!(
            keys.events,
            vec![
                KeyEvent::SpeedPeak,
                KeyEvent::FarthestReach,
                KeyEvent::SpeedPeak
            ],
            "{form:?} x{n}"
        );
    }
    assert!(!keys.events.is_empty());
    // The truth per take: speed and reach of the closed-form point over the take.
    let mut matched: Vec<Option<usize>> = vec![None; keys.events.len()];
    for (t, r) in ranges.iter().enumerate() {
        let p: Vec<(f64, f64)> = r
            .clone()
            .map(|f| closed_form_point(form, &reps, f))
            .collect();
        let k = p.len();
        let speed: Vec<f64> = (0..k)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(k - 1));
                ((p[b].0 - p[a].0).hypot(p[b].1 - p[a].1)) / (b - a).max(1) as f64
            })
            .collect();
        let dist = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).hypot(a.1 - b.1);
        let reach: Vec<f64> = p
            .iter()
            .map(|&q| {
                let d = dist(q, p[0]);
                if matches!(form, Form::Stride) {
                    d.min(dist(q, p[k - 1]))
                } else {
                    d
                }
            })
            .collect();
        for (key, (&frame, &event)) in keys.frames[t].iter().zip(&keys.events).enumerate() {
            let truth = match event {
                KeyEvent::SpeedPeak => maxima(&speed),
                KeyEvent::FarthestReach => maxima(&reach),
            };
            let (which, &near) = truth
                .iter()
                .enumerate()
                .min_by_key(|(_, &f)| f.abs_diff(frame))
                .unwrap_or_else(|| panic!("{form:?} take {t}: no true {event:?}"));
            assert!(
                near.abs_diff(frame) <= 2,
                "{form:?} x{n} take {t} key {key} ({event:?}): {frame}, truth {truth:?}"
            );
            let same = matched[key].get_or_insert(which);
            assert_eq!(
                *same, which,
                "{form:?} x{n} take {t} key {key}: another event"
            );
        }
    }
}

#[test]
fn punches_segment_and_key() {
    for (n, seed) in [(3, 1), (7, 2), (12, 3)] {
        check_form_keys(Form::Punch, n, seed);
    }
}

#[test]
fn kicks_segment_and_key() {
    for (n, seed) in [(3, 4), (8, 5), (12, 6)] {
        check_form_keys(Form::Kick, n, seed);
    }
}

#[test]
fn strides_segment_and_key() {
    for (n, seed) in [(3, 7), (6, 8), (10, 9)] {
        check_form_keys(Form::Stride, n, seed);
    }
}

#[test]
fn jumps_segment_and_key_with_the_jump_detector() {
    for (n, seed) in [(3, 10), (6, 11), (9, 12)] {
        let (m, reps, ranges) = check_segments(Form::Jump, n, seed);
        let takes = takes_from_ranges(&m, &ranges).unwrap();
        let keys = resolve_keys(&takes, None, &KeyChoice::Auto).unwrap();
        assert_eq!(
            keys.source,
            KeySource::default(),
            "jumps keep the jump detector"
        );
        for (t, (take, r)) in takes.iter().zip(&ranges).enumerate() {
            let rep = reps
                .iter()
                .find(|p| p.start.abs_diff(r.start) <= 3)
                .unwrap();
            let truth =
                [0.15, 0.5, 0.85].map(|u| rep.start + (u * rep.len as f64).round() as usize);
            let got = detect_keys(take, &KeyOptions::default()).unwrap();
            for (g, want) in got.iter().zip(truth) {
                assert!(
                    (g + r.start).abs_diff(want) <= 2,
                    "jump x{n} take {t}: {:?} vs {truth:?}",
                    got.iter().map(|g| g + r.start).collect::<Vec<_>>()
                );
            }
        }
    }
}

#[test]
fn a_given_part_a_single_take_and_no_repeats() {
    // --segment-by: the kick cut by the right foot as found, and nothing for the left hand.
    let (m, _) = synthetic(Form::Kick, 4, 20);
    let by = |part| {
        segment_form(
            &m,
            &FormSegmentOptions {
                part: Some(part),
                ..FormSegmentOptions::default()
            },
        )
    };
    assert_eq!(by(BodyPart::RightFoot).unwrap().takes.len(), 4);
    assert!(matches!(
        by(BodyPart::LeftHand),
        Err(VolumeError::NoRepeats { .. })
    ));
    // One punch is one take; a still motion has no repeats, with a message naming it.
    let (one, reps) = synthetic(Form::Punch, 1, 21);
    let seg = segment_form(&one, &FormSegmentOptions::default()).unwrap();
    assert_eq!(seg.takes.len(), 1);
    assert!(seg.takes[0].start.abs_diff(reps[0].start) <= 3);
    let still = one.with_frames(vec![one.frames()[0].clone(); 300]).unwrap();
    let err = segment_form(&still, &FormSegmentOptions::default()).unwrap_err();
    assert!(matches!(err, VolumeError::NoRepeats { .. }), "{err}");
    assert!(err.to_string().contains("Punchx1"), "{err}");
    // --keys N: two keys asked, two given per take, in order.
    let (m, _, ranges) = check_segments(Form::Punch, 5, 22);
    let takes = takes_from_ranges(&m, &ranges).unwrap();
    let two = resolve_keys(&takes, Some(BodyPart::RightHand), &KeyChoice::Count(2)).unwrap();
    let KeySource::Explicit(frames) = two.source else {
        panic!("explicit keys expected");
    };
    assert!(frames.iter().all(|k| k.len() == 2 && k[0] < k[1]));
}

#[test]
fn punches_compared_with_other_punches() {
    // The compared takes get the set's key timings carried along DTW: same count, same
    // events, and a report per key.
    let cut = |n, seed| {
        let (m, _, ranges) = check_segments(Form::Punch, n, seed);
        takes_from_ranges(&m, &ranges).unwrap()
    };
    let (set, other) = (cut(4, 30), cut(2, 31));
    let keys = resolve_keys(&set, Some(BodyPart::RightHand), &KeyChoice::Auto).unwrap();
    let carried = compared_keys(&set, &keys, &other).unwrap();
    let KeySource::Explicit(frames) = &carried else {
        panic!("explicit keys expected");
    };
    assert!(frames
        .iter()
        .all(|k| k.len() == 3 && k[0] < k[1] && k[1] < k[2]));
    let options = VolumeOptions {
        keys: keys.source.clone(),
        parts: vec![BodyPart::RightHand, BodyPart::Pelvis],
        outputs: Outputs::volumes_only(),
        ..VolumeOptions::default()
    };
    let run = volumes_of_takes_keyed(&set, &other, &options, Some(&carried)).unwrap();
    let report = &run.comparison.unwrap().report;
    assert_eq!(report.parts.len(), 2);
    assert!(report.parts.iter().all(|p| p.keys.len() == 3));
    assert_eq!(run.retargeted, vec![false, false]);
}
