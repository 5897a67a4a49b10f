//! Fuzz target: the 3MF model XML, packaged by the harness (see `fuzz/src/targets.rs`).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| mosculp_fuzz::fuzz_one("threemf_model", data));
