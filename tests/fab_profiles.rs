//! Printer profiles read from files: the shipped files on disk match the embedded ones, and
//! a broken file's error names the file, the key and the line.

use mosculp::fab::{Profile, ProfileError};
use std::path::Path;

fn shipped(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("printer_profiles")
        .join(format!("{name}.toml"))
        .display()
        .to_string()
}

#[test]
fn the_shipped_files_load_from_disk_and_equal_the_builtins() {
    for name in Profile::builtin_names() {
        let from_disk = Profile::load(&shipped(name)).unwrap();
        assert_eq!(from_disk, Profile::builtin(name).unwrap(), "{name}");
    }
    let mut files: Vec<String> =
        std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("printer_profiles"))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
    files.sort();
    let mut names: Vec<String> = Profile::builtin_names()
        .iter()
        .map(|n| format!("{n}.toml"))
        .collect();
    names.sort();
    assert_eq!(files, names, "every shipped profile is embedded");
}

#[test]
fn a_broken_file_names_itself_the_key_and_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(shipped("prusa_mk4")).unwrap();
    let bad = text.replace(
        "tray_mm = [250.0, 210.0, 220.0]",
        "tray_mm = [250.0, 0.0, 220.0]",
    );
    assert_ne!(bad, text);
    let path = dir.path().join("broken.toml");
    std::fs::write(&path, &bad).unwrap();
    let err = Profile::load(path.to_str().unwrap()).unwrap_err();
    let line = bad.lines().position(|l| l.starts_with("tray_mm")).unwrap() + 1;
    let msg = err.to_string();
    assert!(
        matches!(err, ProfileError::Invalid { key: "tray_mm", .. }),
        "{msg}"
    );
    assert!(msg.contains(&format!("broken.toml:{line}")), "{msg}");
    assert!(msg.contains("tray_mm"), "{msg}");

    let unknown = text.replace(
        "needs_flat_base = true",
        "needs_flat_base = true\nbed_temp = 60",
    );
    std::fs::write(&path, unknown).unwrap();
    let msg = Profile::load(path.to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("broken.toml") && msg.contains("bed_temp"),
        "{msg}"
    );
}
