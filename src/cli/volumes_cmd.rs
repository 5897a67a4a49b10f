//! `mosculp volumes`: a set of takes in, their motion volumes (and a comparison) out as GLB.

use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};

use super::args::VolumesArgs;
use super::motion_input::{read_map, with_map};
use super::output::outln;
use super::preview::write_beside;
use super::progress::spinner;
use mosculp::export::{ensure_not_input, write_glb, GlbMetadata};
use mosculp::motion::{parse_parts, read_bvh_with, BodyPart, BvhOptions, LengthUnit, Motion};
use mosculp::pipeline::{
    compared_keys, cut_takes, resolve_keys, volumes_of_takes_keyed, write_key_pictures, CutTakes,
    KeyChoice, PreviewOptions, ResolvedKeys, TakeCuts, VolumesRun,
};
use mosculp::units::mm_to_m;
use mosculp::volumes::{parse_keys, parse_take_ranges, VolumeOptions};

/// Reads every file of `paths`, with the skeleton map at `map` applied to each.
fn read_all(paths: &[PathBuf], options: &BvhOptions, map: Option<&Path>) -> Result<Vec<Motion>> {
    paths
        .iter()
        .map(|p| {
            let motion = read_bvh_with(p, options)?;
            match map {
                Some(m) => {
                    let overrides = read_map(m, &motion)?;
                    with_map(motion, &overrides)
                }
                None => Ok(motion),
            }
        })
        .collect()
}

/// `--keys`: a bare whole number is a count of significant points, `auto` the form's
/// choice, anything else a detector or explicit frames.
fn parse_key_choice(spec: &str) -> Result<KeyChoice> {
    let s = spec.trim();
    if let Ok(n) = s.parse::<usize>() {
        return Ok(KeyChoice::Count(n));
    }
    if s.eq_ignore_ascii_case("auto") {
        return Ok(KeyChoice::Auto);
    }
    Ok(KeyChoice::Given(
        parse_keys(spec).with_context(|| format!("--keys {spec}"))?,
    ))
}

/// The part named by `--segment-by`.
fn parse_part(word: &str) -> Result<BodyPart> {
    BodyPart::from_slug(word.trim()).ok_or_else(|| {
        anyhow::anyhow!(
            "--segment-by {word}: not a body part; use one of: {}",
            BodyPart::ALL.map(|p| p.slug()).join(", ")
        )
    })
}

/// The output path: `-o`, or the first take's name with `_volumes.glb`; it must be a GLB.
fn output_path(args: &VolumesArgs) -> Result<PathBuf> {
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
    Ok(output)
}

/// The takes of the run: the files themselves, or one file cut.
fn takes_of(args: &VolumesArgs, motions: Vec<Motion>, by: Option<BodyPart>) -> Result<CutTakes> {
    if motions.len() > 1 {
        if args.takes.is_some() || args.segment {
            bail!(
                "--takes and --segment cut one long file; {} files were given",
                motions.len()
            );
        }
        return Ok(CutTakes {
            ranges: motions.iter().map(|m| 0..m.frame_count()).collect(),
            takes: motions,
            segmentation: None,
        });
    }
    let cuts = match (&args.takes, by) {
        (Some(spec), _) => {
            TakeCuts::Ranges(parse_take_ranges(spec).with_context(|| format!("--takes {spec}"))?)
        }
        (None, Some(part)) => TakeCuts::SegmentedBy(part),
        (None, None) => TakeCuts::Segmented,
    };
    cut_takes(&motions[0], &cuts).with_context(|| {
        format!(
            "{}: cut the takes with --takes FROM..TO,... or name the part with --segment-by PART",
            motions[0].source()
        )
    })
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
    let key_choice = match &args.keys {
        Some(spec) => parse_key_choice(spec)?,
        None => KeyChoice::Auto,
    };
    let by = args.segment_by.as_deref().map(parse_part).transpose()?;
    let first = &args.motions[0];
    let output = output_path(args)?;
    let inputs: Vec<&Path> = args
        .motions
        .iter()
        .chain(&args.compare)
        .map(PathBuf::as_path)
        .collect();
    ensure_not_input(&output, &inputs)?;

    let bar = spinner("reading takes", args.out.json);
    let map = args.map.as_deref();
    let motions = read_all(&args.motions, &bvh, map)?;
    let cut = takes_of(args, motions, by)?;
    let carrier = cut.segmentation.as_ref().map(|s| s.carrier).or(by);
    bar.set_message(format!("key timings of {} takes", cut.takes.len()));
    let keys = resolve_keys(&cut.takes, carrier, &key_choice)?;
    options.keys = keys.source.clone();
    bar.set_message(format!("motion volumes of {} takes", cut.takes.len()));
    let compared = read_all(&args.compare, &bvh, map)?;
    let compared_keys = if compared.is_empty() {
        None
    } else {
        Some(compared_keys(&cut.takes, &keys, &compared)?)
    };
    let run = volumes_of_takes_keyed(&cut.takes, &compared, &options, compared_keys.as_ref())?;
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
    let key_pictures = if args.out.preview.no_preview {
        Vec::new()
    } else {
        bar.set_message("rendering a picture per key timing");
        let options = PreviewOptions {
            size: args.out.preview.preview_size,
        };
        write_key_pictures(&run, &output, &inputs, &options).unwrap_or_else(|e| {
            eprintln!(
                "warning: no key timing pictures: {:#}",
                anyhow::Error::from(e)
            );
            Vec::new()
        })
    };
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let made = Made {
        run: &run,
        cut: &cut,
        keys: &keys,
        output: &output,
        preview: preview.as_deref(),
        key_pictures: &key_pictures,
        seconds,
    };
    if args.out.json {
        report_json(&made)
    } else {
        report_text(&made)
    }
}

/// What `volumes` made and wrote.
struct Made<'a> {
    run: &'a VolumesRun,
    cut: &'a CutTakes,
    keys: &'a ResolvedKeys,
    output: &'a Path,
    preview: Option<&'a Path>,
    key_pictures: &'a [PathBuf],
    seconds: f64,
}

/// Ranges as `[start, end]` pairs.
fn pairs(ranges: &[Range<usize>]) -> Vec<[usize; 2]> {
    ranges.iter().map(|r| [r.start, r.end]).collect()
}

/// The takes, carrier and keys as JSON.
fn form_json(made: &Made) -> serde_json::Value {
    let seg = made.cut.segmentation.as_ref();
    let in_file: Vec<Vec<usize>> = made
        .run
        .volumes
        .keys
        .iter()
        .zip(&made.cut.ranges)
        .map(|(k, r)| k.iter().map(|f| f + r.start).collect())
        .collect();
    serde_json::json!({
        "carrier": made.keys.carrier.or(seg.map(|s| s.carrier)).map(|p| p.slug()),
        "kind": seg.map(|s| s.kind.word()),
        "takes": pairs(&made.cut.ranges),
        "left_out": seg.map(|s| pairs(&s.left_out)).unwrap_or_default(),
        "key_events": made.keys.form.as_ref().map(|f| f.events.iter().map(|e| e.words()).collect::<Vec<_>>()),
        "key_reference_take": made.keys.form.as_ref().map(|f| f.reference),
        "keys_in_file": in_file,
    })
}

/// Prints what `volumes` made and wrote as JSON.
fn report_json(made: &Made) -> Result<()> {
    let VolumesRun {
        volumes,
        comparison,
        retargeted,
        ..
    } = made.run;
    let json = serde_json::json!({
        "output": made.output,
        "preview": made.preview,
        "key_pictures": made.key_pictures,
        "seconds": made.seconds,
        "form": form_json(made),
        "summary": volumes.summary(),
        "comparison": comparison.as_ref().map(|c| &c.report),
        "retargeted": retargeted,
    });
    outln!("{}", serde_json::to_string_pretty(&json)?)?;
    Ok(())
}

/// Prints what `volumes` made and wrote, for people.
fn report_text(made: &Made) -> Result<()> {
    let VolumesRun {
        volumes,
        comparison,
        scene,
        ..
    } = made.run;
    let takes = made.cut.takes.len();
    outln!(
        "Motion volumes of {} takes ({} key timings), {} parts in the scene",
        takes,
        volumes.keyposes.len(),
        scene.parts.len()
    )?;
    if let Some(s) = &made.cut.segmentation {
        let ranges: Vec<String> = s.takes.iter().map(|r| format!("{r:?}")).collect();
        outln!(
            "  takes: {} {} of the {} (frames {})",
            takes,
            s.kind.plural(),
            s.carrier,
            ranges.join(", ")
        )?;
        if !s.left_out.is_empty() {
            let other: Vec<String> = s.left_out.iter().map(|r| format!("{r:?}")).collect();
            outln!(
                "  left out {} other actions of the {} (frames {})",
                s.left_out.len(),
                s.carrier,
                other.join(", ")
            )?;
        }
    }
    if let (Some(f), Some(part)) = (&made.keys.form, made.keys.carrier) {
        let events: Vec<&str> = f.events.iter().map(|e| e.words()).collect();
        outln!(
            "  keys: {} of the {}, aligned to take {}",
            events.join(", "),
            part,
            f.reference + 1
        )?;
    }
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
    outln!("wrote {} in {:.2} s", made.output.display(), made.seconds)?;
    if let Some(p) = made.preview {
        outln!("preview {}", p.display())?;
    }
    for p in made.key_pictures {
        outln!("key timing picture {}", p.display())?;
    }
    Ok(())
}
