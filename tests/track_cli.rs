//! `mosculp track` end to end: real footage (Debian opencv-doc's `vtest.avi`, its first
//! frames), videos written here with OpenCV (no person, no frames), and files that are not
//! videos. Bad input must give a clear error naming the file, exit 1 and write nothing.
//!
//! Needs `bash .ci/install-video.sh` (skipped without it, failed under
//! `MOSCULP_REQUIRE_CLIENTS=1`).
#![cfg(feature = "video")]

#[allow(dead_code)]
#[path = "common/cli.rs"]
mod cli;
#[path = "common/skipping.rs"]
mod skipping;

use std::path::{Path, PathBuf};

use cli::TestDir;
use mosculp::video::{default_models_dir, Keypoints};
use opencv::core::{Mat, Scalar, Size, CV_8UC3};
use opencv::prelude::*;
use opencv::videoio::VideoWriter;

const VTEST: &str = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
/// A footballer, whole body, in front of a crowd (opencv-doc).
const MESSI: &str = "/usr/share/doc/opencv-doc/examples/data/messi5.jpg";

/// Whether the models and the footage are there (else skipped, or failed on CI).
fn ready() -> bool {
    let dir = default_models_dir();
    if !dir.join("libonnxruntime.so").exists() {
        skipping::skip_or_fail(
            &format!("{}: no pose models", dir.display()),
            "run `bash .ci/install-video.sh`; ",
        );
        return false;
    }
    if !Path::new(VTEST).exists() {
        skipping::skip_or_fail(&format!("{VTEST} missing"), "apt-get install opencv-doc; ");
        return false;
    }
    true
}

/// Writes `frames` frames of 160 x 120 to `path` (MPEG-4 Part 2): a plain grey that
/// slowly brightens, with no person in it.
fn write_video(path: &Path, frames: usize) {
    let fourcc = VideoWriter::fourcc('m', 'p', '4', 'v').unwrap();
    let mut w = VideoWriter::new(
        path.to_str().unwrap(),
        fourcc,
        25.0,
        Size::new(160, 120),
        true,
    )
    .unwrap();
    assert!(w.is_opened().unwrap());
    for t in 0..frames {
        let img =
            Mat::new_rows_cols_with_default(120, 160, CV_8UC3, Scalar::all(60.0 + 4.0 * t as f64))
                .unwrap();
        w.write(&img).unwrap();
    }
    w.release().unwrap();
}

/// A camera panning right over `MESSI`, scaled to 800 px wide: `frames` frames of 640 x
/// 400, the window moving `step` px right per frame (the scene moves left in the image).
fn write_pan(path: &Path, frames: usize, step: i32) {
    let img = opencv::imgcodecs::imread(MESSI, opencv::imgcodecs::IMREAD_COLOR).unwrap();
    let mut big = Mat::default();
    let h = (800.0 * img.rows() as f64 / img.cols() as f64).round() as i32;
    opencv::imgproc::resize(
        &img,
        &mut big,
        Size::new(800, h),
        0.0,
        0.0,
        opencv::imgproc::INTER_AREA,
    )
    .unwrap();
    let fourcc = VideoWriter::fourcc('m', 'p', '4', 'v').unwrap();
    let mut w = VideoWriter::new(
        path.to_str().unwrap(),
        fourcc,
        25.0,
        Size::new(640, 400),
        true,
    )
    .unwrap();
    for t in 0..frames as i32 {
        let window = opencv::core::Rect::new(20 + step * t, (h - 400) / 2, 640, 400);
        let crop = Mat::roi(&big, window).unwrap().try_clone().unwrap();
        w.write(&crop).unwrap();
    }
    w.release().unwrap();
}

/// The median over confident joints of `f(joint)`.
fn median(values: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn read_keypoints(path: &PathBuf) -> Keypoints {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn real_footage_gives_keypoints_and_overlays() {
    if !ready() {
        return;
    }
    let dir = TestDir::new();
    let out = dir.join("take.keypoints.json");
    let run = dir.run(&[
        "track",
        VTEST,
        "-o",
        out.to_str().unwrap(),
        "--frames",
        "12",
        "--overlay",
        "check.png",
        "--json",
    ]);
    run.assert_success();
    let summary: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(summary["frames"], 12);
    let k = read_keypoints(&out);
    assert_eq!((k.format.as_str(), k.version), ("mosculp-keypoints", 1));
    assert_eq!((k.width, k.height), (768, 576));
    assert!((k.fps - 10.0).abs() < 0.5, "{}", k.fps);
    assert_eq!(k.joints.len(), 33);
    assert_eq!(k.frames.len(), 12);
    for (t, f) in k.frames.iter().enumerate() {
        assert_eq!(f.index, t);
        assert!(f.time >= 0.0 && (t == 0 || f.time > k.frames[t - 1].time));
        if f.person {
            assert_eq!(f.points.len(), 33);
            assert!(f
                .points
                .iter()
                .all(|p| p.iter().all(|v| v.is_finite()) && (0.0..=1.0).contains(&p[2])));
        }
    }
    let png = std::fs::read(dir.join("check.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    // the overlay as a video: every tracked frame
    let run = dir.run(&[
        "track",
        VTEST,
        "-o",
        "again.json",
        "--frames",
        "5",
        "--overlay",
        "check.avi",
    ]);
    run.assert_success();
    let mut cap = opencv::videoio::VideoCapture::from_file(
        dir.join("check.avi").to_str().unwrap(),
        opencv::videoio::CAP_FFMPEG,
    )
    .unwrap();
    assert_eq!(
        cap.get(opencv::videoio::CAP_PROP_FRAME_COUNT).unwrap() as usize,
        5
    );
    let mut m = Mat::default();
    assert!(cap.read(&mut m).unwrap() && m.cols() == 768);
    assert!(std::fs::read_dir(dir.path()).unwrap().all(|e| !e
        .unwrap()
        .file_name()
        .to_string_lossy()
        .contains(".tmp")));
}

/// A person standing still while the camera pans: tracked in every frame, the keypoints
/// following the pan in the image (the model is close to translation-equivariant), and
/// still in the stabilised frame, whose homographies are the pan.
#[test]
fn a_panning_camera_is_followed_and_stabilised() {
    if !ready() || !Path::new(MESSI).exists() {
        return;
    }
    let dir = TestDir::new();
    let (frames, step) = (8, 4);
    write_pan(&dir.join("pan.mp4"), frames, step);
    let run = dir.run(&[
        "track",
        "pan.mp4",
        "-o",
        "pan.json",
        "--stabilise",
        "--overlay",
        "pan.png",
    ]);
    run.assert_success();
    let k = read_keypoints(&dir.join("pan.json"));
    assert_eq!(k.frames.len(), frames);
    assert!(k.stabilisation.is_some());
    let first = &k.frames[0];
    assert!(k
        .frames
        .iter()
        .all(|f| f.person && f.points.len() == 33 && f.stable_points.len() == 33));
    // a standing person: nose above the hips, shoulders above the knees
    assert!(first.points[0][1] < first.points[23][1] && first.points[11][1] < first.points[25][1]);
    let confident: Vec<usize> = (0..33).filter(|&j| first.points[j][2] > 0.5).collect();
    assert!(confident.len() >= 10, "{confident:?}");
    for f in &k.frames[1..] {
        let shift = (step * f.index as i32) as f64;
        let image_err = median(confident.iter().map(|&j| {
            (f.points[j][0] + shift - first.points[j][0]).hypot(f.points[j][1] - first.points[j][1])
        }));
        let stable_err = median(confident.iter().map(|&j| {
            let (a, b) = (f.stable_points[j], first.stable_points[j]);
            (a[0] - b[0]).hypot(a[1] - b[1])
        }));
        let h = f.homography.unwrap();
        // frame-to-frame homographies are chained, so the error grows with the pan (about
        // 2.6 px after 20 px here); a fixed camera's drift is bounded the same way
        assert!(
            (h[0][2] - shift).abs() < 1.5 + 0.2 * shift && h[1][2].abs() < 1.5 + 0.2 * shift,
            "frame {}: {h:?}",
            f.index
        );
        assert!(
            image_err < 6.0 && stable_err < 6.0,
            "frame {}: {image_err} {stable_err}",
            f.index
        );
    }
}

#[test]
fn a_video_without_a_person_is_an_empty_result_with_a_warning() {
    if !ready() {
        return;
    }
    let dir = TestDir::new();
    write_video(&dir.join("empty.mp4"), 6);
    let run = dir.run(&["track", "empty.mp4", "-o", "k.json"]);
    run.assert_success();
    assert!(run.stderr.contains("no person found"), "{}", run.stderr);
    let k = read_keypoints(&dir.join("k.json"));
    assert_eq!(k.frames.len(), 6);
    assert!(k.frames.iter().all(|f| !f.person && f.points.is_empty()));
}

#[test]
fn bad_videos_are_clear_errors_and_write_nothing() {
    if !ready() {
        return;
    }
    let dir = TestDir::new();
    std::fs::write(dir.join("notes.mp4"), "this is a text file, not a video\n").unwrap();
    write_video(&dir.join("zero.mp4"), 0);
    // the first 20 kB of vtest.avi: a header and a few frames
    let bytes = std::fs::read(VTEST).unwrap();
    std::fs::write(dir.join("cut.avi"), &bytes[..20_000]).unwrap();
    for (file, says) in [
        ("notes.mp4", "not a video"),
        ("zero.mp4", ""),
        ("missing.mp4", "No such file"),
    ] {
        let run = dir.run(&["track", file, "-o", "k.json"]);
        assert_eq!(run.code, Some(1), "{file}: {}", run.stderr);
        assert!(
            run.stderr.contains(file) && run.stderr.contains(says),
            "{file}: {}",
            run.stderr
        );
        assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
        assert!(!dir.join("k.json").exists(), "{file}: no output");
    }
    // a truncated video: what decodes is tracked, or a clear error; never a panic
    let run = dir.run(&["track", "cut.avi", "-o", "cut.json"]);
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    match run.code {
        Some(0) => assert!(run.stderr.contains("truncated"), "{}", run.stderr),
        _ => assert!(
            run.stderr.contains("cut.avi") && !dir.join("cut.json").exists(),
            "{}",
            run.stderr
        ),
    }
    // labels past the end
    std::fs::write(dir.join("labels.json"), r#"{"swapped": [99]}"#).unwrap();
    let run = dir.run(&[
        "track",
        VTEST,
        "--frames",
        "2",
        "-o",
        "l.json",
        "--labels",
        "labels.json",
    ]);
    assert_eq!(run.code, Some(1));
    assert!(
        run.stderr.contains("labels.json") && run.stderr.contains("frame 99"),
        "{}",
        run.stderr
    );
    assert!(!dir.join("l.json").exists());
}
