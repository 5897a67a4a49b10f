//! [`ScalarGrid`]: a scalar field sampled on a regular 3D lattice.

use super::Aabb;
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

/// Samples of a scalar field (usually a signed distance, negative inside) on a regular
/// lattice: sample `(i, j, k)` sits at `origin + spacing * (i, j, k)` and is stored at
/// `values[i + nx * (j + ny * k)]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarGrid {
    /// Position of sample `(0, 0, 0)` (metres, or the mesh's units).
    pub origin: Point3<f64>,
    /// Distance between neighbouring samples, the same on every axis (> 0).
    pub spacing: f64,
    /// Number of samples along x, y and z.
    pub dims: [usize; 3],
    /// The samples, x fastest, then y, then z (length `nx * ny * nz`).
    pub values: Vec<f64>,
}

impl ScalarGrid {
    /// A grid with every sample set to `fill`.
    pub fn new(origin: Point3<f64>, spacing: f64, dims: [usize; 3], fill: f64) -> Self {
        ScalarGrid {
            origin,
            spacing,
            dims,
            values: vec![fill; dims[0] * dims[1] * dims[2]],
        }
    }

    /// A grid with sample `(i, j, k)` set to `f(point(i, j, k))`, evaluated in parallel over
    /// z slices.
    pub fn sample(
        origin: Point3<f64>,
        spacing: f64,
        dims: [usize; 3],
        f: impl Fn(Point3<f64>) -> f64 + Sync,
    ) -> Self {
        let mut g = ScalarGrid::new(origin, spacing, dims, 0.0);
        let slice = dims[0] * dims[1];
        if slice > 0 {
            g.values
                .par_chunks_mut(slice)
                .enumerate()
                .for_each(|(k, s)| {
                    for j in 0..dims[1] {
                        for i in 0..dims[0] {
                            s[i + dims[0] * j] = f(Point3::new(
                                origin.x + spacing * i as f64,
                                origin.y + spacing * j as f64,
                                origin.z + spacing * k as f64,
                            ));
                        }
                    }
                });
        }
        g
    }

    /// A grid of the given `spacing` whose samples cover `aabb` with at least `margin_cells`
    /// extra cells on every side, centred on the box, every sample set to `f64::INFINITY`
    /// (outside). A non-positive or non-finite spacing gives an empty grid.
    pub fn covering(aabb: &Aabb, spacing: f64, margin_cells: usize) -> Self {
        if !(spacing > 0.0 && spacing.is_finite()) {
            return ScalarGrid::new(aabb.min, spacing, [0, 0, 0], f64::INFINITY);
        }
        let size = aabb.size();
        let mut dims = [0usize; 3];
        let mut origin = aabb.min;
        for k in 0..3 {
            let cells = (size[k].max(0.0) / spacing).ceil() as usize + 2 * margin_cells;
            dims[k] = cells + 1;
            let extra = cells as f64 * spacing - size[k].max(0.0);
            origin[k] = aabb.min[k] - 0.5 * extra;
        }
        ScalarGrid::new(origin, spacing, dims, f64::INFINITY)
    }

    /// Total number of samples.
    pub fn len(&self) -> usize {
        self.dims[0] * self.dims[1] * self.dims[2]
    }

    /// Whether the grid has no samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether `values` has one entry per sample (grids made here always do).
    pub fn is_consistent(&self) -> bool {
        self.values.len() == self.len()
    }

    /// Linear index of sample `(i, j, k)` (no bounds check).
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.dims[0] * (j + self.dims[1] * k)
    }

    /// Lattice coordinates `(i, j, k)` of a linear index.
    pub fn coords(&self, index: usize) -> [usize; 3] {
        let nx = self.dims[0].max(1);
        let ny = self.dims[1].max(1);
        [index % nx, (index / nx) % ny, index / (nx * ny)]
    }

    /// Position of sample `(i, j, k)`.
    pub fn point(&self, i: usize, j: usize, k: usize) -> Point3<f64> {
        self.origin + self.spacing * Vector3::new(i as f64, j as f64, k as f64)
    }

    /// Position of the sample with linear index `index`.
    pub fn point_of(&self, index: usize) -> Point3<f64> {
        let [i, j, k] = self.coords(index);
        self.point(i, j, k)
    }

    /// Value of sample `(i, j, k)`, or `None` outside the grid.
    pub fn get(&self, i: usize, j: usize, k: usize) -> Option<f64> {
        if i < self.dims[0] && j < self.dims[1] && k < self.dims[2] {
            self.values.get(self.index(i, j, k)).copied()
        } else {
            None
        }
    }

    /// The box spanned by the sample points, or `None` for an empty grid.
    pub fn bounds(&self) -> Option<Aabb> {
        if self.is_empty() {
            return None;
        }
        let [nx, ny, nz] = self.dims;
        Some(Aabb::new(self.origin, self.point(nx - 1, ny - 1, nz - 1)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_and_sampling() {
        let g = ScalarGrid::sample(Point3::new(1.0, 2.0, 3.0), 0.5, [3, 4, 5], |p| {
            p.x + 10.0 * p.y + 100.0 * p.z
        });
        assert_eq!(g.values.len(), 60);
        let idx = g.index(2, 1, 3);
        assert_eq!(idx, 2 + 3 * (1 + 4 * 3));
        assert_eq!(g.coords(idx), [2, 1, 3]);
        let p = g.point(2, 1, 3);
        assert_eq!(p, Point3::new(2.0, 2.5, 4.5));
        assert_eq!(g.point_of(idx), p);
        assert_eq!(g.values[idx], 2.0 + 25.0 + 450.0);
        assert_eq!(g.get(3, 0, 0), None);
        assert_eq!(g.bounds().unwrap().max, Point3::new(2.0, 3.5, 5.0));
    }

    #[test]
    fn covering_has_margin_and_is_centred() {
        let b = Aabb::new(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 0.25, 0.0));
        let g = ScalarGrid::covering(&b, 0.3, 2);
        let gb = g.bounds().unwrap();
        for k in 0..3 {
            assert!(gb.min[k] <= b.min[k] - 2.0 * 0.3 + 1e-12);
            assert!(gb.max[k] >= b.max[k] + 2.0 * 0.3 - 1e-12);
            assert!(((gb.min[k] + gb.max[k]) - (b.min[k] + b.max[k])).abs() < 1e-12);
        }
        assert_eq!(g.dims, [9, 6, 5]);
        assert!(g.values.iter().all(|v| *v == f64::INFINITY));
    }
}
