//! Bad input: every case gives a clear error naming the source and the line (or the
//! argument), never a panic.

mod common;

use common::bvh::fixture;

use mosculp::motion::{
    parse_bvh, parse_parts, read_bvh, BodyPart, BvhOptions, FrameSpan, MotionError,
};

const GOOD: &str = "HIERARCHY
ROOT Hips
{
\tOFFSET 0 0 0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
\tJOINT Spine
\t{
\t\tOFFSET 0 1 0
\t\tCHANNELS 3 Zrotation Yrotation Xrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0 1 0
\t\t}
\t}
}
MOTION
Frames: 2
Frame Time: 0.01
0 1 0 0 0 0 0 0 0
0 1 0 0 0 0 0 0 5
";

/// Parses `text` and returns the error, checking it is a parse error at `line` whose message
/// names the source and line and contains `needle`.
fn parse_error_at(text: &str, line: usize, needle: &str) -> String {
    let err = parse_bvh(text, "bad.bvh", &BvhOptions::default()).expect_err("must fail");
    let msg = err.to_string();
    match &err {
        MotionError::Parse {
            line: l,
            source_name,
            ..
        } => {
            assert_eq!(*l, line, "{msg}");
            assert_eq!(source_name, "bad.bvh");
        }
        MotionError::EmptyMotion { line: l, .. } => assert_eq!(*l, line, "{msg}"),
        other => panic!("not a parse error: {other:?}"),
    }
    assert!(msg.starts_with(&format!("bad.bvh:{line}: ")), "{msg}");
    assert!(msg.contains(needle), "'{msg}' lacks '{needle}'");
    msg
}

fn replace_line(text: &str, line: usize, with: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                with.to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

#[test]
fn good_text_parses() {
    let m = parse_bvh(GOOD, "good.bvh", &BvhOptions::default()).unwrap();
    assert_eq!(m.frame_count(), 2);
}

#[test]
fn frame_line_with_a_missing_value() {
    let text = replace_line(GOOD, 20, "0 1 0 0 0 0 0 0");
    parse_error_at(&text, 20, "expected 9 channel values, found 8");
}

#[test]
fn frame_line_with_an_extra_value() {
    let text = replace_line(GOOD, 19, "0 1 0 0 0 0 0 0 0 7");
    parse_error_at(&text, 19, "expected 9 channel values, found 10");
}

#[test]
fn nan_and_inf_values() {
    for (bad, word) in [
        ("nan", "'nan'"),
        ("inf", "'inf'"),
        ("-infinity", "'-infinity'"),
        ("1e999", "'1e999'"),
    ] {
        let text = replace_line(GOOD, 20, &format!("0 1 0 0 {bad} 0 0 0 0"));
        let msg = parse_error_at(&text, 20, word);
        assert!(msg.contains("not a finite number"), "{msg}");
    }
    let text = replace_line(GOOD, 8, "\t\tOFFSET 0 NaN 0");
    parse_error_at(&text, 8, "'NaN' is not a finite number");
}

#[test]
fn words_where_numbers_belong() {
    let text = replace_line(GOOD, 19, "0 1 0 0 0,5 0 0 0 0");
    parse_error_at(&text, 19, "expected a number, found '0,5'");
}

#[test]
fn wrong_channel_counts_in_the_hierarchy() {
    let text = replace_line(GOOD, 9, "\t\tCHANNELS 6 Zrotation Yrotation Xrotation");
    parse_error_at(&text, 9, "CHANNELS declares 6 channels but lists 3");
    let text = replace_line(GOOD, 9, "\t\tCHANNELS 3 Zrotation Yrotation Xscale");
    parse_error_at(&text, 9, "unknown channel 'Xscale'");
    let text = replace_line(GOOD, 9, "\t\tCHANNELS 3 Zrotation Zrotation Xrotation");
    parse_error_at(&text, 9, "listed twice");
    let text = replace_line(GOOD, 9, "\t\tCHANNELS three Zrotation Yrotation Xrotation");
    parse_error_at(&text, 9, "expected a channel count");
}

#[test]
fn zero_frames_is_an_empty_motion() {
    let text = GOOD.replace("Frames: 2", "Frames: 0");
    let text: String = text.lines().take(18).map(|l| format!("{l}\n")).collect();
    let msg = parse_error_at(&text, 17, "empty motion");
    assert!(
        matches!(
            parse_bvh(&text, "x", &BvhOptions::default()),
            Err(MotionError::EmptyMotion { .. })
        ),
        "{msg}"
    );
}

#[test]
fn frames_count_disagrees_with_the_data() {
    // more lines than declared: all are read, with a warning naming the first extra line
    let text = GOOD.replace("Frames: 2", "Frames: 1");
    let m = parse_bvh(&text, "bad.bvh", &BvhOptions::default()).unwrap();
    assert_eq!(m.frame_count(), 2);
    assert_eq!(
        m.warnings(),
        [
            "bad.bvh:20: 2 frame lines, more than the 1 declared by 'Frames:' on line 17; \
          all 2 are read"
        ]
    );
    // a bad extra line is still an error
    let text = format!("{text}0 1 0 x 0 0 0 0 0\n");
    parse_error_at(&text, 21, "expected a number, found 'x'");
    // as many lines as declared: no warning
    assert!(parse_bvh(GOOD, "good.bvh", &BvhOptions::default())
        .unwrap()
        .warnings()
        .is_empty());
    // fewer lines than declared: the end of the file is named
    let text = GOOD.replace("Frames: 2", "Frames: 5");
    parse_error_at(
        &text,
        20,
        "2 frame lines found but 'Frames:' on line 17 declares 5",
    );
}

#[test]
fn bad_frame_time_and_headers() {
    let text = GOOD.replace("Frame Time: 0.01", "Frame Time: 0");
    parse_error_at(&text, 18, "Frame Time must be a positive number");
    let text = GOOD.replace("Frame Time: 0.01", "Frame Time: nan");
    parse_error_at(&text, 18, "Frame Time must be a positive number");
    let text = GOOD.replace("Frames: 2", "Frames: two");
    parse_error_at(&text, 17, "expected a whole number of frames");
    let text = GOOD.replace("Frames: 2", "Framez 2");
    parse_error_at(&text, 17, "expected 'Frames:'");
}

#[test]
fn truncated_files() {
    // cut after MOTION
    let text: String = GOOD.lines().take(16).map(|l| format!("{l}\n")).collect();
    parse_error_at(&text, 16, "expected 'Frames:'");
    // cut inside the hierarchy
    let text: String = GOOD.lines().take(9).map(|l| format!("{l}\n")).collect();
    parse_error_at(&text, 9, "joint 'Spine' opened on line 6 is not closed");
    // cut in the middle of an OFFSET
    let text: String = GOOD.lines().take(7).collect::<Vec<_>>().join("\n") + "\n\t\tOFFSET 0 1";
    parse_error_at(&text, 8, "unexpected end of file");
    // empty and garbage
    parse_error_at("", 1, "the file is empty");
    parse_error_at("\n\n  \n", 1, "the file is empty");
    parse_error_at("hello world\n", 1, "expected 'HIERARCHY', found 'hello'");
}

#[test]
fn structural_mistakes() {
    let text = replace_line(GOOD, 8, "\t\tOFFSAT 0 1 0");
    parse_error_at(&text, 8, "unexpected 'OFFSAT' in joint 'Spine'");
    let text = replace_line(GOOD, 15, "}\n}");
    parse_error_at(&text, 16, "'}' without a matching '{'");
    let text = replace_line(GOOD, 12, "\t\t\tOFFSET 0 1 0\n\t\t\tCHANNELS 1 Xrotation");
    parse_error_at(&text, 13, "an End Site cannot have CHANNELS");
    let text = replace_line(GOOD, 8, "\t\tCHANNELS 3 Zrotation Yrotation Xrotation");
    parse_error_at(&text, 9, "a second CHANNELS in joint 'Spine'");
    let text = replace_line(GOOD, 6, "\tJOINT");
    parse_error_at(&text, 6, "'JOINT' needs a joint name");
    let text = GOOD.replace("MOTION", "MOTION\nROOT Again\n{\nOFFSET 0 0 0\n}");
    parse_error_at(&text, 17, "expected 'Frames:'");
}

#[test]
fn files_name_the_path_and_line() {
    let path = fixture("truncated_hierarchy.bvh");
    let msg = read_bvh(&path).unwrap_err().to_string();
    assert!(msg.starts_with(&format!("{}:8: ", path.display())), "{msg}");
    assert!(msg.contains("unexpected end of file"), "{msg}");

    let path = fixture("truncated_frames.bvh");
    let msg = read_bvh(&path).unwrap_err().to_string();
    assert!(
        msg.starts_with(&format!("{}:16: ", path.display())),
        "{msg}"
    );
    assert!(msg.contains("expected 6 channel values, found 4"), "{msg}");

    let missing = fixture("no_such_file.bvh");
    let err = read_bvh(&missing).unwrap_err();
    assert!(matches!(err, MotionError::Io { .. }));
    assert!(err.to_string().contains("no_such_file.bvh"), "{err}");
}

#[test]
fn unknown_part_lists_the_joints() {
    let m = parse_bvh(GOOD, "good.bvh", &BvhOptions::default()).unwrap();
    let msg = m
        .skeleton()
        .bone(BodyPart::LeftForearm)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("left forearm"), "{msg}");
    assert!(msg.contains("left hand or wrist"), "{msg}");
    assert!(msg.contains("Hips, Spine, Spine End"), "{msg}");
    let msg = parse_parts("arms,tail").unwrap_err().to_string();
    assert!(
        msg.contains("'tail'") && msg.contains("left-forearm"),
        "{msg}"
    );
}

#[test]
fn frame_range_outside_the_clip() {
    let m = parse_bvh(GOOD, "good.bvh", &BvhOptions::default()).unwrap();
    let msg = m
        .slice(&FrameSpan::parse_frames("1..3").unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("'1..3'") && msg.contains("good.bvh") && msg.contains("2 frames"),
        "{msg}"
    );
    let msg = m
        .slice(&FrameSpan::parse_time("1s..2s").unwrap())
        .unwrap_err()
        .to_string();
    assert!(msg.contains("0.020 s"), "{msg}");
    let msg = FrameSpan::parse_frames("9..3").unwrap_err().to_string();
    assert!(msg.contains("'9..3'"), "{msg}");
}

#[test]
fn mangled_inputs_never_panic() {
    // every prefix and a few byte-level corruptions of a good file give Ok or Err, never a panic
    for cut in 0..GOOD.len() {
        if GOOD.is_char_boundary(cut) {
            let _ = parse_bvh(&GOOD[..cut], "cut.bvh", &BvhOptions::default());
        }
    }
    let bytes = GOOD.as_bytes();
    for i in 0..bytes.len() {
        for b in [b'{', b'}', b'\n', b' ', b'x', b'-'] {
            let mut v = bytes.to_vec();
            v[i] = b;
            let text = String::from_utf8_lossy(&v);
            let _ = parse_bvh(&text, "mangled.bvh", &BvhOptions::default());
        }
    }
}
