//! Eye pictures written as PNG: `TAG-left.png` and `TAG-right.png`.

use std::path::PathBuf;

use crate::error::XrError;

/// Writes `images` (left eye first) into `dir` as `{tag}-left.png` and `{tag}-right.png`,
/// adding each path to `out`.
pub(super) fn save_eyes(
    dir: &std::path::Path,
    tag: &str,
    images: &[mosculp::render::RgbaImage],
    out: &mut Vec<PathBuf>,
) -> Result<(), XrError> {
    std::fs::create_dir_all(dir).map_err(|e| XrError::Write {
        path: dir.to_path_buf(),
        detail: e.to_string(),
    })?;
    for (i, image) in images.iter().enumerate() {
        let eye = if i == 0 { "left" } else { "right" };
        let path = dir.join(format!("{tag}-{eye}.png"));
        image.save(&path).map_err(|e| XrError::Write {
            path: path.clone(),
            detail: e.to_string(),
        })?;
        out.push(path);
    }
    Ok(())
}
