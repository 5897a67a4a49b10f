//! Runs the planned jobs as child processes of this binary: at most `--jobs` at once, and a
//! new one starts only while the memory the running ones hold, plus what the next is
//! expected to need, fits `--max-memory` (one job always runs, even over the budget).
//!
//! A job's memory is its resident set read from `/proc` while it runs and its peak from the
//! kernel when it ends (`wait4`); what the next job will need is the largest peak seen so
//! far for its command, or a default before any has finished.

use std::collections::{HashMap, VecDeque};
use std::io::{IsTerminal, Read};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use super::plan::{write_stamp, PlannedJob};
use crate::cli::args::BatchCommand;

/// How the jobs run.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RunOptions {
    /// Jobs at once, at most.
    pub jobs: usize,
    /// Memory the running jobs may hold together, bytes.
    pub max_memory: u64,
    /// No progress bar (`--json`).
    pub quiet: bool,
}

/// How a job ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JobStatus {
    /// Ran and succeeded.
    Done,
    /// Its output was already made from the same input and options: not run.
    UpToDate,
    /// Ran and failed.
    Failed,
}

/// What one job did.
#[derive(Debug, Clone, Serialize)]
pub struct JobResult {
    /// Position in the whole batch (0-based).
    pub index: usize,
    /// How it ended.
    pub status: JobStatus,
    /// Wall time, seconds (0 for an up-to-date job).
    pub seconds: f64,
    /// Peak resident memory, megabytes (0 for an up-to-date job).
    pub peak_mb: f64,
    /// Why it failed: the command's error message.
    pub message: Option<String>,
    /// The command's own `--json` summary, when it printed one.
    pub summary: Option<serde_json::Value>,
}

/// As many jobs as the machine has cores.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Four fifths of the memory available now (`MemAvailable` of `/proc/meminfo`), or 4 GiB
/// where that cannot be read.
pub fn default_memory_budget() -> u64 {
    let available = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
            let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
            Some(kib * 1024)
        });
    available.map_or(4 << 30, |bytes| bytes / 5 * 4)
}

/// Memory a job of `command` is expected to need before one has been measured, bytes.
fn default_estimate(command: BatchCommand) -> u64 {
    match command {
        BatchCommand::Print => 1 << 30,
        BatchCommand::Sculpt => 300 << 20,
        BatchCommand::Volumes | BatchCommand::Render => 500 << 20,
        BatchCommand::Inspect => 100 << 20,
    }
}

/// A job that has been started.
struct Running<'a> {
    job: &'a PlannedJob,
    child: Child,
    started: Instant,
    stdout: JoinHandle<Vec<u8>>,
    stderr: JoinHandle<Vec<u8>>,
    /// Resident memory at the last look, or the estimate before the first, bytes.
    held: u64,
}

/// Runs every job of `planned` that is not up to date; returns one result per planned job,
/// in the batch's order.
pub fn run_jobs(
    exe: &Path,
    planned: &[PlannedJob],
    options: &RunOptions,
) -> Result<Vec<JobResult>> {
    let mut results: Vec<JobResult> = planned
        .iter()
        .filter(|j| j.up_to_date)
        .map(|j| JobResult {
            index: j.index,
            status: JobStatus::UpToDate,
            seconds: 0.0,
            peak_mb: 0.0,
            message: None,
            summary: None,
        })
        .collect();
    let mut queue: VecDeque<&PlannedJob> = planned.iter().filter(|j| !j.up_to_date).collect();
    let bar = progress_bar(queue.len(), options.quiet);
    let mut largest_peak: HashMap<BatchCommand, u64> = HashMap::new();
    let mut running: Vec<Running> = Vec::new();
    let jobs = options.jobs.max(1);
    while !queue.is_empty() || !running.is_empty() {
        while running.len() < jobs {
            let Some(next) = queue.front() else { break };
            let command = next.spec.command;
            let need = largest_peak
                .get(&command)
                .copied()
                .unwrap_or_else(|| default_estimate(command));
            let held: u64 = running.iter().map(|r| r.held).sum();
            if !running.is_empty() && held + need > options.max_memory {
                break;
            }
            let job = queue.pop_front().expect("front exists");
            running.push(start(exe, job, need)?);
        }
        bar.set_message(
            running
                .iter()
                .map(|r| r.job.spec.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        );
        std::thread::sleep(Duration::from_millis(40));
        let mut k = 0;
        while k < running.len() {
            match poll_exit(&mut running[k].child) {
                Some(exit) => {
                    let run = running.swap_remove(k);
                    let result = finish(run, exit)?;
                    let peak = (result.peak_mb * 1048576.0) as u64;
                    let entry = largest_peak
                        .entry(planned_command(planned, result.index))
                        .or_insert(0);
                    *entry = (*entry).max(peak);
                    report_line(&bar, planned, &result);
                    bar.inc(1);
                    results.push(result);
                }
                None => {
                    if let Some(rss) = resident_bytes(running[k].child.id()) {
                        running[k].held = rss;
                    }
                    k += 1;
                }
            }
        }
    }
    bar.finish_and_clear();
    results.sort_by_key(|r| r.index);
    Ok(results)
}

fn planned_command(planned: &[PlannedJob], index: usize) -> BatchCommand {
    planned
        .iter()
        .find(|j| j.index == index)
        .map_or(BatchCommand::Print, |j| j.spec.command)
}

/// A bar over the jobs to run; hidden for `--json` and when standard error is no terminal.
fn progress_bar(len: usize, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} jobs [{elapsed}] {wide_msg}")
            .expect("valid template"),
    );
    bar.enable_steady_tick(Duration::from_millis(200));
    bar
}

/// One line per finished job: above the bar, or on standard error when there is no bar.
fn report_line(bar: &ProgressBar, planned: &[PlannedJob], result: &JobResult) {
    let name = planned
        .iter()
        .find(|j| j.index == result.index)
        .map_or("?", |j| j.spec.name.as_str());
    let line = match result.status {
        JobStatus::Failed => format!(
            "FAILED {name} ({:.1} s): {}",
            result.seconds,
            result.message.as_deref().unwrap_or("")
        ),
        _ => format!(
            "done   {name} ({:.1} s, {:.0} MB)",
            result.seconds, result.peak_mb
        ),
    };
    if bar.is_hidden() {
        eprintln!("{line}");
    } else {
        bar.println(line);
    }
}

/// Starts `job` as a child process with its output's folder made and stale temporaries of
/// an earlier, stopped run removed.
fn start<'a>(exe: &Path, job: &'a PlannedJob, need: u64) -> Result<Running<'a>> {
    let output = &job.spec.output;
    if let Some(dir) = output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot make the folder {}", dir.display()))?;
        remove_stale_temporaries(dir, output);
    }
    let mut command = Command::new(exe);
    command
        .arg(job.spec.command.name())
        .arg(&job.spec.input)
        .args(&job.spec.args);
    if job.spec.command != BatchCommand::Inspect {
        command.arg("--output").arg(output);
    }
    command
        .arg("--json")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    die_with_parent(&mut command);
    let mut child = command
        .spawn()
        .with_context(|| format!("cannot start {} for job '{}'", exe.display(), job.spec.name))?;
    let stdout = read_all(child.stdout.take().expect("piped"));
    let stderr = read_all(child.stderr.take().expect("piped"));
    Ok(Running {
        job,
        child,
        started: Instant::now(),
        stdout,
        stderr,
        held: need,
    })
}

/// Reads a child's pipe to its end on a thread, so a chatty child never blocks on a full pipe.
fn read_all(mut pipe: impl Read + Send + 'static) -> JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        let _ = pipe.read_to_end(&mut bytes);
        bytes
    })
}

/// Removes `.<name>.*.tmp` files beside `output`: what a killed command's atomic writer left.
fn remove_stale_temporaries(dir: &Path, output: &Path) {
    let Some(name) = output.file_name().map(|n| n.to_string_lossy().into_owned()) else {
        return;
    };
    let prefix = format!(".{name}.");
    if let Ok(entries) = std::fs::read_dir(dir) {
        for entry in entries.flatten() {
            let file = entry.file_name().to_string_lossy().into_owned();
            if file.starts_with(&prefix) && file.ends_with(".tmp") {
                let _ = std::fs::remove_file(entry.path());
            }
        }
    }
}

/// How a child ended: its exit code or the signal that killed it, and its peak memory.
struct Exit {
    code: Option<i32>,
    signal: Option<i32>,
    peak_bytes: u64,
}

/// Collects a finished job's output: its summary or error, its stamp, and for `inspect`
/// its report written as the output file.
fn finish(run: Running, exit: Exit) -> Result<JobResult> {
    let seconds = run.started.elapsed().as_secs_f64();
    let stdout = run.stdout.join().unwrap_or_default();
    let stderr = String::from_utf8_lossy(&run.stderr.join().unwrap_or_default()).into_owned();
    let peak_mb = exit.peak_bytes as f64 / 1048576.0;
    let job = run.job;
    let mut result = JobResult {
        index: job.index,
        status: JobStatus::Failed,
        seconds,
        peak_mb,
        message: None,
        summary: serde_json::from_slice(&stdout).ok(),
    };
    if exit.code != Some(0) {
        result.message = Some(failure_message(&stderr, &exit));
        return Ok(result);
    }
    if job.spec.command == BatchCommand::Inspect {
        mosculp::export::write_atomic(&job.spec.output, |w| w.write_all(&stdout))?;
    }
    write_stamp(job, seconds, peak_mb)?;
    result.status = JobStatus::Done;
    Ok(result)
}

/// The command's own error lines (from `error:` on), or how it died.
fn failure_message(stderr: &str, exit: &Exit) -> String {
    let lines: Vec<&str> = stderr
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let from = lines.iter().position(|l| l.starts_with("error:"));
    let text = match from {
        Some(k) => lines[k..].join(" / "),
        None => lines
            .iter()
            .rev()
            .take(3)
            .rev()
            .copied()
            .collect::<Vec<_>>()
            .join(" / "),
    };
    let how = match (exit.code, exit.signal) {
        (_, Some(9)) => "killed by signal 9 (out of memory?)".to_owned(),
        (_, Some(s)) => format!("killed by signal {s}"),
        (Some(c), None) => format!("exit code {c}"),
        (None, None) => "ended abnormally".to_owned(),
    };
    if text.is_empty() {
        how
    } else {
        format!("{text} ({how})")
    }
}

/// Whether the child has ended (reaping it), without waiting.
#[cfg(unix)]
fn poll_exit(child: &mut Child) -> Option<Exit> {
    let pid = child.id() as libc::pid_t;
    let mut status: libc::c_int = 0;
    // SAFETY: `rusage` is plain data the kernel fills; `status` and `usage` outlive the call.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut usage) };
    if reaped != pid {
        return None;
    }
    let exited = libc::WIFEXITED(status);
    Some(Exit {
        code: exited.then(|| libc::WEXITSTATUS(status)),
        signal: libc::WIFSIGNALED(status).then(|| libc::WTERMSIG(status)),
        // Linux and the BSDs report ru_maxrss in kibibytes (macOS in bytes).
        peak_bytes: if cfg!(target_os = "macos") {
            usage.ru_maxrss as u64
        } else {
            usage.ru_maxrss as u64 * 1024
        },
    })
}

/// Whether the child has ended, without waiting (no peak memory off Unix).
#[cfg(not(unix))]
fn poll_exit(child: &mut Child) -> Option<Exit> {
    let status = child.try_wait().ok()??;
    Some(Exit {
        code: status.code(),
        signal: None,
        peak_bytes: 0,
    })
}

/// The resident memory of process `pid`, bytes (Linux; `None` elsewhere).
fn resident_bytes(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Makes the child get SIGTERM when the batch dies, so a killed batch leaves no job running.
fn die_with_parent(command: &mut Command) {
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::process::CommandExt;
        // SAFETY: prctl is async-signal-safe and touches no memory of the parent.
        unsafe {
            command.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGTERM);
                Ok(())
            });
        }
    }
}
