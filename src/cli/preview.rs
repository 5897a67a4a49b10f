//! The preview picture that `sculpt`, `volumes` and `print` write beside their output:
//! `<output stem>.png`, in the renderer's default style. A preview is a courtesy: when it
//! cannot be made (no graphics adapter, a build without the `render` feature, a name that
//! would overwrite an input) the command still succeeds, with a warning on standard error.

use std::path::{Path, PathBuf};

use super::args::PreviewArgs;
use crate::mesh::{Mesh, Part, Scene};

/// The preview's path for `output`: the same folder and stem, with `.png`.
pub fn preview_path(output: &Path) -> PathBuf {
    output.with_extension("png")
}

/// Renders `scene` to [`preview_path`]`(output)` unless `args.no_preview`; returns the path
/// when a preview was written. Failures are warnings on standard error, never errors.
pub fn write_beside(
    output: &Path,
    inputs: &[&Path],
    scene: &Scene,
    args: &PreviewArgs,
) -> Option<PathBuf> {
    if args.no_preview {
        return None;
    }
    imp::write(&preview_path(output), output, inputs, scene, args)
}

/// [`write_beside`] for a print job's solid, in millimetres, shown at its printed size in
/// its vertex colours, standing as it stands on the tray.
pub fn write_beside_mm(
    output: &Path,
    inputs: &[&Path],
    mesh_mm: &Mesh,
    args: &PreviewArgs,
) -> Option<PathBuf> {
    if args.no_preview {
        return None;
    }
    let mut mesh = mesh_mm.clone();
    mesh.scale(0.001);
    let scene = Scene {
        parts: vec![Part {
            name: "print".to_owned(),
            mesh,
            color: crate::export::DEFAULT_PART_COLOR,
            role: Default::default(),
        }],
    };
    write_beside(output, inputs, &scene, args)
}

#[cfg(feature = "render")]
mod imp {
    use std::path::{Path, PathBuf};

    use anyhow::{Context, Result};

    use super::PreviewArgs;
    use crate::export::ensure_not_input;
    use crate::mesh::Scene;
    use crate::render::{render_with, write_png, RenderOptions, Style, View};

    pub fn write(
        path: &Path,
        output: &Path,
        inputs: &[&Path],
        scene: &Scene,
        args: &PreviewArgs,
    ) -> Option<PathBuf> {
        match try_write(path, output, inputs, scene, args) {
            Ok(()) => Some(path.to_path_buf()),
            Err(e) => {
                eprintln!("warning: no preview picture: {e:#}");
                None
            }
        }
    }

    fn try_write(
        path: &Path,
        output: &Path,
        inputs: &[&Path],
        scene: &Scene,
        args: &PreviewArgs,
    ) -> Result<()> {
        let mut not_overwritten = inputs.to_vec();
        not_overwritten.push(output);
        ensure_not_input(path, &not_overwritten)?;
        let (w, h) = args.preview_size;
        let image = render_with(
            scene,
            &View::default(),
            &Style::default(),
            &RenderOptions::with_size(w, h),
        )
        .with_context(|| format!("rendering {}", path.display()))?;
        write_png(&image, path)?;
        Ok(())
    }
}

#[cfg(not(feature = "render"))]
mod imp {
    use std::path::{Path, PathBuf};

    use super::PreviewArgs;
    use crate::mesh::Scene;

    /// Built without the `render` feature: no preview, silently.
    pub fn write(_: &Path, _: &Path, _: &[&Path], _: &Scene, _: &PreviewArgs) -> Option<PathBuf> {
        None
    }
}
