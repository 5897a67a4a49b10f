//! The jobs of a batch: every BVH file under a folder, or the entries of a TOML manifest.
//!
//! A manifest (paths relative to the manifest's folder):
//!
//! ```toml
//! command = "print"             # default for every job
//! args = ["--profile", "j750"]  # options for every job
//! out_dir = "prints"            # default: <manifest name>_batch beside the current folder
//!
//! [[job]]
//! input = "takes/01_01.bvh"
//! args = ["--parts", "hands"]   # added after the defaults
//!
//! [[job]]
//! input = "takes/01_03.bvh"
//! command = "sculpt"
//! output = "sculptures/climb.glb"
//! ```

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use serde::Deserialize;

use crate::cli::args::BatchCommand;

/// What a batch runs: its jobs in order and where their outputs go.
#[derive(Debug)]
pub struct Batch {
    /// The folder or manifest the jobs came from.
    pub source: PathBuf,
    /// Where outputs go unless a job names its own.
    pub out_dir: PathBuf,
    /// The jobs, in the manifest's order or sorted by path for a folder.
    pub jobs: Vec<JobSpec>,
}

/// One job as asked for.
#[derive(Debug, Clone)]
pub struct JobSpec {
    /// Name in the report: the input's path (relative to the folder) without extension, or
    /// the manifest's `name`.
    pub name: String,
    /// The input file.
    pub input: PathBuf,
    /// The command to run on it.
    pub command: BatchCommand,
    /// Options passed to the command after the input.
    pub args: Vec<String>,
    /// The output file.
    pub output: PathBuf,
}

/// A manifest file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ManifestFile {
    command: Option<BatchCommand>,
    #[serde(default)]
    args: Vec<String>,
    out_dir: Option<PathBuf>,
    #[serde(default, rename = "job")]
    jobs: Vec<ManifestJob>,
}

/// One `[[job]]` of a manifest.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ManifestJob {
    input: PathBuf,
    name: Option<String>,
    command: Option<BatchCommand>,
    #[serde(default)]
    args: Vec<String>,
    output: Option<PathBuf>,
}

/// Reads the jobs of `source` (a folder or a `.toml` manifest). `command` and `extra`
/// (options after `--` on the command line) apply to every job; `out_dir` overrides the
/// manifest's and the default.
pub fn read(
    source: &Path,
    command: Option<BatchCommand>,
    extra: &[String],
    out_dir: Option<&Path>,
) -> Result<Batch> {
    let meta = std::fs::metadata(source)
        .with_context(|| format!("cannot read the batch source {}", source.display()))?;
    let batch = if meta.is_dir() {
        from_folder(
            source,
            command.unwrap_or(BatchCommand::Print),
            extra,
            out_dir,
        )?
    } else {
        from_manifest(source, command, extra, out_dir)?
    };
    if batch.jobs.is_empty() {
        bail!(
            "{}: no jobs (a folder needs .bvh files; a manifest needs [[job]] entries)",
            source.display()
        );
    }
    check_distinct_outputs(&batch)?;
    Ok(batch)
}

/// Every `.bvh` file under `folder` (any depth, sorted), each through `command`.
fn from_folder(
    folder: &Path,
    command: BatchCommand,
    extra: &[String],
    out_dir: Option<&Path>,
) -> Result<Batch> {
    let mut inputs = Vec::new();
    collect_bvh(folder, &mut inputs)?;
    inputs.sort();
    let out_dir = out_dir.map_or_else(|| default_out_dir(folder), Path::to_path_buf);
    let jobs = inputs
        .into_iter()
        .map(|input| {
            let relative = input.strip_prefix(folder).unwrap_or(&input).to_path_buf();
            let stem = relative.with_extension("");
            JobSpec {
                name: stem.to_string_lossy().into_owned(),
                output: out_dir.join(&stem).with_extension(command.extension(extra)),
                input,
                command,
                args: extra.to_vec(),
            }
        })
        .collect();
    Ok(Batch {
        source: folder.to_path_buf(),
        out_dir,
        jobs,
    })
}

/// Adds the `.bvh` files under `folder` to `found`, skipping hidden entries.
fn collect_bvh(folder: &Path, found: &mut Vec<PathBuf>) -> Result<()> {
    let entries = std::fs::read_dir(folder)
        .with_context(|| format!("cannot list the folder {}", folder.display()))?;
    for entry in entries {
        let path = entry
            .with_context(|| format!("cannot list the folder {}", folder.display()))?
            .path();
        if path
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        {
            continue;
        }
        if path.is_dir() {
            collect_bvh(&path, found)?;
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("bvh"))
        {
            found.push(path);
        }
    }
    Ok(())
}

/// The jobs of a manifest file; its paths are relative to its folder.
fn from_manifest(
    path: &Path,
    command: Option<BatchCommand>,
    extra: &[String],
    out_dir: Option<&Path>,
) -> Result<Batch> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read the manifest {}", path.display()))?;
    // toml's message names the line and column and shows the offending text.
    let file: ManifestFile = toml::from_str(&text)
        .with_context(|| format!("{} is not a valid batch manifest", path.display()))?;
    let base = path.parent().unwrap_or(Path::new(""));
    let out_dir = match (out_dir, &file.out_dir) {
        (Some(dir), _) => dir.to_path_buf(),
        (None, Some(dir)) => base.join(dir),
        (None, None) => default_out_dir(path),
    };
    let jobs = file
        .jobs
        .into_iter()
        .map(|job| {
            let command = command
                .or(job.command)
                .or(file.command)
                .unwrap_or(BatchCommand::Print);
            let args: Vec<String> = file
                .args
                .iter()
                .chain(&job.args)
                .chain(extra)
                .cloned()
                .collect();
            let stem = PathBuf::from(job.input.file_stem().unwrap_or_default());
            let output = job.output.map_or_else(
                || out_dir.join(&stem).with_extension(command.extension(&args)),
                |o| base.join(o),
            );
            JobSpec {
                name: job
                    .name
                    .unwrap_or_else(|| stem.to_string_lossy().into_owned()),
                input: base.join(&job.input),
                command,
                args,
                output,
            }
        })
        .collect();
    Ok(Batch {
        source: path.to_path_buf(),
        out_dir,
        jobs,
    })
}

/// `<source name>_batch` in the current folder.
fn default_out_dir(source: &Path) -> PathBuf {
    let stem = source
        .file_stem()
        .map_or_else(|| "mosculp".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from(format!("{stem}_batch"))
}

/// Refuses two jobs that would write the same file, and a job that would overwrite its input.
fn check_distinct_outputs(batch: &Batch) -> Result<()> {
    let mut seen = std::collections::HashMap::new();
    for job in &batch.jobs {
        if job.output == job.input {
            bail!(
                "job '{}' would overwrite its input {}",
                job.name,
                job.input.display()
            );
        }
        if let Some(other) = seen.insert(job.output.clone(), &job.name) {
            bail!(
                "jobs '{other}' and '{}' would both write {}; give one an `output`",
                job.name,
                job.output.display()
            );
        }
    }
    Ok(())
}
