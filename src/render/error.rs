//! What can go wrong while rendering, and what to install where no graphics adapter is
//! found.

use std::path::PathBuf;

/// The packages that give a machine without a GPU a software Vulkan/GL driver (Debian names).
pub const SOFTWARE_DRIVER_PACKAGES: &str = "mesa-vulkan-drivers libegl-mesa0 libgl1-mesa-dri";

/// What can go wrong while rendering, split by who is at fault.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No graphics adapter (GPU or software driver) could be found on this machine.
    #[error(
        "no graphics adapter found ({detail}); on a machine without a GPU install Mesa's \
         software drivers, e.g. `apt-get install {SOFTWARE_DRIVER_PACKAGES}`"
    )]
    NoAdapter {
        /// What wgpu said.
        detail: String,
    },
    /// The adapter was found but would not give a device.
    #[error("the graphics adapter {adapter} refused to open a device: {detail}")]
    Device {
        /// Adapter name.
        adapter: String,
        /// What wgpu said.
        detail: String,
    },
    /// The scene has no triangles to look at.
    #[error("nothing to render: the scene has no triangles")]
    EmptyScene,
    /// A part's mesh is malformed (non-finite positions, indices out of range, colour count).
    #[error("part {part:?}: {detail}")]
    BadMesh {
        /// The part's name.
        part: String,
        /// What is wrong, and where (vertex or triangle index).
        detail: String,
    },
    /// An option or style value is out of range.
    #[error("bad render setting: {0}")]
    BadSetting(String),
    /// A text value (material, view, lights, floor...) could not be parsed.
    #[error("unknown {what} {input:?}; expected {expected}")]
    Parse {
        /// What was being parsed ("material", "view").
        what: &'static str,
        /// The text given.
        input: String,
        /// What would have been accepted.
        expected: String,
    },
    /// Reading the picture back from the device failed (a driver problem, not the input's).
    #[error("internal rendering error: {0}")]
    Internal(String),
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An image could not be encoded.
    #[error("cannot encode {path}: {source}")]
    Encode {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: image::ImageError,
    },
}
