//! The 3MF writer: a checked solid in millimetres into a package of three parts, the model
//! part written in parallel chunks (see the module docs of `threemf`).

use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::{Cursor, Write};
use std::path::Path;

use quick_xml::events::{BytesDecl, BytesStart, BytesText, Event};
use quick_xml::writer::Writer;
use rayon::prelude::*;

use super::names::{CORE_NS, MATERIAL_NS, MODEL_PART, MODEL_REL_TYPE, MOSCULP_NS};
use crate::export::atomic::write_encoded_to;
use crate::export::srgb::hex_from_linear;
use crate::export::validate::check_mesh;
use crate::export::{write_atomic, ExportError};
use crate::mesh::{Mesh, SolidMm};

/// Descriptive metadata of a 3MF file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ThreeMfMetadata {
    /// Document title (core metadata `Title`); omitted when empty.
    pub title: String,
    /// The motion the solid was made from (vendor metadata `mosculp:source`); omitted when
    /// empty.
    pub source: String,
    /// Free text (core metadata `Description`); omitted when empty.
    pub description: String,
}

/// Writes `solid` (a checked solid in **millimetres**, as a print job's is) as a 3MF file to
/// `path`, atomically: one object of type "model", one build item, vertex colours (if any)
/// as a colour group in sRGB.
///
/// 3MF requires a model object to be a closed, consistently oriented, edge-manifold surface:
/// the type says it is one ([`SolidMm`] is made only from a checked [`crate::mesh::Solid`]).
/// Colours are quantised to 8-bit sRGB (alpha kept when below 1); vertices sharing a
/// quantised colour share a group entry.
///
/// # Errors
/// [`ExportError::InvalidInput`] for non-finite colours; [`ExportError::Io`] if the file
/// cannot be written.
pub fn write_3mf(solid: &SolidMm, path: &Path, meta: &ThreeMfMetadata) -> Result<(), ExportError> {
    let bytes = encode(solid.mesh(), meta, path)?;
    write_atomic(path, |w| w.write_all(&bytes))
}

/// [`write_3mf`] to any writer (errors name the file `<stream>`).
///
/// # Errors
/// As [`write_3mf`].
pub fn write_3mf_to(
    solid: &SolidMm,
    w: impl Write,
    meta: &ThreeMfMetadata,
) -> Result<(), ExportError> {
    write_encoded_to(w, |label| encode(solid.mesh(), meta, label))
}

fn encode(mesh: &Mesh, meta: &ThreeMfMetadata, path: &Path) -> Result<Vec<u8>, ExportError> {
    check_mesh(mesh, path, "mesh")?;
    let internal = |e: std::io::Error| ExportError::Internal {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let model = model_xml(mesh, meta).map_err(internal)?;

    let content_types = concat!(
        r#"<?xml version="1.0" encoding="UTF-8"?>"#,
        "\n",
        r#"<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">"#,
        "\n",
        r#" <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>"#,
        "\n",
        r#" <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>"#,
        "\n",
        "</Types>\n"
    );
    let rels = format!(
        concat!(
            r#"<?xml version="1.0" encoding="UTF-8"?>"#,
            "\n",
            r#"<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">"#,
            "\n",
            r#" <Relationship Target="/{}" Id="rel0" Type="{}"/>"#,
            "\n",
            "</Relationships>\n"
        ),
        MODEL_PART, MODEL_REL_TYPE
    );

    let zip_err = |e: zip::result::ZipError| ExportError::Internal {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    // Fixed timestamps (the zip default, 1980-01-01) keep the output deterministic.
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        // Level 3: on a million-triangle model about three times faster than the default
        // level 6, for a file 5% larger (level 1 is faster still but twice the size).
        .compression_level(Some(3))
        .large_file(model.len() >= u32::MAX as usize);
    for (name, data) in [
        ("[Content_Types].xml", content_types.as_bytes()),
        ("_rels/.rels", rels.as_bytes()),
        (MODEL_PART, &model[..]),
    ] {
        zip.start_file(name, options).map_err(zip_err)?;
        zip.write_all(data).map_err(internal)?;
    }
    Ok(zip.finish().map_err(zip_err)?.into_inner())
}

fn model_xml(mesh: &Mesh, meta: &ThreeMfMetadata) -> std::io::Result<Vec<u8>> {
    // Colour group: each vertex's quantised colour, deduplicated in first-use order.
    let (group, vertex_pindex): (Vec<String>, Vec<u32>) = match &mesh.colours {
        Some(colours) => {
            let mut group = Vec::new();
            let mut seen: HashMap<String, u32> = HashMap::new();
            let idx = colours
                .iter()
                .map(|c| {
                    let hex = hex_from_linear(*c);
                    *seen.entry(hex.clone()).or_insert_with(|| {
                        group.push(hex);
                        (group.len() - 1) as u32
                    })
                })
                .collect();
            (group, idx)
        }
        None => (Vec::new(), Vec::new()),
    };
    let coloured = !group.is_empty();
    let (group_id, object_id) = if coloured { ("1", "2") } else { ("", "1") };

    let mut w = Writer::new_with_indent(Vec::new(), b' ', 1);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut model = BytesStart::new("model");
    model.push_attribute(("unit", "millimeter"));
    model.push_attribute(("xml:lang", "en-US"));
    model.push_attribute(("xmlns", CORE_NS));
    if coloured {
        model.push_attribute(("xmlns:m", MATERIAL_NS));
    }
    model.push_attribute(("xmlns:mosculp", MOSCULP_NS));
    w.write_event(Event::Start(model.borrow()))?;

    let application = format!("mosculp {}", env!("CARGO_PKG_VERSION"));
    for (name, value) in [
        ("Title", meta.title.as_str()),
        ("Application", application.as_str()),
        ("Description", meta.description.as_str()),
        ("mosculp:source", meta.source.as_str()),
    ] {
        if !value.is_empty() {
            w.create_element("metadata")
                .with_attribute(("name", name))
                .write_text_content(BytesText::new(value))?;
        }
    }

    w.create_element("resources").write_inner_content(|w| {
        if coloured {
            w.create_element("m:colorgroup")
                .with_attribute(("id", group_id))
                .write_inner_content(|w| {
                    for hex in &group {
                        w.create_element("m:color")
                            .with_attribute(("color", hex.as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
        }
        let mut object = w
            .create_element("object")
            .with_attribute(("id", object_id))
            .with_attribute(("type", "model"));
        let default_pindex;
        if coloured {
            // The object-level default: the colour of the first triangle's first corner.
            default_pindex = vertex_pindex[mesh.triangles[0][0] as usize].to_string();
            object = object
                .with_attribute(("pid", group_id))
                .with_attribute(("pindex", default_pindex.as_str()));
        }
        if !meta.title.is_empty() {
            object = object.with_attribute(("name", meta.title.as_str()));
        }
        object.write_inner_content(|w| {
            w.create_element("mesh").write_inner_content(|w| {
                // The bulk of the file: formatted in parallel chunks, written in order.
                w.create_element("vertices").write_inner_content(|w| {
                    for chunk in vertex_lines(mesh) {
                        w.get_mut().write_all(chunk.as_bytes())?;
                    }
                    Ok(())
                })?;
                w.create_element("triangles").write_inner_content(|w| {
                    for chunk in triangle_lines(mesh, coloured.then_some(&vertex_pindex[..])) {
                        w.get_mut().write_all(chunk.as_bytes())?;
                    }
                    Ok(())
                })?;
                Ok(())
            })?;
            Ok(())
        })?;
        Ok(())
    })?;
    w.create_element("build").write_inner_content(|w| {
        w.create_element("item")
            .with_attribute(("objectid", object_id))
            .write_empty()?;
        Ok(())
    })?;
    w.write_event(Event::End(quick_xml::events::BytesEnd::new("model")))?;
    let mut out = w.into_inner();
    out.push(b'\n');
    Ok(out)
}

/// Vertices per chunk of XML formatted in parallel.
const CHUNK: usize = 8192;

/// `<vertex>` elements, one per line, in chunks. Coordinates are written as the shortest
/// decimal that reads back to the same `f64`, so a round trip is exact. (Numbers need no XML
/// escaping, so these lines are formatted directly rather than through `quick-xml`.)
fn vertex_lines(mesh: &Mesh) -> Vec<String> {
    mesh.positions
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut s = String::with_capacity(chunk.len() * 72);
            for p in chunk {
                let _ = write!(s, "\n<vertex x=\"{}\" y=\"{}\" z=\"{}\"/>", p.x, p.y, p.z);
            }
            s
        })
        .collect()
}

/// `<triangle>` elements, one per line, in chunks; with `pindex` (the colour-group index of
/// each vertex) the corners' properties: `p1` alone when all three agree (unspecified `p2`
/// and `p3` mean "p1 for the whole triangle"), else `p1`, `p2`, `p3`.
fn triangle_lines(mesh: &Mesh, pindex: Option<&[u32]>) -> Vec<String> {
    mesh.triangles
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut s = String::with_capacity(chunk.len() * 64);
            for &[a, b, c] in chunk {
                let _ = write!(s, "\n<triangle v1=\"{a}\" v2=\"{b}\" v3=\"{c}\"");
                if let Some(pi) = pindex {
                    let p = [a, b, c].map(|i| pi[i as usize]);
                    if p[1] == p[0] && p[2] == p[0] {
                        let _ = write!(s, " p1=\"{}\"", p[0]);
                    } else {
                        let _ = write!(s, " p1=\"{}\" p2=\"{}\" p3=\"{}\"", p[0], p[1], p[2]);
                    }
                }
                s.push_str("/>");
            }
            s
        })
        .collect()
}
