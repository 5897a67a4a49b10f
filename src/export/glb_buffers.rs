//! The glTF reader's checks of what the gltf crate would otherwise panic on.
//!
//! Accessor indices, before `gltf::Gltf::from_slice` validates the document: gltf-json
//! 1.4.1's validation indexes a primitive's POSITION accessor without a bounds check
//! (`mesh.rs`, `primitive_validate_hook`), so a file naming an accessor it does not have
//! panicked (found by fuzzing, `fuzz/regressions/glb`).
//!
//! Buffer URIs, before `gltf::import_buffers` reads them: that
//! function panics on a relative URI whose percent escapes do not decode to UTF-8 (gltf 1.4
//! unwraps the decoding), and reads whatever file a URI names to its end, so `/dev/zero`
//! would fill the memory and a named pipe would wait forever. A buffer's URI must be a data
//! URI or name a regular file.

use std::path::{Path, PathBuf};

use super::ExportError;

/// The bytes of `text` with each `%XX` (two hex digits) decoded, the rest as is: what gltf
/// (through the urlencoding crate) does to a relative URI before it reads the file.
fn percent_decode(text: &str) -> Vec<u8> {
    let b = text.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |k: usize| b.get(k).and_then(|&c| (c as char).to_digit(16));
        match (b[i], hex(i + 1), hex(i + 2)) {
            (b'%', Some(hi), Some(lo)) => {
                out.push((hi * 16 + lo) as u8);
                i += 3;
            }
            (c, _, _) => {
                out.push(c);
                i += 1;
            }
        }
    }
    out
}

/// The file a buffer URI names, as gltf resolves it against `base`; `None` for a data URI or
/// another scheme (which gltf reads without the file system, or refuses).
fn uri_file(uri: &str, base: &Path) -> Result<Option<PathBuf>, String> {
    if uri.contains(':') {
        let file = uri
            .strip_prefix("file://")
            .or_else(|| uri.strip_prefix("file:"));
        return Ok(file.map(PathBuf::from));
    }
    let decoded = String::from_utf8(percent_decode(uri))
        .map_err(|_| format!("URI {uri:?} does not decode to UTF-8 text"))?;
    Ok(Some(base.join(decoded)))
}

/// Refuses, naming the mesh and primitive, a primitive whose attributes, indices or morph
/// targets name an accessor the file does not have. `bytes` is the whole GLB or glTF file.
pub(super) fn check_accessor_indices(bytes: &[u8], path: &Path) -> Result<(), ExportError> {
    // Not validated: this check is what makes gltf's validation safe to run after it.
    let Ok(gltf) = gltf::Gltf::from_slice_without_validation(bytes) else {
        return Ok(()); // not parseable: left to `from_slice`'s own error
    };
    let root = gltf.as_json();
    let count = root.accessors.len();
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let targets = primitive.targets.iter().flatten();
            let named = primitive
                .attributes
                .values()
                .copied()
                .chain(primitive.indices)
                .chain(
                    targets
                        .flat_map(|t| [t.positions, t.normals, t.tangents])
                        .flatten(),
                );
            if let Some(bad) = named.into_iter().find(|i| i.value() >= count) {
                return Err(ExportError::malformed(
                    path,
                    format!("mesh {m}, primitive {p}"),
                    format!("names accessor {}, but the file has {count}", bad.value()),
                ));
            }
        }
    }
    Ok(())
}

/// Refuses, naming the buffer, a buffer whose URI does not decode or names something other
/// than a regular file; `base` is the folder relative URIs start from.
pub(super) fn check_buffer_uris(
    document: &gltf::Document,
    base: &Path,
    path: &Path,
) -> Result<(), ExportError> {
    for buffer in document.buffers() {
        let gltf::buffer::Source::Uri(uri) = buffer.source() else {
            continue;
        };
        let place = || format!("buffer {}", buffer.index());
        let file = uri_file(uri, base).map_err(|m| ExportError::malformed(path, place(), m))?;
        if let Some(file) = file {
            // A missing file is left to gltf's own error; only what exists and is not a
            // plain file is refused here.
            if file.exists() && !file.is_file() {
                return Err(ExportError::malformed(
                    path,
                    place(),
                    format!("URI {uri:?} names {}, which is not a file", file.display()),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_escapes_decode_as_gltf_decodes_them() {
        assert_eq!(percent_decode("a%20b%2"), b"a b%2");
        assert_eq!(percent_decode("%FF%zz"), b"\xFF%zz");
        assert!(uri_file("%FF", Path::new(".")).is_err());
        assert_eq!(
            uri_file("file:///dev/zero", Path::new(".")).unwrap(),
            Some(PathBuf::from("/dev/zero"))
        );
        assert_eq!(uri_file("data:,x", Path::new(".")).unwrap(), None);
    }
}
