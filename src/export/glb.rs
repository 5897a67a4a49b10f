//! glTF 2.0: binary GLB writer (built from `gltf-json` types) and a GLB / glTF reader (via
//! `gltf`).
//!
//! Axes: the library is Z-up metres, glTF is Y-up metres. World `(x, y, z)` is written as
//! glTF `(x, z, -y)` and read back by the inverse `(X, Y, Z) -> (X, -Z, Y)`; both are proper
//! rotations (determinant +1), so counter-clockwise winding and outward normals are kept.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use gltf_json as json;
use json::validation::{Checked::Valid, USize64};
use nalgebra::{Matrix3, Matrix4, Point3, Vector3};

use super::glb_buffers::{check_accessor_indices, check_buffer_uris};
use super::glb_instances::check_instancing;
use super::validate::check_mesh;
use super::{write_atomic, ExportError, STREAM_LABEL};
use crate::mesh::{Mesh, Part, PartRole, Rgba, Scene};

/// Descriptive metadata stored in a GLB file (in the extras of its scene, under `"mosculp"`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GlbMetadata {
    /// Title, also used as the glTF scene's name (`"forward jumps, swept limbs"`); may be empty.
    pub title: String,
    /// The motion the scene was made from (a file name, or a description of it); may be empty.
    pub source: String,
    /// Free text (the command and options that made it); may be empty.
    pub description: String,
}

/// World Z-up -> glTF Y-up: `(x, y, z) -> (x, z, -y)`.
fn to_gltf(v: Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.z as f32, -v.y as f32]
}

/// glTF Y-up -> world Z-up: `(x, y, z) -> (x, -z, y)`.
fn from_gltf(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.z, v.y)
}

/// Writes `scene` as a binary glTF 2.0 file (GLB) to `path`, atomically.
///
/// One node and one mesh per part with triangles (node and mesh named after the part; parts
/// without triangles are skipped), each with one triangle-list primitive: `POSITION` (`f32`,
/// with the `min`/`max` the spec requires), `NORMAL` (area-weighted unit vertex normals,
/// `f32`), `COLOR_0` (linear RGBA `f32`, clamped to `[0, 1]`) when the mesh has vertex
/// colours, and `u32` indices. One material per part: metallic 0, roughness 0.6, base colour
/// the part's colour, or white when the mesh has vertex colours so `COLOR_0` shows true (the
/// part colour is then kept in the material's extras as `"partColor"`); blending when any
/// alpha is below 1. Buffer views are 4-byte aligned. `asset.generator` is
/// `"mosculp <version>"`; `meta` goes in the scene's extras, and each part's
/// [`PartRole`], when known, in its node's extras (`{"mosculp": {"role": ...}}`; see
/// [`crate::mesh::PartKind`] for the form), read back by [`read_glb_with_metadata`].
///
/// # Errors
/// [`ExportError::InvalidInput`] if no part has triangles, or a part has non-finite
/// coordinates or colours, indices out of range, or coordinates beyond the `f32` range;
/// [`ExportError::Io`] if the file cannot be written.
pub fn write_glb(scene: &Scene, path: &Path, meta: &GlbMetadata) -> Result<(), ExportError> {
    let bytes = encode(scene, meta, path)?;
    write_atomic(path, |w| w.write_all(&bytes))
}

/// [`write_glb`] to any writer (errors name the file `<stream>`).
///
/// # Errors
/// As [`write_glb`].
pub fn write_glb_to(
    scene: &Scene,
    mut w: impl Write,
    meta: &GlbMetadata,
) -> Result<(), ExportError> {
    let label = Path::new(STREAM_LABEL);
    let bytes = encode(scene, meta, label)?;
    w.write_all(&bytes)
        .and_then(|()| w.flush())
        .map_err(|e| ExportError::io(label, e))
}

/// Binary chunk under construction plus the JSON root that describes it.
struct Builder {
    root: json::Root,
    bin: Vec<u8>,
}

impl Builder {
    /// Appends `data` as a new 4-byte-aligned buffer view, and an accessor over all of it.
    #[allow(clippy::too_many_arguments)]
    fn accessor(
        &mut self,
        data: &[u8],
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        target: json::buffer::Target,
        min_max: Option<(json::Value, json::Value)>,
        name: String,
    ) -> json::Index<json::Accessor> {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(data);
        let view = self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(data.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: Some(Valid(target)),
            extensions: None,
            extras: None,
        });
        let (min, max) = match min_max {
            Some((a, b)) => (Some(a), Some(b)),
            None => (None, None),
        };
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: None,
            type_: Valid(type_),
            min,
            max,
            name: Some(name),
            normalized: false,
            sparse: None,
        })
    }
}

fn f32_bytes(values: impl IntoIterator<Item = f32>) -> Vec<u8> {
    values.into_iter().flat_map(f32::to_le_bytes).collect()
}

fn raw_json(value: &serde_json::Value, path: &Path) -> Result<json::Extras, ExportError> {
    serde_json::value::to_raw_value(value)
        .map(Some)
        .map_err(|e| ExportError::Internal {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
}

/// The parts `encode` writes (those with triangles), each checked.
fn writable_parts<'a>(scene: &'a Scene, path: &Path) -> Result<Vec<&'a Part>, ExportError> {
    let parts: Vec<&Part> = scene
        .parts
        .iter()
        .filter(|p| !p.mesh.triangles.is_empty())
        .collect();
    if parts.is_empty() {
        return Err(ExportError::invalid(
            path,
            "the scene has no part with triangles",
        ));
    }
    for p in &parts {
        let what = format!("part {:?}", p.name);
        check_mesh(&p.mesh, path, &what)?;
        if p.mesh
            .positions
            .iter()
            .any(|q| q.coords.iter().any(|c| c.abs() > f64::from(f32::MAX)))
        {
            return Err(ExportError::invalid(
                path,
                format!("{what}: a vertex lies beyond the f32 range"),
            ));
        }
        if !p.colour.iter().all(|c| c.is_finite()) {
            return Err(ExportError::invalid(
                path,
                format!("{what}: non-finite colour {:?}", p.colour),
            ));
        }
    }
    Ok(parts)
}

/// A colour clamped to `[0, 1]` per channel.
fn clamp(c: Rgba) -> Rgba {
    c.map(|x| x.clamp(0.0, 1.0))
}

impl Builder {
    /// The vertex attributes of `mesh` (positions, normals, colours when it has them).
    fn attributes(
        &mut self,
        mesh: &Mesh,
        name: &str,
    ) -> BTreeMap<json::validation::Checked<json::mesh::Semantic>, json::Index<json::Accessor>>
    {
        use json::accessor::{ComponentType, Type};
        use json::buffer::Target;
        let n = mesh.positions.len();
        let positions: Vec<[f32; 3]> = mesh.positions.iter().map(|p| to_gltf(p.coords)).collect();
        let mut min = [f32::INFINITY; 3];
        let mut max = [f32::NEG_INFINITY; 3];
        for p in &positions {
            for k in 0..3 {
                min[k] = min[k].min(p[k]);
                max[k] = max[k].max(p[k]);
            }
        }
        let pos = self.accessor(
            &f32_bytes(positions.iter().flatten().copied()),
            n,
            ComponentType::F32,
            Type::Vec3,
            Target::ArrayBuffer,
            Some((serde_json::json!(min), serde_json::json!(max))),
            format!("{name} positions"),
        );

        // Vertices on no triangle of nonzero area have no normal; glTF wants unit vectors, so
        // they get "up", which is harmless for vertices that draw nothing.
        let normals = mesh.vertex_normals().into_iter().map(|v| {
            if v == Vector3::zeros() {
                [0.0, 1.0, 0.0]
            } else {
                to_gltf(v)
            }
        });
        let nor = self.accessor(
            &f32_bytes(normals.flatten()),
            n,
            ComponentType::F32,
            Type::Vec3,
            Target::ArrayBuffer,
            None,
            format!("{name} normals"),
        );

        let mut attributes = BTreeMap::new();
        attributes.insert(Valid(json::mesh::Semantic::Positions), pos);
        attributes.insert(Valid(json::mesh::Semantic::Normals), nor);
        if let Some(colours) = &mesh.colours {
            let col = self.accessor(
                &f32_bytes(colours.iter().flat_map(|c| clamp(*c))),
                n,
                ComponentType::F32,
                Type::Vec4,
                Target::ArrayBuffer,
                None,
                format!("{name} colours"),
            );
            attributes.insert(Valid(json::mesh::Semantic::Colors(0)), col);
        }
        attributes
    }

    /// The material of `part`: its colour, or white with the colour in the extras when the
    /// mesh has vertex colours; blending when any alpha is below 1.
    fn material(
        &mut self,
        part: &Part,
        path: &Path,
    ) -> Result<json::Index<json::Material>, ExportError> {
        let translucent = match &part.mesh.colours {
            Some(colours) => colours.iter().any(|c| c[3] < 1.0),
            None => part.colour[3] < 1.0,
        };
        let (base, extras) = if part.mesh.colours.is_some() {
            let extras = serde_json::json!({ "partColor": clamp(part.colour) });
            ([1.0, 1.0, 1.0, 1.0], raw_json(&extras, path)?)
        } else {
            (clamp(part.colour), None)
        };
        Ok(self.root.push(json::Material {
            name: Some(part.name.clone()),
            alpha_mode: Valid(if translucent {
                json::material::AlphaMode::Blend
            } else {
                json::material::AlphaMode::Opaque
            }),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor(base),
                metallic_factor: json::material::StrengthFactor(0.0),
                roughness_factor: json::material::StrengthFactor(0.6),
                ..Default::default()
            },
            extras,
            ..Default::default()
        }))
    }

    /// Mesh, material and node of one part; the node's extras hold the part's role
    /// (`{"mosculp": {"role": ...}}`) when it is known.
    fn part_node(
        &mut self,
        part: &Part,
        path: &Path,
    ) -> Result<json::Index<json::Node>, ExportError> {
        use json::accessor::{ComponentType, Type};
        use json::buffer::Target;
        let mesh = &part.mesh;
        let attributes = self.attributes(mesh, &part.name);
        let indices: Vec<u8> = mesh
            .triangles
            .iter()
            .flatten()
            .flat_map(|i| i.to_le_bytes())
            .collect();
        let idx = self.accessor(
            &indices,
            mesh.triangles.len() * 3,
            ComponentType::U32,
            Type::Scalar,
            Target::ElementArrayBuffer,
            None,
            format!("{} indices", part.name),
        );
        let material = self.material(part, path)?;
        let gl_mesh = self.root.push(json::Mesh {
            extensions: None,
            extras: None,
            name: Some(part.name.clone()),
            primitives: vec![json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: None,
                indices: Some(idx),
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: None,
            }],
            weights: None,
        });
        let extras = if part.role.is_known() {
            raw_json(
                &serde_json::json!({ "mosculp": { "role": part.role } }),
                path,
            )?
        } else {
            None
        };
        Ok(self.root.push(json::Node {
            mesh: Some(gl_mesh),
            name: Some(part.name.clone()),
            extras,
            ..Default::default()
        }))
    }
}

fn encode(scene: &Scene, meta: &GlbMetadata, path: &Path) -> Result<Vec<u8>, ExportError> {
    let parts = writable_parts(scene, path)?;
    let mut b = Builder {
        root: json::Root::default(),
        bin: Vec::new(),
    };
    b.root.asset = json::Asset {
        copyright: None,
        extensions: None,
        extras: None,
        generator: Some(format!("mosculp {}", env!("CARGO_PKG_VERSION"))),
        min_version: None,
        version: "2.0".to_owned(),
    };
    let nodes = parts
        .into_iter()
        .map(|part| b.part_node(part, path))
        .collect::<Result<Vec<_>, _>>()?;

    let extras = serde_json::json!({
        "mosculp": { "title": meta.title, "source": meta.source, "description": meta.description }
    });
    let scene_index = b.root.push(json::Scene {
        extensions: None,
        extras: raw_json(&extras, path)?,
        name: (!meta.title.is_empty()).then(|| meta.title.clone()),
        nodes,
    });
    b.root.scene = Some(scene_index);
    while b.bin.len() % 4 != 0 {
        b.bin.push(0);
    }
    b.root.push(json::Buffer {
        byte_length: USize64::from(b.bin.len()),
        name: None,
        uri: None,
        extensions: None,
        extras: None,
    });

    let json_bytes = b.root.to_vec().map_err(|e| ExportError::Internal {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let glb = gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: 0,
        },
        json: Cow::Owned(json_bytes),
        bin: Some(Cow::Owned(b.bin)),
    };
    glb.to_vec().map_err(|e| ExportError::Internal {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Reads a GLB file, or a `.gltf` JSON file with its buffers embedded as data URIs or in files
/// beside it, into a scene in world metres, Z-up.
///
/// Walks the default scene (or the first, or every root node when there is none), applying
/// node transforms; one part per node with a mesh, named after the node (or its mesh, or
/// `"node <i>"`); the primitives of a mesh are merged. Vertex colours come from `COLOR_0`
/// (float, or normalised `u8` / `u16`; RGB or RGBA) times the material's base colour; when
/// no primitive has `COLOR_0` but their materials differ, vertices take their material's
/// colour; otherwise the part takes the base colour (or the `"partColor"` this writer keeps
/// in the material's extras). A transform that mirrors flips the winding back to
/// counter-clockwise. Nodes whose meshes have no triangles give no part.
///
/// # Errors
/// [`ExportError::Io`] if the file cannot be read; [`ExportError::Malformed`] if it is not
/// valid glTF, a buffer is missing, a primitive is not a triangle list (naming the mesh and
/// primitive), lacks `POSITION`, has data outside its buffer, or has indices out of range.
pub fn read_glb(path: &Path) -> Result<Scene, ExportError> {
    read_glb_with_metadata(path).map(|(scene, _)| scene)
}

/// [`read_glb`], also returning the file's [`GlbMetadata`], read in the same pass: from the
/// `"mosculp"` extras of the scene this writer keeps, the title falling back to the glTF
/// scene's name (so other writers' files have a title too); empty where there is none. Each
/// part's [`PartRole`] comes from its node's `"mosculp"` extras; a node without one (a file
/// from before roles, or from another program), or with a role this version does not know,
/// gives [`PartRole::default`].
///
/// # Errors
/// As [`read_glb`].
pub fn read_glb_with_metadata(path: &Path) -> Result<(Scene, GlbMetadata), ExportError> {
    let bytes = std::fs::read(path).map_err(|e| ExportError::io(path, e))?;
    check_accessor_indices(&bytes, path)?;
    let gltf::Gltf { document, blob } = gltf::Gltf::from_slice(&bytes)
        .map_err(|e| ExportError::malformed(path, "document", e.to_string()))?;
    let base = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    check_buffer_uris(&document, base, path)?;
    let buffers = gltf::import_buffers(&document, Some(base), blob)
        .map_err(|e| ExportError::malformed(path, "buffers", e.to_string()))?;

    let default_scene = document
        .default_scene()
        .or_else(|| document.scenes().next());
    let meta = default_scene
        .as_ref()
        .map(scene_metadata)
        .unwrap_or_default();
    let roots: Vec<gltf::Node> = match default_scene {
        Some(s) => s.nodes().collect(),
        None => {
            let children: std::collections::HashSet<usize> = document
                .nodes()
                .flat_map(|n| n.children().map(|c| c.index()))
                .collect();
            document
                .nodes()
                .filter(|n| !children.contains(&n.index()))
                .collect()
        }
    };
    check_instancing(&document, &roots, path)?;
    let mut parts = Vec::new();
    // Explicit stack instead of recursion; the depth bound stops cyclic node graphs (which
    // the spec forbids but a file may contain).
    let mut stack: Vec<(gltf::Node, Matrix4<f64>, usize)> = roots
        .into_iter()
        .rev()
        .map(|n| (n, Matrix4::identity(), 0))
        .collect();
    while let Some((node, parent, depth)) = stack.pop() {
        if depth > 256 {
            return Err(ExportError::malformed(
                path,
                format!("node {}", node.index()),
                "node hierarchy deeper than 256 (a cycle?)",
            ));
        }
        let m = node.transform().matrix();
        let local = Matrix4::from_fn(|r, c| f64::from(m[c][r]));
        let world = parent * local;
        if let Some(mesh) = node.mesh() {
            if let Some(part) = read_node_mesh(&node, &mesh, &world, &buffers, path)? {
                parts.push(part);
            }
        }
        let children: Vec<gltf::Node> = node.children().collect();
        for c in children.into_iter().rev() {
            stack.push((c, world, depth + 1));
        }
    }
    Ok((Scene { parts }, meta))
}

/// The `"mosculp"` object of some extras, if there is one.
fn mosculp_extras(extras: &json::Extras) -> Option<serde_json::Value> {
    let v: serde_json::Value = serde_json::from_str(extras.as_ref()?.get()).ok()?;
    v.get("mosculp").cloned()
}

/// Title, source and description of a scene (see [`read_glb_with_metadata`]).
fn scene_metadata(scene: &gltf::Scene) -> GlbMetadata {
    let ours = mosculp_extras(scene.extras());
    let text = |key: &str| {
        ours.as_ref()
            .and_then(|m| m.get(key)?.as_str().map(str::to_owned))
            .unwrap_or_default()
    };
    let mut title = text("title");
    if title.is_empty() {
        title = scene.name().unwrap_or_default().to_owned();
    }
    GlbMetadata {
        title,
        source: text("source"),
        description: text("description"),
    }
}

/// The role this writer keeps in a node's extras, or the default.
fn node_role(node: &gltf::Node) -> PartRole {
    mosculp_extras(node.extras())
        .and_then(|m| serde_json::from_value(m.get("role")?.clone()).ok())
        .unwrap_or_default()
}

/// The part colour this writer keeps in a material's extras (`"partColor"`), if any.
fn material_part_colour(material: &gltf::Material) -> Option<Rgba> {
    let raw = material.extras().as_ref()?;
    let v: serde_json::Value = serde_json::from_str(raw.get()).ok()?;
    let c: Vec<f32> = serde_json::from_value(v.get("partColor")?.clone()).ok()?;
    (c.len() == 4).then(|| [c[0], c[1], c[2], c[3]])
}

/// The vertex colours of a primitive of `n` vertices: `COLOR_0` times the material's `base`
/// colour when it `has_attribute` (then also `true`), else `base` for every vertex.
///
/// # Errors
/// The message when `COLOR_0` has the wrong count, lies outside its buffer or has an
/// unsupported type.
fn primitive_colours<'a, 's, F>(
    reader: &gltf::mesh::Reader<'a, 's, F>,
    has_attribute: bool,
    base: Rgba,
    n: usize,
) -> Result<(Vec<Rgba>, bool), String>
where
    F: Clone + Fn(gltf::Buffer<'a>) -> Option<&'s [u8]>,
{
    match (has_attribute, reader.read_colors(0)) {
        (false, _) => Ok((vec![base; n], false)),
        (true, Some(c)) => {
            let c: Vec<Rgba> = c
                .into_rgba_f32()
                .map(|c| [0, 1, 2, 3].map(|k| c[k] * base[k]))
                .collect();
            if c.len() != n {
                return Err(format!("COLOR_0 has {} entries for {n} vertices", c.len()));
            }
            Ok((c, true))
        }
        (true, None) => {
            Err("COLOR_0 data lies outside its buffer or has an unsupported type".into())
        }
    }
}

fn read_node_mesh(
    node: &gltf::Node,
    mesh: &gltf::Mesh,
    world: &Matrix4<f64>,
    buffers: &[gltf::buffer::Data],
    path: &Path,
) -> Result<Option<Part>, ExportError> {
    let linear: Matrix3<f64> = world.fixed_view::<3, 3>(0, 0).into_owned();
    let mirrored = linear.determinant() < 0.0;
    let mut out = Mesh::default();
    let mut colours: Vec<Rgba> = Vec::new();
    let mut any_colour_attr = false;
    let mut bases: Vec<Rgba> = Vec::new();
    let mut part_colour_extra: Option<Rgba> = None;
    for prim in mesh.primitives() {
        let place = || {
            format!(
                "mesh {} primitive {} (node {})",
                mesh.index(),
                prim.index(),
                node.index()
            )
        };
        let bad = |m: String| ExportError::malformed(path, place(), m);
        if prim.mode() != gltf::mesh::Mode::Triangles {
            return Err(bad(format!(
                "mode {:?} is not supported, only triangle lists",
                prim.mode()
            )));
        }
        let reader = prim.reader(|b| buffers.get(b.index()).map(|d| &d.0[..]));
        if prim.get(&gltf::Semantic::Positions).is_none() {
            return Err(bad("no POSITION attribute".into()));
        }
        let positions: Vec<[f32; 3]> = reader
            .read_positions()
            .ok_or_else(|| bad("POSITION data lies outside its buffer".into()))?
            .collect();
        let n = positions.len();
        let indices: Vec<u32> = match (prim.indices(), reader.read_indices()) {
            (None, _) => (0..n as u32).collect(),
            (Some(_), Some(i)) => i.into_u32().collect(),
            (Some(_), None) => return Err(bad("index data lies outside its buffer".into())),
        };
        if indices.len() % 3 != 0 {
            return Err(bad(format!(
                "{} indices is not a whole number of triangles",
                indices.len()
            )));
        }
        if let Some(i) = indices.iter().find(|&&i| i as usize >= n) {
            return Err(bad(format!("index {i} is out of range ({n} vertices)")));
        }
        let material = prim.material();
        let base = material.pbr_metallic_roughness().base_color_factor();
        bases.push(base);
        if part_colour_extra.is_none() {
            part_colour_extra = material_part_colour(&material);
        }
        let has_colours = prim.get(&gltf::Semantic::Colors(0)).is_some();
        let (prim_colours, coloured) =
            primitive_colours(&reader, has_colours, base, n).map_err(bad)?;
        any_colour_attr |= coloured;
        let offset = out.positions.len() as u32;
        for p in positions {
            // Node matrices are affine (the spec forbids projective ones).
            let v = world.transform_point(&Point3::new(
                f64::from(p[0]),
                f64::from(p[1]),
                f64::from(p[2]),
            ));
            out.positions.push(Point3::from(from_gltf(v.coords)));
        }
        colours.extend(prim_colours);
        for t in indices.chunks_exact(3) {
            let [a, b, c] = [t[0] + offset, t[1] + offset, t[2] + offset];
            out.triangles
                .push(if mirrored { [a, c, b] } else { [a, b, c] });
        }
    }
    if out.triangles.is_empty() {
        return Ok(None);
    }
    let first = bases.first().copied().unwrap_or([1.0; 4]);
    if any_colour_attr || bases.iter().any(|b| *b != first) {
        out.colours = Some(colours);
    }
    let colour = if any_colour_attr {
        part_colour_extra.unwrap_or(first)
    } else {
        first
    };
    let name = node
        .name()
        .or_else(|| mesh.name())
        .map(str::to_owned)
        .unwrap_or_else(|| format!("node {}", node.index()));
    Ok(Some(Part {
        name,
        mesh: out,
        colour,
        role: node_role(node),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_change_is_a_proper_rotation_and_inverts() {
        let m = Matrix3::from_columns(&[
            Vector3::from(to_gltf(Vector3::x()).map(f64::from)),
            Vector3::from(to_gltf(Vector3::y()).map(f64::from)),
            Vector3::from(to_gltf(Vector3::z()).map(f64::from)),
        ]);
        assert_eq!(m.determinant(), 1.0);
        // World up (+Z) is glTF up (+Y); world +Y (forward) is glTF -Z.
        assert_eq!(to_gltf(Vector3::z()), [0.0, 1.0, 0.0]);
        assert_eq!(to_gltf(Vector3::y()), [0.0, 0.0, -1.0]);
        let v = Vector3::new(1.5, -2.0, 3.25);
        assert_eq!(from_gltf(Vector3::from(to_gltf(v).map(f64::from))), v);
    }

    #[test]
    fn roles_and_title_read_back() {
        use crate::mesh::{PartKind, PartSet};
        let tri = |z: f64| crate::mesh::shapes::box_mesh([0.0, 0.0, z], [1.0, 1.0, z + 0.5]);
        let keypose = PartRole::compared(PartKind::Keypose {
            key: 1,
            primary: false,
            take: 4,
        });
        let figure = PartRole::new(PartKind::Figure {
            index: 0,
            frame: 12,
            time_s: 0.1,
        });
        let scene = Scene {
            parts: vec![
                Part::new("a", tri(0.0), [1.0; 4]).with_role(keypose.clone()),
                Part::new("b", tri(1.0), [1.0; 4]).with_role(figure.clone()),
                Part::new("c", tri(2.0), [1.0; 4]),
            ],
        };
        let meta = GlbMetadata {
            title: "jumps".into(),
            source: "01_01.bvh".into(),
            description: "test".into(),
        };
        let dir = std::env::temp_dir().join(format!("mosculp-glb-roles-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("roles.glb");
        write_glb(&scene, &path, &meta).unwrap();
        let (back, back_meta) = read_glb_with_metadata(&path).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        assert_eq!(back_meta, meta);
        let roles: Vec<&PartRole> = back.parts.iter().map(|p| &p.role).collect();
        assert_eq!(roles, [&keypose, &figure, &PartRole::default()]);
        assert_eq!(back.parts[0].role.set, PartSet::Compared);
    }
}
