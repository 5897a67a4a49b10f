//! `mosculp sculpt`: motion in, GLB or STL out, with a summary for people or as JSON.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use super::args::{BodyArg, ColourArg, SculptArgs, SculptureArgs, StyleArg};
use super::motion_input::{load_motion, motion_stem};
use super::output::outln;
use super::preview::write_beside;
use super::progress::spinner;
use mosculp::body::BodyOptions;
use mosculp::export::{ensure_not_input, write_glb, write_stl, GlbMetadata};
use mosculp::mesh::{Mesh, Scene, Smoothing};
use mosculp::motion::{parse_parts, Motion};
use mosculp::sculpt::{sculpt_with, ColourMode, SculptOptions, Sculpture, Style, Surface};
use mosculp::units::{m_to_mm, mm_to_m};

/// The resolved sculpture options of a command line: `defaults` where a flag is not given
/// (`sculpt` and `print` differ, see [`mosculp::pipeline::PrintOptions`]).
pub fn sculpt_options(args: &SculptureArgs, defaults: SculptOptions) -> Result<SculptOptions> {
    let parts = parse_parts(&args.parts).with_context(|| format!("--parts {}", args.parts))?;
    let mm = |v: Option<f64>| v.map(mm_to_m);
    Ok(SculptOptions {
        parts,
        style: match args.style {
            StyleArg::Swept => Style::Swept,
            StyleArg::Ribbon => Style::Ribbon,
        },
        voxel: mm(args.voxel),
        figures: args.figures,
        colour: match args.colour {
            ColourArg::Time => ColourMode::Time,
            ColourArg::Part => ColourMode::Part,
        },
        body: BodyOptions {
            radius_scale: args.radius_scale,
            ..BodyOptions::default()
        },
        surface: match args.body {
            BodyArg::Human => Surface::Human { shape: None },
            BodyArg::Mannequin => Surface::Mannequin,
        },
        ribbon_thickness: mm(args.thickness),
        smoothing: args.smooth.map_or(defaults.smoothing, Smoothing::taubin),
        ..defaults
    })
}

/// Litres in a cubic metre, for the sculpture's volume.
const LITRES_PER_CUBIC_METRE: f64 = 1000.0;

/// What `sculpt` tells its user (and prints with --json).
#[derive(Debug, Serialize)]
pub struct SculptSummary {
    /// The motion's source.
    pub motion: String,
    /// Frames used, and their rate (frames per second).
    pub frames: usize,
    /// Frame rate of the motion, frames per second.
    pub frame_rate: f64,
    /// Seconds of motion used.
    pub duration_s: f64,
    /// Poses swept.
    pub poses_swept: usize,
    /// Parts of the scene (sculpture and figures).
    pub parts: Vec<String>,
    /// Triangles in all parts.
    pub triangles: usize,
    /// Volume of the sculpture part, litres of the real-size motion.
    pub volume_l: f64,
    /// Size of the whole scene, metres (x, y, z; +Z up).
    pub size_m: [f64; 3],
    /// Voxel edge, millimetres.
    pub voxel_mm: f64,
    /// Whether every part is watertight and edge-manifold.
    pub watertight: bool,
    /// Output file.
    pub output: PathBuf,
    /// The preview picture written beside it (`None` with --no-preview, or when it could not
    /// be rendered).
    pub preview: Option<PathBuf>,
    /// Wall-clock seconds for sculpting and writing (and the preview).
    pub seconds: f64,
    /// What people should know of how it was made (e.g. one capsule per bone).
    pub notes: Vec<String>,
}

/// Runs `mosculp sculpt`.
pub fn run(args: &SculptArgs) -> Result<()> {
    let started = Instant::now();
    let options = sculpt_options(&args.sculpture, SculptOptions::default())?;
    let output = args
        .out
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.glb", motion_stem(&args.input))));
    let format = OutputFormat::of(&output)?;
    let inputs: Vec<&Path> = args.input.motion.as_deref().into_iter().collect();
    ensure_not_input(&output, &inputs)?;
    let bar = spinner("reading motion", args.out.json);
    let motion = load_motion(&args.input)?;
    bar.set_message(format!("sculpting {} frames", motion.frame_count()));
    let sculpture =
        sculpt_with(&motion, &options).with_context(|| format!("sculpting {}", motion.source()))?;
    bar.set_message(format!("writing {}", output.display()));
    for note in &sculpture.notes {
        bar.suspend(|| eprintln!("note: {note}"));
    }
    write_scene(&sculpture.scene, &motion, format, &output)?;
    bar.set_message("rendering the preview");
    let preview = write_beside(&output, &inputs, &sculpture.scene, &args.out.preview);
    bar.finish_and_clear();
    let mut summary = summarise(
        &motion,
        &sculpture,
        &output,
        started.elapsed().as_secs_f64(),
    );
    summary.preview = preview;
    if args.out.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        print_summary(&summary)?;
    }
    Ok(())
}

/// The file formats a sculpture can be written as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputFormat {
    /// glTF binary: every part, with colours.
    Glb,
    /// Binary STL: all parts as one triangle soup, no colour.
    Stl,
}

impl OutputFormat {
    /// The format named by `path`'s extension.
    pub fn of(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("glb") => Ok(OutputFormat::Glb),
            Some("stl") => Ok(OutputFormat::Stl),
            _ => bail!(
                "output {}: use a .glb or .stl file name (for 3MF, use `mosculp print`)",
                path.display()
            ),
        }
    }
}

fn write_scene(scene: &Scene, motion: &Motion, format: OutputFormat, output: &Path) -> Result<()> {
    match format {
        OutputFormat::Glb => write_glb(
            scene,
            output,
            &GlbMetadata {
                source: motion.source().to_string(),
                ..GlbMetadata::default()
            },
        )?,
        OutputFormat::Stl => {
            let mut all = Mesh::default();
            for part in &scene.parts {
                all.append(&part.mesh);
            }
            write_stl(&all, output)?;
        }
    }
    Ok(())
}

fn summarise(motion: &Motion, sculpture: &Sculpture, output: &Path, seconds: f64) -> SculptSummary {
    let parts = &sculpture.scene.parts;
    let mut bounds: Option<mosculp::mesh::Aabb> = None;
    for part in parts {
        if let Some(b) = part.mesh.bounding_box() {
            bounds = Some(match bounds {
                Some(a) => a.union(&b),
                None => b,
            });
        }
    }
    let size = bounds.map(|b| b.size()).unwrap_or_default();
    SculptSummary {
        motion: motion.source().to_string(),
        frames: motion.frame_count(),
        frame_rate: motion.frame_rate(),
        duration_s: motion.duration(),
        poses_swept: sculpture.samples,
        parts: parts.iter().map(|p| p.name.clone()).collect(),
        triangles: parts.iter().map(|p| p.mesh.triangles.len()).sum(),
        volume_l: parts
            .first()
            .map(|p| p.mesh.signed_volume() * LITRES_PER_CUBIC_METRE)
            .unwrap_or(0.0),
        size_m: [size.x, size.y, size.z],
        voxel_mm: m_to_mm(sculpture.voxel),
        watertight: parts
            .iter()
            .all(|p| p.mesh.is_watertight() && p.mesh.is_edge_manifold()),
        output: output.to_path_buf(),
        preview: None,
        seconds,
        notes: sculpture.notes.clone(),
    }
}

fn print_summary(s: &SculptSummary) -> std::io::Result<()> {
    outln!(
        "Sculpted {} ({} frames at {:.0} fps, {:.2} s; {} poses swept)",
        s.motion,
        s.frames,
        s.frame_rate,
        s.duration_s,
        s.poses_swept
    )?;
    outln!("  parts:     {}", s.parts.join("; "))?;
    outln!("  triangles: {}", s.triangles)?;
    outln!(
        "  volume:    {:.2} l    size: {:.2} x {:.2} x {:.2} m    voxel: {:.1} mm",
        s.volume_l,
        s.size_m[0],
        s.size_m[1],
        s.size_m[2],
        s.voxel_mm
    )?;
    outln!(
        "  closed:    {}",
        if s.watertight {
            "yes (watertight, edge-manifold)"
        } else {
            "NO"
        }
    )?;
    outln!("  wrote:     {} in {:.2} s", s.output.display(), s.seconds)?;
    if let Some(p) = &s.preview {
        outln!("  preview:   {}", p.display())?;
    }
    Ok(())
}
