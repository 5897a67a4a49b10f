//! Property tests of the geometry and file invariants (issue 4): random skeletons, poses and
//! meshes, at least 256 cases each. Failures that proptest shrinks are kept in
//! `proptests/regressions/` and replayed first on every run.
//!
//! - `sculpt_props`: the swept sculpture is a closed outward solid holding every limb;
//! - `fab_props`: `fab::prepare_with` of random small scenes, on every built-in profile, is
//!   one closed solid in the tray with the minimum wall (measured here by ray casts);
//! - `boolean_props`: vol(A u B) = vol(A) + vol(B) - vol(A n B) and the difference identities;
//! - `roundtrip_props`: BVH, STL, GLB and 3MF write/read round trips;
//! - `volumes`: keypose selection against an exhaustive search.
//!
//! Environment: `MOSCULP_PROPTEST_CASES` sets the case count (quick local runs; CI leaves it
//! unset), `MOSCULP_FAB_STRICT=1` makes the known `fab` bugs that `fab_props` tolerates fail.

mod boolean_props;
#[path = "../tests/common/mod.rs"]
mod common;
mod fab_props;
mod generators;
mod roundtrip_props;
mod sculpt_props;
mod volumes;

use proptest::test_runner::{Config, FileFailurePersistence};

/// 256 cases (or `MOSCULP_PROPTEST_CASES`), regressions kept beside these files.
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
