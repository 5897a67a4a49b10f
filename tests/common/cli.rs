//! Runs the `mosculp` binary in a fresh temporary folder (the ripgrep habit: every CLI test
//! starts from an empty directory and reads back what the command wrote).

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// A fresh temporary folder to run `mosculp` in; removed when dropped.
pub struct TestDir {
    dir: tempfile::TempDir,
}

/// What one run of `mosculp` did.
#[derive(Debug)]
pub struct Run {
    /// The exit code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output, lossily decoded.
    pub stdout: String,
    /// Standard error, lossily decoded.
    pub stderr: String,
}

impl Run {
    /// Asserts the run exited with code 0, showing its output otherwise.
    #[track_caller]
    pub fn assert_success(&self) -> &Self {
        assert_eq!(
            self.code,
            Some(0),
            "mosculp failed\n--- stdout\n{}\n--- stderr\n{}",
            self.stdout,
            self.stderr
        );
        self
    }
}

impl TestDir {
    /// A new empty folder.
    pub fn new() -> TestDir {
        TestDir {
            dir: tempfile::tempdir().expect("temporary folder"),
        }
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        self.dir.path()
    }

    /// A path inside the folder.
    pub fn join(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// Runs `mosculp ARGS` with its standard output a pipe whose reader has already gone, as
    /// `mosculp ... | head -1` is once `head` has its line: every write to it fails.
    pub fn run_into_closed_pipe(&self, args: &[&str]) -> Run {
        let mut child = Command::new(env!("CARGO_BIN_EXE_mosculp"))
            .args(args)
            .current_dir(self.dir.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("mosculp runs");
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("mosculp ends");
        Run {
            code: out.status.code(),
            stdout: String::new(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }

    /// Runs `mosculp ARGS` with the folder as its working directory.
    pub fn run(&self, args: &[&str]) -> Run {
        let out: Output = Command::new(env!("CARGO_BIN_EXE_mosculp"))
            .args(args)
            .current_dir(self.dir.path())
            .output()
            .expect("mosculp runs");
        Run {
            code: out.status.code(),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }
}

impl Default for TestDir {
    fn default() -> Self {
        TestDir::new()
    }
}
