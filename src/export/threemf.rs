//! 3MF: writer (core specification + materials and properties extension, for colour) built
//! with `zip` and `quick-xml`, and a reader of meshes, components, build items and colours.
//!
//! The written package has three parts: `[Content_Types].xml`, `_rels/.rels` (the StartPart
//! relationship) and `3D/3dmodel.model`. The model is in millimetres, has `xml:lang`, the
//! core metadata `Title`, `Application` and `Description`, and the source motion as the
//! vendor metadata `mosculp:source` (the core specification requires names outside its own
//! list to be namespace-qualified). Colour is one `<m:colorgroup>` of deduplicated sRGB
//! colours, referenced per vertex by each triangle's `p1`/`p2`/`p3` (one object `pid` /
//! `pindex` as the default the specification requires).

use std::borrow::Cow;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::{Cursor, Read, Write};
use std::path::{Path, PathBuf};

use nalgebra::{Matrix4, Point3};
use quick_xml::events::{BytesDecl, BytesStart, BytesText, Event};
use quick_xml::name::ResolveResult;
use quick_xml::writer::Writer;
use rayon::prelude::*;

use super::srgb::{hex_from_linear, linear_from_hex};
use super::validate::check_mesh;
use super::{write_atomic, ExportError, DEFAULT_PART_COLOR, STREAM_LABEL};
use crate::mesh::{Mesh, Rgba, SolidMm};
use crate::units::MM_PER_M;

const CORE_NS: &str = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02";
const MATERIAL_NS: &str = "http://schemas.microsoft.com/3dmanufacturing/material/2015/02";
const PRODUCTION_NS: &str = "http://schemas.microsoft.com/3dmanufacturing/production/2015/06";
/// Namespace of mosculp's vendor metadata.
const MOSCULP_NS: &str = "urn:mosculp:3mf:metadata:2025";
const MODEL_REL_TYPE: &str = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
const MODEL_PART: &str = "3D/3dmodel.model";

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
    mut w: impl Write,
    meta: &ThreeMfMetadata,
) -> Result<(), ExportError> {
    let label = Path::new(STREAM_LABEL);
    let bytes = encode(solid.mesh(), meta, label)?;
    w.write_all(&bytes)
        .and_then(|()| w.flush())
        .map_err(|e| ExportError::io(label, e))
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
    let (group, vertex_pindex): (Vec<String>, Vec<u32>) = match &mesh.colors {
        Some(colors) => {
            let mut group = Vec::new();
            let mut seen: HashMap<String, u32> = HashMap::new();
            let idx = colors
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

/// Reads a 3MF file into one mesh in **millimetres** (converted from the model's unit): every
/// build item's object, with component and item transforms applied, of the object types
/// "model" and "solidsupport" ("support", "surface" and "other" objects are skipped). A
/// transform that mirrors has its triangles' winding reversed, as the specification asks.
///
/// Colours come from `<m:colorgroup>` and `<basematerials>` (display colour) properties,
/// per triangle corner, converted from sRGB to linear; each vertex keeps the file's topology
/// and takes the mean of the colours its corners are given (exact for files coloured per
/// vertex, as [`write_3mf`] writes them). Vertices of a coloured file that no property
/// reaches get [`DEFAULT_PART_COLOR`]. Other property kinds (textures, composites) are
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
    let mut data = Vec::new();
    entry.read_to_end(&mut data).map_err(|e| {
        ExportError::malformed(path, name.to_owned(), format!("cannot unpack: {e}"))
    })?;
    Ok(Some(data))
}

/// 1-based line of byte `pos` in `text`.
fn line_of(text: &str, pos: u64) -> usize {
    let pos = (pos as usize).min(text.len());
    text.as_bytes()[..pos]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// A property reference: group id and index.
type Prop = Option<(u32, u32)>;

#[derive(Debug)]
struct Triangle {
    v: [u32; 3],
    props: [Prop; 3],
}

#[derive(Debug)]
enum ObjectBody {
    Mesh {
        positions: Vec<Point3<f64>>,
        triangles: Vec<Triangle>,
    },
    Components(Vec<(u32, Matrix4<f64>)>),
}

#[derive(Debug)]
struct Object {
    printable: bool,
    body: ObjectBody,
}

/// An `<object>` whose end tag has not been read yet.
struct OpenObject {
    id: u32,
    printable: bool,
    /// Object-level default property group and index.
    pid: Option<u32>,
    pindex: Option<u32>,
    body: ObjectBody,
}

#[derive(Debug)]
struct Model {
    /// Millimetres per model unit.
    scale: f64,
    objects: HashMap<u32, Object>,
    groups: HashMap<u32, Vec<Rgba>>,
    items: Vec<(u32, Matrix4<f64>, usize)>,
}

/// The namespaces the reader distinguishes.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Ns {
    Core,
    Material,
    Other,
}

impl Ns {
    fn of(r: &ResolveResult) -> Self {
        match r {
            ResolveResult::Bound(n) if n.as_ref() == CORE_NS.as_bytes() => Ns::Core,
            ResolveResult::Bound(n) if n.as_ref() == MATERIAL_NS.as_bytes() => Ns::Material,
            _ => Ns::Other,
        }
    }
}

/// Parses the model part. `label` names the part in errors.
fn parse_model(text: &str, label: &Path) -> Result<Model, ExportError> {
    let mut reader = quick_xml::NsReader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut model = Model {
        scale: 1.0,
        objects: HashMap::new(),
        groups: HashMap::new(),
        items: Vec::new(),
    };
    let mut current: Option<OpenObject> = None;
    let mut group: Option<(u32, Vec<Rgba>)> = None;
    loop {
        let (ns, event) = match reader.read_resolved_event() {
            Ok((ns, event)) => (Ns::of(&ns), event),
            Err(e) => {
                return Err(ExportError::parse(
                    label,
                    line_of(text, reader.error_position()),
                    e.to_string(),
                ))
            }
        };
        // The end of the event just read: the line of a one-line tag.
        let pos = reader.buffer_position();
        let err = |m: String| ExportError::parse(label, line_of(text, pos), m);
        let ns_is = |which: Ns| ns == which;
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let empty = matches!(event, Event::Empty(_));
                let attrs = Attrs::read(e, &reader, &err)?;
                if attrs.has_production_path {
                    return Err(err(format!(
                        "<{}> refers to another model part (production extension p:path), which \
                         is not supported",
                        String::from_utf8_lossy(e.local_name().as_ref())
                    )));
                }
                match (
                    ns_is(Ns::Core),
                    ns_is(Ns::Material),
                    e.local_name().as_ref(),
                ) {
                    (true, _, b"model") => {
                        model.scale = match attrs.get("unit").unwrap_or("millimeter") {
                            // A thousandth of a millimetre (not the metre factor).
                            "micron" => 0.001,
                            "millimeter" => 1.0,
                            "centimeter" => 10.0,
                            "inch" => 25.4,
                            "foot" => 304.8,
                            "meter" => MM_PER_M,
                            u => return Err(err(format!("unknown unit {u:?}"))),
                        };
                    }
                    (true, _, b"object") => {
                        let id = attrs.id("id", &err)?;
                        let printable = matches!(
                            attrs.get("type").unwrap_or("model"),
                            "model" | "solidsupport"
                        );
                        let pid = attrs.opt_index("pid", &err)?;
                        let pindex = attrs.opt_index("pindex", &err)?;
                        let body = ObjectBody::Mesh {
                            positions: Vec::new(),
                            triangles: Vec::new(),
                        };
                        current = Some(OpenObject {
                            id,
                            printable,
                            pid,
                            pindex,
                            body,
                        });
                        if empty {
                            finish_object(&mut current, &mut model, &err)?;
                        }
                    }
                    (true, _, b"vertex") => {
                        if let Some(OpenObject {
                            body: ObjectBody::Mesh { positions, .. },
                            ..
                        }) = &mut current
                        {
                            positions.push(Point3::new(
                                attrs.num("x", &err)?,
                                attrs.num("y", &err)?,
                                attrs.num("z", &err)?,
                            ));
                        }
                    }
                    (true, _, b"triangle") => {
                        if let Some(OpenObject {
                            pid,
                            pindex,
                            body:
                                ObjectBody::Mesh {
                                    positions,
                                    triangles,
                                },
                            ..
                        }) = &mut current
                        {
                            let v = [
                                attrs.index("v1", &err)?,
                                attrs.index("v2", &err)?,
                                attrs.index("v3", &err)?,
                            ];
                            if let Some(bad) = v.iter().find(|&&i| i as usize >= positions.len()) {
                                return Err(err(format!(
                                    "triangle vertex {bad} is out of range ({} vertices)",
                                    positions.len()
                                )));
                            }
                            let tpid = attrs.opt_index("pid", &err)?.or(*pid);
                            let p1 = attrs.opt_index("p1", &err)?;
                            let p2 = attrs.opt_index("p2", &err)?;
                            let p3 = attrs.opt_index("p3", &err)?;
                            // p1 absent: the object's default; p2 or p3 absent: p1 throughout.
                            let props = match (tpid, p1) {
                                (Some(g), Some(a)) => match (p2, p3) {
                                    (Some(b), Some(c)) => {
                                        [Some((g, a)), Some((g, b)), Some((g, c))]
                                    }
                                    _ => [Some((g, a)); 3],
                                },
                                (Some(g), None) => [pindex.map(|i| (g, i)); 3],
                                (None, _) => [None; 3],
                            };
                            triangles.push(Triangle { v, props });
                        }
                    }
                    (true, _, b"components") => {
                        if let Some(OpenObject { body, .. }) = &mut current {
                            *body = ObjectBody::Components(Vec::new());
                        }
                    }
                    (true, _, b"component") => {
                        let id = attrs.id("objectid", &err)?;
                        if !model.objects.contains_key(&id) {
                            return Err(err(format!(
                                "component refers to object {id}, not defined before"
                            )));
                        }
                        let m = attrs.matrix(&err)?;
                        if let Some(OpenObject {
                            body: ObjectBody::Components(c),
                            ..
                        }) = &mut current
                        {
                            c.push((id, m));
                        }
                    }
                    (true, _, b"basematerials") | (_, true, b"colorgroup") => {
                        group = Some((attrs.id("id", &err)?, Vec::new()));
                    }
                    (true, _, b"base") | (_, true, b"color") => {
                        let key = if e.local_name().as_ref() == b"base" {
                            "displaycolor"
                        } else {
                            "color"
                        };
                        let hex = attrs
                            .get(key)
                            .ok_or_else(|| err(format!("missing attribute {key}")))?;
                        let c = linear_from_hex(hex)
                            .ok_or_else(|| err(format!("bad colour {hex:?}")))?;
                        if let Some((_, colors)) = &mut group {
                            colors.push(c);
                        }
                    }
                    (true, _, b"item") => {
                        let id = attrs.id("objectid", &err)?;
                        if !model.objects.contains_key(&id) {
                            return Err(err(format!(
                                "build item refers to object {id}, not defined"
                            )));
                        }
                        model
                            .items
                            .push((id, attrs.matrix(&err)?, line_of(text, pos)));
                    }
                    _ => {}
                }
            }
            Event::End(ref e) => match (
                ns_is(Ns::Core),
                ns_is(Ns::Material),
                e.local_name().as_ref(),
            ) {
                (true, _, b"object") => finish_object(&mut current, &mut model, &err)?,
                (true, _, b"basematerials") | (_, true, b"colorgroup") => {
                    if let Some((id, colors)) = group.take() {
                        model.groups.insert(id, colors);
                    }
                }
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(model)
}

fn finish_object(
    current: &mut Option<OpenObject>,
    model: &mut Model,
    err: &dyn Fn(String) -> ExportError,
) -> Result<(), ExportError> {
    if let Some(OpenObject {
        id,
        printable,
        body,
        ..
    }) = current.take()
    {
        if model
            .objects
            .insert(id, Object { printable, body })
            .is_some()
        {
            return Err(err(format!("object id {id} is defined twice")));
        }
    }
    Ok(())
}

/// The unprefixed attributes of one element, borrowed from the XML text where they need no
/// unescaping (numbers never do): the reader's hot path allocates one small vector per
/// element and nothing per attribute.
struct Attrs<'a> {
    values: Vec<(&'a [u8], Cow<'a, str>)>,
    has_production_path: bool,
}

impl<'a> Attrs<'a> {
    fn read(
        e: &'a BytesStart<'_>,
        reader: &quick_xml::NsReader<&[u8]>,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<Self, ExportError> {
        let mut values = Vec::with_capacity(6);
        let mut has_production_path = false;
        for a in e.attributes() {
            let a = a.map_err(|e| err(e.to_string()))?;
            let key = a.key.into_inner();
            if key.contains(&b':') {
                // Prefixed: only the production extension's p:path matters (to refuse it).
                if a.key.local_name().as_ref() == b"path" {
                    let (ns, _) = reader.resolve_attribute(a.key);
                    has_production_path |= matches!(ns, ResolveResult::Bound(n) if n.as_ref() == PRODUCTION_NS.as_bytes());
                }
                continue;
            }
            let value = match a.value {
                Cow::Borrowed(v) if !v.contains(&b'&') => Cow::Borrowed(
                    std::str::from_utf8(v).map_err(|e| err(format!("attribute value: {e}")))?,
                ),
                _ => Cow::Owned(
                    a.unescape_value()
                        .map_err(|e| err(e.to_string()))?
                        .into_owned(),
                ),
            };
            values.push((key, value));
        }
        Ok(Self {
            values,
            has_production_path,
        })
    }

    fn get(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(k, _)| *k == name.as_bytes())
            .map(|(_, v)| v.as_ref())
    }

    fn opt_index(
        &self,
        name: &str,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<Option<u32>, ExportError> {
        self.get(name)
            .map(|v| {
                v.trim().parse::<u32>().map_err(|_| {
                    err(format!(
                        "attribute {name}={v:?} is not a non-negative integer"
                    ))
                })
            })
            .transpose()
    }

    fn index(&self, name: &str, err: &dyn Fn(String) -> ExportError) -> Result<u32, ExportError> {
        self.opt_index(name, err)?
            .ok_or_else(|| err(format!("missing attribute {name}")))
    }

    fn id(&self, name: &str, err: &dyn Fn(String) -> ExportError) -> Result<u32, ExportError> {
        self.index(name, err)
    }

    fn num(&self, name: &str, err: &dyn Fn(String) -> ExportError) -> Result<f64, ExportError> {
        let v = self
            .get(name)
            .ok_or_else(|| err(format!("missing attribute {name}")))?;
        v.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| err(format!("attribute {name}={v:?} is not a finite number")))
    }

    /// The `transform` attribute as a column-vector matrix (identity when absent).
    fn matrix(&self, err: &dyn Fn(String) -> ExportError) -> Result<Matrix4<f64>, ExportError> {
        let Some(v) = self.get("transform") else {
            return Ok(Matrix4::identity());
        };
        let m: Vec<f64> = v
            .split_whitespace()
            .map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect::<Option<_>>()
            .filter(|m: &Vec<f64>| m.len() == 12)
            .ok_or_else(|| err(format!("transform {v:?} is not 12 finite numbers")))?;
        // 3MF matrices act on row vectors: p' = [x y z 1] M, M's rows being (m00 m01 m02),
        // (m10 m11 m12), (m20 m21 m22), (m30 m31 m32). As a column-vector matrix that is the
        // transpose, with the translation in the last column.
        Ok(Matrix4::new(
            m[0], m[3], m[6], m[9], //
            m[1], m[4], m[7], m[10], //
            m[2], m[5], m[8], m[11], //
            0.0, 0.0, 0.0, 1.0,
        ))
    }
}

impl Model {
    fn flatten(&self, label: &Path) -> Result<Mesh, ExportError> {
        let mut out = Mesh::default();
        let mut sums: Vec<[f32; 5]> = Vec::new();
        let mut any_color = false;
        for &(id, m, line) in &self.items {
            self.add_object(id, &m, 0, line, label, &mut out, &mut sums, &mut any_color)?;
        }
        for p in &mut out.positions {
            p.coords *= self.scale;
        }
        if any_color {
            out.colors = Some(
                sums.iter()
                    .map(|s| {
                        if s[4] > 0.0 {
                            [0, 1, 2, 3].map(|k| s[k] / s[4])
                        } else {
                            DEFAULT_PART_COLOR
                        }
                    })
                    .collect(),
            );
        }
        Ok(out)
    }

    #[allow(clippy::too_many_arguments)]
    fn add_object(
        &self,
        id: u32,
        m: &Matrix4<f64>,
        depth: usize,
        line: usize,
        label: &Path,
        out: &mut Mesh,
        sums: &mut Vec<[f32; 5]>,
        any_color: &mut bool,
    ) -> Result<(), ExportError> {
        if depth > 64 {
            return Err(ExportError::parse(
                label,
                line,
                "components nest deeper than 64 (a cycle?)",
            ));
        }
        let Some(object) = self.objects.get(&id) else {
            return Err(ExportError::parse(
                label,
                line,
                format!("object {id} is not defined"),
            ));
        };
        match &object.body {
            ObjectBody::Components(components) => {
                for (cid, cm) in components {
                    self.add_object(
                        *cid,
                        &(m * cm),
                        depth + 1,
                        line,
                        label,
                        out,
                        sums,
                        any_color,
                    )?;
                }
            }
            ObjectBody::Mesh {
                positions,
                triangles,
            } if object.printable => {
                let mirrored = m.fixed_view::<3, 3>(0, 0).determinant() < 0.0;
                let offset = out.positions.len() as u32;
                out.positions
                    .extend(positions.iter().map(|p| m.transform_point(p)));
                sums.resize(out.positions.len(), [0.0; 5]);
                for t in triangles {
                    for k in 0..3 {
                        let color =
                            t.props[k].and_then(|(g, i)| self.groups.get(&g)?.get(i as usize));
                        if let Some(c) = color {
                            *any_color = true;
                            let s = &mut sums[(offset + t.v[k]) as usize];
                            for j in 0..4 {
                                s[j] += c[j];
                            }
                            s[4] += 1.0;
                        }
                    }
                    let [a, b, c] = t.v.map(|i| i + offset);
                    out.triangles
                        .push(if mirrored { [a, c, b] } else { [a, b, c] });
                }
            }
            ObjectBody::Mesh { .. } => {}
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn label() -> PathBuf {
        PathBuf::from("x.3mf/3D/3dmodel.model")
    }

    const TETRA: &str = r##"<?xml version="1.0" encoding="UTF-8"?>
<model unit="centimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"
       xmlns:mm="http://schemas.microsoft.com/3dmanufacturing/material/2015/02">
 <resources>
  <mm:colorgroup id="5"><mm:color color="#FF0000"/><mm:color color="#0000FFFF"/></mm:colorgroup>
  <basematerials id="6"><base name="white" displaycolor="#FFFFFF"/></basematerials>
  <object id="1" type="model" pid="5" pindex="1">
   <mesh>
    <vertices>
     <vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>
     <vertex x="0" y="1" z="0"/><vertex x="0" y="0" z="1"/>
    </vertices>
    <triangles>
     <triangle v1="0" v2="2" v3="1" p1="0"/>
     <triangle v1="0" v2="1" v3="3"/>
     <triangle v1="1" v2="2" v3="3" pid="6" p1="0"/>
     <triangle v1="0" v2="3" v3="2" p1="0" p2="1" p3="1"/>
    </triangles>
   </mesh>
  </object>
  <object id="2" type="support"><mesh><vertices/><triangles/></mesh></object>
  <object id="3"><components><component objectid="1" transform="-1 0 0 0 1 0 0 0 1 10 0 0"/><component objectid="2"/></components></object>
 </resources>
 <build><item objectid="1"/><item objectid="3" transform="1 0 0 0 1 0 0 0 1 0 0 5"/></build>
</model>"##;

    #[test]
    fn reads_units_transforms_components_and_colours() {
        let m = parse_model(TETRA, &label())
            .unwrap()
            .flatten(&label())
            .unwrap();
        assert_eq!(m.positions.len(), 8);
        assert_eq!(m.triangles.len(), 8);
        // Unit centimetre: x = 1 becomes 10 mm.
        assert_eq!(m.positions[1], Point3::new(10.0, 0.0, 0.0));
        // Second copy: mirrored in x, moved by 10 (component) and then z by 5 (item), in cm.
        assert_eq!(m.positions[5], Point3::new(90.0, 0.0, 50.0));
        // Mirroring flips the winding back: [0,2,1] becomes [4,5,6].
        assert_eq!(m.triangles[4], [4, 5, 6]);
        let c = m.colors.unwrap();
        // Vertex 1: red (triangle 0, p1 throughout), blue (object default, triangle 1) and
        // white (base material, triangle 2): the mean.
        let e = [
            (1.0 + 0.0 + 1.0) / 3.0,
            1.0 / 3.0,
            (0.0 + 1.0 + 1.0) / 3.0,
            1.0,
        ];
        for k in 0..4 {
            assert!((c[1][k] - e[k]).abs() < 1e-6, "{:?}", c[1]);
        }
    }

    #[test]
    fn errors_name_part_and_line() {
        let bad = TETRA.replace(
            r#"<triangle v1="0" v2="1" v3="3"/>"#,
            r#"<triangle v1="0" v2="1" v3="4"/>"#,
        );
        let e = parse_model(&bad, &label()).unwrap_err();
        assert!(matches!(e, ExportError::Parse { line: 15, .. }), "{e}");
        assert!(
            e.to_string()
                .starts_with("x.3mf/3D/3dmodel.model: line 15:"),
            "{e}"
        );
        let bad = TETRA.replace(r#"x="1" y="0""#, r#"x="1e" y="0""#);
        assert!(matches!(
            parse_model(&bad, &label()).unwrap_err(),
            ExportError::Parse { line: 10, .. }
        ));
        let bad = TETRA.replace(r#"<item objectid="1"/>"#, r#"<item objectid="9"/>"#);
        assert!(parse_model(&bad, &label())
            .unwrap_err()
            .to_string()
            .contains("object 9"));
        let bad = TETRA.replace("</mesh>\n  </object>", "</mesh>\n  </objec>");
        assert!(parse_model(&bad, &label()).is_err());
    }
}
