//! Joining floating components into one printable piece with struts, or with posts down to a
//! base.
//!
//! After the union a sculpture may fall apart into several components (a hand that never
//! touched the body, 20 separate figures). Components are joined along a minimum spanning
//! tree over their closest-point distances (the largest component is the root): each tree
//! edge becomes a cylindrical strut between the two closest points, pushed a little into both
//! components so the union welds it. Closest points between two components are taken from
//! every vertex of one to the surface of the other, both ways (parry point projection with a
//! BVH). Lengths are in the solid's units (mm).

use super::manifold_io::{point, to_mesh, vec3, with_colour};
use super::spatial_groups::SlabTriMesh;
use crate::mesh::{Mesh, Rgba};
use manifold_rust::linalg::Vec3;
use manifold_rust::manifold::Manifold;
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

/// Segments of a strut's circular cross-section.
const STRUT_SEGMENTS: usize = 16;

/// One component prepared for distance queries.
pub(crate) struct Component {
    /// Its surface as a mesh (with colours).
    pub mesh: Mesh,
    /// The same surface with search trees for point projection.
    tri: Option<SlabTriMesh>,
    /// Bounds `(min, max)`.
    lo: Point3<f64>,
    hi: Point3<f64>,
}

impl Component {
    /// Prepares one component.
    pub fn new(solid: Manifold) -> Component {
        let mesh = to_mesh(&solid);
        let tri = SlabTriMesh::whole(&mesh);
        let b = solid.bounding_box();
        Component {
            mesh,
            tri,
            lo: point(b.min),
            hi: point(b.max),
        }
    }

    /// The colour of the vertex nearest `p`.
    pub fn colour_near(&self, p: &Point3<f64>) -> Rgba {
        let Some(colours) = &self.mesh.colours else {
            return [0.8, 0.8, 0.8, 1.0];
        };
        self.mesh
            .positions
            .iter()
            .zip(colours)
            .min_by(|a, b| {
                (a.0 - p)
                    .norm_squared()
                    .total_cmp(&(b.0 - p).norm_squared())
            })
            .map_or([0.8, 0.8, 0.8, 1.0], |(_, c)| *c)
    }

    /// Lowest vertex (smallest z; ties by index).
    pub fn lowest(&self) -> Point3<f64> {
        self.mesh
            .positions
            .iter()
            .copied()
            .min_by(|a, b| a.z.total_cmp(&b.z))
            .unwrap_or(self.lo)
    }

    /// Distance between the two bounding boxes (a lower bound of the true distance).
    fn box_gap(&self, o: &Component) -> f64 {
        let mut d2 = 0.0;
        for k in 0..3 {
            let g = (o.lo[k] - self.hi[k]).max(self.lo[k] - o.hi[k]).max(0.0);
            d2 += g * g;
        }
        d2.sqrt()
    }
}

/// The closest pair of points `(on a, on b, distance)` between two components: every vertex
/// of the smaller is projected onto the larger's surface, which bounds the distance by `d`;
/// then the larger's vertices within `d` of the smaller's bounding box are projected onto
/// the smaller.
fn closest(a: &Component, b: &Component) -> (Point3<f64>, Point3<f64>, f64) {
    let one_way = |from: &Component, to: &Component, reach: f64| {
        let Some(tri) = &to.tri else {
            return (from.lo, to.lo, f64::INFINITY);
        };
        let (lo, hi) = (
            to.lo.coords.add_scalar(-reach),
            to.hi.coords.add_scalar(reach),
        );
        from.mesh
            .positions
            .par_iter()
            .filter(|p| (0..3).all(|k| p[k] >= lo[k] && p[k] <= hi[k]))
            .map(|p| {
                let q = tri.project(p);
                (*p, q, (q - p).norm())
            })
            .min_by(|x, y| {
                x.2.total_cmp(&y.2).then(
                    x.0.coords
                        .as_slice()
                        .partial_cmp(y.0.coords.as_slice())
                        .unwrap_or(std::cmp::Ordering::Equal),
                )
            })
            .unwrap_or((from.lo, to.lo, f64::INFINITY))
    };
    let a_small = a.mesh.positions.len() <= b.mesh.positions.len();
    let (small, large) = if a_small { (a, b) } else { (b, a) };
    let (ps, ql, d1) = one_way(small, large, f64::INFINITY);
    let (pl, qs, d2) = one_way(large, small, d1);
    // (point on the small one, point on the large one, distance)
    let (on_small, on_large, d) = if d1 <= d2 { (ps, ql, d1) } else { (qs, pl, d2) };
    if a_small {
        (on_small, on_large, d)
    } else {
        (on_large, on_small, d)
    }
}

/// An edge of the spanning tree: a component already connected to component `to`.
#[derive(Clone, Debug)]
pub(crate) struct Link {
    /// The component joined by this link.
    pub to: usize,
    /// Closest point on the component already connected.
    pub at_from: Point3<f64>,
    /// Closest point on `to`.
    pub at_to: Point3<f64>,
    /// Their distance.
    pub gap: f64,
}

/// Prim's minimum spanning tree over the components' closest-point distances, rooted at
/// component 0. Pairs whose bounding boxes are already farther apart than a known candidate
/// are not measured.
pub(crate) fn spanning_tree(comps: &[Component]) -> Vec<Link> {
    let n = comps.len();
    let mut in_tree = vec![false; n];
    // best[j]: the cheapest known link from the tree to j.
    let mut best: Vec<Option<Link>> = vec![None; n];
    let mut links = Vec::new();
    let mut newest = 0;
    in_tree[0] = true;
    for _ in 1..n {
        // Update candidate links from the newest tree member.
        for j in 0..n {
            if in_tree[j] {
                continue;
            }
            let bound = best[j].as_ref().map_or(f64::INFINITY, |l| l.gap);
            if comps[newest].box_gap(&comps[j]) >= bound {
                continue;
            }
            let (p, q, d) = closest(&comps[newest], &comps[j]);
            if d < bound {
                best[j] = Some(Link {
                    to: j,
                    at_from: p,
                    at_to: q,
                    gap: d,
                });
            }
        }
        let next = (0..n)
            .filter(|&j| !in_tree[j])
            .min_by(|&a, &b| {
                let ga = best[a].as_ref().map_or(f64::INFINITY, |l| l.gap);
                let gb = best[b].as_ref().map_or(f64::INFINITY, |l| l.gap);
                ga.total_cmp(&gb).then(a.cmp(&b))
            })
            .expect("a component outside the tree remains");
        in_tree[next] = true;
        newest = next;
        if let Some(l) = best[next].take() {
            links.push(l);
        }
    }
    links
}

/// A solid cylinder of diameter `diameter` from `a` to `b`, extended by `embed` past both
/// ends, as the hull of two circles. The circles are circumscribed about the true circle,
/// so the strut is at least `diameter` thick everywhere. Degenerate (`a == b`) struts
/// become a short cylinder along z.
pub(crate) fn strut(a: &Point3<f64>, b: &Point3<f64>, diameter: f64, embed: f64) -> Manifold {
    let axis = (b - a).try_normalize(1e-12).unwrap_or_else(Vector3::z);
    let helper = if axis.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = axis.cross(&helper).normalize();
    let v = axis.cross(&u);
    let r = 0.5 * diameter / (std::f64::consts::PI / STRUT_SEGMENTS as f64).cos();
    let start = a - axis * embed;
    let end = b + axis * embed;
    let mut pts: Vec<Vec3> = Vec::with_capacity(2 * STRUT_SEGMENTS);
    for k in 0..STRUT_SEGMENTS {
        let th = 2.0 * std::f64::consts::PI * k as f64 / STRUT_SEGMENTS as f64;
        let off = u * (r * th.cos()) + v * (r * th.sin());
        pts.push(vec3(&(start + off)));
        pts.push(vec3(&(end + off)));
    }
    Manifold::hull(&pts)
}

/// The struts that join `comps` along their spanning tree, each coloured like the component it
/// joins. Each strut is `diameter` thick and reaches `diameter` into both components.
pub(crate) fn struts(comps: &[Component], diameter: f64) -> (Vec<Manifold>, Vec<Link>) {
    let links = spanning_tree(comps);
    let solids = links
        .iter()
        .map(|l| {
            let colour = comps[l.to].colour_near(&l.at_to);
            with_colour(&strut(&l.at_from, &l.at_to, diameter, diameter), colour)
        })
        .collect();
    (solids, links)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fab::manifold_io::import_strict;
    use crate::mesh::shapes::uv_sphere;

    #[test]
    fn a_strut_is_a_cylinder_at_least_its_diameter_thick() {
        let s = strut(
            &Point3::new(0.0, 0.0, 0.0),
            &Point3::new(10.0, 0.0, 0.0),
            2.0,
            1.0,
        );
        // Length 12, circumscribed 16-gon about radius 1: area 16 tan(pi/16).
        let area = 16.0 * (std::f64::consts::PI / 16.0).tan();
        assert!((s.volume() - 12.0 * area).abs() < 1e-9, "{}", s.volume());
    }

    #[test]
    fn the_spanning_tree_joins_a_row_of_spheres_to_their_neighbours() {
        let comps: Vec<Component> = [0.0, 10.0, 3.0, 6.0]
            .iter()
            .map(|&x| {
                Component::new(import_strict(
                    &uv_sphere([x, 0.0, 0.0], 1.0, 8, 16),
                    [1.0; 4],
                ))
            })
            .collect();
        let tree = spanning_tree(&comps);
        assert_eq!(tree.len(), 3);
        // Neighbours along the row: gaps 1, 1 and 2 (never 10 - 2 = 8 from 0 to 10).
        let mut gaps: Vec<f64> = tree.iter().map(|l| l.gap).collect();
        gaps.sort_by(f64::total_cmp);
        for (g, want) in gaps.iter().zip([1.0, 1.0, 2.0]) {
            assert!((g - want).abs() < 1e-9, "{tree:?}");
        }
        for l in &tree {
            assert!(((l.at_to - l.at_from).norm() - l.gap).abs() < 1e-9);
        }
        let mut joined: Vec<usize> = tree.iter().map(|l| l.to).collect();
        joined.sort();
        assert_eq!(joined, vec![1, 2, 3]);
    }
}
