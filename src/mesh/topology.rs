//! Combinatorial structure of a mesh: the shared edge map, Euler characteristic, genus,
//! connected components, and the watertight, manifold and orientation checks.
//!
//! Everything here is built from one [`EdgeTopology`], made in linear time by a counting sort
//! of the half-edges on their smaller vertex (no hashing), so a mesh of a few million
//! triangles is checked in a fraction of a second.

use super::{winding, Aabb, Mesh};

/// The undirected edges of a mesh and the triangles that use each, built once and shared by
/// all the topological checks.
///
/// Half-edge `h = 3 t + k` runs from `triangles[t][k]` to `triangles[t][(k + 1) % 3]`.
/// Triangles with a repeated index give self-loop edges `[v, v]`, counted like any other.
#[derive(Clone, Debug)]
pub struct EdgeTopology {
    /// The unique undirected edges `[lo, hi]` with `lo <= hi`, sorted.
    pub edges: Vec<[u32; 2]>,
    /// `edge_half_edges[edge_offsets[e]..edge_offsets[e + 1]]` are the half-edges of edge `e`,
    /// in increasing order.
    pub edge_offsets: Vec<u32>,
    /// Half-edge indices grouped by edge (see `edge_offsets`).
    pub edge_half_edges: Vec<u32>,
    /// Number of distinct vertices used by at least one triangle.
    pub referenced_vertices: usize,
    /// Edges used by exactly one triangle.
    pub boundary_edges: usize,
    /// Edges used by three or more triangles.
    pub non_manifold_edges: usize,
    /// Edges used by two or more triangles that are not traversed equally often in each
    /// direction (for an edge of two triangles: both traverse it the same way).
    pub misoriented_edges: usize,
    /// Number of triangles the map was built from.
    pub triangle_count: usize,
    /// Size of the vertex index space (`max(positions, largest index + 1)`).
    pub vertex_slots: usize,
}

impl EdgeTopology {
    /// Builds the edge map of `mesh` in O(V + F).
    pub fn new(mesh: &Mesh) -> Self {
        let tris = &mesh.triangles;
        let n = vertex_slots(mesh);
        let nh = tris.len() * 3;
        assert!(
            nh < u32::MAX as usize,
            "mesh too large for 32-bit half-edge ids"
        );
        // Counting sort of half-edges on their smaller endpoint.
        let mut start = vec![0u32; n + 1];
        let mut referenced = vec![false; n];
        for tri in tris {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                start[a.min(b) as usize + 1] += 1;
                referenced[tri[k] as usize] = true;
            }
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        // Entries are (hi << 32 | h): sorting a bucket groups equal `hi`, half-edges ascending.
        let mut bucket = vec![0u64; nh];
        for (t, tri) in tris.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let lo = a.min(b) as usize;
                bucket[fill[lo] as usize] = ((a.max(b) as u64) << 32) | (3 * t + k) as u64;
                fill[lo] += 1;
            }
        }
        drop(fill);
        let mut edges = Vec::with_capacity(nh / 2 + 1);
        let mut edge_offsets = Vec::with_capacity(nh / 2 + 2);
        let mut edge_half_edges = Vec::with_capacity(nh);
        let (mut boundary, mut non_manifold, mut misoriented) = (0, 0, 0);
        for lo in 0..n {
            let s = &mut bucket[start[lo] as usize..start[lo + 1] as usize];
            if s.len() > 1 {
                if s.len() < 16 {
                    insertion_sort(s);
                } else {
                    s.sort_unstable();
                }
            }
            let mut i = 0;
            while i < s.len() {
                let hi = (s[i] >> 32) as u32;
                let mut j = i;
                let mut forward = 0usize;
                edge_offsets.push(edge_half_edges.len() as u32);
                while j < s.len() && (s[j] >> 32) as u32 == hi {
                    let h = (s[j] & 0xffff_ffff) as u32;
                    edge_half_edges.push(h);
                    let (t, k) = (h as usize / 3, h as usize % 3);
                    if tris[t][k] as usize == lo {
                        forward += 1;
                    }
                    j += 1;
                }
                let count = j - i;
                match count {
                    1 => boundary += 1,
                    2 => {}
                    _ => non_manifold += 1,
                }
                if count >= 2 && 2 * forward != count {
                    misoriented += 1;
                }
                edges.push([lo as u32, hi]);
                i = j;
            }
        }
        edge_offsets.push(edge_half_edges.len() as u32);
        EdgeTopology {
            edges,
            edge_offsets,
            edge_half_edges,
            referenced_vertices: referenced.iter().filter(|&&r| r).count(),
            boundary_edges: boundary,
            non_manifold_edges: non_manifold,
            misoriented_edges: misoriented,
            triangle_count: tris.len(),
            vertex_slots: n,
        }
    }

    /// Number of unique undirected edges.
    pub fn edge_count(&self) -> usize {
        self.edges.len()
    }

    /// The half-edges (`3 t + k`) of edge `e`.
    pub fn half_edges(&self, e: usize) -> &[u32] {
        &self.edge_half_edges[self.edge_offsets[e] as usize..self.edge_offsets[e + 1] as usize]
    }

    /// Every edge has exactly two triangles, and there is at least one triangle.
    pub fn is_watertight(&self) -> bool {
        self.triangle_count > 0 && self.boundary_edges == 0 && self.non_manifold_edges == 0
    }

    /// No edge has more than two triangles.
    pub fn is_edge_manifold(&self) -> bool {
        self.non_manifold_edges == 0
    }

    /// Every shared edge is traversed once in each direction (equally often each way where
    /// more than two triangles share it).
    pub fn is_consistently_oriented(&self) -> bool {
        self.misoriented_edges == 0
    }

    /// `V - E + F`, with `V` the referenced vertices.
    pub fn euler_characteristic(&self) -> i64 {
        self.referenced_vertices as i64 - self.edges.len() as i64 + self.triangle_count as i64
    }
}

fn insertion_sort(s: &mut [u64]) {
    for i in 1..s.len() {
        let x = s[i];
        let mut j = i;
        while j > 0 && s[j - 1] > x {
            s[j] = s[j - 1];
            j -= 1;
        }
        s[j] = x;
    }
}

/// Union-find with path halving; the smaller index becomes the root (deterministic).
pub(crate) struct UnionFind {
    parent: Vec<u32>,
}

impl UnionFind {
    pub(crate) fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n as u32).collect(),
        }
    }

    pub(crate) fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let g = self.parent[self.parent[x as usize] as usize];
            self.parent[x as usize] = g;
            x = g;
        }
        x
    }

    pub(crate) fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            let (lo, hi) = (ra.min(rb), ra.max(rb));
            self.parent[hi as usize] = lo;
        }
    }
}

/// Connected components of the triangles (through shared vertices).
pub(crate) struct Components {
    /// Component of each triangle; component 0 is the largest.
    pub(crate) triangle_label: Vec<u32>,
    /// Number of triangles in each component.
    pub(crate) sizes: Vec<usize>,
}

impl Components {
    pub(crate) fn new(mesh: &Mesh, vertex_slots: usize) -> Self {
        let mut uf = UnionFind::new(vertex_slots);
        for tri in &mesh.triangles {
            uf.union(tri[0], tri[1]);
            uf.union(tri[0], tri[2]);
        }
        // Number roots in order of first appearance, then sort by size (largest first, ties
        // by first triangle).
        let mut root_id = vec![u32::MAX; vertex_slots];
        let mut first_ids = Vec::new();
        let mut raw = Vec::with_capacity(mesh.triangles.len());
        for tri in &mesh.triangles {
            let r = uf.find(tri[0]) as usize;
            if root_id[r] == u32::MAX {
                root_id[r] = first_ids.len() as u32;
                first_ids.push(0usize);
            }
            let id = root_id[r];
            first_ids[id as usize] += 1;
            raw.push(id);
        }
        let mut order: Vec<usize> = (0..first_ids.len()).collect();
        order.sort_by(|&a, &b| first_ids[b].cmp(&first_ids[a]).then(a.cmp(&b)));
        let mut rank = vec![0u32; order.len()];
        for (new, &old) in order.iter().enumerate() {
            rank[old] = new as u32;
        }
        Components {
            triangle_label: raw.iter().map(|&r| rank[r as usize]).collect(),
            sizes: order.iter().map(|&o| first_ids[o]).collect(),
        }
    }

    pub(crate) fn count(&self) -> usize {
        self.sizes.len()
    }

    pub(crate) fn lists(&self) -> Vec<Vec<usize>> {
        let mut out: Vec<Vec<usize>> = self.sizes.iter().map(|&s| Vec::with_capacity(s)).collect();
        for (t, &l) in self.triangle_label.iter().enumerate() {
            out[l as usize].push(t);
        }
        out
    }

    /// Euler characteristic of each component.
    pub(crate) fn euler(&self, mesh: &Mesh, topo: &EdgeTopology) -> Vec<i64> {
        let mut chi: Vec<i64> = self.sizes.iter().map(|&s| s as i64).collect();
        for e in 0..topo.edge_count() {
            let h = topo.half_edges(e)[0] as usize;
            chi[self.triangle_label[h / 3] as usize] -= 1;
        }
        let mut seen = vec![false; topo.vertex_slots];
        for (t, tri) in mesh.triangles.iter().enumerate() {
            for &v in tri {
                if !seen[v as usize] {
                    seen[v as usize] = true;
                    chi[self.triangle_label[t] as usize] += 1;
                }
            }
        }
        chi
    }

    /// Genus summed over components, `None` unless closed, edge-manifold and every component's
    /// Euler characteristic is even and at most 2.
    pub(crate) fn genus(&self, mesh: &Mesh, topo: &EdgeTopology) -> Option<i64> {
        if !topo.is_watertight() {
            return None;
        }
        let mut g = 0;
        for chi in self.euler(mesh, topo) {
            if chi % 2 != 0 || chi > 2 {
                return None;
            }
            g += (2 - chi) / 2;
        }
        Some(g)
    }

    /// Signed volume of each component (about the mesh's bounding-box centre).
    pub(crate) fn volumes(&self, mesh: &Mesh) -> Vec<f64> {
        let c = mesh
            .bounding_box()
            .map(|b| b.center())
            .unwrap_or_else(nalgebra::Point3::origin);
        let mut vol = vec![super::metrics::Neumaier::default(); self.count()];
        for (t, &l) in self.triangle_label.iter().enumerate() {
            if let Some([a, b, d]) = mesh.triangle_points(t) {
                vol[l as usize].add((a - c).dot(&(b - c).cross(&(d - c))) / 6.0);
            }
        }
        vol.iter().map(|v| v.sum()).collect()
    }

    /// Whether a closed mesh is wound outward: every component encloses positive volume, or
    /// is a cavity (negative volume, lying inside the rest of the mesh: winding number 1).
    pub(crate) fn outward(&self, mesh: &Mesh, topo: &EdgeTopology) -> bool {
        self.inward_count(mesh, topo).is_some_and(|n| n == 0)
    }

    /// Number of components wound inside out (see [`Components::outward`]); `None` when the
    /// mesh is not closed.
    pub(crate) fn inward_count(&self, mesh: &Mesh, topo: &EdgeTopology) -> Option<usize> {
        if !topo.is_watertight() {
            return None;
        }
        let vols = self.volumes(mesh);
        if vols.iter().all(|&v| v > 0.0) {
            return Some(0);
        }
        let lists = self.lists();
        let boxes: Vec<Option<Aabb>> = lists
            .iter()
            .map(|ts| {
                Aabb::from_points(
                    ts.iter()
                        .flat_map(|&t| mesh.triangles[t])
                        .filter_map(|v| mesh.positions.get(v as usize)),
                )
            })
            .collect();
        let mut bad = 0;
        for (c, &v) in vols.iter().enumerate() {
            if v > 0.0 {
                continue;
            }
            if v.is_nan() || v == 0.0 {
                bad += 1;
                continue;
            }
            // A cavity: a point on it must lie inside the rest (winding number 1).
            let probe = lists[c]
                .iter()
                .filter_map(|&t| mesh.triangle_points(t))
                .map(|[a, b, d]| {
                    (
                        (b - a).cross(&(d - a)).norm(),
                        (a.coords + b.coords + d.coords) / 3.0,
                    )
                })
                .max_by(|x, y| x.0.total_cmp(&y.0))
                .map(|(_, p)| nalgebra::Point3::from(p));
            let Some(p) = probe else {
                bad += 1;
                continue;
            };
            let mut w = 0.0;
            for (o, ts) in lists.iter().enumerate() {
                if o == c || !boxes[o].is_some_and(|b| b.contains(&p)) {
                    continue;
                }
                w += winding::winding_number_of(mesh, ts.iter().copied(), &p);
            }
            if (w - 1.0).abs() > 0.25 {
                bad += 1;
            }
        }
        Some(bad)
    }
}

/// Vertices around which the triangles do not form a single fan (a disc, or a half-disc on
/// the boundary), and endpoints of edges with more than two triangles. Sorted.
pub(crate) fn non_manifold_vertices(mesh: &Mesh, topo: &EdgeTopology) -> Vec<u32> {
    let tris = &mesh.triangles;
    let mut uf = UnionFind::new(tris.len() * 3);
    let mut bad = vec![false; topo.vertex_slots];
    let corner = |h: u32, v: u32| -> u32 {
        let t = h as usize / 3;
        let k = (0..3).find(|&k| tris[t][k] == v).unwrap_or(0);
        (3 * t + k) as u32
    };
    for e in 0..topo.edge_count() {
        let [lo, hi] = topo.edges[e];
        let hs = topo.half_edges(e);
        if hs.len() > 2 {
            bad[lo as usize] = true;
            bad[hi as usize] = true;
        }
        if hs.len() != 2 || lo == hi {
            continue;
        }
        for v in [lo, hi] {
            uf.union(corner(hs[0], v), corner(hs[1], v));
        }
    }
    let mut fans = vec![0u32; topo.vertex_slots];
    for (t, tri) in tris.iter().enumerate() {
        for (k, &v) in tri.iter().enumerate() {
            let c = (3 * t + k) as u32;
            if uf.find(c) == c {
                fans[v as usize] += 1;
            }
        }
    }
    (0..topo.vertex_slots as u32)
        .filter(|&v| bad[v as usize] || fans[v as usize] > 1)
        .collect()
}

/// Size of the vertex index space of `mesh`: `max(positions, largest index + 1)`.
fn vertex_slots(mesh: &Mesh) -> usize {
    mesh.triangles
        .iter()
        .flatten()
        .map(|&i| i as usize + 1)
        .max()
        .unwrap_or(0)
        .max(mesh.positions.len())
}

impl Mesh {
    /// The shared edge map; build it once when several checks are needed.
    pub fn topology(&self) -> EdgeTopology {
        EdgeTopology::new(self)
    }

    /// Euler characteristic `V - E + F`, counting only vertices used by a triangle.
    pub fn euler_characteristic(&self) -> i64 {
        self.topology().euler_characteristic()
    }

    /// Total genus: the sum over connected components of `(2 - chi) / 2`.
    ///
    /// `None` unless the mesh is closed and edge-manifold ([`Mesh::is_watertight`]) and every
    /// component's Euler characteristic is even and at most 2 (a pinched vertex joining two
    /// shells makes it odd or larger). A sphere has genus 0, a torus 1; two spheres 0.
    pub fn genus(&self) -> Option<i64> {
        let topo = self.topology();
        Components::new(self, topo.vertex_slots).genus(self, &topo)
    }

    /// Connected components as lists of triangle indices (triangles are connected when they
    /// share a vertex). Largest component first, ties broken by the smallest triangle index;
    /// indices ascending in each list.
    pub fn connected_components(&self) -> Vec<Vec<usize>> {
        // Only the index space is needed, not the edge map.
        Components::new(self, vertex_slots(self)).lists()
    }

    /// One mesh per connected component (order of [`Mesh::connected_components`]), each with
    /// only its own vertices (and their colours), in their original order.
    pub fn split_components(&self) -> Vec<Mesh> {
        self.connected_components()
            .iter()
            .map(|ts| {
                let mut m = Mesh {
                    positions: self.positions.clone(),
                    triangles: ts.iter().map(|&t| self.triangles[t]).collect(),
                    colours: self.colours.clone(),
                };
                m.remove_unreferenced_vertices();
                m
            })
            .collect()
    }

    /// Every edge is shared by exactly two triangles (and there is at least one triangle).
    pub fn is_watertight(&self) -> bool {
        self.topology().is_watertight()
    }

    /// No edge is shared by more than two triangles.
    pub fn is_edge_manifold(&self) -> bool {
        self.topology().is_edge_manifold()
    }

    /// Vertices whose triangles do not form one fan (disc or half-disc), or that lie on an
    /// edge with more than two triangles; sorted ascending.
    pub fn non_manifold_vertices(&self) -> Vec<u32> {
        non_manifold_vertices(self, &self.topology())
    }

    /// Each shared edge is traversed once in each direction by its two triangles.
    pub fn is_consistently_oriented(&self) -> bool {
        self.topology().is_consistently_oriented()
    }

    /// The mesh is closed and wound outward: every connected component encloses positive
    /// signed volume, except cavities, which are components with negative volume lying inside
    /// the rest of the mesh (generalized winding number 1 there). Nested positive shells
    /// (overlapping solids) are not rejected here.
    pub fn is_outward(&self) -> bool {
        let topo = self.topology();
        Components::new(self, topo.vertex_slots).outward(self, &topo)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use nalgebra::Point3;

    /// A closed cube of 12 triangles, outward, side `s`, min corner at `o`.
    pub(crate) fn cube(o: [f64; 3], s: f64) -> Mesh {
        let p = |x: f64, y: f64, z: f64| Point3::new(o[0] + s * x, o[1] + s * y, o[2] + s * z);
        let positions = vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(1., 1., 0.),
            p(0., 1., 0.),
            p(0., 0., 1.),
            p(1., 0., 1.),
            p(1., 1., 1.),
            p(0., 1., 1.),
        ];
        let triangles = vec![
            [0, 2, 1],
            [0, 3, 2],
            [4, 5, 6],
            [4, 6, 7],
            [0, 1, 5],
            [0, 5, 4],
            [1, 2, 6],
            [1, 6, 5],
            [2, 3, 7],
            [2, 7, 6],
            [3, 0, 4],
            [3, 4, 7],
        ];
        Mesh::new(positions, triangles)
    }

    /// A square torus (a 3x3 ring of unit cells with the centre removed), built from quads.
    pub(crate) fn square_torus() -> Mesh {
        // Vertices on a 4x4 grid at z = 0 and z = 1; faces of the 8 ring cells' outer skin.
        let mut positions = Vec::new();
        for z in 0..2 {
            for y in 0..4 {
                for x in 0..4 {
                    positions.push(Point3::new(x as f64, y as f64, z as f64));
                }
            }
        }
        let id = |x: usize, y: usize, z: usize| (x + 4 * y + 16 * z) as u32;
        let mut triangles = Vec::new();
        let mut quad = |a: u32, b: u32, c: u32, d: u32| {
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        };
        for y in 0..3 {
            for x in 0..3 {
                if x == 1 && y == 1 {
                    continue;
                }
                // bottom (normal -z) and top (+z)
                quad(
                    id(x, y, 0),
                    id(x, y + 1, 0),
                    id(x + 1, y + 1, 0),
                    id(x + 1, y, 0),
                );
                quad(
                    id(x, y, 1),
                    id(x + 1, y, 1),
                    id(x + 1, y + 1, 1),
                    id(x, y + 1, 1),
                );
            }
        }
        // Side walls: between an occupied cell and an empty one (or outside).
        let occ =
            |x: i32, y: i32| (0..3).contains(&x) && (0..3).contains(&y) && !(x == 1 && y == 1);
        for y in 0..3i32 {
            for x in 0..3i32 {
                if !occ(x, y) {
                    continue;
                }
                let (ux, uy) = (x as usize, y as usize);
                if !occ(x + 1, y) {
                    quad(
                        id(ux + 1, uy, 0),
                        id(ux + 1, uy + 1, 0),
                        id(ux + 1, uy + 1, 1),
                        id(ux + 1, uy, 1),
                    );
                }
                if !occ(x - 1, y) {
                    quad(
                        id(ux, uy, 0),
                        id(ux, uy, 1),
                        id(ux, uy + 1, 1),
                        id(ux, uy + 1, 0),
                    );
                }
                if !occ(x, y + 1) {
                    quad(
                        id(ux, uy + 1, 0),
                        id(ux, uy + 1, 1),
                        id(ux + 1, uy + 1, 1),
                        id(ux + 1, uy + 1, 0),
                    );
                }
                if !occ(x, y - 1) {
                    quad(
                        id(ux, uy, 0),
                        id(ux + 1, uy, 0),
                        id(ux + 1, uy, 1),
                        id(ux, uy, 1),
                    );
                }
            }
        }
        Mesh::new(positions, triangles)
    }

    #[test]
    fn cube_topology() {
        let m = cube([0.0; 3], 1.0);
        let t = m.topology();
        assert_eq!(t.edge_count(), 18);
        assert_eq!(t.euler_characteristic(), 2);
        assert!(t.is_watertight() && t.is_edge_manifold() && t.is_consistently_oriented());
        assert_eq!(m.genus(), Some(0));
        assert!(m.is_outward());
        assert!(m.non_manifold_vertices().is_empty());
        let mut f = m.clone();
        f.flip_winding();
        assert!(f.is_consistently_oriented() && !f.is_outward());
    }

    #[test]
    fn torus_has_genus_one() {
        let m = square_torus();
        assert!(m.is_watertight(), "{:?}", m.topology());
        assert!(m.is_consistently_oriented());
        assert_eq!(m.euler_characteristic(), 0);
        assert_eq!(m.genus(), Some(1));
        assert!(m.is_outward());
        assert!((m.signed_volume() - 8.0).abs() < 1e-12);
    }

    #[test]
    fn open_and_broken_meshes() {
        let mut m = cube([0.0; 3], 1.0);
        m.triangles.pop();
        let t = m.topology();
        assert_eq!(t.boundary_edges, 3);
        assert!(!t.is_watertight() && t.is_edge_manifold() && t.is_consistently_oriented());
        assert_eq!(m.genus(), None);
        assert!(!m.is_outward());
        // One triangle flipped: three misoriented edges.
        let mut m = cube([0.0; 3], 1.0);
        m.triangles[0].swap(1, 2);
        assert_eq!(m.topology().misoriented_edges, 3);
        // A fin: a third triangle on an existing edge.
        let mut m = cube([0.0; 3], 1.0);
        m.positions.push(Point3::new(0.5, 0.5, -1.0));
        m.triangles.push([0, 2, 8]);
        let t = m.topology();
        assert_eq!(t.non_manifold_edges, 1);
        assert!(!t.is_edge_manifold());
        let nmv = m.non_manifold_vertices();
        assert!(nmv.contains(&0) && nmv.contains(&2));
    }

    #[test]
    fn components_and_pinched_vertex() {
        let mut m = cube([0.0; 3], 1.0);
        let small = cube([3.0, 0.0, 0.0], 0.5);
        let big = cube([-5.0, 0.0, 0.0], 2.0);
        m.append(&small);
        m.append(&big);
        // Equal sizes: ordered by first triangle.
        let c = m.connected_components();
        assert_eq!(c.len(), 3);
        assert_eq!(c[0], (0..12).collect::<Vec<_>>());
        assert_eq!(c[1], (12..24).collect::<Vec<_>>());
        let parts = m.split_components();
        assert_eq!(parts.len(), 3);
        assert_eq!(parts[1].positions.len(), 8);
        assert!((parts[1].signed_volume() - 0.125).abs() < 1e-12);
        assert_eq!(m.genus(), Some(0));
        assert_eq!(m.euler_characteristic(), 6);
        // Two cubes sharing one corner vertex: watertight and edge-manifold, but vertex 6 of
        // the first is pinched.
        let mut a = cube([0.0; 3], 1.0);
        let b = cube([1.0, 1.0, 1.0], 1.0);
        let off = a.positions.len() as u32;
        a.append(&b);
        for t in a.triangles.iter_mut().skip(12) {
            for v in t.iter_mut() {
                if *v == off {
                    *v = 6;
                }
            }
        }
        a.remove_unreferenced_vertices();
        assert!(a.is_watertight());
        assert_eq!(a.non_manifold_vertices(), vec![6]);
        assert_eq!(a.connected_components().len(), 1);
        assert_eq!(a.euler_characteristic(), 3);
        assert_eq!(a.genus(), None);
    }

    #[test]
    fn cavity_counts_as_outward() {
        let mut m = cube([0.0; 3], 3.0);
        let mut hole = cube([1.0, 1.0, 1.0], 1.0);
        hole.flip_winding();
        m.append(&hole);
        assert!(m.is_outward());
        assert!((m.signed_volume() - 26.0).abs() < 1e-12);
        // The same inverted cube outside the big one is not a cavity.
        let mut m = cube([0.0; 3], 3.0);
        let mut bad = cube([5.0, 1.0, 1.0], 1.0);
        bad.flip_winding();
        m.append(&bad);
        assert!(!m.is_outward());
    }
}
