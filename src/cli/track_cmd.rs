//! `mosculp track`: a video in, the person's 2D keypoints per frame out (a keypoints JSON
//! file), optionally drawn over the frames. Only built with the `video` feature.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use super::output::outln;
use mosculp::export::{ensure_not_input, write_atomic};
use mosculp::video::{
    default_models_dir, render_overlay, track_video, OverlayTarget, PersonChoice, SmoothOptions,
    TrackOptions,
};

/// Arguments of `mosculp track`.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// The video (mp4, avi, mov, webm, ... anything FFmpeg reads).
    pub video: PathBuf,
    /// The keypoints file to write (default: VIDEO's name with .keypoints.json).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Also draw the keypoints over the video: a .png shows the most confident frame, any
    /// other name (.mp4, .avi) gets every frame.
    #[arg(long, value_name = "FILE")]
    pub overlay: Option<PathBuf>,
    /// Follow the N-th person from the left (from 0) of the first frame with people
    /// (default: the largest).
    #[arg(long, value_name = "N")]
    pub person: Option<usize>,
    /// Left/right labels: a JSON file {"swapped": [frames], "correct": [frames]}.
    #[arg(long, value_name = "FILE")]
    pub labels: Option<PathBuf>,
    /// No left/right repair.
    #[arg(long)]
    pub no_flip_repair: bool,
    /// The HMM's transition standard deviation, pixels.
    #[arg(long, default_value_t = 3.0, value_name = "PX")]
    pub sigma: f64,
    /// Register every frame to the first (ORB + RANSAC homography), for a moving camera:
    /// keypoints also in the stabilised frame.
    #[arg(long)]
    pub stabilise: bool,
    /// Track only the first N frames.
    #[arg(long, value_name = "N")]
    pub frames: Option<usize>,
    /// The folder with the ONNX models and ONNX Runtime (default: $MOSCULP_VIDEO_MODELS,
    /// else the one .ci/install-video.sh fills).
    #[arg(long, value_name = "DIR")]
    pub models: Option<PathBuf>,
    /// Threads per model run.
    #[arg(long, default_value_t = 2, value_name = "N")]
    pub threads: usize,
    /// Print a JSON summary on standard output.
    #[arg(long)]
    pub json: bool,
}

/// What `track --json` prints.
#[derive(Debug, Serialize)]
struct TrackSummary {
    input: PathBuf,
    output: PathBuf,
    overlay: Option<PathBuf>,
    /// Frames decoded and tracked.
    frames: usize,
    /// Frames with a person.
    frames_with_person: usize,
    /// Frames whose left and right were swapped by the repair.
    swapped_frames: usize,
    /// Joints interpolated, over all frames.
    interpolated_joints: usize,
    width: u32,
    height: u32,
    fps: f64,
    rotation_deg: i32,
    /// Landmark model and detector runs.
    landmark_runs: usize,
    detector_runs: usize,
    warnings: Vec<String>,
    /// Wall-clock seconds, and frames tracked per second.
    seconds: f64,
    frames_per_second: f64,
}

fn progress_bar(quiet: bool) -> ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("tracking {bar:30} {pos}/{len} frames [{elapsed}, {per_sec}]")
            .expect("valid template"),
    );
    bar
}

/// Runs `mosculp track`.
pub fn run(args: &TrackArgs) -> Result<()> {
    let started = Instant::now();
    let output = args.output.clone().unwrap_or_else(|| {
        let stem = args
            .video
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned());
        args.video.with_file_name(format!(
            "{}.keypoints.json",
            stem.as_deref().unwrap_or("video")
        ))
    });
    ensure_not_input(&output, &[&args.video])?;
    if let Some(o) = &args.overlay {
        ensure_not_input(o, &[&args.video, &output])?;
    }
    let options = TrackOptions {
        models_dir: args.models.clone().unwrap_or_else(default_models_dir),
        threads: args.threads,
        person: args
            .person
            .map_or(PersonChoice::Largest, PersonChoice::Index),
        smooth: SmoothOptions {
            sigma_px: args.sigma,
            flip_repair: !args.no_flip_repair,
            labels: Vec::new(),
        },
        labels_file: args.labels.clone(),
        max_frames: args.frames,
        stabilise: args.stabilise,
    };
    let bar = progress_bar(args.json);
    let outcome = track_video(&args.video, &options, &mut |done, total| {
        if total >= done {
            bar.set_length(total as u64);
        }
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    for w in &outcome.warnings {
        eprintln!("warning: {w}");
    }
    let k = &outcome.keypoints;
    let json = serde_json::to_vec(k).context("encoding the keypoints")?;
    write_atomic(&output, |w| w.write_all(&json))?;
    if let Some(o) = &args.overlay {
        write_overlay(&args.video, k, o)?;
    }
    let seconds = started.elapsed().as_secs_f64();
    let summary = TrackSummary {
        input: args.video.clone(),
        output,
        overlay: args.overlay.clone(),
        frames: k.frames.len(),
        frames_with_person: k.frames.iter().filter(|f| f.person).count(),
        swapped_frames: k.frames.iter().filter(|f| f.swapped).count(),
        interpolated_joints: k.frames.iter().map(|f| f.interpolated.len()).sum(),
        width: k.width,
        height: k.height,
        fps: k.fps,
        rotation_deg: k.rotation_deg,
        landmark_runs: outcome.runs.0,
        detector_runs: outcome.runs.1,
        warnings: outcome.warnings.clone(),
        seconds,
        frames_per_second: k.frames.len() as f64 / seconds.max(1e-9),
    };
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        outln!(
            "Tracked {} ({}x{}, {:.2} fps): {} frames, a person in {}, {} swapped, {} joints interpolated",
            summary.input.display(),
            summary.width,
            summary.height,
            summary.fps,
            summary.frames,
            summary.frames_with_person,
            summary.swapped_frames,
            summary.interpolated_joints
        )?;
        outln!(
            "  wrote:     {} in {:.2} s ({:.1} frames/s)",
            summary.output.display(),
            seconds,
            summary.frames_per_second
        )?;
        if let Some(o) = &summary.overlay {
            outln!("  overlay:   {}", o.display())?;
        }
    }
    Ok(())
}

/// Draws the keypoints over the video into `out`: a PNG of one frame, or a video (written
/// to a temporary file beside `out`, then renamed over it).
fn write_overlay(video: &Path, k: &mosculp::video::Keypoints, out: &Path) -> Result<()> {
    let is_png = out
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if is_png {
        let png = render_overlay(video, k, OverlayTarget::Png)?;
        write_atomic(out, |w| w.write_all(&png))?;
        return Ok(());
    }
    let Some(name) = out.file_name() else {
        bail!("--overlay {}: names no file", out.display());
    };
    // FFmpeg picks the container from the extension, so the temporary name keeps it
    let tmp = out.with_file_name(format!(
        ".{}.tmp.{}",
        name.to_string_lossy(),
        out.extension().and_then(|e| e.to_str()).unwrap_or("mp4")
    ));
    let result = render_overlay(video, k, OverlayTarget::Video(&tmp));
    match result.map_err(anyhow::Error::from).and_then(|_| {
        std::fs::rename(&tmp, out)
            .with_context(|| format!("{}: moving the overlay in place", out.display()))
    }) {
        Ok(()) => Ok(()),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}
