//! Moving, scaling and joining meshes.

use super::{Mesh, WHITE};
use nalgebra::{Matrix4, Point3, Vector3};

impl Mesh {
    /// Appends `other`'s vertices and triangles (indices shifted). When only one of the two
    /// has vertex colours, the other's vertices get opaque white.
    pub fn append(&mut self, other: &Mesh) {
        let n = self.positions.len();
        let off = n as u32;
        match (&mut self.colours, &other.colours) {
            (None, None) => {}
            (Some(c), Some(o)) => {
                c.resize(n, WHITE);
                c.extend_from_slice(o);
                c.resize(n + other.positions.len(), WHITE);
            }
            (Some(c), None) => {
                c.resize(n + other.positions.len(), WHITE);
            }
            (None, Some(o)) => {
                let mut c = vec![WHITE; n];
                c.extend_from_slice(o);
                c.resize(n + other.positions.len(), WHITE);
                self.colours = Some(c);
            }
        }
        self.positions.extend_from_slice(&other.positions);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + off)));
    }

    /// Reverses every triangle's winding (turns the mesh inside out).
    pub fn flip_winding(&mut self) {
        for t in &mut self.triangles {
            t.swap(1, 2);
        }
    }

    /// Moves every vertex by `v`.
    pub fn translate(&mut self, v: Vector3<f64>) {
        for p in &mut self.positions {
            *p += v;
        }
    }

    /// Scales about the origin by `s`; a negative factor mirrors, and the winding is then
    /// reversed so the mesh stays wound outward.
    pub fn scale(&mut self, s: f64) {
        for p in &mut self.positions {
            p.coords *= s;
        }
        if s < 0.0 {
            self.flip_winding();
        }
    }

    /// Applies an affine map given as anything convertible to a homogeneous 4x4 matrix
    /// (`Isometry3`, `Similarity3`, `Translation3`, `Matrix4`...). The last row is assumed
    /// `[0, 0, 0, 1]`; when the linear part has a negative determinant (a mirror), the
    /// winding is reversed so the mesh stays wound outward.
    pub fn transform(&mut self, m: impl Into<Matrix4<f64>>) {
        let m: Matrix4<f64> = m.into();
        for p in &mut self.positions {
            *p = Point3::from_homogeneous(m * p.to_homogeneous()).unwrap_or(*p);
        }
        if m.fixed_view::<3, 3>(0, 0).determinant() < 0.0 {
            self.flip_winding();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;
    use nalgebra::{Isometry3, Translation3};

    #[test]
    fn maps_keep_volume_sign() {
        let mut m = cube([0.0; 3], 1.0);
        m.transform(Isometry3::new(
            Vector3::new(1.0, 2.0, 3.0),
            Vector3::new(0.3, -0.2, 1.0),
        ));
        assert!((m.signed_volume() - 1.0).abs() < 1e-12);
        m.scale(-2.0);
        assert!((m.signed_volume() - 8.0).abs() < 1e-12);
        let mirror = Matrix4::new_nonuniform_scaling(&Vector3::new(1.0, -1.0, 1.0));
        m.transform(mirror);
        assert!((m.signed_volume() - 8.0).abs() < 1e-12 && m.is_outward());
        let mut c = cube([0.0; 3], 1.0);
        c.transform(Translation3::new(1.0, 0.0, 0.0));
        c.translate(Vector3::new(-1.0, 0.0, 0.0));
        assert_eq!(c, cube([0.0; 3], 1.0));
    }

    #[test]
    fn append_fills_white() {
        let mut a = cube([0.0; 3], 1.0);
        let mut b = cube([2.0, 0.0, 0.0], 1.0);
        b.colours = Some(vec![[1.0, 0.0, 0.0, 1.0]; 8]);
        a.append(&b);
        let c = a.colours.as_ref().unwrap();
        assert_eq!(c.len(), 16);
        assert_eq!(c[0], WHITE);
        assert_eq!(c[8], [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(a.triangles[12], [8, 10, 9]);
        assert!((a.signed_volume() - 2.0).abs() < 1e-12);
    }
}
