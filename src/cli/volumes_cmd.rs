//! `mosculp volumes`: a set of takes in, their motion volumes (and a comparison) out as GLB.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};

use super::args::VolumesArgs;
use super::preview::write_beside;
use super::progress::spinner;
use crate::export::{ensure_not_input, write_glb, GlbMetadata};
use crate::motion::{parse_parts, read_bvh_with, BvhOptions, LengthUnit, Motion};
use crate::volumes::{
    compare, motion_volumes, parse_keys, parse_take_ranges, segment_repeats, takes_from_ranges,
    SegmentOptions, VolumeOptions,
};

/// Reads every file of `paths`.
fn read_all(paths: &[PathBuf], options: &BvhOptions) -> Result<Vec<Motion>> {
    paths
        .iter()
        .map(|p| Ok(read_bvh_with(p, options)?))
        .collect()
}

/// Runs `mosculp volumes`.
pub fn run(args: &VolumesArgs) -> Result<()> {
    let started = Instant::now();
    let unit = args
        .units
        .as_deref()
        .map(|u| {
            u.parse::<LengthUnit>()
                .map_err(|e| anyhow::anyhow!("--units {u}: {e}"))
        })
        .transpose()?;
    let bvh = BvhOptions {
        unit,
        up: None,
        keep_reference_frame: args.keep_reference_frame,
    };
    let mut options = VolumeOptions {
        voxel: args.voxel / 1000.0,
        radius: args.radius / 1000.0,
        ..VolumeOptions::default()
    };
    if let Some(spec) = &args.parts {
        options.parts = parse_parts(spec).with_context(|| format!("--parts {spec}"))?;
    }
    if let Some(spec) = &args.keys {
        options.keys = parse_keys(spec).with_context(|| format!("--keys {spec}"))?;
    }
    let first = &args.motions[0];
    let output = args.output.clone().unwrap_or_else(|| {
        PathBuf::from(format!(
            "{}_volumes.glb",
            first
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "motion".into())
        ))
    });
    if output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
        != Some("glb")
    {
        bail!("output {}: volumes are written as a .glb scene (print it with `mosculp print FILE.glb`)", output.display());
    }
    let inputs: Vec<&Path> = args
        .motions
        .iter()
        .chain(&args.compare)
        .map(PathBuf::as_path)
        .collect();
    ensure_not_input(&output, &inputs)?;

    let bar = spinner("reading takes", args.json);
    let motions = read_all(&args.motions, &bvh)?;
    let takes = if motions.len() > 1 {
        if args.takes.is_some() || args.segment {
            bail!(
                "--takes and --segment cut one long file; {} files were given",
                motions.len()
            );
        }
        motions
    } else {
        let motion = &motions[0];
        let ranges = match &args.takes {
            Some(spec) => parse_take_ranges(spec).with_context(|| format!("--takes {spec}"))?,
            None => segment_repeats(motion, &SegmentOptions::default())
                .with_context(|| format!("segmenting the repeats of {}", motion.source()))?,
        };
        takes_from_ranges(motion, &ranges)
            .with_context(|| format!("cutting takes from {}", motion.source()))?
    };
    bar.set_message(format!("motion volumes of {} takes", takes.len()));
    let volumes = motion_volumes(&takes, &options).context("motion volumes")?;
    let mut scene = volumes.scene.clone();
    let comparison = if args.compare.is_empty() {
        None
    } else {
        bar.set_message("comparing");
        let others = read_all(&args.compare, &bvh)?;
        let c = compare(&volumes, &others, &options).context("comparison")?;
        scene.parts.extend(c.scene.parts.iter().cloned());
        Some(c)
    };
    bar.set_message(format!("writing {}", output.display()));
    write_glb(
        &scene,
        &output,
        &GlbMetadata {
            source: first.display().to_string(),
            title: "motion volumes".into(),
            ..GlbMetadata::default()
        },
    )?;
    bar.set_message("rendering the preview");
    let preview = write_beside(&output, &inputs, &scene, &args.preview);
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    if args.json {
        let json = serde_json::json!({
            "output": output,
            "preview": preview,
            "seconds": seconds,
            "summary": volumes.summary(),
            "comparison": comparison.as_ref().map(|c| &c.report),
        });
        println!("{}", serde_json::to_string_pretty(&json)?);
    } else {
        println!(
            "Motion volumes of {} takes ({} key timings), {} parts in the scene",
            takes.len(),
            volumes.keyposes.len(),
            scene.parts.len()
        );
        for (k, choice) in volumes.keyposes.iter().enumerate() {
            let secondary: Vec<String> = choice
                .secondary
                .iter()
                .map(|t| (t + 1).to_string())
                .collect();
            println!(
                "  key {}: primary take {}, secondary takes {} ({})",
                k + 1,
                choice.primary + 1,
                secondary.join(", "),
                if choice.exact {
                    "exhaustive search"
                } else {
                    "greedy with swaps"
                }
            );
        }
        if let Some(c) = &comparison {
            println!("{}", c.report);
        }
        println!("wrote {} in {seconds:.2} s", output.display());
        if let Some(p) = &preview {
            println!("preview {}", p.display());
        }
    }
    Ok(())
}
