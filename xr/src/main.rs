//! `mosculp-xr`: view a mosculp GLB scene in a head-mounted display through OpenXR.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::Parser;
use mosculp_xr::panel::read_report;
use mosculp_xr::session::GraphicsChoice;
use mosculp_xr::{load_scene, run, RunOptions, ScaleMode, SceneError, XrError};

/// View a mosculp scene (GLB from `mosculp sculpt`, `mosculp volumes`...) in a headset.
///
/// Controls: squeeze to grab (both hands: scale and turn), thumbstick left/right to step
/// through key timings, A to show/hide the selected part group, B to select the next group,
/// X (Index: left A) to switch comparison sets, Y (Index: left B) to show/hide the panel
/// (title, key timing, part groups, deviation figures), which floats above the left
/// controller.
///
/// Exit codes: 0 done, 1 error, 2 bad arguments, 3 no OpenXR runtime, 4 unusable scene.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// The scene: GLB (or glTF, STL, OBJ, 3MF).
    scene: PathBuf,
    /// Show it life size on the floor instead of on a table.
    #[arg(long)]
    life_size: bool,
    /// Largest side on the table, metres.
    #[arg(long, default_value_t = 0.5)]
    table_size: f64,
    /// A comparison report (`mosculp volumes ... --json`) for the panel's deviation figures.
    #[arg(long)]
    report: Option<PathBuf>,
    /// Leave after this many frames.
    #[arg(long)]
    frames: Option<u64>,
    /// Draw the eyes every N frames (0: never).
    #[arg(long, default_value_t = 1)]
    render_every: u64,
    /// Eye picture size, WIDTHxHEIGHT pixels (default: the runtime's recommendation).
    #[arg(long, value_parser = parse_size)]
    eye_size: Option<(u32, u32)>,
    /// Save the first and last eye pictures (PNG) in this folder.
    #[arg(long)]
    eyes_dir: Option<PathBuf>,
    /// Kind of session: vulkan (drawn into the headset's swapchains), headless (no
    /// swapchains: eyes drawn offscreen only), or auto (vulkan when the runtime offers it).
    #[arg(long, value_enum, default_value_t = Graphics::Auto)]
    graphics: Graphics,
    /// Write a JSON summary of the session (states, transforms, events) to this file.
    #[arg(long)]
    summary: Option<PathBuf>,
}

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum Graphics {
    Auto,
    Vulkan,
    Headless,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once('x').ok_or("expected WIDTHxHEIGHT")?;
    let n = |v: &str| {
        v.parse::<u32>()
            .ok()
            .filter(|&n| n > 0)
            .ok_or("sizes are positive integers")
    };
    Ok((n(w)?, n(h)?))
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run_cli(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("mosculp-xr: {e:#}");
            let code = if e.downcast_ref::<SceneError>().is_some() {
                4
            } else if matches!(
                e.downcast_ref::<XrError>(),
                Some(XrError::NoRuntime { .. } | XrError::NoLoader { .. })
            ) {
                3
            } else {
                1
            };
            ExitCode::from(code)
        }
    }
}

fn run_cli(args: &Args) -> anyhow::Result<()> {
    if !mosculp::units::is_positive_finite(args.table_size) {
        anyhow::bail!(
            "--table-size must be a positive number of metres, not {}",
            args.table_size
        );
    }
    let scene = load_scene(&args.scene)?;
    let deviations = match &args.report {
        Some(p) => read_report(p)?,
        None => Vec::new(),
    };
    let mode = if args.life_size {
        ScaleMode::LIFE_SIZE
    } else {
        match ScaleMode::TABLETOP {
            ScaleMode::Tabletop {
                height_m,
                distance_m,
                ..
            } => ScaleMode::Tabletop {
                size_m: args.table_size,
                height_m,
                distance_m,
            },
            m => m,
        }
    };
    let options = RunOptions {
        mode,
        max_frames: args.frames,
        render_every: args.render_every,
        eye_size: args.eye_size,
        eyes_dir: args.eyes_dir.clone(),
        deviations,
        graphics: match args.graphics {
            Graphics::Auto => GraphicsChoice::Auto,
            Graphics::Vulkan => GraphicsChoice::Vulkan,
            Graphics::Headless => GraphicsChoice::Headless,
        },
    };
    let summary = run(&scene, &options)?;
    eprintln!(
        "{} frames on {} ({}), {:.3} ms CPU per frame, {} frames drawn ({:.1} ms per pair of eyes)",
        summary.frames,
        summary.runtime,
        summary.system,
        summary.frame_ms,
        summary.rendered_frames,
        summary.eyes_ms
    );
    if let Some(path) = &args.summary {
        let json = serde_json::to_string_pretty(&summary).context("encoding the summary")?;
        std::fs::write(path, json).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
}
