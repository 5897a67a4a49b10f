//! Mesh facts computed by the tests themselves, independently of the crate, and assertions on
//! them (the Manifold habit: test helpers that check counts and strictness).
//!
//! Definitions (the same as in `reference/generate.py`):
//! - signed volume: sum over triangles of `det(v0, v1, v2) / 6` about the origin;
//! - Euler characteristic: referenced vertices - undirected edges + triangles;
//! - generalised winding number: sum of the triangles' signed solid angles over `4 pi`
//!   (Van Oosterom and Strackee's formula, as libigl computes it);
//! - signed distance: unsigned distance, negative where the winding number exceeds 1/2.

use std::collections::{BTreeSet, HashMap};

use mosculp::mesh::Mesh;
use nalgebra::{Point3, Vector3};
use parry3d_f64::math::Isometry;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh;

/// For each undirected edge `(min, max)`: how many triangles use it, and how many of those
/// run min -> max (the rest run max -> min).
pub fn edge_uses(mesh: &Mesh) -> HashMap<(u32, u32), (usize, usize)> {
    let mut uses: HashMap<(u32, u32), (usize, usize)> = HashMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = uses.entry((a.min(b), a.max(b))).or_default();
            e.0 += 1;
            if a < b {
                e.1 += 1;
            }
        }
    }
    uses
}

/// Counts of an edge census: boundary (one triangle), manifold (two), non-manifold (more).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeCensus {
    /// Undirected edges.
    pub edges: usize,
    /// Edges of one triangle.
    pub boundary: usize,
    /// Edges of three or more triangles.
    pub nonmanifold: usize,
    /// Edges of two triangles that run the same way (inconsistent orientation).
    pub misoriented: usize,
}

/// The edge census of a mesh.
pub fn edge_census(mesh: &Mesh) -> EdgeCensus {
    let uses = edge_uses(mesh);
    EdgeCensus {
        edges: uses.len(),
        boundary: uses.values().filter(|u| u.0 == 1).count(),
        nonmanifold: uses.values().filter(|u| u.0 > 2).count(),
        misoriented: uses.values().filter(|u| u.0 == 2 && u.1 != 1).count(),
    }
}

/// Referenced vertices - undirected edges + triangles.
pub fn euler_characteristic(mesh: &Mesh) -> i64 {
    let referenced: BTreeSet<u32> = mesh.triangles.iter().flatten().copied().collect();
    referenced.len() as i64 - edge_uses(mesh).len() as i64 + mesh.triangles.len() as i64
}

/// Sum of `det(v0, v1, v2) / 6` (the enclosed volume of a closed, outward mesh).
pub fn signed_volume(mesh: &Mesh) -> f64 {
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize].coords);
            a.dot(&b.cross(&c))
        })
        .sum::<f64>()
        / 6.0
}

/// Total triangle area.
pub fn area(mesh: &Mesh) -> f64 {
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            (b - a).cross(&(c - a)).norm() / 2.0
        })
        .sum()
}

/// The generalised winding number of the mesh at `p`: 1 inside a closed outward mesh, 0
/// outside, fractional for open meshes.
pub fn winding_number(mesh: &Mesh, p: &Point3<f64>) -> f64 {
    let mut total = 0.0;
    for t in &mesh.triangles {
        let [a, b, c]: [Vector3<f64>; 3] = t.map(|i| mesh.positions[i as usize] - p);
        let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
        let num = a.dot(&b.cross(&c));
        let den = la * lb * lc + a.dot(&b) * lc + b.dot(&c) * la + c.dot(&a) * lb;
        total += 2.0 * num.atan2(den);
    }
    total / (4.0 * std::f64::consts::PI)
}

/// A parry triangle mesh of the same vertices and triangles (no flags: no merging, no
/// topology, so awkward meshes stay as they are).
pub fn parry_trimesh(mesh: &Mesh) -> TriMesh {
    TriMesh::new(mesh.positions.clone(), mesh.triangles.clone()).expect("non-empty mesh")
}

/// Distance from `p` to the nearest point of the surface (parry's point projection).
pub fn unsigned_distance(tm: &TriMesh, p: &Point3<f64>) -> f64 {
    let proj = tm.project_point(&Isometry::identity(), p, false);
    (proj.point - p).norm()
}

/// Signed distance: negative where the winding number exceeds 1/2.
pub fn signed_distance(mesh: &Mesh, tm: &TriMesh, p: &Point3<f64>) -> f64 {
    let d = unsigned_distance(tm, p);
    if winding_number(mesh, p) > 0.5 {
        -d
    } else {
        d
    }
}

/// Asserts a mesh is a solid: finite, every edge in exactly two triangles running opposite
/// ways, indices in range, positive enclosed volume.
#[track_caller]
pub fn assert_solid(mesh: &Mesh, what: &str) {
    assert!(!mesh.triangles.is_empty(), "{what}: no triangles");
    assert!(
        mesh.positions
            .iter()
            .all(|p| p.iter().all(|c| c.is_finite())),
        "{what}: non-finite vertex"
    );
    let n = mesh.positions.len() as u32;
    assert!(
        mesh.triangles.iter().flatten().all(|&i| i < n),
        "{what}: index out of range"
    );
    let census = edge_census(mesh);
    assert_eq!(census.boundary, 0, "{what}: boundary edges");
    assert_eq!(census.nonmanifold, 0, "{what}: non-manifold edges");
    assert_eq!(
        census.misoriented, 0,
        "{what}: inconsistently oriented edges"
    );
    assert!(
        signed_volume(mesh) > 0.0,
        "{what}: not outward (volume <= 0)"
    );
}

/// Connected components through shared vertex indices (union-find over the triangles).
pub fn components(mesh: &Mesh) -> usize {
    let mut parent: Vec<usize> = (0..mesh.positions.len()).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    for t in &mesh.triangles {
        let a = find(&mut parent, t[0] as usize);
        for &v in &t[1..] {
            let b = find(&mut parent, v as usize);
            parent[b] = a;
        }
    }
    let mut roots: Vec<usize> = mesh
        .triangles
        .iter()
        .map(|t| find(&mut parent, t[0] as usize))
        .collect();
    roots.sort_unstable();
    roots.dedup();
    roots.len()
}
