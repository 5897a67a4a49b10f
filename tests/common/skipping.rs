//! Skipping a test whose outside client is missing, or failing it where clients are required
//! (`MOSCULP_REQUIRE_CLIENTS=1`, as CI sets it). Shared by the crate's integration tests
//! ([`super::clients`]) and the viewer's (`xr/tests/common/mod.rs` includes this file by
//! path), so that both say it the same way.

use std::io::Write;

/// Whether outside clients must be present (CI).
pub fn clients_required() -> bool {
    std::env::var("MOSCULP_REQUIRE_CLIENTS").as_deref() == Ok("1")
}

/// Panics with `"{why} and MOSCULP_REQUIRE_CLIENTS=1"` where clients are required; otherwise
/// prints `"SKIPPED: {why} ({how}set MOSCULP_REQUIRE_CLIENTS=1 to fail instead)"`. `how`,
/// where not empty, says what to run or install and ends in `"; "`.
#[track_caller]
pub fn skip_or_fail(why: &str, how: &str) {
    if clients_required() {
        panic!("{why} and MOSCULP_REQUIRE_CLIENTS=1");
    }
    // Straight to the process's stderr: the harness captures eprintln! of passing tests.
    let _ = writeln!(
        std::io::stderr(),
        "SKIPPED: {why} ({how}set MOSCULP_REQUIRE_CLIENTS=1 to fail instead)"
    );
}
