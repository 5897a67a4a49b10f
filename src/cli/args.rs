//! The command line as clap sees it: raw flags, kept apart from the resolved configuration
//! that the commands build from them.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

pub use super::batch_args::{BatchArgs, BatchCommand};

/// Exit codes, documented in `--help`.
pub const EXIT_CODES: &str =
    "Exit codes: 0 success; 1 the work failed (bad input file, I/O error, \
impossible request, no graphics adapter for `render`); 2 bad command line; 3 `check` found \
the mesh unfit for the printer; 4 `batch` ran to its end but some jobs failed; 130/143 \
stopped by Ctrl-C/SIGTERM. A preview picture that cannot be made is a warning only.";

/// mosculp: motion capture in, motion sculptures and printable solids out.
#[derive(Debug, Parser)]
#[command(name = "mosculp", version, about, long_about = None, after_help = EXIT_CODES)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Sculpt a motion: the space its body parts sweep over time, as a GLB scene or an STL.
    ///
    /// With no MOTION, sculpts the bundled default (a forward jump from CMU clip 01_01).
    #[command(after_help = EXIT_CODES)]
    Sculpt(SculptArgs),
    /// Prepare a motion or a mesh for a printer: one solid, walls thick enough, floating
    /// parts joined, placed on the tray; written as 3MF (with colour) or STL.
    ///
    /// INPUT is a BVH motion (sculpted first; the sculpt options apply) or a mesh (STL, 3MF,
    /// GLB, glTF, OBJ). With no INPUT, prints the bundled default motion.
    #[command(after_help = EXIT_CODES)]
    Print(PrintArgs),
    /// Check a mesh against a printer profile and print the report (exit 3 when unfit).
    #[command(after_help = EXIT_CODES)]
    Check(CheckArgs),
    /// List the built-in printer profiles.
    Profiles(ProfilesArgs),
    /// Motion volumes of a set of takes of one motion (Oshita et al.): keyposes, spatial
    /// volumes per body part, centre trajectories, flat arrows and orientational hulls, as a
    /// GLB scene; optionally compared with other takes (a trainee against a skilled player).
    #[command(after_help = EXIT_CODES)]
    Volumes(VolumesArgs),
    /// Render a picture: a scene (GLB), a mesh (STL, 3MF, OBJ) or a motion (BVH, as stick
    /// figures at keyframes over the floor), offscreen, to PNG (or a turntable of PNGs and
    /// an animated GIF).
    ///
    /// Runs with no GPU and no display through Mesa's software Vulkan driver (lavapipe):
    /// `apt-get install mesa-vulkan-drivers libegl-mesa0 libgl1-mesa-dri`. With no INPUT,
    /// renders the bundled default motion.
    #[command(after_help = EXIT_CODES)]
    Render(RenderArgs),
    /// Inspect a motion: how its joints map to body parts and why, its units and up axis as
    /// detected and why, its frames, rate and duration.
    ///
    /// With no MOTION, inspects the bundled default motion.
    #[command(after_help = EXIT_CODES)]
    Inspect(InspectArgs),
    /// Motion cues (Bouvier-Zappa et al.): one still picture that explains a motion, with
    /// arrows, noise waves, stroboscopic ghosts, key poses or numbered footsteps, as SVG
    /// (vector), PNG (rendered) or GLB (the cues as solids).
    ///
    /// With no MOTION, illustrates the bundled default motion.
    #[command(after_help = EXIT_CODES)]
    Cues(CuesArgs),
    /// Run one command over many takes: every BVH file under a folder, or the jobs of a
    /// TOML manifest (input, command, options per job), in parallel within a memory budget.
    ///
    /// Each job is this mosculp run as a separate process with `--output` and `--json`, so a
    /// failing job stops no other and leaves no partial file. Resumable: a job whose output
    /// exists and was made from the same input bytes, options and mosculp version is skipped
    /// (stamps in OUT_DIR/.mosculp-batch/). `--shard I/N` runs the I-th of N shares, for a
    /// Slurm job array or a Kubernetes Indexed Job (see README). Options after `--` go to
    /// every job: `mosculp batch takes/ --command print -- --profile j750 --no-preview`.
    #[command(after_help = EXIT_CODES)]
    Batch(BatchArgs),
    /// Retarget a motion onto another skeleton: every mapped bone of the rig (`--onto`, a BVH
    /// file) follows the motion's world bone directions, the root is scaled by the leg-length
    /// ratio and the feet stay on the ground; written as BVH, with the joint-position error.
    #[command(after_help = EXIT_CODES)]
    Retarget(RetargetArgs),
    /// Track a person through a video: 2D body keypoints per frame (MediaPipe BlazePose,
    /// smoothed by MoSculp's HMM, left/right repaired) to a keypoints JSON file.
    #[cfg(feature = "video")]
    #[command(after_help = EXIT_CODES)]
    Track(super::track_cmd::TrackArgs),
}

/// Which figure `mosculp cues` draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CueFigureArg {
    /// Key poses when the body travels over 1.5 body sizes, else the pose.
    Auto,
    /// One pose with its arrows, noise waves and ghosts (the paper's Figure 1).
    Pose,
    /// Key poses joined by arrows (Figure 10).
    Keys,
    /// Numbered footsteps (Figure 11).
    Steps,
    /// Everything at once.
    All,
}

/// Arguments of `mosculp cues` (the paper's Table 1 parameters and thresholds; defaults
/// chosen from the motion are reported).
#[derive(Debug, Args)]
pub struct CuesArgs {
    /// The motion to read.
    #[command(flatten)]
    pub input: MotionArgs,
    /// Level of the motion hierarchy: 1 whole body, 2 upper/lower body, 3 torso, head and
    /// limbs, 4 limb segments.
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub level: usize,
    /// gamma: where along each part the motion is followed, 0 (its root) to 1 (its tip).
    #[arg(long, default_value_t = 0.75)]
    pub gamma: f64,
    /// w_c: arrow width, as a fraction of 4 % of the body's size.
    #[arg(long = "width", default_value_t = 0.6, value_name = "W_C")]
    pub width: f64,
    /// phi: arc angle of rotation arrows, degrees (default: the measured roll).
    #[arg(long, value_name = "DEG")]
    pub phi: Option<f64>,
    /// Smallest roll given a rotation arrow, degrees.
    #[arg(long, default_value_t = 30.0, value_name = "DEG")]
    pub roll_min: f64,
    /// n_w: outlines per noise wave.
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub waves: usize,
    /// epsilon: spacing of noise-wave outlines, in limb radii.
    #[arg(long, default_value_t = 0.5)]
    pub epsilon: f64,
    /// n_s: stroboscopic ghosts.
    #[arg(long, default_value_t = 4, value_name = "N")]
    pub ghosts: usize,
    /// alpha_0: the ghost j steps back has opacity alpha_0^j.
    #[arg(long, default_value_t = 0.4, value_name = "ALPHA")]
    pub alpha0: f64,
    /// Frames between ghosts (default: the ghosts spread over the frames before the pose).
    #[arg(long, value_name = "FRAMES")]
    pub strobe_step: Option<usize>,
    /// th_min in metres: smaller motions are noise (default: 4 x the motion's jitter, at
    /// least 1 cm).
    #[arg(long, value_name = "M")]
    pub th_min: Option<f64>,
    /// th_max in metres: larger motions get arrows, smaller ones noise waves (default: 8 %
    /// of the body's size).
    #[arg(long, value_name = "M")]
    pub th_max: Option<f64>,
    /// The frame of the pose drawn (t_i), counted in the frames used (default: the middle).
    #[arg(long, value_name = "FRAME")]
    pub pose: Option<usize>,
    /// Number of key poses (default: from the motion's travel, 2 to 8).
    #[arg(long, value_name = "N")]
    pub key_poses: Option<usize>,
    /// Which figure to draw.
    #[arg(long, value_enum, default_value = "auto")]
    pub figure: CueFigureArg,
    /// View: auto (side-on to the main travel, 15 degrees up; 60 for footsteps) or
    /// AZIMUTH,ELEVATION in degrees.
    #[arg(long, default_value = "auto", value_name = "VIEW")]
    pub view: String,
    /// Picture size (SVG and PNG), WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1024x768", value_name = "WxH", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The output .svg (vector), .png (rendered) or .glb (cues as solids, with a preview
    /// beside it), default the motion's name with .svg; the summary as JSON.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `mosculp inspect`.
#[derive(Debug, Args)]
pub struct InspectArgs {
    /// The motion to read.
    #[command(flatten)]
    pub input: MotionArgs,
    /// Print the report as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `mosculp retarget`.
#[derive(Debug, Args)]
pub struct RetargetArgs {
    /// The motion to retarget.
    #[command(flatten)]
    pub input: MotionArgs,
    /// The BVH file whose skeleton plays the motion (its own motion is not used).
    #[arg(long, value_name = "RIG.bvh")]
    pub onto: PathBuf,
    /// Output BVH file. Default: MOTION's name with `_retargeted.bvh`, in the current folder.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Do not move the root to keep the feet on the ground where the source's are.
    #[arg(long)]
    pub no_foot_correction: bool,
    /// Print the report as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

/// The preview PNG that `sculpt`, `volumes` and `print` write beside their output.
#[derive(Debug, Args, Clone)]
pub struct PreviewArgs {
    /// Do not write the preview picture (OUTPUT's name with .png) beside the output.
    #[arg(long)]
    pub no_preview: bool,
    /// Size of the preview picture, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1024x768", value_name = "WxH", value_parser = parse_size)]
    pub preview_size: (u32, u32),
}

/// Where `sculpt`, `volumes` and `print` write: the output file, the preview picture beside
/// it, and whether the summary is printed as JSON.
#[derive(Debug, Args, Clone)]
pub struct OutputArgs {
    /// Output file. Default: named after the input, in the current folder (the command's
    /// help says which extension).
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// The preview picture beside the output.
    #[command(flatten)]
    pub preview: PreviewArgs,
    /// Print the summary (for `print`, the report) as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

/// Surface material of a rendering (MoSculp's six).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MaterialArg {
    /// Dark brown grained leather.
    Leather,
    /// White marble with grey veins.
    Marble,
    /// Brushed steel.
    Metal,
    /// Blue woven tarpaulin.
    Tarp,
    /// Glazed 10 cm tiles with grout.
    Tiles,
    /// Light wood with growth rings.
    Wood,
}

/// Where a rendered surface takes its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ColourSourceArg {
    /// Vertex colours (time or part) where the mesh has them, else the material's.
    Auto,
    /// The material's own colours.
    Material,
    /// Vertex colours; parts without them take their part colour.
    Vertex,
    /// One colour per part.
    Part,
}

/// The floor under a rendering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FloorArg {
    /// Glossy: reflects the scene, receives its shadows.
    Glossy,
    /// Matte: receives shadows only.
    Matte,
    /// No floor.
    None,
}

/// What is behind a rendering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BackgroundArg {
    /// A light studio backdrop.
    Studio,
    /// Transparent (alpha 0), for compositing.
    Transparent,
}

/// Arguments of `mosculp render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The input (a scene, a mesh or a motion) and, for a motion, how to read it.
    #[command(flatten)]
    pub input: MotionArgs,
    /// Surface material.
    #[arg(long, value_enum, default_value = "marble")]
    pub material: MaterialArg,
    /// Where surface colour comes from (`--color` is taken too).
    #[arg(long, visible_alias = "color", value_enum, default_value = "auto")]
    pub colour: ColourSourceArg,
    /// Lights that are on: a comma-separated list of left, right, top; or all, none.
    #[arg(long, default_value = "left,right,top", value_name = "LIGHTS", value_parser = parse_lights)]
    pub lights: String,
    /// The floor.
    #[arg(long, value_enum, default_value = "glossy")]
    pub floor: FloorArg,
    /// Turn off the shadows the lights cast.
    #[arg(long)]
    pub no_shadows: bool,
    /// What is behind the scene.
    #[arg(long, value_enum, default_value = "studio")]
    pub background: BackgroundArg,
    /// Where the camera looks from: auto (framed from the scene's longest side), front,
    /// side, top, three-quarter, or AZIMUTH,ELEVATION in degrees (e.g. 30,20).
    #[arg(long, default_value = "auto", value_name = "VIEW", value_parser = parse_view)]
    pub view: String,
    /// Orthographic (parallel) projection instead of perspective.
    #[arg(long)]
    pub ortho: bool,
    /// Picture size, WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1024x768", value_name = "WxH", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Opacity of the surfaces, 0 to 1 (below 1 they are see-through).
    #[arg(long, default_value_t = 1.0, value_name = "A", value_parser = parse_unit_interval)]
    pub opacity: f32,
    /// Specular highlights relative to the material's own (0 none, 1 the material's, 2 twice).
    #[arg(long, default_value_t = 1.0, value_name = "K", value_parser = parse_non_negative)]
    pub specularity: f32,
    /// Size of the material's pattern relative to its natural size (tiles 10 cm...).
    #[arg(long, default_value_t = 1.0, value_name = "K", value_parser = parse_positive)]
    pub texture_scale: f32,
    /// Anti-aliasing samples per pixel: 1, 4, or 0 (automatic: 4 on a GPU, 1 on a software
    /// rasteriser).
    #[arg(long, default_value = "0", value_name = "N", value_parser = ["0", "1", "4"])]
    pub samples: String,
    /// Stick figures drawn for a motion: the body at N evenly spaced frames.
    #[arg(long, default_value_t = 8, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub figures: u32,
    /// Render a turntable of N views turning once around the scene: OUTPUT_0000.png...
    /// and an animated OUTPUT.gif, instead of one picture.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=3600))]
    pub turntable: Option<u32>,
    /// Milliseconds per frame of the turntable GIF.
    #[arg(long, default_value_t = 100, value_name = "MS", value_parser = clap::value_parser!(u32).range(10..=60000))]
    pub frame_ms: u32,
    /// Output PNG. Default: the input's name with .png, in the current folder.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Print a summary as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

/// Parses `WIDTHxHEIGHT` (e.g. `1024x768`), each 1 to 16384 pixels.
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let err = || format!("'{text}' is not a size in pixels; expected WIDTHxHEIGHT, e.g. 1024x768");
    let (w, h) = text.trim().split_once(['x', 'X']).ok_or_else(err)?;
    let w: u32 = w.trim().parse().map_err(|_| err())?;
    let h: u32 = h.trim().parse().map_err(|_| err())?;
    if !(1..=16384).contains(&w) || !(1..=16384).contains(&h) {
        return Err(format!(
            "{text}: width and height must be 1 to 16384 pixels"
        ));
    }
    Ok((w, h))
}

fn parse_f32(text: &str) -> Result<f32, String> {
    let v: f32 = text
        .trim()
        .parse()
        .map_err(|_| format!("'{text}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{text}' is not a finite number"))
    }
}

fn parse_unit_interval(text: &str) -> Result<f32, String> {
    let v = parse_f32(text)?;
    if (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!("{text} is outside 0..1"))
    }
}

fn parse_non_negative(text: &str) -> Result<f32, String> {
    let v = parse_f32(text)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("{text} is negative"))
    }
}

fn parse_positive(text: &str) -> Result<f32, String> {
    let v = parse_f32(text)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{text} must be greater than 0"))
    }
}

/// Checks a `--view` value (kept as text; the render command parses it again).
fn parse_view(text: &str) -> Result<String, String> {
    #[cfg(feature = "render")]
    text.parse::<mosculp::render::View>()
        .map_err(|e| e.to_string())?;
    Ok(text.to_owned())
}

/// Checks a `--lights` value (kept as text; the render command parses it again).
fn parse_lights(text: &str) -> Result<String, String> {
    #[cfg(feature = "render")]
    text.parse::<mosculp::render::Lights>()
        .map_err(|e| e.to_string())?;
    Ok(text.to_owned())
}

/// Arguments of `mosculp volumes`.
#[derive(Debug, Args)]
pub struct VolumesArgs {
    /// BVH takes of one motion form: several files, or one long file cut with --takes or
    /// --segment.
    #[arg(required = true, num_args = 1..)]
    pub motions: Vec<PathBuf>,
    /// Take ranges of one long file, frames, half-open: 0..300,310..620.
    #[arg(long, value_name = "RANGES", conflicts_with = "segment")]
    pub takes: Option<String>,
    /// Find the repeats of one long file automatically (the action of the part that carries
    /// it: a hand, a foot, or the pelvis for jumps). The default when a single file is given
    /// without --takes.
    #[arg(long)]
    pub segment: bool,
    /// The part whose action is repeated (right-hand, left-foot, pelvis, ...), instead of the
    /// one found; implies --segment (with several files: the part the key timings follow).
    #[arg(long, value_name = "PART", conflicts_with = "takes")]
    pub segment_by: Option<String>,
    /// Key timings: N (that many significant points of the carrier's motion, aligned across
    /// takes), auto, a detector (pelvis:height:min,max,min), or frames per take, e.g.
    /// 40,95,150;38,90,151. Default auto: a jump's crouch, apex and landing for jumps, else
    /// every significant point (speed peaks, farthest reach).
    #[arg(long, value_name = "KEYS")]
    pub keys: Option<String>,
    /// Skeleton map (TOML) for the BVH files: part bones, units and up axis.
    #[arg(long, value_name = "FILE.toml")]
    pub map: Option<PathBuf>,
    /// Body parts with volumes: default pelvis, torso (chest), head, both hands, both feet.
    #[arg(long, value_name = "PARTS")]
    pub parts: Option<String>,
    /// Grid spacing of the spatial volumes, millimetres (the paper's 50 mm by default).
    #[arg(long, default_value_t = 50.0, value_name = "MM")]
    pub voxel: f64,
    /// Distance of the volume surface from the trajectories, millimetres (default 50 mm).
    #[arg(long, default_value_t = 50.0, value_name = "MM")]
    pub radius: f64,
    /// Takes to compare against the set (BVH files); their tubes are coloured by deviation.
    #[arg(long, value_name = "BVH", num_args = 1..)]
    pub compare: Vec<PathBuf>,
    /// Length unit of the BVH files (m, cm, mm, in, cmu). Default: detected.
    #[arg(long, value_name = "UNIT")]
    pub units: Option<String>,
    /// Keep a leading reference frame of each file (a rest pose before the take, as in the
    /// CMU files), which is otherwise left out with a note.
    #[arg(long)]
    pub keep_reference_frame: bool,
    /// The output GLB (default: the first take's name with _volumes.glb), its preview, and
    /// the summary (with the comparison's report) as JSON.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Base under a print.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum BaseArg {
    /// A plate only where the printer needs a flat base.
    Auto,
    /// No base; floating parts joined by struts.
    None,
    /// A rectangular plate with posts.
    Plate,
    /// A round disc with posts.
    Disc,
}

/// Orientation on the tray.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum OrientArg {
    /// Keep the sculpture's up.
    AsIs,
    /// Rest on the largest flat face of the hull.
    LargestBase,
    /// Least overhang needing support.
    LeastSupport,
}

/// Options of print preparation.
#[derive(Debug, Args, Clone)]
pub struct PrepareArgs {
    /// Printer profile: a built-in name (see `mosculp profiles`) or a TOML file.
    #[arg(long, default_value = "j750", value_name = "NAME|FILE")]
    pub profile: String,
    /// Height of the print, e.g. 150mm or 12cm. Default: longest side 150 mm (within the tray).
    #[arg(long, value_name = "LENGTH", conflicts_with = "scale")]
    pub height: Option<String>,
    /// Print size as a fraction of life size (0.1 = 1:10).
    #[arg(long, value_name = "FACTOR")]
    pub scale: Option<f64>,
    /// Base under the print.
    #[arg(long, value_enum, default_value = "auto")]
    pub base: BaseArg,
    /// Orientation on the tray.
    #[arg(long, value_enum, default_value = "as-is")]
    pub orient: OrientArg,
}

/// Arguments of `mosculp print`.
#[derive(Debug, Args)]
pub struct PrintArgs {
    /// The motion (or mesh) to read, and how.
    #[command(flatten)]
    pub input: MotionArgs,
    /// How to sculpt a motion.
    #[command(flatten)]
    pub sculpture: SculptureArgs,
    /// How to prepare the print.
    #[command(flatten)]
    pub prepare: PrepareArgs,
    /// Write STL (no colour) instead of 3MF.
    #[arg(long)]
    pub stl: bool,
    /// Keep the sculpture's narrow gaps: by default a motion's sculpture is closed by a ball
    /// of the printer's wall (at the print's scale) before meshing, which fills gaps, slits
    /// and thin necks narrower than two walls, where the body passed close to itself; a
    /// printer cannot build them, and thickening them afterwards is slower.
    #[arg(long)]
    pub keep_gaps: bool,
    /// The output .3mf or .stl (default: the input's name with .3mf, .stl with --stl), its
    /// preview (the prepared solid on the tray), and the report as JSON.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `mosculp check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Mesh to check (STL, 3MF, GLB, glTF, OBJ); its lengths are taken as millimetres
    /// (3MF: its own unit).
    pub mesh: PathBuf,
    /// Printer profile: a built-in name or a TOML file.
    #[arg(long, default_value = "j750", value_name = "NAME|FILE")]
    pub profile: String,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `mosculp profiles`.
#[derive(Debug, Args)]
pub struct ProfilesArgs {
    /// Print the profiles as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Options shared by every command that reads a motion.
#[derive(Debug, Args, Clone)]
pub struct MotionArgs {
    /// BVH file to read (default: the bundled CMU 01_01 jump). `print` and `render` also
    /// take a mesh (STL, 3MF, GLB, glTF, OBJ).
    pub motion: Option<PathBuf>,
    /// Length unit of the BVH file: m, cm, mm, in or cmu. Default: detected from the
    /// skeleton's height (the unit that makes it closest to 1.7 m).
    #[arg(long, value_name = "UNIT")]
    pub units: Option<String>,
    /// Up axis of the BVH file: y or z. Default: detected (Y unless the skeleton stands on Z).
    #[arg(long, value_name = "AXIS")]
    pub up: Option<String>,
    /// Frames to use, half-open: 240..480, 240.., ..480.
    #[arg(long, value_name = "A..B", conflicts_with = "time")]
    pub frames: Option<String>,
    /// Time span to use, seconds, half-open: 2s..4s, 1.5..
    #[arg(long, value_name = "A..B")]
    pub time: Option<String>,
    /// Resample the motion to this frame rate (frames per second) before use.
    #[arg(long, value_name = "FPS")]
    pub fps: Option<f64>,
    /// Keep a leading reference frame (a rest pose before the take, as in the CMU files),
    /// which is otherwise left out with a note.
    #[arg(long)]
    pub keep_reference_frame: bool,
    /// A map file (TOML) overriding the units, the up axis and the joints of any part:
    /// `units = "cm"`, `up = "z"`, and under `[parts]` lines like
    /// `head = ["Neck", "Neck End"]` (`mosculp inspect --map` shows the result).
    #[arg(long, value_name = "FILE")]
    pub map: Option<PathBuf>,
}

/// Sculpture style.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum StyleArg {
    /// The volume swept by the limbs.
    Swept,
    /// MoSculp's ribbon: the limbs' back contours swept into a thick surface.
    Ribbon,
}

/// The body a sculpture sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BodyArg {
    /// The CC0 MakeHuman body, shaped to the take's bone lengths and driven by it.
    Human,
    /// Round cones along the bones (faster; the only body of a skeleton that is not human).
    Mannequin,
}

/// Sculpture colouring.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ColourArg {
    /// By time, first frame to last (viridis).
    Time,
    /// By body part.
    Part,
}

/// Options of a sculpture.
#[derive(Debug, Args, Clone)]
pub struct SculptureArgs {
    /// Body parts: all, arms, legs, left-arm, right-arm, left-leg, right-leg, hands, feet,
    /// head, torso, or single parts (left-forearm, right-hand, pelvis...), comma-separated.
    #[arg(long, default_value = "all", value_name = "PARTS")]
    pub parts: String,
    /// Sculpture style.
    #[arg(long, value_enum, default_value = "swept")]
    pub style: StyleArg,
    /// The body swept: the mannequin (round cones), or a human body (the CC0 MakeHuman body
    /// shaped to the take's limb lengths and driven by it). A skeleton that is not a human one
    /// always sweeps one capsule per bone.
    #[arg(long, value_enum, default_value = "mannequin")]
    pub body: BodyArg,
    /// Number of keyframe figures (the body at evenly spaced frames) added to the scene.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub figures: usize,
    /// Voxel edge in millimetres of the real motion (not of the print). Default: the
    /// sculpture's longest side / 300, so a 150 mm print keeps 0.5 mm detail.
    #[arg(long, value_name = "MM")]
    pub voxel: Option<f64>,
    /// Colour the surface by time or by body part (`--color` is taken too).
    #[arg(long, visible_alias = "color", value_enum, default_value = "time")]
    pub colour: ColourArg,
    /// Multiply every limb radius (default 1.0: adult proportions from bone lengths).
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub radius_scale: f64,
    /// Ribbon thickness in millimetres of the real motion. Default: three voxels.
    #[arg(long, value_name = "MM")]
    pub thickness: Option<f64>,
    /// Taubin smoothing passes on the surface (0 keeps the raw voxel surface). Default: 6
    /// for `sculpt` and `volumes`; 0 for `print`, whose unsmoothed surface is already
    /// accurate to the voxel and cannot fold the two sides of a narrow gap into each other.
    #[arg(long, value_name = "N")]
    pub smooth: Option<usize>,
}

/// Arguments of `mosculp sculpt`.
#[derive(Debug, Args)]
pub struct SculptArgs {
    /// The motion to read.
    #[command(flatten)]
    pub input: MotionArgs,
    /// How to sculpt it.
    #[command(flatten)]
    pub sculpture: SculptureArgs,
    /// The output .glb (scene with colours, one node per part) or .stl (one solid),
    /// default the motion's name with .glb; its preview; the summary as JSON.
    #[command(flatten)]
    pub out: OutputArgs,
}
