//! [`Solid`]: a mesh known to bound a region of space.

use super::topology::Components;
use super::{Mesh, MeshError};

/// A mesh that bounds a solid: finite coordinates, indices in range, closed (watertight),
/// edge-manifold, consistently oriented and wound outward (cavities allowed, see
/// [`Mesh::is_outward`]). Only [`Solid::new`] makes one, so booleans and 3MF export can rely
/// on it.
#[derive(Clone, Debug, PartialEq)]
pub struct Solid {
    mesh: Mesh,
}

impl Solid {
    /// Checks `mesh` and wraps it.
    ///
    /// # Errors
    /// The first failed check, in this order, with counts: [`MeshError::IndexOutOfRange`],
    /// [`MeshError::NonFinite`], [`MeshError::ColorCount`], [`MeshError::Empty`],
    /// [`MeshError::NotEdgeManifold`], [`MeshError::NotWatertight`],
    /// [`MeshError::NotConsistentlyOriented`], [`MeshError::NotOutward`].
    pub fn new(mesh: Mesh) -> Result<Solid, MeshError> {
        mesh.validate()?;
        if mesh.is_empty() {
            return Err(MeshError::Empty);
        }
        let topo = mesh.topology();
        if topo.non_manifold_edges > 0 {
            return Err(MeshError::NotEdgeManifold {
                non_manifold_edges: topo.non_manifold_edges,
            });
        }
        if topo.boundary_edges > 0 {
            return Err(MeshError::NotWatertight {
                boundary_edges: topo.boundary_edges,
            });
        }
        if topo.misoriented_edges > 0 {
            return Err(MeshError::NotConsistentlyOriented {
                misoriented_edges: topo.misoriented_edges,
            });
        }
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
    }
}
