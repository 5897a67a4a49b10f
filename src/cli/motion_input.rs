//! Reading the motion a command works on: the file or the bundled default, its units and
//! axes, the frame span and the frame rate. What the reader warns about (more frame lines than
//! declared, a reference frame left out) goes to stderr.

use std::path::Path;

use anyhow::{bail, Context, Result};

use super::args::MotionArgs;
use mosculp::motion::{
    default_motion, parse_map_file, read_bvh_with, BvhOptions, FrameSpan, LengthUnit, MapOverrides,
    Motion, UpAxis,
};
use mosculp::units::is_positive_finite;

/// Reads and trims the motion `args` name.
pub fn load_motion(args: &MotionArgs) -> Result<Motion> {
    let options = BvhOptions {
        unit: args.units.as_deref().map(parse_unit).transpose()?,
        up: args.up.as_deref().map(parse_up).transpose()?,
        keep_reference_frame: args.keep_reference_frame,
    };
    let mut motion = match &args.motion {
        Some(path) => read_bvh_with(path, &options)?,
        None => {
            let mut m = default_motion();
            if let Some(unit) = options.unit {
                m = m.with_unit(unit);
            }
            if let Some(up) = options.up {
                m = m.with_up(up);
            }
            m
        }
    };
    for warning in motion.warnings() {
        eprintln!("warning: {warning}");
    }
    if let Some(path) = &args.map {
        let overrides = read_map(path, &motion)?;
        motion = with_map(motion, &overrides)?;
    }
    if let Some(spec) = &args.frames {
        let span = FrameSpan::parse_frames(spec).with_context(|| format!("--frames {spec}"))?;
        motion = motion
            .slice(&span)
            .with_context(|| format!("--frames {spec}"))?;
    }
    if let Some(spec) = &args.time {
        let span = FrameSpan::parse_time(spec).with_context(|| format!("--time {spec}"))?;
        motion = motion
            .slice(&span)
            .with_context(|| format!("--time {spec}"))?;
    }
    if let Some(fps) = args.fps {
        if !is_positive_finite(fps) {
            bail!("--fps {fps}: must be a positive number of frames per second");
        }
        motion = motion
            .resample(fps)
            .with_context(|| format!("--fps {fps}"))?;
    }
    Ok(motion)
}

/// The overrides of the map file at `path` for `motion`'s skeleton.
pub fn read_map(path: &Path, motion: &Motion) -> Result<MapOverrides> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading --map {}", path.display()))?;
    Ok(parse_map_file(
        &text,
        &path.display().to_string(),
        motion.skeleton(),
    )?)
}

/// `motion` with a map file's units, up axis and part bones.
pub fn with_map(mut motion: Motion, overrides: &MapOverrides) -> Result<Motion> {
    if let Some((unit, _)) = overrides.unit {
        motion = motion.with_unit(unit);
    }
    if let Some((up, _)) = overrides.up {
        motion = motion.with_up(up);
    }
    let mut skeleton = motion.skeleton().clone();
    skeleton.part_overrides = overrides.bones.clone();
    Ok(motion.with_skeleton(skeleton)?)
}

fn parse_unit(s: &str) -> Result<LengthUnit> {
    s.parse::<LengthUnit>()
        .map_err(|e| anyhow::anyhow!("--units {s}: {e}"))
}

fn parse_up(s: &str) -> Result<UpAxis> {
    s.parse::<UpAxis>()
        .map_err(|e| anyhow::anyhow!("--up {s}: {e}"))
}

/// The stem that outputs are named after: the motion file's stem, or the bundled default's.
pub fn motion_stem(args: &MotionArgs) -> String {
    args.motion
        .as_deref()
        .and_then(Path::file_stem)
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "01_01_jump".to_owned())
}
