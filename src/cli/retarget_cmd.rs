//! `mosculp retarget`: a motion played by another skeleton (`motion::retarget`), written as
//! BVH, with the parts matched and the joint-position error printed (or as `--json`).

use anyhow::{Context, Result};
use serde_json::json;

use super::args::RetargetArgs;
use super::motion_input::{load_motion, motion_stem};
use super::output::outln;
use mosculp::export::ensure_not_input;
use mosculp::motion::{read_bvh, retarget, write_bvh_file, RetargetOptions, TargetRig};

/// Runs `mosculp retarget`.
pub fn run(args: &RetargetArgs) -> Result<()> {
    let source = load_motion(&args.input)?;
    let rig = read_bvh(&args.onto)?;
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| format!("{}_retargeted.bvh", motion_stem(&args.input)).into());
    let mut inputs = vec![args.onto.as_path()];
    inputs.extend(args.input.motion.as_deref());
    ensure_not_input(&output, &inputs)?;
    let options = RetargetOptions {
        keep_feet_on_ground: !args.no_foot_correction,
        ..RetargetOptions::default()
    };
    let out = retarget(&source, &TargetRig::of(&rig), &options)
        .with_context(|| format!("retargeting onto {}", args.onto.display()))?;
    write_bvh_file(&out.motion, &output)?;
    let r = &out.report;
    if args.json {
        let report = json!({
            "output": output.display().to_string(),
            "frames": out.motion.frame_count(),
            "leg_ratio": r.leg_ratio,
            "mean_error_m": r.mean_error_m,
            "worst_error_m": r.worst_error_m,
            "worst_frame": r.worst_frame,
            "changed_channels": r.changed_channels,
        });
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        outln!(
            "{} frames onto {}, written to {}",
            out.motion.frame_count(),
            args.onto.display(),
            output.display()
        )?;
        for line in r.summary() {
            outln!("{line}")?;
        }
    }
    Ok(())
}
