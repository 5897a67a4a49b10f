//! Triangles split into slabs along a mesh's longest axis, one search tree per slab.
//!
//! parry builds a BVH (and so a `TriMesh`) on one thread: 0.2 s for the 350k triangles of
//! the CMU 01_01 sculpture, several times per print. Built as one tree per slab, in
//! parallel, the trees cost that divided by the threads; a query visits every tree, and those
//! far from the query are left at their root box.

use crate::mesh::Mesh;
use nalgebra::Point3;
use parry3d_f64::query::{PointQuery, Ray, RayCullingMode};
use parry3d_f64::shape::{FeatureId, TriMesh};
use rayon::prelude::*;

/// Triangles per slab at least: below that one tree is as fast.
const MIN_TRIANGLES_PER_GROUP: usize = 20_000;

/// How many slabs `triangles` triangles are searched in: one per thread of rayon's pool, with
/// at least [`MIN_TRIANGLES_PER_GROUP`] in each.
pub(crate) fn group_count(triangles: usize) -> usize {
    rayon::current_num_threads()
        .min(triangles / MIN_TRIANGLES_PER_GROUP)
        .max(1)
}

/// `triangles` (indices into `mesh.triangles`) in `groups` slabs (at most; at least one) of
/// consecutive centroids along the axis where the centroids spread most. Every triangle is
/// in exactly one group; the order is deterministic.
pub(crate) fn spatial_groups(mesh: &Mesh, triangles: &[u32], groups: usize) -> Vec<Vec<u32>> {
    let groups = groups.clamp(1, triangles.len().max(1));
    if groups == 1 {
        return vec![triangles.to_vec()];
    }
    let centroid = |t: u32| {
        let [a, b, c] = mesh.triangles[t as usize].map(|v| mesh.positions[v as usize].coords);
        (a + b + c) / 3.0
    };
    let (lo, hi) = triangles
        .par_iter()
        .map(|&t| {
            let c = centroid(t);
            (c, c)
        })
        .reduce_with(|(lo1, hi1), (lo2, hi2)| (lo1.inf(&lo2), hi1.sup(&hi2)))
        .unwrap_or_default();
    let axis = (hi - lo).imax();
    let mut keyed: Vec<(f64, u32)> = triangles
        .par_iter()
        .map(|&t| (centroid(t)[axis], t))
        .collect();
    keyed.par_sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let per_group = keyed.len().div_ceil(groups);
    keyed
        .chunks(per_group)
        .map(|chunk| chunk.iter().map(|&(_, t)| t).collect())
        .collect()
}

/// Triangles of a mesh for ray casts and point projections: one parry `TriMesh` per slab
/// (see [`spatial_groups`]), built in parallel, with each slab's triangle indices in the mesh.
pub(crate) struct SlabTriMesh {
    slabs: Vec<(TriMesh, Vec<u32>)>,
}

impl SlabTriMesh {
    /// `triangles` of `mesh` (not empty) in `slabs` slabs (see [`group_count`]); `None` if
    /// parry rejects the mesh.
    pub fn new(mesh: &Mesh, triangles: &[u32], slabs: usize) -> Option<SlabTriMesh> {
        let slabs = spatial_groups(mesh, triangles, slabs)
            .into_par_iter()
            .map(|group| {
                let indices = group.iter().map(|&t| mesh.triangles[t as usize]).collect();
                TriMesh::new(mesh.positions.clone(), indices)
                    .ok()
                    .map(|tri| (tri, group))
            })
            .collect::<Option<Vec<_>>>()?;
        Some(SlabTriMesh { slabs })
    }

    /// All triangles of `mesh` (not empty), in as many slabs as [`group_count`] gives.
    pub fn whole(mesh: &Mesh) -> Option<SlabTriMesh> {
        let all: Vec<u32> = (0..mesh.triangles.len() as u32).collect();
        SlabTriMesh::new(mesh, &all, group_count(all.len()))
    }

    /// The nearest triangle, seen from behind, that `ray` meets within `max_time`: the time
    /// of impact and the triangle's index in the mesh (`u32::MAX` when parry names an edge
    /// or vertex instead). Front faces are passed through.
    pub fn cast_to_back_face(&self, ray: &Ray, max_time: f64) -> Option<(f64, u32)> {
        let mut nearest: Option<(f64, u32)> = None;
        for (tri, group) in &self.slabs {
            let reach = nearest.map_or(max_time, |(t, _)| t);
            let Some(hit) =
                tri.cast_local_ray_with_culling(ray, reach, RayCullingMode::IgnoreFrontfaces)
            else {
                continue;
            };
            if nearest.is_some_and(|(t, _)| t <= hit.time_of_impact) {
                continue;
            }
            let face = match hit.feature {
                // parry numbers back faces after the front ones.
                FeatureId::Face(f) => group[(f as usize) % group.len()],
                _ => u32::MAX,
            };
            nearest = Some((hit.time_of_impact, face));
        }
        nearest
    }

    /// The point of the surface nearest `p`.
    pub fn project(&self, p: &Point3<f64>) -> Point3<f64> {
        let mut best = (*p, f64::INFINITY);
        for (tri, _) in &self.slabs {
            // Slabs whose box is farther than the best so far cannot hold a nearer point.
            if tri.local_aabb().distance_to_local_point(p, true) >= best.1 {
                continue;
            }
            let q = tri.project_local_point(p, false).point;
            let d = (q - p).norm();
            if d < best.1 {
                best = (q, d);
            }
        }
        best.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::uv_sphere;

    #[test]
    fn every_triangle_is_in_one_slab_and_slabs_follow_the_long_axis() {
        // A strip of 3000 triangles along y.
        let n = 1500u32;
        let mut positions = Vec::new();
        for i in 0..=n {
            positions.push(Point3::new(0.0, f64::from(i), 0.0));
            positions.push(Point3::new(1.0, f64::from(i), 0.0));
        }
        let triangles: Vec<[u32; 3]> = (0..n)
            .flat_map(|i| {
                let (a, b, c, d) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
                [[a, b, d], [a, d, c]]
            })
            .collect();
        let mesh = Mesh {
            positions,
            triangles,
            colours: None,
        };
        let all: Vec<u32> = (0..mesh.triangles.len() as u32).collect();
        let groups = spatial_groups(&mesh, &all, 3);
        assert_eq!(groups.len(), 3);
        assert!(groups.iter().all(|g| g.len().abs_diff(all.len() / 3) <= 1));
        let mut seen: Vec<u32> = groups.concat();
        seen.sort_unstable();
        assert_eq!(seen, all);
        // Slabs along y: a group's triangles all lie before the next group's.
        let y = |t: u32| mesh.positions[mesh.triangles[t as usize][0] as usize].y;
        for pair in groups.windows(2) {
            let last = pair[0].iter().map(|&t| y(t)).fold(f64::MIN, f64::max);
            let first = pair[1].iter().map(|&t| y(t)).fold(f64::MAX, f64::min);
            assert!(last <= first + 1.0, "{last} {first}");
        }
    }
    #[test]
    fn rays_hit_the_same_faces_in_slabs_as_in_one_tree() {
        let sphere = uv_sphere([0.2, -0.1, 0.3], 2.0, 24, 32);
        let all: Vec<u32> = (0..sphere.triangles.len() as u32).collect();
        let one = SlabTriMesh::new(&sphere, &all, 1).expect("a mesh");
        let slabs = SlabTriMesh::new(&sphere, &all, 4).expect("a mesh");
        assert_eq!(slabs.slabs.len(), 4);
        let (vn, _) = crate::fab::wall_thickness::normals(&sphere);
        let mut hits = 0;
        for (p, n) in sphere.positions.iter().zip(&vn) {
            let ray = Ray::new(p - n * 1e-6, -n);
            let (a, b) = (
                one.cast_to_back_face(&ray, 10.0),
                slabs.cast_to_back_face(&ray, 10.0),
            );
            assert_eq!(a.is_some(), b.is_some());
            if let (Some((ta, fa)), Some((tb, fb))) = (a, b) {
                // Across the sphere: a chord of at most the diameter.
                assert!(ta > 0.1 && ta <= 4.0 + 1e-9, "{ta}");
                assert!((ta - tb).abs() < 1e-12, "{ta} {tb}");
                // The same face, or one that the ray meets at the same point (an edge).
                let hit = ray.point_at(ta);
                let corners =
                    |f: u32| sphere.triangles[f as usize].map(|v| sphere.positions[v as usize]);
                let on = |f: u32| {
                    let [a, b, c] = corners(f);
                    ((b - a).cross(&(c - a))).normalize().dot(&(hit - a)).abs() < 1e-9
                };
                assert!(fa == fb || (on(fa) && on(fb)), "{fa} {fb}");
                hits += 1;
            }
        }
        assert!(hits > sphere.positions.len() / 2, "{hits}");
    }

    #[test]
    fn points_project_to_the_same_surface_point_in_slabs() {
        let sphere = uv_sphere([0.0; 3], 1.5, 16, 24);
        let all: Vec<u32> = (0..sphere.triangles.len() as u32).collect();
        let one = SlabTriMesh::new(&sphere, &all, 1).expect("a mesh");
        let slabs = SlabTriMesh::new(&sphere, &all, 3).expect("a mesh");
        for k in 0..200 {
            let t = f64::from(k);
            let p = Point3::new(
                3.0 * (0.37 * t).sin(),
                2.5 * (0.61 * t).cos(),
                (0.13 * t).sin(),
            );
            let (a, b) = (one.project(&p), slabs.project(&p));
            assert!((a - b).norm() < 1e-9, "{p} {a} {b}");
            // On the sphere's polyhedron: within its sagitta of radius 1.5.
            assert!((a.coords.norm() - 1.5).abs() < 0.05, "{a}");
        }
    }
}
