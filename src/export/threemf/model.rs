//! The 3MF model part: its XML read into objects, colour groups and build items
//! ([`parse_model`]), and those flattened into one mesh in millimetres ([`Model::flatten`]).

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Matrix4, Point3};
use quick_xml::events::Event;
use quick_xml::name::ResolveResult;

use super::names::{CORE_NS, MATERIAL_NS};
use super::xml_attrs::{line_of, Attrs};
use crate::export::instance_count::{InstanceCounter, MAX_INSTANCED_ELEMENTS};
use crate::export::srgb::linear_from_hex;
use crate::export::{ExportError, DEFAULT_PART_COLOUR};
use crate::mesh::{Mesh, Rgba};
use crate::units::MM_PER_M;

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
pub(super) struct Model {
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
pub(super) fn parse_model(text: &str, label: &Path) -> Result<Model, ExportError> {
    let mut reader = quick_xml::NsReader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut parser = Parser {
        model: Model {
            scale: 1.0,
            objects: HashMap::new(),
            groups: HashMap::new(),
            items: Vec::new(),
        },
        current: None,
        group: None,
    };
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
                let name = e.local_name();
                let tag = Tag {
                    ns,
                    name: name.as_ref(),
                };
                parser.start(tag, &attrs, empty, &|| line_of(text, pos), &err)?;
            }
            Event::End(ref e) => {
                let name = e.local_name();
                let tag = Tag {
                    ns,
                    name: name.as_ref(),
                };
                parser.end(tag, &err)?;
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(parser.model)
}

/// An element's namespace and local name.
#[derive(Clone, Copy)]
struct Tag<'a> {
    ns: Ns,
    name: &'a [u8],
}

impl Tag<'_> {
    /// Whether this is the core element `name`.
    fn core(&self, name: &[u8]) -> bool {
        self.ns == Ns::Core && self.name == name
    }

    /// Whether this is the materials extension's element `name`.
    fn material(&self, name: &[u8]) -> bool {
        self.ns == Ns::Material && self.name == name
    }
}

/// What [`parse_model`] holds between events.
struct Parser {
    model: Model,
    /// The `<object>` being read.
    current: Option<OpenObject>,
    /// The colour group (or base materials) being read: its id and colours so far.
    group: Option<(u32, Vec<Rgba>)>,
}

impl Parser {
    /// A start (or empty, `empty`) element with its attributes; `line` is its line, for the
    /// build items.
    fn start(
        &mut self,
        tag: Tag,
        attrs: &Attrs,
        empty: bool,
        line: &dyn Fn() -> usize,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<(), ExportError> {
        if tag.core(b"model") {
            self.model.scale = unit_scale(attrs, err)?;
        } else if tag.core(b"object") {
            self.current = Some(OpenObject {
                id: attrs.id("id", err)?,
                printable: matches!(
                    attrs.get("type").unwrap_or("model"),
                    "model" | "solidsupport"
                ),
                pid: attrs.opt_index("pid", err)?,
                pindex: attrs.opt_index("pindex", err)?,
                body: ObjectBody::Mesh {
                    positions: Vec::new(),
                    triangles: Vec::new(),
                },
            });
            if empty {
                finish_object(&mut self.current, &mut self.model, err)?;
            }
        } else if tag.core(b"vertex") {
            if let Some(OpenObject {
                body: ObjectBody::Mesh { positions, .. },
                ..
            }) = &mut self.current
            {
                positions.push(Point3::new(
                    attrs.num("x", err)?,
                    attrs.num("y", err)?,
                    attrs.num("z", err)?,
                ));
            }
        } else if tag.core(b"triangle") {
            self.triangle(attrs, err)?;
        } else if tag.core(b"components") {
            if let Some(OpenObject { body, .. }) = &mut self.current {
                *body = ObjectBody::Components(Vec::new());
            }
        } else if tag.core(b"component") {
            let id = self.defined(attrs.id("objectid", err)?, err, |id| {
                format!("component refers to object {id}, not defined before")
            })?;
            let m = attrs.matrix(err)?;
            if let Some(OpenObject {
                body: ObjectBody::Components(c),
                ..
            }) = &mut self.current
            {
                c.push((id, m));
            }
        } else if tag.core(b"basematerials") || tag.material(b"colorgroup") {
            self.group = Some((attrs.id("id", err)?, Vec::new()));
        } else if tag.core(b"base") || tag.material(b"color") {
            let key = if tag.name == b"base" {
                "displaycolor"
            } else {
                "color"
            };
            let hex = attrs
                .get(key)
                .ok_or_else(|| err(format!("missing attribute {key}")))?;
            let c = linear_from_hex(hex).ok_or_else(|| err(format!("bad colour {hex:?}")))?;
            if let Some((_, colours)) = &mut self.group {
                colours.push(c);
            }
        } else if tag.core(b"item") {
            let id = self.defined(attrs.id("objectid", err)?, err, |id| {
                format!("build item refers to object {id}, not defined")
            })?;
            self.model.items.push((id, attrs.matrix(err)?, line()));
        }
        Ok(())
    }

    /// An end element.
    fn end(&mut self, tag: Tag, err: &dyn Fn(String) -> ExportError) -> Result<(), ExportError> {
        if tag.core(b"object") {
            finish_object(&mut self.current, &mut self.model, err)?;
        } else if tag.core(b"basematerials") || tag.material(b"colorgroup") {
            if let Some((id, colours)) = self.group.take() {
                self.model.groups.insert(id, colours);
            }
        }
        Ok(())
    }

    /// `id` when an object of that id was defined before, or the error `undefined` says.
    fn defined(
        &self,
        id: u32,
        err: &dyn Fn(String) -> ExportError,
        undefined: impl FnOnce(u32) -> String,
    ) -> Result<u32, ExportError> {
        if self.model.objects.contains_key(&id) {
            Ok(id)
        } else {
            Err(err(undefined(id)))
        }
    }

    /// A `<triangle>` of the open object's mesh, with its property references.
    fn triangle(
        &mut self,
        attrs: &Attrs,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<(), ExportError> {
        let Some(OpenObject {
            pid,
            pindex,
            body:
                ObjectBody::Mesh {
                    positions,
                    triangles,
                },
            ..
        }) = &mut self.current
        else {
            return Ok(());
        };
        let v = [
            attrs.index("v1", err)?,
            attrs.index("v2", err)?,
            attrs.index("v3", err)?,
        ];
        if let Some(bad) = v.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(err(format!(
                "triangle vertex {bad} is out of range ({} vertices)",
                positions.len()
            )));
        }
        let tpid = attrs.opt_index("pid", err)?.or(*pid);
        let p1 = attrs.opt_index("p1", err)?;
        let p2 = attrs.opt_index("p2", err)?;
        let p3 = attrs.opt_index("p3", err)?;
        // p1 absent: the object's default; p2 or p3 absent: p1 throughout.
        let props = match (tpid, p1) {
            (Some(g), Some(a)) => match (p2, p3) {
                (Some(b), Some(c)) => [Some((g, a)), Some((g, b)), Some((g, c))],
                _ => [Some((g, a)); 3],
            },
            (Some(g), None) => [pindex.map(|i| (g, i)); 3],
            (None, _) => [None; 3],
        };
        triangles.push(Triangle { v, props });
        Ok(())
    }
}

/// Millimetres per unit of the `<model>`'s `unit` attribute (default millimetre).
fn unit_scale(attrs: &Attrs, err: &dyn Fn(String) -> ExportError) -> Result<f64, ExportError> {
    Ok(match attrs.get("unit").unwrap_or("millimeter") {
        // A thousandth of a millimetre (not the metre factor).
        "micron" => 0.001,
        "millimeter" => 1.0,
        "centimeter" => 10.0,
        "inch" => 25.4,
        "foot" => 304.8,
        "meter" => MM_PER_M,
        u => return Err(err(format!("unknown unit {u:?}"))),
    })
}

/// Ends the open object: stores it in the model under its id (refusing a second definition).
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

impl Model {
    /// Every build item's printable objects as one mesh in millimetres (see
    /// [`super::read_3mf`]); `label` names the part in errors.
    pub(super) fn flatten(&self, label: &Path) -> Result<Mesh, ExportError> {
        self.check_instancing(label)?;
        let mut out = Mesh::default();
        let mut sums: Vec<[f32; 5]> = Vec::new();
        let mut any_colour = false;
        for &(id, m, line) in &self.items {
            self.add_object(id, &m, 0, line, label, &mut out, &mut sums, &mut any_colour)?;
        }
        for p in &mut out.positions {
            p.coords *= self.scale;
        }
        if any_colour {
            out.colours = Some(
                sums.iter()
                    .map(|s| {
                        if s[4] > 0.0 {
                            [0, 1, 2, 3].map(|k| s[k] / s[4])
                        } else {
                            DEFAULT_PART_COLOUR
                        }
                    })
                    .collect(),
            );
        }
        Ok(out)
    }

    /// Refuses, naming the build item, a model whose items and components would expand it
    /// past [`MAX_INSTANCED_ELEMENTS`] vertices and triangles and past what it stores.
    fn check_instancing(&self, label: &Path) -> Result<(), ExportError> {
        let own = |id: u32| match self.objects.get(&id) {
            Some(Object {
                printable: true,
                body:
                    ObjectBody::Mesh {
                        positions,
                        triangles,
                    },
            }) => (positions.len() + triangles.len()) as u64,
            _ => 0,
        };
        let children = |id: u32| match self.objects.get(&id) {
            Some(Object {
                body: ObjectBody::Components(c),
                ..
            }) => c.iter().map(|&(cid, _)| cid).collect(),
            _ => Vec::new(),
        };
        let stored = self.objects.keys().map(|&id| own(id)).sum::<u64>();
        let limit = stored.max(MAX_INSTANCED_ELEMENTS);
        let mut counter = InstanceCounter::new();
        let mut total = 0u64;
        for &(id, _, line) in &self.items {
            total = total.saturating_add(counter.count(id, &own, &children));
            if total > limit {
                return Err(ExportError::parse(
                    label,
                    line,
                    format!(
                        "build items and components expand the model to more than {limit} \
                         vertices and triangles (the file stores {stored}): refused"
                    ),
                ));
            }
        }
        Ok(())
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
        any_colour: &mut bool,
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
                        any_colour,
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
                        let colour =
                            t.props[k].and_then(|(g, i)| self.groups.get(&g)?.get(i as usize));
                        if let Some(c) = colour {
                            *any_colour = true;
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
    use std::path::PathBuf;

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
        let c = m.colours.unwrap();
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
