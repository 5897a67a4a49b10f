//! Motion-capture inputs of the tests: the hand-written BVH fixtures in `tests/data/bvh`,
//! and the real CMU clips of Debian's `assimp-testmodels` (01_01, 01_03, Boxing_Toes).
//!
//! A missing clip skips the test with a printed notice; with `MOSCULP_REQUIRE_CLIENTS=1`
//! (as CI sets it) it fails instead.

use std::path::{Path, PathBuf};

use mosculp::motion::{read_bvh, Motion};

use super::clients::clients_required;

/// Where `assimp-testmodels` installs the CMU clips.
pub const CMU_DIR: &str = "/usr/share/assimp/models/BVH";

/// A hand-written fixture of `tests/data/bvh`.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/bvh")
        .join(name)
}

/// The CMU clip `name` (`"01_01.bvh"`), or `None` with a notice when it is not installed
/// (a failure instead under `MOSCULP_REQUIRE_CLIENTS=1`).
pub fn cmu_path(name: &str) -> Option<PathBuf> {
    let path = Path::new(CMU_DIR).join(name);
    if path.exists() {
        return Some(path);
    }
    assert!(
        !clients_required(),
        "{} missing and MOSCULP_REQUIRE_CLIENTS=1 (apt-get install assimp-testmodels)",
        path.display()
    );
    eprintln!(
        "SKIPPED: {} is missing (apt-get install assimp-testmodels)",
        path.display()
    );
    None
}

/// The CMU clip `name`, read, or `None` as for [`cmu_path`].
pub fn cmu_motion(name: &str) -> Option<Motion> {
    cmu_path(name).map(|p| read_bvh(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
}
