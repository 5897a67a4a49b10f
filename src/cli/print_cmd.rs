//! `mosculp print`, `mosculp check` and `mosculp profiles`: print preparation from the
//! command line.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use super::args::{BaseArg, CheckArgs, OrientArg, PrepareArgs, PrintArgs, ProfilesArgs};
use super::motion_input::{load_motion, motion_stem};
use super::progress::spinner;
use super::sculpt_cmd::sculpt_options;
use crate::export::{ensure_not_input, read_mesh_file, write_3mf, write_stl, ThreeMfMetadata};
use crate::fab::{
    check, min_life_radius, prepare_with, wall_life_length, Base, Orient, PrepareOptions,
    PrintReport, Profile,
};
use crate::mesh::{Mesh, Scene};
use crate::sculpt::{sculpt_with, sculpture_bounds};

/// Extensions read as meshes rather than motions.
const MESH_EXTENSIONS: [&str; 5] = ["stl", "3mf", "glb", "gltf", "obj"];

pub(super) fn is_mesh_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| MESH_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}

/// Parses a length such as `150mm`, `12cm`, `0.2m` or `150` (millimetres) into millimetres.
pub fn parse_length_mm(text: &str) -> Result<f64> {
    let t = text.trim().to_ascii_lowercase();
    let (number, factor) = if let Some(n) = t.strip_suffix("mm") {
        (n, 1.0)
    } else if let Some(n) = t.strip_suffix("cm") {
        (n, 10.0)
    } else if let Some(n) = t.strip_suffix('m') {
        (n, 1000.0)
    } else if let Some(n) = t.strip_suffix("in") {
        (n, 25.4)
    } else {
        (t.as_str(), 1.0)
    };
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| anyhow::anyhow!("'{text}' is not a length (examples: 150mm, 12cm, 0.2m)"))?;
    if !(value.is_finite() && value > 0.0) {
        bail!("'{text}': a length must be positive");
    }
    Ok(value * factor)
}

/// The resolved preparation options of a command line.
pub fn prepare_options(args: &PrepareArgs) -> Result<PrepareOptions> {
    let height_mm = args
        .height
        .as_deref()
        .map(|h| parse_length_mm(h).with_context(|| format!("--height {h}")))
        .transpose()?;
    if let Some(s) = args.scale {
        if !(s.is_finite() && s > 0.0) {
            bail!("--scale {s}: must be a positive factor");
        }
    }
    Ok(PrepareOptions {
        height_mm,
        scale: args.scale,
        base: match args.base {
            BaseArg::Auto => Base::Auto,
            BaseArg::None => Base::None,
            BaseArg::Plate => Base::Plate,
            BaseArg::Disc => Base::Disc,
        },
        orient: match args.orient {
            OrientArg::AsIs => Orient::AsIs,
            OrientArg::LargestBase => Orient::LargestBase,
            OrientArg::LeastSupport => Orient::LeastSupport,
        },
        ..PrepareOptions::default()
    })
}

/// What `print --json` prints.
#[derive(Debug, Serialize)]
struct PrintSummary<'a> {
    input: String,
    output: PathBuf,
    format: &'static str,
    seconds: f64,
    preview: Option<PathBuf>,
    /// Wall-clock seconds of the command's steps: read, sculpt, prepare, write, preview
    /// (write and preview run at the same time).
    step_seconds: Vec<(&'static str, f64)>,
    report: &'a PrintReport,
}

/// Runs `mosculp print`.
pub fn run_print(args: &PrintArgs) -> Result<()> {
    let started = Instant::now();
    let profile = Profile::load(&args.prepare.profile)?;
    let options = prepare_options(&args.prepare)?;
    let extension = if args.stl { "stl" } else { "3mf" };
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.{extension}", motion_stem(&args.input))));
    let as_stl = match output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("stl") => true,
        Some("3mf") => args.stl,
        _ => bail!("output {}: use a .3mf or .stl file name", output.display()),
    };
    let inputs: Vec<&Path> = args.input.motion.as_deref().into_iter().collect();
    ensure_not_input(&output, &inputs)?;

    let bar = spinner("reading input", args.json);
    let mut steps = Vec::new();
    let mut lap = {
        let mut last = Instant::now();
        move |steps: &mut Vec<(&'static str, f64)>, name: &'static str| {
            steps.push((name, last.elapsed().as_secs_f64()));
            last = Instant::now();
        }
    };
    // What sculpting did for the printer, for the report.
    let mut sculpt_notes = Vec::new();
    let (scene, source) = match &args.input.motion {
        Some(path) if is_mesh_file(path) => (read_mesh_file(path)?, path.display().to_string()),
        _ => {
            let motion = load_motion(&args.input)?;
            lap(&mut steps, "read");
            bar.set_message(format!("sculpting {} frames", motion.frame_count()));
            let mut sculpting = sculpt_options(&args.sculpture)?;
            // A print is meshed unsmoothed unless asked: the field is a true distance field,
            // so its marching-cubes surface is already accurate to the voxel, while smoothing
            // can fold the two sides of a narrow gap through each other, which then costs a
            // slow winding-number repair and leaves slivers to thicken.
            sculpting.smoothing = args.sculpture.smooth.unwrap_or(0);
            // No limb thinner than the printer's wall at the print's scale, and no gap or
            // neck narrower than two walls: prepare then has little to thicken.
            let (lo, hi) = sculpture_bounds(&motion, &sculpting)
                .with_context(|| format!("sculpting {}", motion.source()))?;
            let min_radius = min_life_radius(&(hi - lo), &profile, &options);
            sculpting.min_radius = Some(
                sculpting
                    .min_radius
                    .map_or(min_radius, |r| r.max(min_radius)),
            );
            if !args.keep_gaps {
                sculpting.closing_radius = Some(wall_life_length(&(hi - lo), &profile, &options));
                sculpt_notes.push(format!(
                    "sculpted with gaps and necks under {:.1} mm closed (--keep-gaps keeps them)",
                    2.0 * profile.min_wall_mm * options.wall_margin
                ));
            }
            let sculpture = sculpt_with(&motion, &sculpting)
                .with_context(|| format!("sculpting {}", motion.source()))?;
            lap(&mut steps, "sculpt");
            (sculpture.scene, motion.source().to_string())
        }
    };
    if steps.is_empty() {
        lap(&mut steps, "read");
    }
    bar.set_message(format!("preparing for {}", profile.name));
    let mut job = prepare_with(&scene, &profile, &options)
        .with_context(|| format!("preparing {source} for {}", profile.name))?;
    job.report.notes.splice(0..0, sculpt_notes);
    lap(&mut steps, "prepare");
    bar.set_message(if args.preview.no_preview {
        format!("writing {}", output.display())
    } else {
        format!("writing {} and its preview", output.display())
    });
    let mesh = job.solid_mm.mesh();
    let write = || -> Result<()> {
        if as_stl {
            write_stl(mesh, &output)?;
        } else {
            let title = Path::new(&source)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| source.clone());
            let meta = ThreeMfMetadata {
                title,
                source: source.clone(),
                description: format!("mosculp print for {}", profile.name),
            };
            write_3mf(mesh, &output, &meta)?;
        }
        Ok(())
    };
    // The preview is rendered while the file is written: both are mostly one thread's work.
    let (written, preview) = std::thread::scope(|scope| {
        let preview = scope.spawn(|| {
            let t = Instant::now();
            let path = super::preview::write_beside_mm(&output, &inputs, mesh, &args.preview);
            (path, t.elapsed().as_secs_f64())
        });
        let t = Instant::now();
        let written = write().map(|()| t.elapsed().as_secs_f64());
        (written, preview.join().unwrap_or((None, 0.0)))
    });
    let (preview, preview_seconds) = preview;
    let write_seconds = match written {
        Ok(s) => s,
        Err(e) => {
            // No picture of a print that was not written.
            if let Some(p) = &preview {
                let _ = std::fs::remove_file(p);
            }
            return Err(e);
        }
    };
    steps.push(("write", write_seconds));
    if preview.is_some() {
        steps.push(("preview", preview_seconds));
    }
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    if args.json {
        let summary = PrintSummary {
            input: source,
            output: output.clone(),
            format: if as_stl { "stl" } else { "3mf" },
            seconds,
            preview,
            step_seconds: steps,
            report: &job.report,
        };
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        println!("{}", job.report);
        let steps: Vec<String> = steps
            .iter()
            .map(|(name, s)| format!("{name} {s:.2}"))
            .collect();
        println!(
            "wrote {} ({}) in {seconds:.2} s ({})",
            output.display(),
            if as_stl { "STL" } else { "3MF with colour" },
            steps.join(", ")
        );
        if let Some(p) = &preview {
            println!("preview {}", p.display());
        }
    }
    if !job.report.passes() {
        eprintln!(
            "warning: the print does not meet every check of {}; see the report",
            profile.name
        );
    }
    Ok(())
}

/// Runs `mosculp check`; returns whether the mesh passes.
pub fn run_check(args: &CheckArgs) -> Result<bool> {
    let profile = Profile::load(&args.profile)?;
    let scene = read_mesh_file(&args.mesh)?;
    let mut mesh_mm = Mesh::default();
    for part in scene_parts(&scene) {
        mesh_mm.append(part);
    }
    // read_mesh_file gives metres; the check works in millimetres.
    mesh_mm.scale(1000.0);
    let report = check(&mesh_mm, &profile);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!("{report}");
    }
    Ok(report.passes())
}

fn scene_parts(scene: &Scene) -> impl Iterator<Item = &Mesh> {
    scene.parts.iter().map(|p| &p.mesh)
}

/// Runs `mosculp profiles`.
pub fn run_profiles(args: &ProfilesArgs) -> Result<()> {
    let profiles: Vec<Profile> = Profile::builtin_names()
        .into_iter()
        .map(Profile::builtin)
        .collect::<Result<_, _>>()?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&profiles)?);
    } else {
        for (name, p) in Profile::builtin_names().iter().zip(&profiles) {
            println!("{name:<10} {p}");
        }
        println!(
            "\nUse one with --profile NAME, or your own with --profile FILE.toml (same keys)."
        );
    }
    Ok(())
}
