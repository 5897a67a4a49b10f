//! [`Solid`]: a mesh known to bound a region of space.

use super::invariants::check_solid_invariants;
use super::topology::Components;
use super::{Mesh, MeshError};
use crate::units::is_positive_finite;

/// A mesh that bounds a solid: finite coordinates, indices in range, no triangle repeating a
/// vertex, closed (watertight), edge-manifold, consistently oriented and wound outward
/// (cavities allowed, see [`Mesh::is_outward`]). Only [`Solid::new`] makes one, so booleans
/// and 3MF export can rely on it. Its unit is its maker's; [`SolidMm`] says millimetres.
#[derive(Clone, Debug, PartialEq)]
pub struct Solid {
    mesh: Mesh,
}

impl Solid {
    /// Checks `mesh` and wraps it.
    ///
    /// # Errors
    /// The first failed check, in this order, with counts: [`MeshError::IndexOutOfRange`],
    /// [`MeshError::NonFinite`], [`MeshError::ColourCount`], [`MeshError::Empty`],
    /// [`MeshError::DegenerateTriangles`], [`MeshError::NotEdgeManifold`],
    /// [`MeshError::NotWatertight`], [`MeshError::NotConsistentlyOriented`] (these are
    /// [`check_solid_invariants`]), then [`MeshError::NotOutward`].
    pub fn new(mesh: Mesh) -> Result<Solid, MeshError> {
        let topo = check_solid_invariants(&mesh)?;
        let comps = Components::new(&mesh, topo.vertex_slots);
        let inward = comps.inward_count(&mesh, &topo).unwrap_or(comps.count());
        if inward > 0 {
            return Err(MeshError::NotOutward {
                inward_components: inward,
                components: comps.count(),
            });
        }
        Ok(Solid { mesh })
    }

    /// The checked mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Gives the mesh back.
    pub fn into_mesh(self) -> Mesh {
        self.mesh
    }
}

/// A [`Solid`] in print **millimetres**: what the 3MF writer and the print check take. Made
/// only from a checked [`Solid`] and its scale ([`SolidMm::new`]), so a mesh in metres (or
/// one never checked) cannot reach a printer by mistake.
#[derive(Clone, Debug, PartialEq)]
pub struct SolidMm {
    solid: Solid,
}

impl SolidMm {
    /// The solid `solid` whose unit is `mm_per_unit` millimetres (`1.0` for a solid already
    /// in millimetres, [`crate::units::MM_PER_M`] for one in metres), scaled to millimetres.
    /// A positive scale keeps every invariant of the solid; the scaled coordinates are
    /// checked to be finite.
    ///
    /// # Errors
    /// [`MeshError::InvalidScale`] when `mm_per_unit` is not positive and finite;
    /// [`MeshError::NonFinite`] when scaling overflows a coordinate.
    pub fn new(solid: Solid, mm_per_unit: f64) -> Result<SolidMm, MeshError> {
        if !is_positive_finite(mm_per_unit) {
            return Err(MeshError::InvalidScale { mm_per_unit });
        }
        if mm_per_unit == 1.0 {
            return Ok(SolidMm { solid });
        }
        let mut mesh = solid.into_mesh();
        mesh.scale(mm_per_unit);
        mesh.validate()?;
        Ok(SolidMm {
            solid: Solid { mesh },
        })
    }

    /// The checked solid, in millimetres.
    pub fn solid(&self) -> &Solid {
        &self.solid
    }

    /// The checked mesh, in millimetres.
    pub fn mesh(&self) -> &Mesh {
        self.solid.mesh()
    }

    /// Gives the mesh (millimetres) back.
    pub fn into_mesh(self) -> Mesh {
        self.solid.into_mesh()
    }
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn solid_checks_name_the_failure() {
        assert!(Solid::new(cube([0.0; 3], 1.0)).is_ok());
        assert_eq!(Solid::new(Mesh::default()), Err(MeshError::Empty));
        let mut open = cube([0.0; 3], 1.0);
        open.triangles.pop();
        assert_eq!(
            Solid::new(open),
            Err(MeshError::NotWatertight { boundary_edges: 3 })
        );
        let mut inv = cube([0.0; 3], 1.0);
        inv.flip_winding();
        assert_eq!(
            Solid::new(inv),
            Err(MeshError::NotOutward {
                inward_components: 1,
                components: 1
            })
        );
        let mut mis = cube([0.0; 3], 1.0);
        mis.triangles[3].swap(0, 1);
        assert_eq!(
            Solid::new(mis),
            Err(MeshError::NotConsistentlyOriented {
                misoriented_edges: 3
            })
        );
        let mut nan = cube([0.0; 3], 1.0);
        nan.positions[2] = Point3::new(f64::NAN, 0.0, 0.0);
        assert!(matches!(
            Solid::new(nan),
            Err(MeshError::NonFinite { count: 1, first: 2 })
        ));
        let mut bad = cube([0.0; 3], 1.0);
        bad.triangles[5][1] = 40;
        assert!(matches!(
            Solid::new(bad),
            Err(MeshError::IndexOutOfRange {
                triangle: 5,
                index: 40,
                ..
            })
        ));
        let s = Solid::new(cube([0.0; 3], 2.0)).unwrap();
        assert!((s.mesh().signed_volume() - 8.0).abs() < 1e-12);
        assert_eq!(s.into_mesh().triangles.len(), 12);
        let mut degenerate = cube([0.0; 3], 1.0);
        degenerate.triangles[0] = [0, 0, 1];
        assert!(matches!(
            Solid::new(degenerate),
            Err(MeshError::DegenerateTriangles { count: 1, first: 0 })
        ));
    }

    #[test]
    fn a_solid_in_millimetres_is_scaled_once() {
        let metres = Solid::new(cube([0.0; 3], 0.01)).unwrap();
        let mm = SolidMm::new(metres.clone(), crate::units::MM_PER_M).unwrap();
        assert!((mm.mesh().signed_volume() - 1000.0).abs() < 1e-9);
        assert_eq!(SolidMm::new(metres.clone(), 1.0).unwrap().solid(), &metres);
        for bad in [0.0, -1.0, f64::NAN] {
            assert!(matches!(
                SolidMm::new(metres.clone(), bad),
                Err(MeshError::InvalidScale { .. })
            ));
        }
        assert!(matches!(
            SolidMm::new(Solid::new(cube([0.0; 3], 2.0)).unwrap(), f64::MAX),
            Err(MeshError::NonFinite { .. })
        ));
    }
}
