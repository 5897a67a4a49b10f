//! The preview picture that `sculpt`, `volumes` and `print` write beside their output
//! ([`mosculp::pipeline::write_preview`]). A preview is a courtesy: when it cannot be made
//! (no graphics adapter, a build without the `render` feature, a name that would overwrite an
//! input) the command still succeeds, with a warning on standard error.

use std::path::{Path, PathBuf};

use mosculp::mesh::Scene;
use mosculp::pipeline::{write_preview, PreviewOptions};

use super::args::PreviewArgs;

/// Renders `scene` beside `output` unless `args.no_preview`; returns the path when a preview
/// was written. Failures are warnings on standard error, never errors.
pub fn write_beside(
    output: &Path,
    inputs: &[&Path],
    scene: &Scene,
    args: &PreviewArgs,
) -> Option<PathBuf> {
    if args.no_preview {
        return None;
    }
    let options = PreviewOptions {
        size: args.preview_size,
    };
    match write_preview(scene, output, inputs, &options) {
        Ok(path) => path,
        Err(e) => {
            eprintln!("warning: no preview picture: {:#}", anyhow::Error::from(e));
            None
        }
    }
}
