//! Which jobs this run does: the shard's share of the batch, less the jobs whose output is
//! already there and was made from the same input, options and mosculp version.
//!
//! A finished job leaves a stamp in `<out_dir>/.mosculp-batch/`: the job's fingerprint (a
//! SHA-256 of the mosculp version, the command line and the bytes of the input and of every
//! option that names a file, such as `--map` or `--profile-file`). A job is up to date when
//! its output exists and its stamp holds the same fingerprint.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::manifest::{Batch, JobSpec};

/// A job of this run and what is known of it before it runs.
#[derive(Debug, Clone)]
pub struct PlannedJob {
    /// Position of the job in the whole batch (0-based), the same on every shard.
    pub index: usize,
    /// The job.
    pub spec: JobSpec,
    /// SHA-256 of what the output depends on, hex.
    pub fingerprint: String,
    /// Where the job's stamp is kept.
    pub stamp: PathBuf,
    /// Whether its output is already up to date (then it is not run).
    pub up_to_date: bool,
}

/// What a stamp file holds.
#[derive(Debug, Serialize, Deserialize)]
pub struct Stamp {
    /// The fingerprint of the job that made the output.
    pub fingerprint: String,
    /// The output made.
    pub output: PathBuf,
    /// Seconds the job ran.
    pub seconds: f64,
    /// The job's peak resident memory, megabytes.
    pub peak_mb: f64,
}

/// The jobs of `batch` that belong to `shard` (`(i, n)`: the i-th of n, from 1; job k goes
/// to shard `k mod n + 1`), each marked up to date or not (`force`: none is).
pub fn plan(batch: &Batch, shard: Option<(usize, usize)>, force: bool) -> Result<Vec<PlannedJob>> {
    let stamps = batch.out_dir.join(".mosculp-batch");
    batch
        .jobs
        .iter()
        .enumerate()
        .filter(|(k, _)| shard.is_none_or(|(i, n)| k % n + 1 == i))
        .map(|(index, spec)| {
            let fingerprint = fingerprint(spec)?;
            let stamp = stamps.join(format!(
                "{}.json",
                &hex(&Sha256::digest(spec.output.as_os_str().as_encoded_bytes()))[..24]
            ));
            let up_to_date = !force
                && spec.output.exists()
                && stamp_fingerprint(&stamp).as_deref() == Some(fingerprint.as_str());
            Ok(PlannedJob {
                index,
                spec: spec.clone(),
                fingerprint,
                stamp,
                up_to_date,
            })
        })
        .collect()
}

/// The fingerprint of `job`: the version, command and options, the input's bytes and the
/// bytes of every option that is a path to an existing file.
fn fingerprint(job: &JobSpec) -> Result<String> {
    let mut hash = Sha256::new();
    hash.update(env!("CARGO_PKG_VERSION"));
    hash.update([0]);
    hash.update(job.command.name());
    for arg in &job.args {
        hash.update([0]);
        hash.update(arg);
    }
    hash.update([0]);
    hash_file(&mut hash, &job.input).with_context(|| {
        format!(
            "job '{}': cannot read its input {}",
            job.name,
            job.input.display()
        )
    })?;
    for arg in &job.args {
        let path = Path::new(arg);
        if path.is_file() {
            hash_file(&mut hash, path)?;
        }
    }
    Ok(hex(&hash.finalize()))
}

fn hash_file(hash: &mut Sha256, path: &Path) -> Result<()> {
    let mut file = std::fs::File::open(path)?;
    std::io::copy(&mut file, hash)?;
    Ok(())
}

/// The fingerprint in the stamp at `path`, if there is a readable one.
fn stamp_fingerprint(path: &Path) -> Option<String> {
    let text = std::fs::read_to_string(path).ok()?;
    serde_json::from_str::<Stamp>(&text)
        .ok()
        .map(|s| s.fingerprint)
}

/// Records that `job` made its output (atomically: a stopped batch leaves no half stamp).
pub fn write_stamp(job: &PlannedJob, seconds: f64, peak_mb: f64) -> Result<()> {
    let stamp = Stamp {
        fingerprint: job.fingerprint.clone(),
        output: job.spec.output.clone(),
        seconds,
        peak_mb,
    };
    if let Some(dir) = job.stamp.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot make {}", dir.display()))?;
    }
    let text = serde_json::to_vec_pretty(&stamp)?;
    mosculp::export::write_atomic(&job.stamp, |w| w.write_all(&text))?;
    Ok(())
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
