//! Files in fresh temporary folders.

use std::path::PathBuf;

use tempfile::TempDir;

/// The path `name` in a fresh temporary folder; the folder (removed when dropped) comes with
/// it, to be held for as long as the file is used.
pub fn file(name: &str) -> (TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    (dir, path)
}
