//! The crate's boolean engine (manifold-rust) seen from the tests: meshes in and out through
//! its f64 mesh type, positions only.

use manifold_rust::manifold::Manifold;
use manifold_rust::types::MeshGL64;
use mosculp::mesh::Mesh;
use nalgebra::Point3;

/// The engine's solid of a closed mesh (its status tells whether it took it).
pub fn manifold_of(m: &Mesh) -> Manifold {
    let mesh = MeshGL64 {
        num_prop: 3,
        vert_properties: m.positions.iter().flat_map(|p| [p.x, p.y, p.z]).collect(),
        tri_verts: m.triangles.iter().flatten().map(|&i| i as u64).collect(),
        ..Default::default()
    };
    Manifold::from_mesh_gl64(&mesh)
}

/// The mesh of an engine solid, in f64 (no colours).
pub fn mesh_of(m: &Manifold) -> Mesh {
    let gl = m.get_mesh_gl64(-1);
    let n = gl.num_prop as usize;
    Mesh {
        positions: gl
            .vert_properties
            .chunks_exact(n)
            .map(|v| Point3::new(v[0], v[1], v[2]))
            .collect(),
        triangles: gl
            .tri_verts
            .chunks_exact(3)
            .map(|t| [t[0] as u32, t[1] as u32, t[2] as u32])
            .collect(),
        colours: None,
    }
}
