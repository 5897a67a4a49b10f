//! Face and vertex normals of a [`Mesh`], from its counter-clockwise winding.

use nalgebra::Vector3;

use super::Mesh;

impl Mesh {
    /// The unit normal of triangle `t`, pointing to the side from which its corners run
    /// counter-clockwise (outward, by the crate's winding convention).
    ///
    /// Returns the zero vector for a degenerate triangle (zero area, or a corner index out of
    /// range), so callers never see NaN.
    ///
    /// # Panics
    /// If `t >= self.triangles.len()`, as slice indexing does.
    pub fn triangle_normal(&self, t: usize) -> Vector3<f64> {
        let n = self.triangle_area_vector(self.triangles[t]);
        normalize_or_zero(n, 0.0)
    }

    /// Per-vertex unit normals, the area-weighted mean of the normals of the triangles around
    /// each vertex (one entry per position).
    ///
    /// Area weighting makes a vertex's normal independent of how finely the surface around it
    /// is split into triangles. A vertex that touches no triangle of nonzero area, or whose
    /// incident triangles cancel out (a sheet folded back on itself), gets the zero vector
    /// rather than NaN; writers that need unit normals substitute their own fallback there.
    /// Triangles with a corner index out of range are skipped.
    pub fn vertex_normals(&self) -> Vec<Vector3<f64>> {
        let mut sums = vec![Vector3::zeros(); self.positions.len()];
        // Sum of incident doubled areas, for a cancellation threshold relative to scale.
        let mut weights = vec![0.0_f64; self.positions.len()];
        for &tri in &self.triangles {
            if tri.iter().any(|&i| i as usize >= self.positions.len()) {
                continue;
            }
            // The cross product's length is twice the area: its direction is the face normal
            // and its length the area weight, both at once.
            let n = self.triangle_area_vector(tri);
            let len = n.norm();
            for &i in &tri {
                sums[i as usize] += n;
                weights[i as usize] += len;
            }
        }
        sums.into_iter()
            .zip(weights)
            .map(|(s, w)| normalize_or_zero(s, w * 1e-12))
            .collect()
    }

    /// `(b - a) x (c - a)`: normal direction with length twice the area; zero when a corner
    /// index is out of range.
    fn triangle_area_vector(&self, [a, b, c]: [u32; 3]) -> Vector3<f64> {
        let p = |i: u32| self.positions.get(i as usize);
        match (p(a), p(b), p(c)) {
            (Some(a), Some(b), Some(c)) => (b - a).cross(&(c - a)),
            _ => Vector3::zeros(),
        }
    }
}

/// `v / |v|`, or zero when `|v| <= min_norm` (or `v` is zero or not finite).
fn normalize_or_zero(v: Vector3<f64>, min_norm: f64) -> Vector3<f64> {
    let len = v.norm();
    if len.is_finite() && len > min_norm && len > 0.0 {
        v / len
    } else {
        Vector3::zeros()
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::*;

    /// Unit cube [0,1]^3, 8 shared corners, 12 outward triangles.
    fn cube() -> Mesh {
        let positions = (0..8)
            .map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let triangles = vec![
            [0, 2, 1],
            [1, 2, 3], // z = 0, normal -z
            [4, 5, 6],
            [5, 7, 6], // z = 1, normal +z
            [0, 1, 4],
            [1, 5, 4], // y = 0, normal -y
            [2, 6, 3],
            [3, 6, 7], // y = 1, normal +y
            [0, 4, 2],
            [2, 4, 6], // x = 0, normal -x
            [1, 3, 5],
            [3, 7, 5], // x = 1, normal +x
        ];
        Mesh {
            positions,
            triangles,
            colours: None,
        }
    }

    #[test]
    fn cube_face_normals_point_outward() {
        let m = cube();
        let expected = [
            [0.0, 0.0, -1.0],
            [0.0, 0.0, 1.0],
            [0.0, -1.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
        ];
        for t in 0..12 {
            let e = Vector3::from(expected[t / 2]);
            assert!((m.triangle_normal(t) - e).norm() < 1e-15, "triangle {t}");
        }
    }

    #[test]
    fn cube_corner_normals_follow_incident_areas() {
        let m = cube();
        let n = m.vertex_normals();
        // Corner 0 touches one triangle (area 1/2) on each of the faces x=0, y=0, z=0.
        let e0 = Vector3::new(-1.0, -1.0, -1.0).normalize();
        // Corner 1 touches two triangles on z=0 and on y=0, and one on x=1.
        let e1 = Vector3::new(0.5, -1.0, -1.0).normalize();
        assert!((n[0] - e0).norm() < 1e-15, "{:?}", n[0]);
        assert!((n[1] - e1).norm() < 1e-15, "{:?}", n[1]);
        // Every corner's normal is unit and points into its own octant.
        let centre = Point3::new(0.5, 0.5, 0.5);
        for (i, v) in n.iter().enumerate() {
            assert!((v.norm() - 1.0).abs() < 1e-12);
            let out = m.positions[i] - centre;
            for k in 0..3 {
                assert!(v[k] * out[k] > 0.0, "vertex {i} axis {k}: {v:?}");
            }
        }
    }

    #[test]
    fn area_weighting_follows_the_larger_triangle() {
        // At vertex 0: [0,1,2] lies in z=0 (normal +z, area 2) and [0,4,3] in x=0
        // (normal -x, area 1/2), so the weighted sum is (-1/2, 0, 2).
        let m = Mesh {
            positions: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(0.0, 2.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(0.0, 0.0, 1.0),
            ],
            triangles: vec![[0, 1, 2], [0, 4, 3]],
            colours: None,
        };
        let expected = Vector3::new(-0.5, 0.0, 2.0).normalize();
        assert!((m.vertex_normals()[0] - expected).norm() < 1e-15);
    }

    #[test]
    fn degenerate_and_isolated_vertices_get_zero_not_nan() {
        let m = Mesh {
            positions: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(5.0, 5.0, 5.0),
            ],
            triangles: vec![[0, 1, 2], [0, 1, 9]],
            colours: None,
        };
        assert_eq!(m.triangle_normal(0), Vector3::zeros());
        assert_eq!(m.triangle_normal(1), Vector3::zeros());
        assert!(m.vertex_normals().iter().all(|n| *n == Vector3::zeros()));
    }
}
