//! `mosculp batch` end to end (issue 13, item 3): a folder of 20 takes (pieces of the bundled
//! jump, the human rig fixtures, a quadruped and one malformed file) gives 19 results and one
//! clear failure; a second run redoes nothing; deleting two outputs redoes exactly those two;
//! a changed option redoes all; four shards run as separate processes together do every
//! job exactly once; manifests and their errors.

mod common;

use std::collections::BTreeSet;
use std::path::Path;

use common::cli::{Run, TestDir};
use serde_json::Value;

/// Options of every job: quick sculptures (coarse voxels, no preview).
const JOB_OPTIONS: [&str; 4] = ["--", "--no-preview", "--voxel", "40"];

/// Writes the 20 takes into `dir/takes`: 8 pieces of the bundled jump, the 10 named human
/// rig fixtures, the quadruped (not a human: one capsule per bone) and a truncated file.
fn write_takes(dir: &TestDir) -> std::path::PathBuf {
    let takes = dir.join("takes");
    std::fs::create_dir_all(takes.join("rigs")).unwrap();
    let jump = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/01_01_jump.bvh"
    ))
    .unwrap();
    let (hierarchy, motion) = jump.split_once("MOTION").unwrap();
    let rows: Vec<&str> = motion
        .lines()
        .skip(3)
        .filter(|l| !l.trim().is_empty())
        .collect();
    let frame_time = motion.lines().nth(2).unwrap();
    for (k, piece) in rows.chunks(45).enumerate() {
        let text = format!(
            "{hierarchy}MOTION\nFrames: {}\n{frame_time}\n{}\n",
            piece.len(),
            piece.join("\n")
        );
        std::fs::write(takes.join(format!("jump_{k}.bvh")), text).unwrap();
    }
    let rigs = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/rigs"));
    for rig in [
        "biped",
        "cmu",
        "kinect_v2",
        "minimal_16",
        "mixamo",
        "neuron",
        "rigify",
        "unreal",
        "unnamed_y_up",
        "unnamed_z_up",
        "quadruped",
    ] {
        std::fs::copy(
            rigs.join(format!("{rig}.bvh")),
            takes.join("rigs").join(format!("{rig}.bvh")),
        )
        .unwrap();
    }
    // Cut in the middle of the motion: fewer rows than its Frames line says.
    let truncated = &jump[..jump.len() * 2 / 3];
    std::fs::write(takes.join("truncated.bvh"), truncated).unwrap();
    takes
}

fn batch(dir: &TestDir, extra: &[&str]) -> (Run, Value) {
    let mut args = vec![
        "batch",
        "takes",
        "--command",
        "sculpt",
        "--jobs",
        "2",
        "--json",
    ];
    args.extend_from_slice(extra);
    let run = dir.run(&args);
    let summary: Value = serde_json::from_str(&run.stdout)
        .unwrap_or_else(|e| panic!("--json prints JSON ({e})\n{}\n{}", run.stdout, run.stderr));
    (run, summary)
}

/// The names of the rows with `status`.
fn names(summary: &Value, status: &str) -> BTreeSet<String> {
    summary["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["status"] == status)
        .map(|r| r["name"].as_str().unwrap().to_owned())
        .collect()
}

#[test]
fn a_folder_of_takes_runs_resumes_and_redoes_only_what_changed() {
    let dir = TestDir::new();
    write_takes(&dir);
    let (run, first) = batch(&dir, &JOB_OPTIONS);
    assert_eq!(run.code, Some(4), "some job failed: exit 4\n{}", run.stderr);
    assert_eq!(first["jobs_in_batch"], 20);
    assert_eq!(first["done"], 19, "{first:#}");
    assert_eq!(first["failed"], 1, "{first:#}");
    let failed: Vec<&Value> = first["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["status"] == "failed")
        .collect();
    assert_eq!(failed[0]["name"], "truncated");
    let message = failed[0]["message"].as_str().unwrap();
    assert!(
        message.contains("truncated.bvh"),
        "the error names the file: {message}"
    );
    // Every result is a GLB named after its input; no temporary file is left.
    let out = dir.join("takes_batch");
    for name in names(&first, "done") {
        let glb = out.join(format!("{name}.glb"));
        let scene = mosculp::export::read_glb(&glb).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(scene.parts[0].mesh.is_watertight(), "{name}");
    }
    assert!(!out.join("truncated.glb").exists());
    assert_no_temporaries(&out);

    let (_, second) = batch(&dir, &JOB_OPTIONS);
    assert_eq!(second["done"], 0, "nothing redone: {second:#}");
    assert_eq!(second["up_to_date"], 19);

    std::fs::remove_file(out.join("jump_3.glb")).unwrap();
    std::fs::remove_file(out.join("rigs/mixamo.glb")).unwrap();
    let (_, third) = batch(&dir, &JOB_OPTIONS);
    let redone = names(&third, "done");
    assert_eq!(
        redone,
        BTreeSet::from(["jump_3".to_owned(), "rigs/mixamo".to_owned()])
    );

    // Another option: another fingerprint, so every job runs again.
    let (_, fourth) = batch(&dir, &["--", "--no-preview", "--voxel", "45"]);
    assert_eq!(fourth["done"], 19, "{fourth:#}");
}

#[test]
fn four_shards_together_do_every_job_exactly_once() {
    let dir = TestDir::new();
    write_takes(&dir);
    let mut seen: Vec<u64> = Vec::new();
    for shard in 1..=4 {
        let shard_arg = format!("{shard}/4");
        let mut options = vec!["--shard", shard_arg.as_str(), "--out-dir", "sharded"];
        options.extend_from_slice(&JOB_OPTIONS);
        let (_, summary) = batch(&dir, &options);
        assert_eq!(summary["shard"], serde_json::json!([shard, 4]));
        for row in summary["rows"].as_array().unwrap() {
            assert_ne!(
                row["status"], "up_to_date",
                "a fresh folder: nothing done before"
            );
            seen.push(row["index"].as_u64().unwrap());
        }
    }
    seen.sort_unstable();
    assert_eq!(
        seen,
        (0..20).collect::<Vec<u64>>(),
        "each of the 20 jobs in exactly one shard"
    );
    // Together they did the whole batch: a run without shards finds it all done.
    let mut options = vec!["--out-dir", "sharded"];
    options.extend_from_slice(&JOB_OPTIONS);
    let (_, whole) = batch(&dir, &options);
    assert_eq!(whole["up_to_date"], 19, "{whole:#}");
    assert_eq!(whole["done"], 0);
}

#[test]
fn a_manifest_sets_command_options_and_outputs_per_job() {
    let dir = TestDir::new();
    let takes = write_takes(&dir);
    let manifest = dir.join("library.toml");
    std::fs::write(
        &manifest,
        r#"
command = "sculpt"
out_dir = "out"

[[job]]
input = "takes/jump_0.bvh"
args = ["--no-preview", "--voxel", "40", "--parts", "arms"]
output = "out/arms_of_jump_0.glb"

[[job]]
input = "takes/rigs/cmu.bvh"
command = "inspect"
"#,
    )
    .unwrap();
    assert!(takes.exists());
    let run = dir.run(&["batch", "library.toml", "--json", "--csv", "summary.csv"]);
    run.assert_success();
    let summary: Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(summary["done"], 2, "{summary:#}");
    assert!(dir.join("out/arms_of_jump_0.glb").exists());
    let inspect: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("out/cmu.json")).unwrap()).unwrap();
    assert!(
        inspect.is_object(),
        "inspect's JSON report is the job's output"
    );
    let csv = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "a header and a row per job:\n{csv}");
    assert!(csv.lines().nth(1).unwrap().contains(",sculpt,"), "{csv}");

    // A misspelt key is refused with its line named.
    std::fs::write(
        &manifest,
        "command = \"sculpt\"\n[[job]]\ninptu = \"takes/jump_0.bvh\"\n",
    )
    .unwrap();
    let bad = dir.run(&["batch", "library.toml"]);
    assert_eq!(bad.code, Some(1));
    assert!(
        bad.stderr.contains("library.toml") && bad.stderr.contains("line 3"),
        "{}",
        bad.stderr
    );
}

#[test]
fn bad_batch_arguments_are_refused() {
    let dir = TestDir::new();
    let missing = dir.run(&["batch", "nowhere"]);
    assert_eq!(missing.code, Some(1));
    assert!(missing.stderr.contains("nowhere"), "{}", missing.stderr);
    std::fs::create_dir_all(dir.join("empty")).unwrap();
    let empty = dir.run(&["batch", "empty"]);
    assert_eq!(empty.code, Some(1));
    assert!(empty.stderr.contains("no jobs"), "{}", empty.stderr);
    for shard in ["0/4", "5/4", "x"] {
        let run = dir.run(&["batch", "empty", "--shard", shard]);
        assert_eq!(run.code, Some(2), "bad --shard {shard}: {}", run.stderr);
    }
}

fn assert_no_temporaries(dir: &Path) {
    for entry in walk(dir) {
        let name = entry.file_name().unwrap().to_string_lossy().into_owned();
        assert!(
            !name.ends_with(".tmp"),
            "temporary file left: {}",
            entry.display()
        );
    }
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            found.extend(walk(&path));
        } else {
            found.push(path);
        }
    }
    found
}
