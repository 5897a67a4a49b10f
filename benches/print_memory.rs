//! Peak memory and time of `mosculp print` (issue 13, item 1), measured on the binary as a
//! child process: the wall time by criterion, the peak resident set size by the kernel's
//! account of the child (`wait4`'s `ru_maxrss`), printed beside it for every run.
//!
//! Cases: the full CMU clip 01_01 for the J750 without and with the preview picture, and
//! takes of 30 s, 60 s and 120 s (J750, no preview) spliced from CMU 01_03 and 01_01 (the
//! same skeleton): each clip after the first drops its leading reference pose and is moved
//! so that its root starts where the last one ended, so a longer take sweeps new ground
//! (not the same path again); the take is cut to its length at 120 frames a second. The
//! peaks of the three takes give the growth with the take's length.
//!
//! `MOSCULP_BASELINE_BIN=/path/to/mosculp` runs every case with that binary too, in the
//! same run (before/after on one machine under one load). Needs Debian's
//! `assimp-testmodels` (`/usr/share/assimp/models/BVH/`); without it the bench is skipped
//! with a notice. Each print takes seconds: run one case with a filter, e.g.
//! `cargo bench --bench print_memory -- 01_01/j750`.

use criterion::{criterion_group, criterion_main, Criterion};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Debian's CMU clips.
const CLIPS: &str = "/usr/share/assimp/models/BVH";

/// Frames a second of the CMU clips (their frame time is 1/120 s).
const FPS: usize = 120;

/// The peak RSS (bytes) seen per benchmark id, over all its runs.
static PEAKS: Mutex<BTreeMap<String, u64>> = Mutex::new(BTreeMap::new());

fn bench_dir() -> PathBuf {
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/print-memory-bench");
    std::fs::create_dir_all(&d).expect("bench folder");
    d
}

/// Runs `bin args` in `dir` with its output discarded; returns its wall time and peak RSS
/// (bytes). Panics when it cannot start or fails: a bench of a failing print means nothing.
fn run_child(bin: &Path, args: &[String], dir: &Path) -> (Duration, u64) {
    let start = Instant::now();
    // Waited for by `wait4` below, which also gives the peak RSS (`Child::wait` does not).
    #[allow(clippy::zombie_processes)]
    let child = Command::new(bin)
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| panic!("{}: {e}", bin.display()));
    let pid = child.id() as libc::pid_t;
    let mut status = 0;
    // SAFETY: rusage is plain data the kernel fills in; the pid is our own child's, waited
    // for once here (the `Child` handle is not waited on).
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let r = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    let elapsed = start.elapsed();
    assert_eq!(r, pid, "wait4: {}", std::io::Error::last_os_error());
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "{} {args:?} failed (status {status})",
        bin.display()
    );
    // ru_maxrss is in kilobytes on Linux.
    (elapsed, usage.ru_maxrss as u64 * 1024)
}

/// The lines of a BVH file: its header (through `Frame Time`) and its frame rows.
fn split_bvh(text: &str) -> (Vec<&str>, Vec<&str>) {
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.trim_start().starts_with("Frame Time"))
        .expect("a BVH file with a MOTION section");
    let rows = lines[at + 1..]
        .iter()
        .copied()
        .filter(|l| !l.trim().is_empty())
        .collect();
    (lines[..=at].to_vec(), rows)
}

/// A take of `seconds` spliced from `clips` (same skeleton, root channels Xposition
/// Yposition Zposition first, Y up) as the module doc says; written to `path`.
fn write_take(clips: &[PathBuf], seconds: usize, path: &Path) {
    let texts: Vec<String> = clips
        .iter()
        .map(|c| std::fs::read_to_string(c).expect("clip"))
        .collect();
    let want = seconds * FPS;
    let mut header: Vec<String> = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    'fill: for k in 0.. {
        let text = &texts[k % texts.len()];
        let (h, r) = split_bvh(text);
        if header.is_empty() {
            header = h.iter().map(|s| s.to_string()).collect();
        }
        let parse = |l: &str| -> Vec<f64> {
            l.split_whitespace()
                .map(|v| v.parse().expect("a number"))
                .collect()
        };
        // Every clip's frame 0 is the reference pose.
        let clip: Vec<Vec<f64>> = r[1..].iter().map(|l| parse(l)).collect();
        let shift = match (rows.last(), clip.first()) {
            (Some(end), Some(first)) => [end[0] - first[0], end[2] - first[2]],
            _ => [0.0, 0.0],
        };
        for mut row in clip {
            row[0] += shift[0];
            row[2] += shift[1];
            rows.push(row);
            if rows.len() == want {
                break 'fill;
            }
        }
    }
    let mut out = String::new();
    for l in &header {
        let l = if l.trim_start().starts_with("Frames:") {
            format!("Frames: {want}")
        } else {
            l.clone()
        };
        out.push_str(&l);
        out.push('\n');
    }
    for row in &rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:.4}")).collect();
        out.push_str(&cells.join(" "));
        out.push('\n');
    }
    std::fs::write(path, out).expect("take written");
}

/// The cases: (id, arguments of `mosculp`).
fn cases(dir: &Path) -> Vec<(String, Vec<String>)> {
    let clip = |n: &str| Path::new(CLIPS).join(n);
    let full = clip("01_01.bvh").display().to_string();
    let print = |input: &str, out: &str, preview: bool| -> Vec<String> {
        let mut a = vec![
            "print".into(),
            input.into(),
            "--profile".into(),
            "j750".into(),
        ];
        if !preview {
            a.push("--no-preview".into());
        }
        a.extend(["-o".into(), out.into()]);
        a
    };
    let mut cases = vec![
        (
            "01_01/j750_no_preview".to_string(),
            print(&full, "full.3mf", false),
        ),
        (
            "01_01/j750_preview".to_string(),
            print(&full, "full_preview.3mf", true),
        ),
    ];
    for seconds in [30, 60, 120] {
        let take = dir.join(format!("take_{seconds}s.bvh"));
        if !take.exists() {
            write_take(&[clip("01_03.bvh"), clip("01_01.bvh")], seconds, &take);
        }
        cases.push((
            format!("take/{seconds}s_j750_no_preview"),
            print(
                &take.display().to_string(),
                &format!("take_{seconds}s.3mf"),
                false,
            ),
        ));
    }
    cases
}

fn print_memory(c: &mut Criterion) {
    if !Path::new(CLIPS).join("01_01.bvh").exists() || !Path::new(CLIPS).join("01_03.bvh").exists()
    {
        eprintln!("print_memory: skipped ({CLIPS}/01_01.bvh and 01_03.bvh are missing: Debian's assimp-testmodels)");
        return;
    }
    let dir = bench_dir();
    let mut bins = vec![("this", PathBuf::from(env!("CARGO_BIN_EXE_mosculp")))];
    if let Ok(b) = std::env::var("MOSCULP_BASELINE_BIN") {
        bins.push(("baseline", PathBuf::from(b)));
    }
    let mut group = c.benchmark_group("print_memory");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
    for (case, args) in cases(&dir) {
        for (which, bin) in &bins {
            let id = format!("{case}/{which}");
            group.bench_function(&id, |b| {
                b.iter_custom(|iters| {
                    let mut total = Duration::ZERO;
                    for _ in 0..iters {
                        let (t, peak) = run_child(bin, &args, &dir);
                        total += t;
                        let mut peaks = PEAKS.lock().unwrap();
                        let p = peaks.entry(id.clone()).or_default();
                        *p = (*p).max(peak);
                    }
                    total
                })
            });
            if let Some(p) = PEAKS.lock().unwrap().get(&id) {
                eprintln!("print_memory/{id}: peak RSS {:.0} MB", *p as f64 / 1e6);
            }
        }
    }
    group.finish();
    eprintln!("print_memory: peak RSS of the child (max over runs)");
    for (id, p) in PEAKS.lock().unwrap().iter() {
        eprintln!("  {id:45} {:7.0} MB", *p as f64 / 1e6);
    }
}

criterion_group!(benches, print_memory);
criterion_main!(benches);
