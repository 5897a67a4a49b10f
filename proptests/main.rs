//! Property tests of the geometry and file invariants (issue 4): random skeletons, poses and
//! meshes, at least 256 cases each. Failures that proptest shrinks are kept in
//! `proptests/regressions/` and replayed first on every run.

mod generators;
mod roundtrip_props;
mod sculpt_props;
mod volumes;

use proptest::test_runner::{Config, FileFailurePersistence};

/// 256 cases, regressions kept beside these files.
pub fn config() -> Config {
    Config {
        cases: 256,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/proptests/regressions/regressions.txt"
        )))),
        ..Config::default()
    }
}
