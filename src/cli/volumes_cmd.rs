//! `mosculp volumes`: a set of takes in, their motion volumes (and a comparison) out as GLB.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};

use super::args::VolumesArgs;
use super::output::outln;
use super::preview::write_beside;
use super::progress::spinner;
use mosculp::export::{ensure_not_input, write_glb, GlbMetadata};
use mosculp::motion::{parse_parts, read_bvh_with, BvhOptions, LengthUnit, Motion};
use mosculp::pipeline::{takes_of_one_motion, volumes_of_takes, TakeCuts, VolumesRun};
use mosculp::units::mm_to_m;
use mosculp::volumes::{parse_keys, parse_take_ranges, VolumeOptions};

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
        voxel: mm_to_m(args.voxel),
        radius: mm_to_m(args.radius),
        ..VolumeOptions::default()
    };
    if let Some(spec) = &args.parts {
        options.parts = parse_parts(spec).with_context(|| format!("--parts {spec}"))?;
    }
    if let Some(spec) = &args.keys {
        options.keys = parse_keys(spec).with_context(|| format!("--keys {spec}"))?;
    }
    let first = &args.motions[0];
    let output = args.out.output.clone().unwrap_or_else(|| {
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

    let bar = spinner("reading takes", args.out.json);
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
        let cuts = match &args.takes {
            Some(spec) => TakeCuts::Ranges(
                parse_take_ranges(spec).with_context(|| format!("--takes {spec}"))?,
            ),
            None => TakeCuts::Segmented,
        };
        takes_of_one_motion(&motions[0], &cuts)?
    };
    bar.set_message(format!("motion volumes of {} takes", takes.len()));
    let compared = read_all(&args.compare, &bvh)?;
    let run = volumes_of_takes(&takes, &compared, &options)?;
    let scene = &run.scene;
    bar.set_message(format!("writing {}", output.display()));
    write_glb(
        scene,
        &output,
        &GlbMetadata {
            source: first.display().to_string(),
            title: "motion volumes".into(),
            ..GlbMetadata::default()
        },
    )?;
    bar.set_message("rendering the preview");
    let preview = write_beside(&output, &inputs, scene, &args.out.preview);
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    report_volumes(
        &run,
        takes.len(),
        &output,
        preview.as_deref(),
        seconds,
        args.out.json,
    )?;
    Ok(())
}

/// Prints what `volumes` made and wrote, for people or as JSON.
fn report_volumes(
    run: &VolumesRun,
    takes: usize,
    output: &Path,
    preview: Option<&Path>,
    seconds: f64,
    json: bool,
) -> Result<()> {
    let VolumesRun {
        volumes,
        comparison,
        scene,
    } = run;
    if json {
        let json = serde_json::json!({
            "output": output,
            "preview": preview,
            "seconds": seconds,
            "summary": volumes.summary(),
            "comparison": comparison.as_ref().map(|c| &c.report),
        });
        outln!("{}", serde_json::to_string_pretty(&json)?)?;
        return Ok(());
    }
    outln!(
        "Motion volumes of {} takes ({} key timings), {} parts in the scene",
        takes,
        volumes.keyposes.len(),
        scene.parts.len()
    )?;
    for (k, choice) in volumes.keyposes.iter().enumerate() {
        let secondary: Vec<String> = choice
            .secondary
            .iter()
            .map(|t| (t + 1).to_string())
            .collect();
        outln!(
            "  key {}: primary take {}, secondary takes {} ({})",
            k + 1,
            choice.primary + 1,
            secondary.join(", "),
            if choice.exact {
                "exhaustive search"
            } else {
                "greedy with swaps"
            }
        )?;
    }
    if let Some(c) = comparison {
        outln!("{}", c.report)?;
    }
    outln!("wrote {} in {seconds:.2} s", output.display())?;
    if let Some(p) = preview {
        outln!("preview {}", p.display())?;
    }
    Ok(())
}
