//! `mosculp print`, `mosculp check` and `mosculp profiles`: print preparation from the
//! command line.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use super::args::{BaseArg, CheckArgs, OrientArg, PrepareArgs, PrintArgs, ProfilesArgs};
use super::motion_input::{load_motion, motion_stem};
use super::output::outln;
use super::progress::spinner;
use super::sculpt_cmd::sculpt_options;
use mosculp::export::{ensure_not_input, read_mesh_file, write_3mf, write_stl, ThreeMfMetadata};
use mosculp::fab::{check_mesh_mm, Base, Orient, PrepareOptions, PrintJob, PrintReport, Profile};
use mosculp::mesh::repair::repair_topology;
use mosculp::mesh::{Mesh, Scene};
use mosculp::pipeline::{prepare_scene, print_preview_scene, sculpt_for_print, PrintOptions};
use mosculp::units::{is_positive_finite, m_to_mm};

/// Extensions read as meshes rather than motions.
const MESH_EXTENSIONS: [&str; 5] = ["stl", "3mf", "glb", "gltf", "obj"];

pub(super) fn is_mesh_file(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| MESH_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}

/// Extensions of meshes in millimetres, printed at their own size unless `--height` or
/// `--scale` says otherwise (GLB and glTF are in metres: life-size scenes, printed at the
/// default longest side like a sculpture).
const SIZED_MESH_EXTENSIONS: [&str; 3] = ["stl", "3mf", "obj"];

/// Whether `path` is a mesh that keeps its size by default ([`SIZED_MESH_EXTENSIONS`]).
fn keeps_its_size(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| SIZED_MESH_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}

/// Parses a length such as `150mm`, `12cm`, `0.2m` or `150` (millimetres) into millimetres.
pub fn parse_length_mm(text: &str) -> Result<f64> {
    let t = text.trim().to_ascii_lowercase();
    let (number, factor) = if let Some(n) = t.strip_suffix("mm") {
        (n, 1.0)
    } else if let Some(n) = t.strip_suffix("cm") {
        (n, 10.0)
    } else if let Some(n) = t.strip_suffix('m') {
        (n, m_to_mm(1.0))
    } else if let Some(n) = t.strip_suffix("in") {
        (n, 25.4)
    } else {
        (t.as_str(), 1.0)
    };
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| anyhow::anyhow!("'{text}' is not a length (examples: 150mm, 12cm, 0.2m)"))?;
    if !is_positive_finite(value) {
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
        if !is_positive_finite(s) {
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
    let mut options = prepare_options(&args.prepare)?;
    let (output, as_stl) = print_output(args)?;
    let inputs: Vec<&Path> = args.input.motion.as_deref().into_iter().collect();
    ensure_not_input(&output, &inputs)?;

    let bar = spinner("reading input", args.out.json);
    let mut steps = Steps::default();
    // What sculpting did for the printer, for the report.
    let mut sculpt_notes = Vec::new();
    let (scene, source) = match &args.input.motion {
        Some(path) if is_mesh_file(path) => {
            options.keep_size = keeps_its_size(path);
            (read_mesh_file(path)?, path.display().to_string())
        }
        _ => {
            let motion = load_motion(&args.input)?;
            steps.lap("read");
            bar.set_message(format!("sculpting {} frames", motion.frame_count()));
            let print = PrintOptions {
                sculpture: sculpt_options(&args.sculpture, PrintOptions::default().sculpture)?,
                prepare: options.clone(),
                keep_gaps: args.keep_gaps,
            };
            let made = sculpt_for_print(&motion, &profile, &print)?;
            sculpt_notes = made.notes;
            steps.lap("sculpt");
            (made.sculpture.scene, motion.source().to_string())
        }
    };
    if steps.done.is_empty() {
        steps.lap("read");
    }
    bar.set_message(format!("preparing for {}", profile.name));
    let mut job = prepare_scene(&scene, &source, &profile, &options)?;
    job.report.notes.splice(0..0, sculpt_notes);
    steps.lap("prepare");
    bar.set_message(if args.out.preview.no_preview {
        format!("writing {}", output.display())
    } else {
        format!("writing {} and its preview", output.display())
    });
    let file = PrintFile {
        output: &output,
        as_stl,
        source: &source,
        printer: &profile.name,
    };
    let preview = write_with_preview(&file, &job, &inputs, args, &mut steps.done)?;
    bar.finish_and_clear();
    let summary = PrintSummary {
        input: source.clone(),
        output: output.clone(),
        format: if as_stl { "stl" } else { "3mf" },
        seconds: started.elapsed().as_secs_f64(),
        preview,
        step_seconds: steps.done,
        report: &job.report,
    };
    report_print(&summary, args.out.json)?;
    if !job.report.passes() {
        eprintln!(
            "warning: the print does not meet every check of {}; see the report",
            profile.name
        );
    }
    Ok(())
}

/// Wall-clock seconds of a command's steps, each lap from the end of the last.
struct Steps {
    done: Vec<(&'static str, f64)>,
    last: Instant,
}

impl Default for Steps {
    fn default() -> Self {
        Steps {
            done: Vec::new(),
            last: Instant::now(),
        }
    }
}

impl Steps {
    /// Ends the step `name` now.
    fn lap(&mut self, name: &'static str) {
        self.done.push((name, self.last.elapsed().as_secs_f64()));
        self.last = Instant::now();
    }
}

/// `print`'s output file and whether it is STL (else 3MF).
fn print_output(args: &PrintArgs) -> Result<(PathBuf, bool)> {
    let extension = if args.stl { "stl" } else { "3mf" };
    let output = args
        .out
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
    Ok((output, as_stl))
}

/// The print file to write and what its metadata says.
struct PrintFile<'a> {
    output: &'a Path,
    as_stl: bool,
    /// The input's name.
    source: &'a str,
    printer: &'a str,
}

impl PrintFile<'_> {
    fn write(&self, job: &PrintJob) -> Result<()> {
        let mesh = job.solid_mm.mesh();
        if self.as_stl {
            write_stl(mesh, self.output)?;
        } else {
            let title = Path::new(self.source).file_stem().map_or_else(
                || self.source.to_owned(),
                |s| s.to_string_lossy().into_owned(),
            );
            let meta = ThreeMfMetadata {
                title,
                source: self.source.to_owned(),
                description: format!("mosculp print for {}", self.printer),
            };
            write_3mf(&job.solid_mm, self.output, &meta)?;
        }
        Ok(())
    }
}

/// Writes the print file and, at the same time (both are mostly one thread's work), its
/// preview; adds both steps' seconds. A preview is removed again when the file could not be
/// written: no picture of a print that was not written.
fn write_with_preview(
    file: &PrintFile,
    job: &PrintJob,
    inputs: &[&Path],
    args: &PrintArgs,
    steps: &mut Vec<(&'static str, f64)>,
) -> Result<Option<PathBuf>> {
    let (written, (preview, preview_seconds)) = std::thread::scope(|scope| {
        let preview = scope.spawn(|| {
            let t = Instant::now();
            let scene = print_preview_scene(job.solid_mm.mesh());
            let path = super::preview::write_beside(file.output, inputs, &scene, &args.out.preview);
            (path, t.elapsed().as_secs_f64())
        });
        let t = Instant::now();
        let written = file.write(job).map(|()| t.elapsed().as_secs_f64());
        (written, preview.join().unwrap_or((None, 0.0)))
    });
    match written {
        Ok(seconds) => steps.push(("write", seconds)),
        Err(e) => {
            if let Some(p) = &preview {
                let _ = std::fs::remove_file(p);
            }
            return Err(e);
        }
    }
    if preview.is_some() {
        steps.push(("preview", preview_seconds));
    }
    Ok(preview)
}

/// Prints `print`'s report and what was written, for people or as JSON.
fn report_print(summary: &PrintSummary, json: bool) -> Result<()> {
    if json {
        outln!("{}", serde_json::to_string_pretty(summary)?)?;
        return Ok(());
    }
    outln!("{}", summary.report)?;
    let steps: Vec<String> = summary
        .step_seconds
        .iter()
        .map(|(name, s)| format!("{name} {s:.2}"))
        .collect();
    outln!(
        "wrote {} ({}) in {:.2} s ({})",
        summary.output.display(),
        if summary.format == "stl" {
            "STL"
        } else {
            "3MF with colour"
        },
        summary.seconds,
        steps.join(", ")
    )?;
    if let Some(p) = &summary.preview {
        outln!("preview {}", p.display())?;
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
    mesh_mm.scale(m_to_mm(1.0));
    let mut report = check_mesh_mm(&mesh_mm, &profile);
    // What print would repair (check reports, does not repair).
    let repair = repair_topology(&mesh_mm);
    let mut would: Vec<String> = repair.notes;
    if !repair.closed {
        would.push("rebuild it from the winding number".to_owned());
    }
    if !would.is_empty() {
        report
            .notes
            .push(format!("print would repair: {}", would.join(", ")));
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&report)?)?;
    } else {
        outln!("{report}")?;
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
        outln!("{}", serde_json::to_string_pretty(&profiles)?)?;
    } else {
        for (name, p) in Profile::builtin_names().iter().zip(&profiles) {
            outln!("{name:<10} {p}")?;
        }
        outln!("\nUse one with --profile NAME, or your own with --profile FILE.toml (same keys).")?;
    }
    Ok(())
}
