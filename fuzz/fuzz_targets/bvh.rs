//! Fuzz target: the bvh reader (see `fuzz/src/targets.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| mosculp_fuzz::fuzz_one("bvh", data));
