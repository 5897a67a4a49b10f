//! The fuzzing findings stay fixed: every input under `fuzz/regressions/TARGET/` (a panic, a
//! hang or a huge allocation that `fuzz/run.sh` once found in that reader) is read again
//! through the same entry the fuzz target calls (`fuzz/src/targets.rs`), under the same
//! 1 GiB allocation limit (`fuzz/src/counting_alloc.rs`). Each must now be read or refused
//! with an error that names the file; a panic or an abort fails the test. The seeds of
//! `fuzz/seeds/` are replayed the same way (each is a valid file but for a few, and none may
//! panic either).

use std::path::{Path, PathBuf};

#[path = "../fuzz/src/counting_alloc.rs"]
mod counting_alloc;
#[path = "../fuzz/src/targets.rs"]
mod targets;

#[global_allocator]
static ALLOCATOR: counting_alloc::CountingAllocator = counting_alloc::CountingAllocator;

/// The files of `fuzz/FOLDER/TARGET/`, sorted, for every target that has such a folder.
fn inputs(folder: &str) -> Vec<(&'static str, PathBuf)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz")
        .join(folder);
    let mut found = Vec::new();
    for target in targets::TARGETS {
        let Ok(entries) = std::fs::read_dir(root.join(target)) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries
            .map(|e| e.expect("list the corpus folder").path())
            .filter(|p| p.is_file())
            .collect();
        files.sort();
        found.extend(files.into_iter().map(|p| (target, p)));
    }
    found
}

/// Reads each input; an error must name the file it was given (its message names the
/// file and the place, as every reader error does).
fn replay(folder: &str) -> usize {
    let all = inputs(folder);
    for (target, path) in &all {
        let data = std::fs::read(path).expect("read the committed input");
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("file name");
        let result = targets::read_input(target, &data, name);
        println!("{target} {}: {result:?}", path.display());
        match result {
            Ok(_) => {}
            Err(message) => assert!(
                message.contains(name),
                "{target} {}: the error does not name the file: {message}",
                path.display()
            ),
        }
    }
    all.len()
}

#[test]
fn fuzz_findings_are_read_or_refused_with_a_clear_error() {
    replay("regressions");
}

#[test]
fn fuzz_seeds_are_read_or_refused_with_a_clear_error() {
    assert!(
        replay("seeds") >= 7,
        "the hand-made seeds of fuzz/seeds/ are missing"
    );
}
