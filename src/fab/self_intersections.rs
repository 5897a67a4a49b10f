//! Counting pairs of triangles of one mesh that cross each other.
//!
//! Candidate pairs come from a BVH over the triangles' bounding boxes (parry); each pair that
//! shares no vertex is tested exactly enough for printing with the separating-axis theorem
//! (the two normals, the nine edge-edge cross products, and the six in-plane edge normals, so
//! coplanar overlaps count too). Pairs that only touch, within a relative tolerance, do not
//! count. Pairs that share a vertex are not tested (in a closed mesh they always touch).

use super::spatial_groups::{group_count, spatial_groups};
use crate::mesh::Mesh;
use nalgebra::{Point3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use rayon::prelude::*;
use serde::Serialize;

/// The self-intersection measurement, for the print report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SelfIntersections {
    /// Crossing triangle pairs.
    pub pairs: usize,
    /// Up to ten of them, as triangle indices, lowest first.
    pub examples: Vec<[u32; 2]>,
}

/// Whether triangles `a` and `b` overlap by more than `tol` along every axis of the
/// separating-axis test.
pub(crate) fn triangles_cross(a: &[Point3<f64>; 3], b: &[Point3<f64>; 3], tol: f64) -> bool {
    let ea = [a[1] - a[0], a[2] - a[1], a[0] - a[2]];
    let eb = [b[1] - b[0], b[2] - b[1], b[0] - b[2]];
    let na = ea[0].cross(&ea[1]);
    let nb = eb[0].cross(&eb[1]);
    // The 17 candidate separating axes, on the stack (this runs for millions of pairs).
    let mut axes = [Vector3::zeros(); 17];
    axes[0] = na;
    axes[1] = nb;
    for (k, u) in ea.iter().enumerate() {
        for (l, v) in eb.iter().enumerate() {
            axes[2 + 3 * k + l] = u.cross(v);
        }
    }
    for k in 0..3 {
        axes[11 + k] = na.cross(&ea[k]);
        axes[14 + k] = nb.cross(&eb[k]);
    }
    for axis in axes {
        let Some(axis) = axis.try_normalize(1e-300) else {
            continue;
        };
        let project = |t: &[Point3<f64>; 3]| {
            let d = t.map(|p| p.coords.dot(&axis));
            (d[0].min(d[1]).min(d[2]), d[0].max(d[1]).max(d[2]))
        };
        let (amin, amax) = project(a);
        let (bmin, bmax) = project(b);
        if amax - amin <= tol && bmax - bmin <= tol && (amin - bmin).abs() <= tol {
            // Both flat along this axis in the same plane: coplanar, decided in-plane.
            continue;
        }
        if amax <= bmin + tol || bmax <= amin + tol {
            return false;
        }
    }
    true
}

/// Counts the crossing triangle pairs of `mesh` (see the module doc).
pub fn self_intersections(mesh: &Mesh) -> SelfIntersections {
    self_intersections_in(mesh, group_count(mesh.triangles.len()))
}

/// [`self_intersections`] with the triangles searched in `groups` slabs.
fn self_intersections_in(mesh: &Mesh, groups: usize) -> SelfIntersections {
    let p = &mesh.positions;
    // Corners are looked up per test rather than copied out (72 bytes a triangle).
    let tri = |t: usize| mesh.triangles[t].map(|i| p[i as usize]);
    let n = mesh.triangles.len();
    if n < 2 {
        return SelfIntersections {
            pairs: 0,
            examples: vec![],
        };
    }
    let boxes: Vec<Aabb> = (0..n)
        .map(|t| Aabb::from_points(tri(t).iter().copied()))
        .collect();
    let lo = boxes
        .iter()
        .fold(Point3::from([f64::INFINITY; 3]), |m, b| m.inf(&b.mins));
    let hi = boxes
        .iter()
        .fold(Point3::from([f64::NEG_INFINITY; 3]), |m, b| m.sup(&b.maxs));
    let tol = 1e-9 * (hi - lo).norm();
    // One tree per slab of triangles, built in parallel (see `spatial_groups`).
    let all: Vec<u32> = (0..n as u32).collect();
    let trees: Vec<(Bvh, Vec<u32>)> = spatial_groups(mesh, &all, groups)
        .into_par_iter()
        .map(|group| {
            let leaves: Vec<Aabb> = group.iter().map(|&t| boxes[t as usize]).collect();
            (Bvh::from_leaves(BvhBuildStrategy::Binned, &leaves), group)
        })
        .collect();
    let mut pairs: Vec<[u32; 2]> = (0..n)
        .into_par_iter()
        .flat_map_iter(|i| {
            let ti = mesh.triangles[i];
            let corners = tri(i);
            let query = &boxes[i];
            trees
                .iter()
                .flat_map(move |(bvh, group)| {
                    bvh.intersect_aabb(query)
                        .map(move |local| group[local as usize])
                })
                .filter(move |&j| (j as usize) > i)
                .filter(move |&j| {
                    let tj = mesh.triangles[j as usize];
                    !ti.iter().any(|v| tj.contains(v))
                })
                .filter(move |&j| triangles_cross(&corners, &tri(j as usize), tol))
                .map(move |j| [i as u32, j])
                .collect::<Vec<_>>()
        })
        .collect();
    pairs.sort_unstable();
    pairs.dedup();
    SelfIntersections {
        pairs: pairs.len(),
        examples: pairs.iter().take(10).copied().collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [Point3<f64>; 3] {
        [a.into(), b.into(), c.into()]
    }

    #[test]
    fn crossing_touching_and_apart() {
        let a = tri([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
        // Pierces a through its interior.
        let b = tri([0.5, 0.5, -1.0], [0.5, 0.5, 1.0], [1.0, 0.2, 1.0]);
        assert!(triangles_cross(&a, &b, 1e-12));
        // Above a, parallel.
        let c = tri([0.0, 0.0, 0.1], [2.0, 0.0, 0.1], [0.0, 2.0, 0.1]);
        assert!(!triangles_cross(&a, &c, 1e-12));
        // Shares the edge line x+y=2 from the other side (touching only).
        let d = tri([2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [2.0, 2.0, 0.0]);
        assert!(!triangles_cross(&a, &d, 1e-12));
        // Coplanar overlap.
        let e = tri([0.2, 0.2, 0.0], [1.5, 0.2, 0.0], [0.2, 1.5, 0.0]);
        assert!(triangles_cross(&a, &e, 1e-12));
        // Near-miss: b's edge passes beside a's hypotenuse.
        let f = tri([1.2, 1.2, -1.0], [1.2, 1.2, 1.0], [3.0, 3.0, 0.0]);
        assert!(!triangles_cross(&a, &f, 1e-12));
    }

    #[test]
    fn two_overlapping_boxes_cross_where_their_faces_meet() {
        use crate::mesh::shapes::box_mesh;
        let a = box_mesh([0.0; 3], [2.0; 3]);
        let b = box_mesh([1.0, 0.5, 0.5], [3.0, 1.5, 1.5]);
        let mut m = a.clone();
        let n = m.positions.len() as u32;
        m.positions.extend(b.positions);
        m.triangles
            .extend(b.triangles.iter().map(|t| t.map(|v| v + n)));
        assert_eq!(self_intersections(&a).pairs, 0);
        let s = self_intersections(&m);
        // b's four side faces (8 triangles) pierce a's x = 2 face (2 triangles); each of
        // b's side triangles crosses one or both of a's.
        assert!(s.pairs >= 8, "{s:?}");
        for [i, j] in s.examples {
            assert!(i < 12 && j >= 12, "pairs are between the boxes: {i} {j}");
        }
    }

    #[test]
    fn slabs_find_the_pairs_that_every_pair_tested_finds() {
        use crate::mesh::shapes::uv_sphere;
        // Two overlapping spheres: their surfaces cross along a circle.
        let mut m = uv_sphere([0.0; 3], 1.0, 12, 16);
        let b = uv_sphere([1.2, 0.3, 0.1], 1.0, 12, 16);
        let n = m.positions.len() as u32;
        m.positions.extend(b.positions);
        m.triangles
            .extend(b.triangles.iter().map(|t| t.map(|v| v + n)));
        let tris: Vec<[Point3<f64>; 3]> = m
            .triangles
            .iter()
            .map(|t| t.map(|i| m.positions[i as usize]))
            .collect();
        let lo = m
            .positions
            .iter()
            .fold(Point3::from([f64::MAX; 3]), |a, p| a.inf(p));
        let hi = m
            .positions
            .iter()
            .fold(Point3::from([f64::MIN; 3]), |a, p| a.sup(p));
        let tol = 1e-9 * (hi - lo).norm();
        let mut brute = 0;
        for i in 0..tris.len() {
            for j in i + 1..tris.len() {
                let shared = m.triangles[i].iter().any(|v| m.triangles[j].contains(v));
                if !shared && triangles_cross(&tris[i], &tris[j], tol) {
                    brute += 1;
                }
            }
        }
        assert!(brute > 20, "{brute}");
        for groups in [1, 2, 5] {
            assert_eq!(
                self_intersections_in(&m, groups).pairs,
                brute,
                "{groups} slabs"
            );
        }
    }
}
