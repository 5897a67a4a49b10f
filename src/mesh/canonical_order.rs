//! A canonical order of vertices and triangles, so that the same surface always comes out as
//! the same mesh whatever order the steps that built it (parallel booleans) produced.

use super::Mesh;
use rayon::slice::ParallelSliceMut;
use std::cmp::Ordering;

impl Mesh {
    /// Sorts the vertices by position (x, then y, then z; ties by colour) and the triangles
    /// by their indices, each triangle rotated to start at its smallest index (the winding is
    /// kept). Two meshes with the same triangles on the same points become equal, index for
    /// index; the surface is unchanged.
    pub fn sort_canonically(&mut self) {
        let n = self.positions.len();
        let colour = |i: usize| self.colours.as_ref().and_then(|c| c.get(i)).copied();
        let mut order: Vec<usize> = (0..n).collect();
        order.par_sort_unstable_by(|&a, &b| {
            let (p, q) = (&self.positions[a], &self.positions[b]);
            (p.x.total_cmp(&q.x))
                .then(p.y.total_cmp(&q.y))
                .then(p.z.total_cmp(&q.z))
                .then_with(|| match (colour(a), colour(b)) {
                    (Some(c), Some(d)) => c
                        .iter()
                        .zip(&d)
                        .map(|(x, y)| x.total_cmp(y))
                        .find(|o| o.is_ne())
                        .unwrap_or(Ordering::Equal),
                    _ => Ordering::Equal,
                })
                .then(a.cmp(&b))
        });
        let mut new_index = vec![0u32; n];
        for (new, &old) in order.iter().enumerate() {
            new_index[old] = new as u32;
        }
        self.positions = order.iter().map(|&i| self.positions[i]).collect();
        if let Some(colours) = &self.colours {
            if colours.len() == n {
                self.colours = Some(order.iter().map(|&i| colours[i]).collect());
            }
        }
        for t in &mut self.triangles {
            let r = t.map(|v| new_index.get(v as usize).copied().unwrap_or(v));
            let first = (0..3).min_by_key(|&k| r[k]).unwrap_or(0);
            *t = [r[first], r[(first + 1) % 3], r[(first + 2) % 3]];
        }
        self.triangles.par_sort_unstable();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn reordered_copies_become_equal_and_keep_their_winding() {
        let p = |x: f64, y: f64, z: f64| Point3::new(x, y, z);
        let a = Mesh {
            positions: vec![p(0., 0., 0.), p(1., 0., 0.), p(0., 1., 0.), p(0., 0., 1.)],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
            colours: None,
        };
        // The same tetrahedron with vertices and triangles shuffled and triangles rotated.
        let b = Mesh {
            positions: vec![p(0., 0., 1.), p(0., 1., 0.), p(0., 0., 0.), p(1., 0., 0.)],
            triangles: vec![[3, 1, 0], [1, 2, 0], [2, 1, 3], [3, 0, 2]],
            colours: None,
        };
        let volume = a.signed_volume();
        let (mut a, mut b) = (a, b);
        a.sort_canonically();
        b.sort_canonically();
        assert_eq!(a.positions, b.positions);
        assert_eq!(a.triangles, b.triangles);
        assert!(
            volume > 0.0 && (a.signed_volume() - volume).abs() < 1e-15,
            "winding kept"
        );
    }
}
