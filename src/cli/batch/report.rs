//! The batch's summary: one row per job of this run (status, time, memory, the command's own
//! checks), as a table for people, JSON (`--json`) and CSV (`--csv FILE`).

use std::path::{Path, PathBuf};

use anyhow::Result;
use serde::Serialize;

use super::manifest::Batch;
use super::plan::PlannedJob;
use super::runner::{JobResult, JobStatus, RunOptions};
use crate::cli::output::outln;

/// What `batch --json` prints.
#[derive(Debug, Serialize)]
pub struct Summary {
    /// The folder or manifest.
    pub source: PathBuf,
    /// Jobs in the whole batch (all shards).
    pub jobs_in_batch: usize,
    /// This run's shard, `[i, n]`, or none for the whole batch.
    pub shard: Option<[usize; 2]>,
    /// Jobs at once and the memory budget used.
    pub options: RunOptions,
    /// Jobs run and succeeded.
    pub done: usize,
    /// Jobs skipped as already up to date.
    pub up_to_date: usize,
    /// Jobs run and failed.
    pub failed: usize,
    /// One row per job of this run, in the batch's order.
    pub rows: Vec<Row>,
}

/// One job in the summary.
#[derive(Debug, Serialize)]
pub struct Row {
    /// The job's name.
    pub name: String,
    /// The command run.
    pub command: &'static str,
    /// Input file.
    pub input: PathBuf,
    /// Output file.
    pub output: PathBuf,
    /// What happened, time, memory, error and the command's summary.
    #[serde(flatten)]
    pub result: JobResult,
    /// The print's verdict (`print` jobs): whether every check of the profile passed.
    pub printable: Option<bool>,
}

impl Summary {
    /// The summary of `planned`'s `results` (one per planned job, same order).
    pub fn new(
        batch: &Batch,
        shard: Option<(usize, usize)>,
        planned: &[PlannedJob],
        results: Vec<JobResult>,
        options: &RunOptions,
    ) -> Self {
        let count = |s: JobStatus| results.iter().filter(|r| r.status == s).count();
        let (done, up_to_date, failed) = (
            count(JobStatus::Done),
            count(JobStatus::UpToDate),
            count(JobStatus::Failed),
        );
        let rows = planned
            .iter()
            .zip(results)
            .map(|(job, result)| Row {
                name: job.spec.name.clone(),
                command: job.spec.command.name(),
                input: job.spec.input.clone(),
                output: job.spec.output.clone(),
                printable: result.summary.as_ref().and_then(printable),
                result,
            })
            .collect();
        Summary {
            source: batch.source.clone(),
            jobs_in_batch: batch.jobs.len(),
            shard: shard.map(|(i, n)| [i, n]),
            options: *options,
            done,
            up_to_date,
            failed,
            rows,
        }
    }
}

/// `print --json`'s verdict: whether every check of its report passed.
fn printable(summary: &serde_json::Value) -> Option<bool> {
    let checks = summary.pointer("/report/checks")?.as_array()?;
    Some(
        checks
            .iter()
            .all(|c| c.get("pass").and_then(serde_json::Value::as_bool) == Some(true)),
    )
}

/// Prints the summary as a table, then a line of totals.
pub fn print_table(summary: &Summary) -> Result<()> {
    outln!(
        "{:<28} {:<8} {:<10} {:>8} {:>8}  output / error",
        "job",
        "command",
        "status",
        "seconds",
        "peak MB"
    )?;
    for row in &summary.rows {
        let status = match row.result.status {
            JobStatus::Done => "done",
            JobStatus::UpToDate => "up to date",
            JobStatus::Failed => "FAILED",
        };
        let detail = match row.result.status {
            JobStatus::Failed => row.result.message.clone().unwrap_or_default(),
            _ => row.output.display().to_string(),
        };
        outln!(
            "{:<28} {:<8} {:<10} {:>8.1} {:>8.0}  {detail}",
            row.name,
            row.command,
            status,
            row.result.seconds,
            row.result.peak_mb
        )?;
    }
    let shard = summary.shard.map_or_else(String::new, |[i, n]| {
        format!(" (shard {i}/{n} of {} jobs)", summary.jobs_in_batch)
    });
    outln!(
        "{} jobs{shard}: {} done, {} up to date, {} failed",
        summary.rows.len(),
        summary.done,
        summary.up_to_date,
        summary.failed
    )?;
    Ok(())
}

/// Writes the rows as CSV to `path` (atomically).
pub fn write_csv(summary: &Summary, path: &Path) -> Result<()> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "index",
        "name",
        "command",
        "input",
        "output",
        "status",
        "seconds",
        "peak_mb",
        "printable",
        "message",
    ])?;
    for row in &summary.rows {
        let status = serde_json::to_value(row.result.status)?;
        writer.write_record([
            row.result.index.to_string(),
            row.name.clone(),
            row.command.to_owned(),
            row.input.display().to_string(),
            row.output.display().to_string(),
            status.as_str().unwrap_or_default().to_owned(),
            format!("{:.3}", row.result.seconds),
            format!("{:.1}", row.result.peak_mb),
            row.printable.map_or_else(String::new, |p| p.to_string()),
            row.result.message.clone().unwrap_or_default(),
        ])?;
    }
    let bytes = writer.into_inner()?;
    mosculp::export::write_atomic(path, |w| w.write_all(&bytes))?;
    Ok(())
}
