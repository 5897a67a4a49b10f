//! Holes in a mesh from elsewhere: its boundary loops, each closed by triangles (a
//! constrained Delaunay triangulation of the loop projected on its own plane, by `spade`, or
//! a fan about the loop's centre where the projection folds over itself).

use crate::mesh::{EdgeTopology, Mesh};
use nalgebra::{Point3, Vector3};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use std::collections::HashMap;

/// What [`fill_holes`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Holes {
    /// Boundary loops closed.
    pub filled: usize,
    /// Edges of the longest loop closed.
    pub largest_edges: usize,
    /// Loops whose projection folds over itself, closed by a fan about their centre (one
    /// vertex added each).
    pub fanned: usize,
    /// Boundary edges left open: they form no loop (a chain through a vertex where the surface
    /// pinches, or edges of triangles wound against their neighbours).
    pub open_edges: usize,
}

impl Holes {
    /// A note for the print report (`"filled 3 holes (largest 41 edges)"`), or `None` when no
    /// hole was filled.
    pub fn note(&self) -> Option<String> {
        (self.filled > 0).then(|| {
            format!(
                "filled {} hole{} (largest {} edges)",
                self.filled,
                if self.filled == 1 { "" } else { "s" },
                self.largest_edges
            )
        })
    }
}

/// The boundary loops of `mesh`: chains of edges used by one triangle each, in the direction
/// their triangle traverses them, each closed (its last vertex leads back to its first).
/// Returns the loops and the number of boundary edges that close no loop.
pub fn boundary_loops(mesh: &Mesh) -> (Vec<Vec<u32>>, usize) {
    let topo = EdgeTopology::new(mesh);
    let mut outgoing: HashMap<u32, Vec<u32>> = HashMap::new();
    let mut total = 0usize;
    for e in 0..topo.edge_count() {
        if let [h] = *topo.half_edges(e) {
            let (t, k) = (h as usize / 3, h as usize % 3);
            let tri = mesh.triangles[t];
            outgoing.entry(tri[k]).or_default().push(tri[(k + 1) % 3]);
            total += 1;
        }
    }
    let mut starts: Vec<u32> = outgoing.keys().copied().collect();
    starts.sort_unstable();
    let mut loops = Vec::new();
    let mut used = 0usize;
    for start in starts {
        while let Some(next) = outgoing.get_mut(&start).and_then(Vec::pop) {
            let mut chain = vec![start];
            let mut cur = next;
            let closed = loop {
                if cur == start {
                    break true;
                }
                chain.push(cur);
                match outgoing.get_mut(&cur).and_then(Vec::pop) {
                    Some(n) => cur = n,
                    None => break false,
                }
            };
            if closed && chain.len() >= 3 {
                used += chain.len();
                loops.push(chain);
            }
        }
    }
    (loops, total - used)
}

/// Closes every boundary loop of `mesh` with triangles wound against the loop (so that they
/// agree with the triangles beside it), new triangles appended after the old. Orient the
/// mesh first ([`super::orient`]): loops are followed in their triangles' direction.
pub fn fill_holes(mesh: &mut Mesh) -> Holes {
    let (loops, open_edges) = boundary_loops(mesh);
    let mut out = Holes {
        open_edges,
        ..Holes::default()
    };
    for chain in &loops {
        let points: Vec<Point3<f64>> = chain.iter().map(|&i| mesh.positions[i as usize]).collect();
        match triangulate_loop(&points) {
            Some(tris) => mesh
                .triangles
                .extend(tris.iter().map(|t| t.map(|k| chain[k]))),
            None => {
                fan(mesh, chain, &points);
                out.fanned += 1;
            }
        }
        out.filled += 1;
        out.largest_edges = out.largest_edges.max(chain.len());
    }
    out
}

/// Closes `chain` by a fan about its centroid (a new vertex, coloured as the loop's first).
fn fan(mesh: &mut Mesh, chain: &[u32], points: &[Point3<f64>]) {
    let centre =
        Point3::from(points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / points.len() as f64);
    let c = mesh.positions.len() as u32;
    mesh.positions.push(centre);
    if let Some(colours) = &mut mesh.colours {
        let first = colours
            .get(chain[0] as usize)
            .copied()
            .unwrap_or(crate::mesh::WHITE);
        colours.push(first);
    }
    for i in 0..chain.len() {
        let (a, b) = (chain[i], chain[(i + 1) % chain.len()]);
        mesh.triangles.push([b, a, c]);
    }
}

/// Triangles (indices into `points`) closing the loop `points`, wound against it: its
/// constrained Delaunay triangulation in the plane of its Newell normal, the triangles inside
/// the loop kept. `None` when the loop is degenerate or its projection crosses itself.
fn triangulate_loop(points: &[Point3<f64>]) -> Option<Vec<[usize; 3]>> {
    let m = points.len();
    if m == 3 {
        return Some(vec![[0, 2, 1]]);
    }
    let mut normal = Vector3::zeros();
    for i in 0..m {
        normal += points[i].coords.cross(&points[(i + 1) % m].coords);
    }
    let n = normal.try_normalize(1e-300)?;
    let u = n
        .cross(&if n.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        })
        .normalize();
    let w = n.cross(&u);
    // (u, w, n) is right-handed, so the loop runs counter-clockwise in (u, w).
    let flat: Vec<[f64; 2]> = points
        .iter()
        .map(|p| [p.coords.dot(&u), p.coords.dot(&w)])
        .collect();
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
    let mut handles = Vec::with_capacity(m);
    for p in &flat {
        handles.push(cdt.insert(Point2::new(p[0], p[1])).ok()?);
    }
    let mut index = HashMap::with_capacity(m);
    for (k, h) in handles.iter().enumerate() {
        if index.insert(h.index(), k).is_some() {
            // Two corners of the loop project to one point.
            return None;
        }
    }
    for i in 0..m {
        if cdt
            .try_add_constraint(handles[i], handles[(i + 1) % m])
            .len()
            != 1
        {
            return None;
        }
    }
    let mut tris = Vec::with_capacity(m - 2);
    for face in cdt.inner_faces() {
        let [a, b, c] = face.vertices().map(|v| index[&v.fix().index()]);
        let centroid = [0, 1].map(|k| (flat[a][k] + flat[b][k] + flat[c][k]) / 3.0);
        if inside(&flat, centroid) {
            // Counter-clockwise in the plane, as the loop: reversed to run against it.
            tris.push([a, c, b]);
        }
    }
    (tris.len() == m - 2).then_some(tris)
}

/// Whether `p` lies inside the polygon `poly` (even-odd rule).
fn inside(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut odd = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
        {
            odd = !odd;
        }
        j = i;
    }
    odd
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{box_mesh, uv_sphere};

    #[test]
    fn a_box_without_its_top_is_closed_again() {
        let full = box_mesh([0.0; 3], [1.0; 3]);
        // Drop the two triangles whose corners all lie at z = 1.
        let mut m = full.clone();
        m.triangles
            .retain(|t| !t.iter().all(|&i| m.positions[i as usize].z == 1.0));
        assert_eq!(m.triangles.len(), 10);
        let (loops, open) = boundary_loops(&m);
        assert_eq!((loops.len(), loops[0].len(), open), (1, 4, 0));
        let h = fill_holes(&mut m);
        assert_eq!((h.filled, h.largest_edges, h.fanned), (1, 4, 0));
        assert!(m.is_watertight() && m.is_outward());
        assert!((m.signed_volume() - 1.0).abs() < 1e-12);
        assert_eq!(h.note().unwrap(), "filled 1 hole (largest 4 edges)");
    }

    #[test]
    fn a_sphere_with_a_cap_cut_off_is_closed_by_a_planar_patch() {
        let mut m = uv_sphere([0.0; 3], 1.0, 12, 24);
        let cut = |p: &Point3<f64>| p.z > 0.8;
        m.triangles
            .retain(|t| !t.iter().all(|&i| cut(&m.positions[i as usize])));
        let h = fill_holes(&mut m);
        assert_eq!(h.filled, 1);
        assert_eq!(h.fanned, 0);
        assert!(m.is_watertight() && m.is_outward());
    }

    #[test]
    fn a_loop_that_folds_in_projection_is_fanned() {
        // A saddle-shaped loop whose Newell normal is zero: the fan closes it.
        let points = [
            Point3::new(1.0, 0.0, 1.0),
            Point3::new(0.0, 1.0, -1.0),
            Point3::new(-1.0, 0.0, 1.0),
            Point3::new(0.0, -1.0, -1.0),
        ];
        let mut m = Mesh::new(points.to_vec(), vec![]);
        fan(&mut m, &[0, 1, 2, 3], &points);
        assert_eq!(m.triangles.len(), 4);
        assert_eq!(m.positions.len(), 5);
        assert!(inside(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], [0.2, 0.2]));
        assert!(!inside(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], [0.8, 0.8]));
    }
}
