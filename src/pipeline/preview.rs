//! The preview picture written beside an output (`arms.glb` gets `arms.png`), in the
//! renderer's default style, and the scene of a print job to show in it.
//!
//! A preview is a courtesy: the caller decides what a failure means (the command line warns
//! and goes on). Without the `render` feature there is no renderer and no preview
//! (`Ok(None)`).

use std::path::{Path, PathBuf};

use crate::export::DEFAULT_PART_COLOUR;
use crate::mesh::{Mesh, Part, Scene};
use crate::units::MM_PER_M;

use super::PipelineError;

/// How a preview is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreviewOptions {
    /// Picture width and height, pixels. Default 1024 x 768.
    pub size: (u32, u32),
}

impl Default for PreviewOptions {
    fn default() -> Self {
        PreviewOptions { size: (1024, 768) }
    }
}

/// The preview's path for `output`: the same folder and stem, with `.png`.
pub fn preview_path(output: &Path) -> PathBuf {
    output.with_extension("png")
}

/// A print job's solid (millimetres) as a scene in metres, at its printed size in its vertex
/// colours, standing as it stands on the tray.
pub fn print_preview_scene(mesh_mm: &Mesh) -> Scene {
    let mut mesh = mesh_mm.clone();
    mesh.scale(1.0 / MM_PER_M);
    Scene {
        parts: vec![Part::new("print", mesh, DEFAULT_PART_COLOUR)],
    }
}

/// Renders `scene` to [`preview_path`]`(output)`; returns the path written, or `None` when
/// this build has no renderer.
///
/// # Errors
/// [`PipelineError::Export`] when the picture would overwrite `output` or one of `inputs`;
/// [`PipelineError::Preview`] when rendering or writing fails (no graphics adapter, I/O).
pub fn write_preview(
    scene: &Scene,
    output: &Path,
    inputs: &[&Path],
    options: &PreviewOptions,
) -> Result<Option<PathBuf>, PipelineError> {
    let path = preview_path(output);
    let mut not_overwritten = inputs.to_vec();
    not_overwritten.push(output);
    crate::export::ensure_not_input(&path, &not_overwritten)?;
    render_to(scene, &path, options)
}

#[cfg(feature = "render")]
fn render_to(
    scene: &Scene,
    path: &Path,
    options: &PreviewOptions,
) -> Result<Option<PathBuf>, PipelineError> {
    use crate::render::{render_with, write_png, RenderOptions, Style, View};
    let failed = |cause: crate::render::RenderError| PipelineError::Preview {
        path: path.to_path_buf(),
        cause: Box::new(cause),
    };
    let (w, h) = options.size;
    let image = render_with(
        scene,
        &View::default(),
        &Style::default(),
        &RenderOptions::with_size(w, h),
    )
    .map_err(failed)?;
    write_png(&image, path).map_err(failed)?;
    Ok(Some(path.to_path_buf()))
}

#[cfg(not(feature = "render"))]
fn render_to(_: &Scene, _: &Path, _: &PreviewOptions) -> Result<Option<PathBuf>, PipelineError> {
    Ok(None)
}
