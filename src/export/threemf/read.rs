//! The 3MF reader's package level: the zip archive, the start part its relationships name,
//! and the model part handed to `model.rs`.

use std::io::{Cursor, Read};
use std::path::{Path, PathBuf};

use quick_xml::events::Event;

use super::model::parse_model;
use super::names::{MODEL_PART, MODEL_REL_TYPE};
use super::xml_attrs::line_of;
use crate::export::ExportError;
use crate::mesh::Mesh;

/// Reads a 3MF file into one mesh in **millimetres** (converted from the model's unit): every
/// build item's object, with component and item transforms applied, of the object types
/// "model" and "solidsupport" ("support", "surface" and "other" objects are skipped). A
/// transform that mirrors has its triangles' winding reversed, as the specification asks.
///
/// Colours come from `<m:colorgroup>` and `<basematerials>` (display colour) properties,
/// per triangle corner, converted from sRGB to linear; each vertex keeps the file's topology
/// and takes the mean of the colours its corners are given (exact for files coloured per
/// vertex, as [`super::write_3mf`] writes them). Vertices of a coloured file that no property
/// reaches get [`crate::export::DEFAULT_PART_COLOUR`]. Other property kinds (textures, composites) are
/// ignored.
///
/// # Errors
/// [`ExportError::Io`] if the file cannot be read; [`ExportError::Malformed`] if it is not a
/// zip archive or has no 3D model part; [`ExportError::Parse`] naming the part and line for
/// malformed XML, attributes, references to undefined resources, indices out of range, or
/// references into other model parts (production extension), which are not supported.
pub fn read_3mf(path: &Path) -> Result<Mesh, ExportError> {
    let bytes = std::fs::read(path).map_err(|e| ExportError::io(path, e))?;
    let mut zip = zip::ZipArchive::new(Cursor::new(bytes)).map_err(|e| {
        ExportError::malformed(path, "zip archive", format!("not a 3MF (zip) file: {e}"))
    })?;
    let part = start_part(&mut zip, path)?;
    let xml = read_entry(&mut zip, &part, path)?.ok_or_else(|| {
        ExportError::malformed(
            path,
            part.clone(),
            "the 3D model part named by the package is missing",
        )
    })?;
    let label = PathBuf::from(format!("{}/{}", path.display(), part));
    let model = parse_model(&String::from_utf8_lossy(&xml), &label)?;
    model.flatten(&label)
}

/// Finds the StartPart relationship's target, or the conventional name when the package has
/// no relationships part.
fn start_part(
    zip: &mut zip::ZipArchive<Cursor<Vec<u8>>>,
    path: &Path,
) -> Result<String, ExportError> {
    if let Some(rels) = read_entry(zip, "_rels/.rels", path)? {
        let text = String::from_utf8_lossy(&rels);
        let mut reader = quick_xml::Reader::from_str(&text);
        loop {
            match reader.read_event() {
                Ok(Event::Empty(e) | Event::Start(e))
                    if e.local_name().as_ref() == b"Relationship" =>
                {
                    let mut target = None;
                    let mut is_model = false;
                    for a in e.attributes().flatten() {
                        let v = a
                            .unescape_value()
                            .map(|v| v.into_owned())
                            .unwrap_or_default();
                        match a.key.as_ref() {
                            b"Target" => target = Some(v),
                            b"Type" => is_model = v == MODEL_REL_TYPE,
                            _ => {}
                        }
                    }
                    if let (true, Some(t)) = (is_model, target) {
                        return Ok(t.trim_start_matches('/').to_owned());
                    }
                }
                Ok(Event::Eof) => break,
                Ok(_) => {}
                Err(e) => {
                    let line = line_of(&text, reader.error_position());
                    let p = PathBuf::from(format!("{}/_rels/.rels", path.display()));
                    return Err(ExportError::parse(&p, line, e.to_string()));
                }
            }
        }
    }
    if zip.index_for_name(MODEL_PART).is_some() || find_ci(zip, MODEL_PART).is_some() {
        return Ok(MODEL_PART.to_owned());
    }
    Err(ExportError::malformed(
        path,
        "package",
        "no 3D model part (_rels/.rels names none and 3D/3dmodel.model is missing)",
    ))
}

/// Index of an entry by case-insensitive name (OPC part names are case-insensitive).
fn find_ci(zip: &zip::ZipArchive<Cursor<Vec<u8>>>, name: &str) -> Option<usize> {
    (0..zip.len()).find(|&i| {
        zip.name_for_index(i)
            .is_some_and(|n| n.eq_ignore_ascii_case(name))
    })
}

/// How many times its packed size an entry may unpack to: deflate reaches about 1000:1 on
/// repeated bytes, so a 1 MB file could unpack to a gigabyte; model XML packs about 5:1.
const MAX_UNPACK_RATIO: u64 = 100;
/// Bytes an entry may always unpack to, whatever its packed size (64 MiB).
const MIN_UNPACK_LIMIT: u64 = 64 << 20;

/// An entry's bytes, unpacked (at most [`MAX_UNPACK_RATIO`] times its packed size, or
/// [`MIN_UNPACK_LIMIT`]); `None` when the archive has no entry of that name.
fn read_entry(
    zip: &mut zip::ZipArchive<Cursor<Vec<u8>>>,
    name: &str,
    path: &Path,
) -> Result<Option<Vec<u8>>, ExportError> {
    let Some(i) = zip.index_for_name(name).or_else(|| find_ci(zip, name)) else {
        return Ok(None);
    };
    let mut entry = zip
        .by_index(i)
        .map_err(|e| ExportError::malformed(path, name.to_owned(), e.to_string()))?;
    let limit = MIN_UNPACK_LIMIT.max(entry.compressed_size().saturating_mul(MAX_UNPACK_RATIO));
    let mut data = Vec::new();
    (&mut entry)
        .take(limit.saturating_add(1))
        .read_to_end(&mut data)
        .map_err(|e| {
            ExportError::malformed(path, name.to_owned(), format!("cannot unpack: {e}"))
        })?;
    if data.len() as u64 > limit {
        return Err(ExportError::malformed(
            path,
            name.to_owned(),
            format!(
                "unpacks to more than {limit} bytes from {} packed: refused (a zip bomb?)",
                entry.compressed_size()
            ),
        ));
    }
    Ok(Some(data))
}
