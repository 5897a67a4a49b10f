//! `mosculp batch`: many takes through one command, in parallel within a memory budget,
//! resumable, shardable across machines.
//!
//! Each job runs as a child process of this same binary (`mosculp print take.bvh -o ...
//! --json`), so a job that fails or runs out of memory takes no other job with it, every
//! output is written atomically by the command itself, and the batch measures each job's
//! peak memory exactly. The flow: [`manifest`] (jobs from a folder or a TOML manifest) ->
//! [`plan`] (outputs, fingerprints, the shard's share, what is already done) -> [`runner`]
//! (children under `--jobs` and `--max-memory`) -> [`report`] (table, JSON, CSV).

mod manifest;
mod plan;
mod report;
mod runner;

use anyhow::{Context, Result};

use super::args::BatchArgs;
use super::output::outln;

/// Exit code of a batch that ran to its end with at least one failed job.
pub const EXIT_SOME_FAILED: u8 = 4;

/// Runs `mosculp batch`; returns whether every job succeeded (or was already done).
pub fn run(args: &BatchArgs) -> Result<bool> {
    let batch = manifest::read(
        &args.source,
        args.command,
        &args.extra,
        args.out_dir.as_deref(),
    )?;
    let planned = plan::plan(&batch, args.shard, args.force)?;
    let exe = std::env::current_exe().context("cannot find the mosculp binary to run the jobs")?;
    let options = runner::RunOptions {
        jobs: args.jobs.map_or_else(runner::default_jobs, |n| n as usize),
        max_memory: args
            .max_memory
            .unwrap_or_else(runner::default_memory_budget),
        quiet: args.json,
    };
    let results = runner::run_jobs(&exe, &planned, &options)?;
    let summary = report::Summary::new(&batch, args.shard, &planned, results, &options);
    if let Some(csv) = &args.csv {
        report::write_csv(&summary, csv)?;
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?)?;
    } else {
        report::print_table(&summary)?;
    }
    Ok(summary.failed == 0)
}
