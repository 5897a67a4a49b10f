//! Scene to GPU vertex data: checked positions, vertex normals and per-vertex tints.

use nalgebra::{Point3, Vector3};

use super::material::ColourSource;
use super::RenderError;
use crate::mesh::{Mesh, Scene};

/// One vertex as the shader reads it: position, normal, tint (rgb, and in `a` how much the
/// tint replaces the material's own colour: 1 or 0). 40 bytes.
pub(crate) const VERTEX_FLOATS: usize = 10;

/// A scene flattened into one vertex and one index list.
#[derive(Debug)]
pub(crate) struct SceneBuffers {
    /// `VERTEX_FLOATS` floats per vertex.
    pub vertices: Vec<f32>,
    /// Triangle indices into the flattened vertices: first those of the closed parts
    /// (watertight, consistently wound, enclosing positive volume: their back faces can be
    /// culled), then the others.
    pub indices: Vec<u32>,
    /// How many of `indices` (from the start) belong to closed parts.
    pub closed_index_count: usize,
    /// All positions in world metres (for framing).
    pub positions: Vec<Point3<f64>>,
}

/// Checks and flattens a scene.
///
/// # Errors
/// [`RenderError::EmptyScene`] when no part has a triangle; [`RenderError::BadMesh`] for
/// non-finite positions, out-of-range indices, or a colour list of the wrong length.
pub(crate) fn build(scene: &Scene, colour: ColourSource) -> Result<SceneBuffers, RenderError> {
    let total_v: usize = scene.parts.iter().map(|p| p.mesh.positions.len()).sum();
    let total_t: usize = scene.parts.iter().map(|p| p.mesh.triangles.len()).sum();
    if total_t == 0 {
        return Err(RenderError::EmptyScene);
    }
    if total_v > u32::MAX as usize {
        return Err(RenderError::BadSetting(format!(
            "{total_v} vertices is more than one draw can index"
        )));
    }
    let mut vertices = Vec::with_capacity(total_v * VERTEX_FLOATS);
    let mut indices = Vec::with_capacity(total_t * 3);
    let mut open_indices = Vec::new();
    let mut positions = Vec::with_capacity(total_v);
    for part in &scene.parts {
        let mesh = &part.mesh;
        if mesh.triangles.is_empty() {
            continue;
        }
        check(mesh).map_err(|detail| RenderError::BadMesh {
            part: part.name.clone(),
            detail,
        })?;
        let (normals, closed) = rayon::join(|| vertex_normals(mesh), || is_closed_outward(mesh));
        let base = positions.len() as u32;
        let use_vertex = matches!(colour, ColourSource::Auto | ColourSource::Vertex);
        for (i, p) in mesh.positions.iter().enumerate() {
            let n = normals[i];
            let tint: [f32; 4] = match (colour, mesh.colours.as_ref()) {
                (ColourSource::Material, _) => [1.0, 1.0, 1.0, 0.0],
                (_, Some(c)) if use_vertex => [c[i][0], c[i][1], c[i][2], 1.0],
                (ColourSource::Auto, _) => [1.0, 1.0, 1.0, 0.0],
                _ => [part.colour[0], part.colour[1], part.colour[2], 1.0],
            };
            vertices.extend_from_slice(&[p.x as f32, p.y as f32, p.z as f32]);
            vertices.extend_from_slice(&[n.x as f32, n.y as f32, n.z as f32]);
            vertices.extend_from_slice(&tint.map(|c| c.clamp(0.0, 1.0)));
            positions.push(*p);
        }
        let to = if closed {
            &mut indices
        } else {
            &mut open_indices
        };
        to.extend(mesh.triangles.iter().flatten().map(|&i| base + i));
    }
    let closed_index_count = indices.len();
    indices.append(&mut open_indices);
    Ok(SceneBuffers {
        vertices,
        indices,
        closed_index_count,
        positions,
    })
}

/// What is wrong with a mesh, if anything.
fn check(mesh: &Mesh) -> Result<(), String> {
    if let Some(i) = mesh
        .positions
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
    {
        return Err(format!("vertex {i} has a non-finite position"));
    }
    let n = mesh.positions.len();
    if let Some(t) = mesh
        .triangles
        .iter()
        .position(|t| t.iter().any(|&i| i as usize >= n))
    {
        return Err(format!(
            "triangle {t} indexes a vertex beyond the {n} there are"
        ));
    }
    if let Some(c) = &mesh.colours {
        if c.len() != n {
            return Err(format!("{} vertex colours for {n} vertices", c.len()));
        }
    }
    Ok(())
}

/// Whether every edge of `mesh` joins two triangles that traverse it in opposite directions
/// and the mesh encloses a positive volume: a closed solid wound outward, whose back faces
/// are never the nearest surface.
fn is_closed_outward(mesh: &Mesh) -> bool {
    let topology = mesh.topology();
    topology.is_watertight() && topology.is_consistently_oriented() && mesh.signed_volume() > 0.0
}

/// Area-weighted vertex normals from [`Mesh::vertex_normals`], with +Z where a vertex touches
/// only degenerate triangles (that returns zero there; a shader needs a unit vector).
fn vertex_normals(mesh: &Mesh) -> Vec<Vector3<f64>> {
    mesh.vertex_normals()
        .into_iter()
        .map(|n| n.try_normalize(1e-300).unwrap_or_else(Vector3::z))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::tetra;
    use crate::mesh::Part;

    fn scene(mesh: Mesh) -> Scene {
        Scene {
            parts: vec![Part {
                name: "t".into(),
                mesh,
                colour: [0.2, 0.4, 0.6, 1.0],
                role: Default::default(),
            }],
        }
    }

    #[test]
    fn normals_point_outward() {
        let m = tetra();
        let n = vertex_normals(&m);
        let c = Point3::new(0.25, 0.25, 0.25);
        for (p, n) in m.positions.iter().zip(&n) {
            assert!((n.norm() - 1.0).abs() < 1e-12);
            assert!((p - c).dot(n) > 0.0);
        }
        // Vertex 3 (apex on +Z) touches faces with normals -x, -y, and (1,1,1)/sqrt3 weighted
        // by area: sum = (-0.5, -0.5, 0) + (0.5, 0.5, 0.5) -> +Z.
        assert!((n[3] - Vector3::z()).norm() < 1e-12);
    }

    #[test]
    fn tints_follow_the_colour_source() {
        let mut m = tetra();
        m.colours = Some(vec![[1.0, 0.0, 0.0, 1.0]; 4]);
        let s = scene(m);
        let tint = |src| build(&s, src).unwrap().vertices[6..10].to_vec();
        assert_eq!(tint(ColourSource::Auto), vec![1.0, 0.0, 0.0, 1.0]);
        assert_eq!(tint(ColourSource::Part), vec![0.2, 0.4, 0.6, 1.0]);
        assert_eq!(tint(ColourSource::Material)[3], 0.0);
        let plain = scene(tetra());
        let b = build(&plain, ColourSource::Auto).unwrap();
        assert_eq!(b.vertices[9], 0.0);
        let b = build(&plain, ColourSource::Vertex).unwrap();
        assert_eq!(b.vertices[6..10], [0.2, 0.4, 0.6, 1.0]);
        assert_eq!(b.indices.len(), 12);
        assert_eq!(b.closed_index_count, 12);
    }

    #[test]
    fn closed_parts_come_first_and_open_or_inside_out_ones_after() {
        let mut open = tetra();
        open.triangles.pop();
        let mut inside_out = tetra();
        for t in &mut inside_out.triangles {
            t.swap(1, 2);
        }
        let part = |name: &str, mesh| Part {
            name: name.into(),
            mesh,
            colour: [1.0; 4],
            role: Default::default(),
        };
        let s = Scene {
            parts: vec![
                part("open", open),
                part("closed", tetra()),
                part("inside out", inside_out),
            ],
        };
        let b = build(&s, ColourSource::Auto).unwrap();
        assert_eq!(b.indices.len(), 9 + 12 + 12);
        assert_eq!(b.closed_index_count, 12);
        // The closed tetrahedron's vertices are 4..8 of the flattened list.
        assert!(b.indices[..12].iter().all(|&i| (4..8).contains(&i)));
    }

    #[test]
    fn bad_meshes_are_named() {
        assert!(matches!(
            build(&Scene::default(), ColourSource::Auto),
            Err(RenderError::EmptyScene)
        ));
        let mut m = tetra();
        m.triangles.push([0, 1, 9]);
        let e = build(&scene(m), ColourSource::Auto)
            .unwrap_err()
            .to_string();
        assert!(e.contains("triangle 4") && e.contains("\"t\""), "{e}");
        let mut m = tetra();
        m.positions[2].y = f64::NAN;
        let e = build(&scene(m), ColourSource::Auto)
            .unwrap_err()
            .to_string();
        assert!(e.contains("vertex 2"), "{e}");
        let mut m = tetra();
        m.colours = Some(vec![[0.0; 4]; 3]);
        assert!(build(&scene(m), ColourSource::Auto).is_err());
    }
}
