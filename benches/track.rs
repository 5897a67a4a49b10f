//! Benchmark of `mosculp track`'s work per frame: decode + detect / follow + landmarks +
//! smoothing, at 640 x 480 (the figure: frames per second on this 2-core machine).
//! Input: the first 30 frames of Debian opencv-doc's `vtest.avi`, resized to 640 x 480 and
//! written as MPEG-4 to a temporary file. Needs `bash .ci/install-video.sh`.

use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use mosculp::video::{default_models_dir, track_video, PersonChoice, SmoothOptions, TrackOptions};
use opencv::core::{Mat, Size};
use opencv::prelude::*;
use opencv::videoio::{VideoCapture, VideoWriter, CAP_FFMPEG};

const VTEST: &str = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
const FRAMES: usize = 30;

fn clip_640x480(out: &Path) -> bool {
    let Ok(mut cap) = VideoCapture::from_file(VTEST, CAP_FFMPEG) else {
        return false;
    };
    if !cap.is_opened().unwrap_or(false) {
        return false;
    }
    let fourcc = VideoWriter::fourcc('m', 'p', '4', 'v').unwrap();
    let mut w = VideoWriter::new(
        out.to_str().unwrap(),
        fourcc,
        10.0,
        Size::new(640, 480),
        true,
    )
    .unwrap();
    let (mut frame, mut small) = (Mat::default(), Mat::default());
    for _ in 0..FRAMES {
        if !cap.read(&mut frame).unwrap_or(false) {
            return false;
        }
        opencv::imgproc::resize(
            &frame,
            &mut small,
            Size::new(640, 480),
            0.0,
            0.0,
            opencv::imgproc::INTER_AREA,
        )
        .unwrap();
        w.write(&small).unwrap();
    }
    w.release().unwrap();
    true
}

fn bench_track(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let clip = dir.path().join("vtest_640x480.mp4");
    let models = default_models_dir();
    if !models.join("libonnxruntime.so").exists() || !clip_640x480(&clip) {
        eprintln!("note: no pose models or no {VTEST}; run `bash .ci/install-video.sh`");
        return;
    }
    let options = TrackOptions {
        models_dir: models,
        threads: 2,
        person: PersonChoice::Largest,
        smooth: SmoothOptions::default(),
        labels_file: None,
        max_frames: None,
        stabilise: false,
    };
    let mut group = c.benchmark_group("track");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.throughput(Throughput::Elements(FRAMES as u64));
    group.bench_function("vtest_640x480_30_frames", |b| {
        b.iter(|| track_video(&clip, &options, &mut |_, _| {}).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench_track);
criterion_main!(benches);
