//! The command line as clap sees it: raw flags, kept apart from the resolved configuration
//! that the commands build from them.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Exit codes, documented in `--help`.
pub const EXIT_CODES: &str = "Exit codes: 0 success; 1 the work failed (bad input file, I/O error, \
impossible request); 2 bad command line; 3 `check` found the mesh unfit for the printer.";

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
}

/// Options shared by every command that reads a motion.
#[derive(Debug, Args, Clone)]
pub struct MotionArgs {
    /// BVH file to read (default: the bundled CMU 01_01 jump).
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
}

/// Sculpture style.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum StyleArg {
    /// The volume swept by the limbs.
    Swept,
    /// MoSculp's ribbon: the limbs' back contours swept into a thick surface.
    Ribbon,
}

/// Sculpture colouring.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ColorArg {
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
    /// Number of keyframe figures (the body at evenly spaced frames) added to the scene.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub figures: usize,
    /// Voxel edge in millimetres of the real motion (not of the print). Default: the
    /// sculpture's longest side / 300, so a 150 mm print keeps 0.5 mm detail.
    #[arg(long, value_name = "MM")]
    pub voxel: Option<f64>,
    /// Colour the surface by time or by body part.
    #[arg(long, value_enum, default_value = "time")]
    pub color: ColorArg,
    /// Multiply every limb radius (default 1.0: adult proportions from bone lengths).
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub radius_scale: f64,
    /// Ribbon thickness in millimetres of the real motion. Default: three voxels.
    #[arg(long, value_name = "MM")]
    pub thickness: Option<f64>,
    /// Taubin smoothing passes on the surface (0 keeps the raw voxel surface).
    #[arg(long, default_value_t = 6, value_name = "N")]
    pub smooth: usize,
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
    /// Output file, .glb (scene with colours, one node per part) or .stl (one solid).
    /// Default: the motion's name with .glb, in the current folder.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Print the summary as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}
