//! Triangles split into slabs along a mesh's longest axis, one search tree per slab.
//!
//! parry builds a BVH (and so a `TriMesh`) on one thread: 0.2 s for the 350k triangles of
//! the CMU 01_01 sculpture, three times per print. Built as one tree per slab, in parallel,
//! the trees cost that divided by the threads; a query visits every tree, and those far from
//! the query are left at their root box.

use crate::mesh::Mesh;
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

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
            colors: None,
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
}
