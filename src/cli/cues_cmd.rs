//! `mosculp cues`: motion in, a motion-cue illustration out (SVG, PNG or GLB), with the
//! parameters chosen reported for people or as JSON.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use serde::Serialize;

use super::args::{CueFigureArg, CuesArgs};
use super::motion_input::{load_motion, motion_stem};
use super::output::outln;
use super::preview::write_beside;
use super::progress::spinner;
use mosculp::body::BodyModel;
use mosculp::cues::svg::{cue_svg, SvgOptions};
use mosculp::cues::{
    analyse, cue_scene, ChosenParameters, CueCamera, CueOptions, Cues, NodeCue, Show,
};
use mosculp::export::{ensure_not_input, write_atomic, write_glb, GlbMetadata};
use mosculp::mesh::Scene;
use mosculp::motion::{BodyPart, Motion};

/// What `cues` tells its user (and prints with --json).
#[derive(Debug, Serialize)]
struct CuesSummary {
    /// The motion's source.
    motion: String,
    /// Frames used.
    frames: usize,
    /// The file written.
    output: PathBuf,
    /// `svg`, `png` or `glb`.
    format: String,
    /// The figure drawn: `pose`, `keys`, `steps` or `all`.
    figure: &'static str,
    /// The parameters used (given or chosen from the motion).
    parameters: ChosenParameters,
    /// The camera: azimuth and elevation, degrees; whether chosen automatically.
    azimuth_deg: f64,
    /// Elevation, degrees.
    elevation_deg: f64,
    /// Whether the view was chosen from the motion.
    auto_view: bool,
    /// Each node of the level and what it got.
    nodes: Vec<NodeCue>,
    /// Counts of each cue.
    translation_arrows: usize,
    rotation_arrows: usize,
    noise_waves: usize,
    ghosts: usize,
    key_poses: Vec<usize>,
    key_arrows: usize,
    footprints: usize,
    /// Nodes of the hierarchy that could not be built, with why.
    missing_nodes: Vec<(String, String)>,
    /// The preview picture beside a GLB.
    preview: Option<PathBuf>,
    /// Wall-clock seconds.
    seconds: f64,
}

fn options(args: &CuesArgs) -> CueOptions {
    CueOptions {
        level: args.level,
        gamma: args.gamma,
        width: args.width,
        phi: args.phi.map(f64::to_radians),
        roll_min: args.roll_min.to_radians(),
        n_w: args.waves,
        epsilon: args.epsilon,
        n_s: args.ghosts,
        alpha_0: args.alpha0,
        strobe_step: args.strobe_step,
        th_min: args.th_min,
        th_max: args.th_max,
        pose: args.pose,
        key_poses: args.key_poses,
    }
}

/// The camera of `--view` (auto, or azimuth,elevation in degrees).
fn camera(view: &str, cues: &Cues) -> Result<(CueCamera, bool)> {
    if view.eq_ignore_ascii_case("auto") {
        return Ok((CueCamera::auto(cues.travel, &cues.facing), true));
    }
    let parts: Vec<&str> = view.split(',').map(str::trim).collect();
    let angles: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
    match angles.as_deref() {
        Some([az, el]) if az.is_finite() && el.is_finite() && el.abs() <= 90.0 => Ok((
            CueCamera::from_angles(az.to_radians(), el.to_radians()),
            false,
        )),
        _ => bail!(
            "--view {view}: give auto or AZIMUTH,ELEVATION in degrees (elevation within +-90)"
        ),
    }
}

/// The figure to draw and its name.
fn figure(arg: CueFigureArg, cues: &Cues) -> (Show, &'static str) {
    match arg {
        CueFigureArg::Pose => (Show::POSE, "pose"),
        CueFigureArg::Keys => (Show::KEY_POSES, "keys"),
        CueFigureArg::Steps => (Show::FOOTSTEPS, "steps"),
        CueFigureArg::All => (Show::ALL, "all"),
        CueFigureArg::Auto => {
            let root: Vec<_> = cues.positions.iter().map(|p| p[0]).collect();
            let travel = match (root.first(), root.last()) {
                (Some(a), Some(b)) => (b - a).xy().norm(),
                _ => 0.0,
            };
            if travel > 1.5 * cues.chosen.body_size_m && !cues.key_arrows.is_empty() {
                (Show::KEY_POSES, "keys")
            } else {
                (Show::POSE, "pose")
            }
        }
    }
}

/// The body drawn under the cues (the mannequin of the limb model).
fn body_model(motion: &Motion) -> Result<BodyModel> {
    BodyModel::new(motion, &BodyPart::ALL)
        .with_context(|| format!("{}: the body to draw under the cues", motion.source()))
}

/// Renders `scene` seen from `camera` to a PNG at `path` (orthographic, so the arrows face
/// the picture exactly); ghosts' transparency is shown by blending them into the backdrop.
#[cfg(feature = "render")]
fn write_png_picture(
    scene: &Scene,
    camera: &CueCamera,
    size: (u32, u32),
    path: &Path,
) -> Result<()> {
    use mosculp::render::{write_png, ColourSource, RenderOptions, Renderer, Style, View};
    let mut scene = scene.clone();
    for part in &mut scene.parts {
        let a = part.colour[3];
        if a < 1.0 {
            for c in &mut part.colour[..3] {
                *c = *c * a + (1.0 - a) * 0.9;
            }
            part.colour[3] = 1.0;
        }
    }
    let view = View::from_angles(camera.azimuth, camera.elevation).orthographic();
    let style = Style {
        colour: ColourSource::Vertex,
        ..Style::default()
    };
    let options = RenderOptions {
        width: size.0,
        height: size.1,
        ..RenderOptions::default()
    };
    let image = Renderer::shared()?.render(&scene, &view, &style, &options)?;
    write_png(&image, path)?;
    Ok(())
}

#[cfg(not(feature = "render"))]
fn write_png_picture(_: &Scene, _: &CueCamera, _: (u32, u32), _: &Path) -> Result<()> {
    bail!("this mosculp was built without rendering (cargo feature `render`): write .svg or .glb")
}

/// Runs `mosculp cues`.
pub fn run(args: &CuesArgs) -> Result<()> {
    let started = Instant::now();
    let output = args
        .out
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.svg", motion_stem(&args.input))));
    let format = output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    if !matches!(format.as_str(), "svg" | "png" | "glb") {
        bail!(
            "output {}: use a .svg, .png or .glb file name",
            output.display()
        );
    }
    let inputs: Vec<&Path> = args.input.motion.as_deref().into_iter().collect();
    ensure_not_input(&output, &inputs)?;
    let bar = spinner("reading the motion", args.out.json);
    let motion = load_motion(&args.input)?;
    bar.set_message("analysing the motion");
    let cues =
        analyse(&motion, &options(args)).with_context(|| format!("cues of {}", motion.source()))?;
    let (show, figure_name) = figure(args.figure, &cues);
    let (mut camera, auto_view) = camera(&args.view, &cues)?;
    if auto_view && figure_name == "steps" {
        // Footprints lie on the ground: look down on them.
        camera = CueCamera::from_angles(camera.azimuth, 60f64.to_radians());
    }
    let model = body_model(&motion)?;
    let title = format!("motion cues of {} ({figure_name})", motion.source());
    bar.set_message(format!("writing {}", output.display()));
    let mut preview = None;
    match format.as_str() {
        "svg" => {
            let svg_options = SvgOptions {
                width: args.size.0,
                height: args.size.1,
                show,
                title,
            };
            let text = cue_svg(&cues, &model, &camera, &svg_options);
            write_atomic(&output, |w| w.write_all(text.as_bytes()))?;
        }
        "png" => write_png_picture(
            &cue_scene(&cues, &model, &camera, &show),
            &camera,
            args.size,
            &output,
        )?,
        _ => {
            let scene = cue_scene(&cues, &model, &camera, &show);
            let meta = GlbMetadata {
                title,
                source: motion.source().to_owned(),
                description: format!(
                    "mosculp cues, figure {figure_name}, level {}",
                    cues.chosen.level
                ),
            };
            write_glb(&scene, &output, &meta)?;
            preview = write_beside(&output, &inputs, &scene, &args.out.preview);
        }
    }
    bar.finish_and_clear();
    let summary = CuesSummary {
        motion: motion.source().to_owned(),
        frames: motion.frame_count(),
        output,
        format,
        figure: figure_name,
        parameters: cues.chosen.clone(),
        azimuth_deg: camera.azimuth.to_degrees(),
        elevation_deg: camera.elevation.to_degrees(),
        auto_view,
        nodes: cues.nodes.clone(),
        translation_arrows: cues.translation_arrows.len(),
        rotation_arrows: cues.rotation_arrows.len(),
        noise_waves: cues.noise_waves.len(),
        ghosts: cues.ghosts.len(),
        key_poses: cues.key_poses.clone(),
        key_arrows: cues.key_arrows.len(),
        footprints: cues.footprints.len(),
        missing_nodes: cues.hierarchy.missing.clone(),
        preview,
        seconds: started.elapsed().as_secs_f64(),
    };
    if args.out.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        print_summary(&summary)?;
    }
    Ok(())
}

fn print_summary(s: &CuesSummary) -> std::io::Result<()> {
    let p = &s.parameters;
    outln!(
        "Motion cues of {} ({} frames), figure {}",
        s.motion,
        s.frames,
        s.figure
    )?;
    outln!(
        "  parameters: level {}, gamma {}, w_c {} ({:.3} m), phi {}, n_w {}, epsilon {}, n_s {}, alpha_0 {}",
        p.level,
        p.gamma,
        p.w_c,
        p.arrow_width_m,
        p.phi_deg.map_or("measured roll".to_owned(), |d| format!("{d:.0} deg")),
        p.n_w,
        p.epsilon,
        p.n_s,
        p.alpha_0
    )?;
    outln!(
        "  chosen:     pose frame {}, th_min {:.3} m, th_max {:.3} m, strobe step {} frames, {} key poses (body size {:.2} m, jitter {:.4} m)",
        p.pose,
        p.th_min_m,
        p.th_max_m,
        p.strobe_step,
        p.key_poses,
        p.body_size_m,
        p.jitter_m
    )?;
    for n in &s.nodes {
        outln!(
            "  {:<16} {:<12} local {:.3} m, global {:.3} m, roll {:.0} deg",
            n.node,
            format!("{:?}", n.verdict).to_lowercase(),
            n.local_amplitude_m,
            n.global_amplitude_m,
            n.roll_deg
        )?;
    }
    outln!(
        "  cues:       {} translation and {} rotation arrows, {} noise waves, {} ghosts, key poses {:?} with {} arrows, {} footprints",
        s.translation_arrows,
        s.rotation_arrows,
        s.noise_waves,
        s.ghosts,
        s.key_poses,
        s.key_arrows,
        s.footprints
    )?;
    outln!(
        "  view:       azimuth {:.0} deg, elevation {:.0} deg{}",
        s.azimuth_deg,
        s.elevation_deg,
        if s.auto_view {
            " (chosen from the motion)"
        } else {
            ""
        }
    )?;
    if let Some(p) = &s.preview {
        outln!("  preview:    {}", p.display())?;
    }
    outln!("  wrote:      {} in {:.2} s", s.output.display(), s.seconds)
}
