//! Property tests of the geometry and file invariants (issue 4): random skeletons, poses and
//! meshes, at least 256 cases each. Failures that proptest shrinks are kept in
//! `proptests/regressions/` and replayed first on every run.

mod boolean_props;
#[path = "../tests/common/mod.rs"]
mod common;
mod fab_props;
mod generators;
mod roundtrip_props;
mod sculpt_props;
mod volumes;

use proptest::test_runner::{Config, FileFailurePersistence};

/// 256 cases (`MOSCULP_PROPTEST_CASES` overrides, for quick local runs; CI leaves it unset),
/// regressions kept beside these files.
pub fn config() -> Config {
    Config {
        cases: std::env::var("MOSCULP_PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(256),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/proptests/regressions/regressions.txt"
        )))),
        ..Config::default()
    }
}
