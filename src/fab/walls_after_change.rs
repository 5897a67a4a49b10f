//! Keeping a wall measurement valid through local changes of the solid, instead of casting
//! every ray again.
//!
//! Thickening, the tiny-triangle clean-up and placement change a solid in a few places (or
//! move it whole). The samples of a measurement that lie away from every changed place still
//! hold: the surface there is the surface that was measured, and the changes only add
//! material (thickening, filled pockets) or move the surface by far less than a wall (the
//! clean-up), so an inward ray there leaves where it left, or later. Only the surface near the
//! changes is measured again.

use super::wall_thickness::{thickness_map_near, Regions, Sample};
use crate::mesh::{Aabb, Mesh};
use nalgebra::Vector3;
use rayon::prelude::*;

/// The wall samples of a solid (mm).
#[derive(Clone, Debug, Default)]
pub(crate) struct Walls {
    /// The samples.
    pub samples: Vec<Sample>,
}

impl Walls {
    /// The same samples with the solid moved by `by` (mm).
    pub fn shifted(mut self, by: &Vector3<f64>) -> Walls {
        for s in &mut self.samples {
            s.surface += by;
            s.medial += by;
        }
        self
    }

    /// The samples of `mesh`, which differs from the measured solid only within `margin` of
    /// the boxes `changed`: the samples there are measured again on `mesh` (rays looking as
    /// far as [`thickness_map_near`] does), the others kept.
    pub fn after_change(self, mesh: &Mesh, changed: &[Aabb], margin: f64, threshold: f64) -> Walls {
        if changed.is_empty() {
            return self;
        }
        let near = Regions::new(changed, margin);
        let fresh = thickness_map_near(mesh, changed, margin, threshold);
        let mut samples: Vec<Sample> = self
            .samples
            .into_iter()
            .filter(|s| !near.contains(&s.surface))
            .collect();
        samples.extend(fresh.samples().filter(|s| near.contains(&s.surface)));
        Walls { samples }
    }
}

/// The boxes of the triangles of `before` that `after` lacks and of those of
/// `after` that `before` lacks, comparing triangles by their corners' positions (so vertex
/// and triangle order do not matter): where an edit of `before` into `after` changed the
/// surface.
pub(crate) fn changed_triangles(before: &Mesh, after: &Mesh) -> Vec<Aabb> {
    // Each triangle's corners (as bits, smallest first: the same triangle from any starting
    // corner), sorted, so that the two lists are compared in one merge-like walk.
    let sorted_keys = |m: &Mesh| -> Vec<([[u64; 3]; 3], u32)> {
        let mut keys: Vec<([[u64; 3]; 3], u32)> = m
            .triangles
            .par_iter()
            .enumerate()
            .map(|(i, t)| {
                let mut corners =
                    t.map(|v| m.positions[v as usize].coords.map(f64::to_bits).into());
                corners.sort_unstable();
                (corners, i as u32)
            })
            .collect();
        keys.par_sort_unstable();
        keys
    };
    let (kb, ka) = (sorted_keys(before), sorted_keys(after));
    let bounds = |m: &Mesh, t: u32| {
        let [a, b, c] = m.triangles[t as usize].map(|v| m.positions[v as usize]);
        Aabb::of_triangle(&a, &b, &c)
    };
    let (mut i, mut j) = (0, 0);
    let mut out = Vec::new();
    while i < kb.len() || j < ka.len() {
        match (kb.get(i), ka.get(j)) {
            (Some(b), Some(a)) if b.0 == a.0 => {
                i += 1;
                j += 1;
            }
            (Some(b), Some(a)) if b.0 < a.0 => {
                out.push(bounds(before, b.1));
                i += 1;
            }
            (Some(_), Some(a)) | (None, Some(a)) => {
                out.push(bounds(after, a.1));
                j += 1;
            }
            (Some(b), None) => {
                out.push(bounds(before, b.1));
                i += 1;
            }
            (None, None) => break,
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fab::wall_thickness::{summarise, thickness_map};
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn an_unchanged_mesh_has_no_changed_triangles_in_any_order() {
        let a = box_mesh([0.0; 3], [1.0, 2.0, 3.0]);
        let mut b = a.clone();
        b.triangles.reverse();
        b.triangles.iter_mut().for_each(|t| t.rotate_left(1));
        assert!(changed_triangles(&a, &b).is_empty());
    }

    #[test]
    fn walls_kept_away_from_a_change_and_measured_again_near_it() {
        // A 2 mm cube becomes a 0.5 mm slab on top: the slab's walls must come out thin
        // although the cube's map said 2 mm everywhere.
        let cube = box_mesh([0.0; 3], [2.0; 3]);
        let walls = Walls {
            samples: thickness_map(&cube, 1.0).samples().copied().collect(),
        };
        let slab = box_mesh([0.0; 3], [2.0, 2.0, 0.5]);
        let changed = changed_triangles(&cube, &slab);
        assert!(!changed.is_empty());
        let after = walls.after_change(&slab, &changed, 0.1, 1.0);
        let map = thickness_map(&slab, 1.0);
        let direct = summarise(&map, 1.0);
        let min = after
            .samples
            .iter()
            .map(|s| s.thickness)
            .fold(f64::INFINITY, f64::min);
        assert!(
            (min - direct.min_mm.unwrap()).abs() < 1e-9,
            "{min} vs {direct:?}"
        );
        assert!((min - 0.5).abs() < 1e-6);
    }
}
