//! The flags of `mosculp batch` as clap sees them (kept apart from `args.rs`, which holds
//! the other commands): the commands a batch runs, its options, and their parsers.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

/// The commands `batch` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BatchCommand {
    /// `mosculp sculpt` (a GLB scene per take).
    Sculpt,
    /// `mosculp print` (a 3MF per take; STL with `--stl`).
    Print,
    /// `mosculp volumes` (the motion volumes of each file's repeats, a GLB per file).
    Volumes,
    /// `mosculp render` (a PNG per take).
    Render,
    /// `mosculp inspect` (the skeleton mapping of each take, a JSON per take).
    Inspect,
}

impl BatchCommand {
    /// The subcommand's name.
    pub fn name(self) -> &'static str {
        match self {
            BatchCommand::Sculpt => "sculpt",
            BatchCommand::Print => "print",
            BatchCommand::Volumes => "volumes",
            BatchCommand::Render => "render",
            BatchCommand::Inspect => "inspect",
        }
    }

    /// The extension of the file the command writes with options `args`.
    pub fn extension(self, args: &[String]) -> &'static str {
        let stl = args.iter().any(|a| a == "--stl");
        match self {
            BatchCommand::Print if stl => "stl",
            BatchCommand::Print => "3mf",
            BatchCommand::Sculpt | BatchCommand::Volumes => "glb",
            BatchCommand::Render => "png",
            BatchCommand::Inspect => "json",
        }
    }
}

/// Arguments of `mosculp batch`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// A folder (every .bvh file under it) or a manifest (.toml).
    pub source: PathBuf,
    /// The command for every job (a manifest's own `command` otherwise; default print).
    #[arg(long, value_enum)]
    pub command: Option<BatchCommand>,
    /// Folder of the outputs, named after the inputs. Default: the manifest's `out_dir`, or
    /// SOURCE's name with `_batch`, in the current folder.
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// Jobs at once. Default: one per core.
    #[arg(short, long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub jobs: Option<u32>,
    /// Memory the running jobs may hold together, e.g. 8G, 500M. Default: four fifths of
    /// the memory available. A job starts only while the running ones plus its expected
    /// need (the largest peak of its command so far) fit; one job always runs.
    #[arg(long, value_name = "SIZE", value_parser = parse_bytes)]
    pub max_memory: Option<u64>,
    /// Run only the I-th of N equal shares of the jobs (I from 1): job k (from 0) belongs
    /// to share k mod N + 1. Every shard plans the same list, so N machines together do
    /// every job exactly once.
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    pub shard: Option<(usize, usize)>,
    /// Run every job, even those already up to date.
    #[arg(long)]
    pub force: bool,
    /// Also write the summary table as CSV to FILE.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print the summary as JSON on standard output.
    #[arg(long)]
    pub json: bool,
    /// Options passed to every job's command, after `--`.
    #[arg(last = true, value_name = "OPTIONS")]
    pub extra: Vec<String>,
}

/// Parses a size in bytes: a number with an optional K, M, G or T (powers of 1024).
pub fn parse_bytes(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let (number, unit) = match t.find(|c: char| c.is_ascii_alphabetic()) {
        Some(k) => t.split_at(k),
        None => (t, ""),
    };
    let shift = match unit
        .trim_end_matches(['B', 'b', 'i'])
        .to_ascii_uppercase()
        .as_str()
    {
        "" => 0,
        "K" => 10,
        "M" => 20,
        "G" => 30,
        "T" => 40,
        _ => {
            return Err(format!(
                "'{text}' is not a size; expected e.g. 8G, 500M or 1048576"
            ))
        }
    };
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| format!("'{text}' is not a size; expected e.g. 8G, 500M or 1048576"))?;
    if !(value.is_finite() && value > 0.0) {
        return Err(format!("{text}: the size must be greater than 0"));
    }
    Ok((value * (1u64 << shift) as f64) as u64)
}

/// Parses `I/N` with 1 <= I <= N.
pub fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let err = || format!("'{text}' is not a shard; expected I/N with 1 <= I <= N, e.g. 2/4");
    let (i, n) = text.trim().split_once('/').ok_or_else(err)?;
    let i: usize = i.trim().parse().map_err(|_| err())?;
    let n: usize = n.trim().parse().map_err(|_| err())?;
    if i == 0 || n == 0 || i > n {
        return Err(err());
    }
    Ok((i, n))
}
