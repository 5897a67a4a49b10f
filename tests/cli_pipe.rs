//! Regression for issue 19: `mosculp ... | head -1` panicked with "failed printing to stdout:
//! Broken pipe" and exited 101. Every command that prints, run with its output into a pipe
//! whose reader has gone, must end quietly with exit 0 (as `head` expects, and ripgrep does).

mod common;

use common::cli::TestDir;

/// Asserts a run into a closed pipe exited 0 without a panic.
#[track_caller]
fn assert_quiet_end(dir: &TestDir, args: &[&str]) {
    let run = dir.run_into_closed_pipe(args);
    assert!(
        !run.stderr.contains("panicked"),
        "mosculp {args:?} panicked on a closed pipe:\n{}",
        run.stderr
    );
    assert_eq!(
        run.code,
        Some(0),
        "mosculp {args:?} into a closed pipe: exit {:?}\n{}",
        run.code,
        run.stderr
    );
}

/// The bundled jump (CMU 01_01, 360 frames).
const JUMP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/01_01_jump.bvh");

#[test]
fn every_printing_command_ends_quietly_on_a_closed_pipe() {
    let dir = TestDir::new();
    // A short piece of the bundled jump keeps the sculpture and the print small.
    let sculpt = [
        "sculpt",
        "--frames",
        "0..40",
        "--no-preview",
        "-o",
        "short.stl",
    ];
    dir.run(&sculpt).assert_success();
    for args in [
        &["profiles"][..],
        &["profiles", "--json"],
        &sculpt,
        &[
            "sculpt",
            "--frames",
            "0..40",
            "--no-preview",
            "--json",
            "-o",
            "s.glb",
        ],
        &["check", "short.stl", "--profile", "j750"],
        &["check", "short.stl", "--profile", "j750", "--json"],
        &[
            "print",
            "short.stl",
            "--profile",
            "j750",
            "--no-preview",
            "--json",
        ],
        &["render", "short.stl", "--size", "64x48"],
        &[
            "volumes",
            JUMP,
            "--takes",
            "0..180,180..360",
            "--no-preview",
            "-o",
            "v.glb",
        ],
        &["inspect"],
        &["inspect", JUMP, "--json"],
        &["--help"],
        &["sculpt", "--help"],
    ] {
        assert_quiet_end(&dir, args);
    }
}
