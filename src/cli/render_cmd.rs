//! `mosculp render`: a scene, mesh or motion in, a PNG (or a turntable of PNGs and a GIF)
//! out. Only built with the `render` feature; without it the command says so.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use super::args::{BackgroundArg, ColourSourceArg, FloorArg, MaterialArg, RenderArgs};
use super::motion_input::{load_motion, motion_stem};
use super::output::outln;
use super::print_cmd::is_mesh_file;
use super::progress::spinner;
use mosculp::export::{ensure_not_input, read_mesh_file};
use mosculp::mesh::Scene;
use mosculp::render::{
    skeleton_segments, stick_figures, turntable_with, write_gif, write_png, write_png_sequence,
    Background, ColourSource, Floor, Lights, Material, RenderOptions, Renderer, StickFigureOptions,
    Style, View,
};

/// The resolved configuration of one `mosculp render`.
#[derive(Debug)]
struct RenderConfig {
    style: Style,
    view: View,
    options: RenderOptions,
    /// Frames of a turntable, or `None` for one picture.
    turntable: Option<usize>,
    /// Milliseconds per turntable GIF frame.
    frame_ms: u32,
    /// Stick figures for a motion.
    figures: usize,
    /// The PNG (with a turntable: the stem its frames and GIF are named after).
    output: PathBuf,
}

fn material(arg: MaterialArg) -> Material {
    match arg {
        MaterialArg::Leather => Material::Leather,
        MaterialArg::Marble => Material::Marble,
        MaterialArg::Metal => Material::Metal,
        MaterialArg::Tarp => Material::Tarp,
        MaterialArg::Tiles => Material::Tiles,
        MaterialArg::Wood => Material::Wood,
    }
}

/// Resolves the command line (values were checked by clap; re-parsing cannot fail).
fn config(args: &RenderArgs) -> Result<RenderConfig> {
    let lights: Lights = args
        .lights
        .parse()
        .with_context(|| format!("--lights {}", args.lights))?;
    let mut view: View = args
        .view
        .parse()
        .with_context(|| format!("--view {}", args.view))?;
    if args.ortho {
        view = view.orthographic();
    }
    let style = Style {
        material: material(args.material),
        colour: match args.colour {
            ColourSourceArg::Auto => ColourSource::Auto,
            ColourSourceArg::Material => ColourSource::Material,
            ColourSourceArg::Vertex => ColourSource::Vertex,
            ColourSourceArg::Part => ColourSource::Part,
        },
        lights,
        floor: match args.floor {
            FloorArg::Glossy => Floor::Glossy,
            FloorArg::Matte => Floor::Matte,
            FloorArg::None => Floor::None,
        },
        shadows: !args.no_shadows,
        background: match args.background {
            BackgroundArg::Studio => Background::Studio,
            BackgroundArg::Transparent => Background::Transparent,
        },
        opacity: args.opacity,
        specularity: args.specularity,
        texture_scale: args.texture_scale,
    };
    let (width, height) = args.size;
    let options = RenderOptions {
        width,
        height,
        samples: args.samples.parse().context("--samples")?,
        ..RenderOptions::default()
    };
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.png", motion_stem(&args.input))));
    if !output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        bail!("output {}: use a .png file name", output.display());
    }
    Ok(RenderConfig {
        style,
        view,
        options,
        turntable: args.turntable.map(|n| n as usize),
        frame_ms: args.frame_ms,
        figures: args.figures as usize,
        output,
    })
}

/// What was read: the scene to render and where it came from.
struct Loaded {
    scene: Scene,
    source: String,
    kind: &'static str,
    /// For a motion: the frames drawn as stick figures (of the trimmed motion).
    keyframes: Vec<usize>,
}

/// Reads the input: a mesh or scene file, or a motion (the file, or the bundled default)
/// turned into stick figures at `figures` evenly spaced frames.
fn load(args: &RenderArgs, figures: usize) -> Result<Loaded> {
    if let Some(path) = &args.input.motion {
        if is_mesh_file(path) {
            let scene = read_mesh_file(path)?;
            if scene.parts.iter().all(|p| p.mesh.triangles.is_empty()) {
                bail!(
                    "{}: nothing to render (the file has no meshes with triangles)",
                    path.display()
                );
            }
            let glb = matches!(
                path.extension()
                    .and_then(|e| e.to_str())
                    .map(str::to_ascii_lowercase)
                    .as_deref(),
                Some("glb" | "gltf")
            );
            return Ok(Loaded {
                scene,
                source: path.display().to_string(),
                kind: if glb { "scene" } else { "mesh" },
                keyframes: Vec::new(),
            });
        }
        let bvh = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("bvh"));
        if !bvh {
            bail!(
                "{}: cannot render this file; give a scene (.glb, .gltf), a mesh (.stl, .3mf, \
                 .obj) or a motion (.bvh)",
                path.display()
            );
        }
    }
    let motion = load_motion(&args.input)?;
    let n = motion.frame_count();
    if n == 0 {
        bail!("{}: the motion has no frames", motion.source());
    }
    let count = figures.min(n);
    let keyframes: Vec<usize> = if count == 1 {
        vec![0]
    } else {
        (0..count)
            .map(|k| ((k * (n - 1)) as f64 / (count - 1) as f64).round() as usize)
            .collect()
    };
    let poses: Vec<_> = keyframes
        .iter()
        .map(|&f| skeleton_segments(motion.skeleton(), &motion.joint_positions(f)))
        .collect();
    let scene = stick_figures(&poses, &StickFigureOptions::default());
    Ok(Loaded {
        scene,
        source: motion.source().to_string(),
        kind: "motion",
        keyframes,
    })
}

/// What `render --json` prints.
#[derive(Debug, Serialize)]
struct RenderSummary {
    /// The input file (or the bundled motion).
    input: String,
    /// `scene` (GLB/glTF), `mesh` (STL, 3MF, OBJ) or `motion` (BVH, as stick figures).
    kind: &'static str,
    /// The picture written (`None` for a turntable).
    output: Option<PathBuf>,
    /// The turntable's frames, in order.
    frames: Vec<PathBuf>,
    /// The turntable's animated GIF.
    gif: Option<PathBuf>,
    /// Picture size, pixels.
    width: u32,
    /// Picture height, pixels.
    height: u32,
    material: String,
    view: String,
    lights: String,
    floor: &'static str,
    /// Parts and triangles of the rendered scene.
    parts: usize,
    triangles: usize,
    /// For a motion: the frames drawn as stick figures.
    keyframes: Vec<usize>,
    /// The graphics adapter, e.g. llvmpipe on Vulkan.
    adapter: String,
    /// Wall-clock seconds, reading to writing.
    seconds: f64,
}

/// Runs `mosculp render`.
pub fn run(args: &RenderArgs) -> Result<()> {
    let started = Instant::now();
    let config = config(args)?;
    let inputs: Vec<&Path> = args.input.motion.as_deref().into_iter().collect();
    let (frame_paths, gif) = match config.turntable {
        Some(n) => {
            let (dir, stem) = dir_and_stem(&config.output);
            let digits = n.saturating_sub(1).to_string().len().max(4);
            let frames: Vec<PathBuf> = (0..n)
                .map(|k| dir.join(format!("{stem}_{k:0digits$}.png")))
                .collect();
            (frames, Some(config.output.with_extension("gif")))
        }
        None => (Vec::new(), None),
    };
    for out in frame_paths.iter().chain(&gif) {
        ensure_not_input(out, &inputs)?;
    }
    if config.turntable.is_none() {
        ensure_not_input(&config.output, &inputs)?;
    }

    let bar = spinner("reading input", args.json);
    let loaded = load(args, config.figures)?;
    bar.set_message("opening the graphics adapter");
    let renderer = Renderer::shared()?;
    let (w, h) = (config.options.width, config.options.height);
    let render_context = || format!("rendering {}", loaded.source);
    let output = match config.turntable {
        Some(n) => {
            bar.set_message(format!("rendering a turntable of {n} frames, {w}x{h}"));
            let frames = turntable_with(
                &loaded.scene,
                &config.view,
                &config.style,
                n,
                &config.options,
            )
            .with_context(render_context)?;
            bar.set_message("writing the frames and the GIF");
            let (dir, stem) = dir_and_stem(&config.output);
            let written = write_png_sequence(&frames, &dir, &stem)?;
            debug_assert_eq!(written, frame_paths);
            if let Some(gif) = &gif {
                write_gif(&frames, gif, config.frame_ms)?;
            }
            None
        }
        None => {
            bar.set_message(format!("rendering {w}x{h} on {}", renderer.adapter()));
            let image = renderer
                .render(&loaded.scene, &config.view, &config.style, &config.options)
                .with_context(render_context)?;
            bar.set_message(format!("writing {}", config.output.display()));
            write_png(&image, &config.output)?;
            Some(config.output.clone())
        }
    };
    bar.finish_and_clear();
    let summary = RenderSummary {
        input: loaded.source,
        kind: loaded.kind,
        output,
        frames: frame_paths,
        gif,
        width: w,
        height: h,
        material: config.style.material.to_string(),
        view: format!(
            "{}{}",
            config.view,
            if args.ortho { " (orthographic)" } else { "" }
        ),
        lights: config.style.lights.to_string(),
        floor: match config.style.floor {
            Floor::Glossy => "glossy",
            Floor::Matte => "matte",
            Floor::None => "none",
        },
        parts: loaded.scene.parts.len(),
        triangles: loaded
            .scene
            .parts
            .iter()
            .map(|p| p.mesh.triangles.len())
            .sum(),
        keyframes: loaded.keyframes,
        adapter: renderer.adapter().to_owned(),
        seconds: started.elapsed().as_secs_f64(),
    };
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        print_summary(&summary)?;
    }
    Ok(())
}

/// The folder and file stem of an output path (`.` for a bare file name).
fn dir_and_stem(output: &Path) -> (PathBuf, String) {
    let dir = match output.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let stem = output
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "render".to_owned());
    (dir, stem)
}

fn print_summary(s: &RenderSummary) -> std::io::Result<()> {
    let what = if s.kind == "motion" {
        format!("{} stick figures", s.keyframes.len())
    } else {
        format!("{} parts, {} triangles", s.parts, s.triangles)
    };
    outln!(
        "Rendered {} ({what}) in {}, view {}, lights {}, floor {}, {}x{} on {}",
        s.input,
        s.material,
        s.view,
        s.lights,
        s.floor,
        s.width,
        s.height,
        s.adapter
    )?;
    if let Some(out) = &s.output {
        outln!("  wrote:     {} in {:.2} s", out.display(), s.seconds)?;
    } else {
        if let (Some(first), Some(last)) = (s.frames.first(), s.frames.last()) {
            outln!(
                "  frames:    {} .. {} ({})",
                first.display(),
                last.display(),
                s.frames.len()
            )?;
        }
        if let Some(gif) = &s.gif {
            outln!("  wrote:     {} in {:.2} s", gif.display(), s.seconds)?;
        }
    }
    Ok(())
}
