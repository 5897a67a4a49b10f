//! File formats: binary STL, 3MF core + materials (colour), glTF 2.0 binary (GLB), OBJ; and
//! readers for all of them, so a user can bring any of these to `mosculp print` and tests can
//! read outputs back.
//!
//! Every writer writes atomically ([`write_atomic`]): a reader of the destination sees either
//! the old file or the complete new one, never a part. Each writer comes as `write_x(..,
//! path)` and `write_x_to(.., writer)`.
//!
//! Units and axes at the edges:
//! - STL and OBJ carry no unit: the writers write coordinates as given (print jobs are in
//!   millimetres), the readers return them as stored.
//! - 3MF is written and read in millimetres ([`write_3mf`] takes a checked solid in
//!   millimetres, a [`crate::mesh::SolidMm`]; [`read_3mf`] converts the file's unit to
//!   millimetres and returns any mesh, solid or not, for `mosculp check` to report on).
//! - glTF is Y-up metres; the library is Z-up metres: world `(x, y, z)` is glTF
//!   `(x, z, -y)`, a proper rotation, so winding and outward normals survive.
//! - [`read_mesh_file`] returns a [`Scene`] in world metres, Z-up, taking unitless STL/OBJ
//!   files to be millimetres (see [`ReadOptions`]).
//!
//! Colours are linear RGBA inside the library; 3MF and OBJ store sRGB, glTF stores linear.
//!
//! This module imports only [`crate::mesh`] (and [`crate::units`], below it).

mod atomic;
mod glb;
mod glb_buffers;
mod glb_instances;
mod instance_count;
mod obj;
mod srgb;
mod stl;
mod threemf;
mod validate;

use std::path::{Path, PathBuf};

use crate::mesh::{Part, Rgba, Scene};
use crate::units;

pub use atomic::{ensure_not_input, write_atomic};
pub use glb::{read_glb, read_glb_with_metadata, write_glb, write_glb_to, GlbMetadata};
pub use obj::{read_obj, write_obj, write_obj_to};
pub use stl::{read_stl, write_stl, write_stl_to};
pub use threemf::{read_3mf, write_3mf, write_3mf_to, ThreeMfMetadata};

/// Colour given to parts read from files that carry none (a light grey, linear RGBA).
pub const DEFAULT_PART_COLOUR: Rgba = [0.8, 0.8, 0.8, 1.0];

/// Everything that can go wrong reading or writing a mesh file. Every variant names the file;
/// parse errors name the line (text formats) or the place (byte offset, zip entry, glTF
/// primitive).
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    /// The operating system failed to read, write, sync or rename the file.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// A text file (ASCII STL, OBJ, 3MF XML part) is malformed at a line (bad input).
    #[error("{}: line {line}: {message}", path.display())]
    Parse {
        /// The file (for 3MF, the archive and the part, as `file.3mf/3D/3dmodel.model`).
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong there.
        message: String,
    },
    /// A file is malformed at a place that is not a text line (bad input): a byte offset of a
    /// binary STL, an entry of a zip archive, a glTF primitive.
    #[error("{}: {place}: {message}", path.display())]
    Malformed {
        /// The file.
        path: PathBuf,
        /// Where in the file (`"triangle 12 (byte 684)"`, `"mesh 0 primitive 1"`).
        place: String,
        /// What is wrong there.
        message: String,
    },
    /// The mesh or scene handed to a writer cannot be written in that format (bad input from
    /// the caller): non-finite coordinates, indices out of range, an empty scene.
    #[error("{}: cannot write: {message}", path.display())]
    InvalidInput {
        /// The destination.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// The output path is one of the inputs; inputs are never overwritten.
    #[error("{}: refusing to overwrite the input file {}", output.display(), input.display())]
    WouldOverwriteInput {
        /// The output asked for.
        output: PathBuf,
        /// The input it resolves to.
        input: PathBuf,
    },
    /// The file's extension names no format this module reads.
    #[error("{}: unsupported mesh format (expected .stl, .obj, .3mf, .glb or .gltf)", path.display())]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
    },
    /// A bug in this module (an encoder refused data it was built to accept).
    #[error("{}: internal error: {message}", path.display())]
    Internal {
        /// The file being written.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

impl ExportError {
    /// An [`ExportError::Io`] for `path`.
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }

    /// An [`ExportError::InvalidInput`] for `path`.
    pub(crate) fn invalid(path: &Path, message: impl Into<String>) -> Self {
        Self::InvalidInput {
            path: path.to_path_buf(),
            message: message.into(),
        }
    }

    /// An [`ExportError::Malformed`] for `path`.
    pub(crate) fn malformed(
        path: &Path,
        place: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Self::Malformed {
            path: path.to_path_buf(),
            place: place.into(),
            message: message.into(),
        }
    }

    /// An [`ExportError::Parse`] for `path`.
    pub(crate) fn parse(path: &Path, line: usize, message: impl Into<String>) -> Self {
        Self::Parse {
            path: path.to_path_buf(),
            line,
            message: message.into(),
        }
    }
}

/// The label used as the "file" in errors of the `write_x_to` functions, which see no path.
pub(crate) const STREAM_LABEL: &str = "<stream>";

/// How [`read_mesh_file_with`] interprets files.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadOptions {
    /// Length of one file unit in metres for formats that carry no unit (STL, OBJ).
    /// Default `0.001`: such files are, by the custom of 3D printing, in millimetres.
    pub unitless_unit_m: f64,
}

impl Default for ReadOptions {
    fn default() -> Self {
        Self {
            unitless_unit_m: units::mm_to_m(1.0),
        }
    }
}

/// Reads a mesh file of any supported format (by extension, case-insensitive: `.stl`, `.obj`,
/// `.3mf`, `.glb`, `.gltf`) into a scene in world metres, Z-up, with
/// [`ReadOptions::default`] (unitless files are millimetres).
///
/// STL, OBJ and 3MF give one part named after the file stem, coloured
/// [`DEFAULT_PART_COLOUR`] (vertex colours kept where the file has them); glTF gives one part
/// per mesh node.
///
/// # Errors
/// [`ExportError::UnsupportedFormat`] for another extension; otherwise the errors of the
/// format's reader.
pub fn read_mesh_file(path: &Path) -> Result<Scene, ExportError> {
    read_mesh_file_with(path, &ReadOptions::default())
}

/// [`read_mesh_file`] with explicit [`ReadOptions`].
///
/// # Errors
/// As [`read_mesh_file`]; also [`ExportError::InvalidInput`] when
/// `options.unitless_unit_m` is not a finite positive number.
pub fn read_mesh_file_with(path: &Path, options: &ReadOptions) -> Result<Scene, ExportError> {
    if !units::is_positive_finite(options.unitless_unit_m) {
        return Err(ExportError::invalid(
            path,
            format!(
                "unit length must be a positive number of metres, not {}",
                options.unitless_unit_m
            ),
        ));
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let (mut mesh, scale) = match ext.as_str() {
        "glb" | "gltf" => return read_glb(path),
        "stl" => (read_stl(path)?, options.unitless_unit_m),
        "obj" => (read_obj(path)?, options.unitless_unit_m),
        "3mf" => (read_3mf(path)?, units::mm_to_m(1.0)),
        _ => {
            return Err(ExportError::UnsupportedFormat {
                path: path.to_path_buf(),
            })
        }
    };
    mesh.scale(scale);
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "part".to_owned());
    Ok(Scene {
        parts: vec![Part {
            name,
            mesh,
            colour: DEFAULT_PART_COLOUR,
            role: Default::default(),
        }],
    })
}
