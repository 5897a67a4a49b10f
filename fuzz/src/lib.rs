//! The fuzzing harness of mosculp's readers: libFuzzer (through `libfuzzer-sys`, on stable
//! Rust with SanitizerCoverage passes; see `fuzz/run.sh`) drives one binary per reader in
//! `fuzz_targets/`, each a one-line call of [`fuzz_one`].
//!
//! What counts as a finding, for one input under 1 MB:
//! - a panic (libFuzzer sees the abort and keeps the input as `crash-*`);
//! - a run over one second (`-timeout=1`: kept as `timeout-*`);
//! - an allocation that would take the memory held by the reader over 1 GiB: the
//!   [`counting_alloc::CountingAllocator`] aborts with a message instead of allocating (kept as
//!   `crash-*`); libFuzzer's own `-malloc_limit_mb` needs a sanitizer's allocator hooks,
//!   which a stable build has not.
//!
//! A finding is fixed in the reader and its input committed under `fuzz/regressions/<target>/`,
//! which `tests/fuzz_regressions.rs` replays in the ordinary test suite.

#![warn(missing_docs)]

pub mod counting_alloc;
pub mod targets;

#[global_allocator]
static ALLOCATOR: counting_alloc::CountingAllocator = counting_alloc::CountingAllocator;

/// The largest input a target reads, in bytes (1 MiB; longer inputs are skipped, so the
/// limits hold for inputs under 1 MB as asked).
pub const MAX_INPUT_BYTES: usize = 1 << 20;

/// One fuzz input through the reader of `target` (one of [`targets::TARGETS`]). Errors are
/// the reader refusing bad input, which is fine; a panic propagates to libFuzzer.
pub fn fuzz_one(target: &str, data: &[u8]) {
    if data.len() > MAX_INPUT_BYTES {
        return;
    }
    let _ = targets::read_input(target, data, "fuzz-input");
}
