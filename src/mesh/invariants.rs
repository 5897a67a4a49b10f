//! The invariants of a mesh that bounds a solid, checked in one place: finite coordinates,
//! indices in range, one colour per vertex, at least one triangle, no degenerate triangle
//! (one that repeats a vertex), edge-manifold, closed (watertight) and consistently
//! oriented.
//!
//! [`Solid::new`](super::Solid::new) runs this check (and then asks that the solid be wound
//! outward); the print pipeline runs it in debug builds (and the crate's unit tests) after
//! every stage that changes a mesh ([`debug_assert_solid`]), as the Manifold library checks
//! its own invariants; tests call it directly.

use super::topology::EdgeTopology;
use super::{Mesh, MeshError};

/// Checks the invariants of a solid mesh (see the module docs) and returns the edge map it
/// built for them, so a caller that needs more (the outward check) does not build it again.
///
/// # Errors
/// The first failed check, in this order, with counts: [`MeshError::IndexOutOfRange`],
/// [`MeshError::NonFinite`], [`MeshError::ColourCount`], [`MeshError::Empty`],
/// [`MeshError::DegenerateTriangles`], [`MeshError::NotEdgeManifold`],
/// [`MeshError::NotWatertight`], [`MeshError::NotConsistentlyOriented`].
pub fn check_solid_invariants(mesh: &Mesh) -> Result<EdgeTopology, MeshError> {
    mesh.validate()?;
    if mesh.is_empty() {
        return Err(MeshError::Empty);
    }
    let repeats = |&[a, b, c]: &[u32; 3]| a == b || b == c || a == c;
    if let Some(first) = mesh.triangles.iter().position(repeats) {
        return Err(MeshError::DegenerateTriangles {
            count: mesh.triangles[first..]
                .iter()
                .filter(|t| repeats(t))
                .count(),
            first,
        });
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
    Ok(topo)
}

/// Panics, in debug builds and in the crate's own unit tests, when `mesh` (what `stage` just
/// made) breaks an invariant of [`check_solid_invariants`]; does nothing in a release build.
/// A stage that changes a solid's mesh calls it after its work, so a bug is caught at the
/// stage that made it rather than at the writer.
pub(crate) fn debug_assert_solid(mesh: &Mesh, stage: &str) {
    if cfg!(any(debug_assertions, test)) {
        if let Err(e) = check_solid_invariants(mesh) {
            panic!("the mesh after {stage} is not a solid: {e}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;

    #[test]
    fn a_cube_passes_and_a_repeated_vertex_is_named() {
        let topo = check_solid_invariants(&cube([0.0; 3], 1.0)).unwrap();
        assert_eq!(topo.boundary_edges, 0);
        let mut m = cube([0.0; 3], 1.0);
        m.triangles[4] = [1, 1, 2];
        m.triangles[7] = [3, 5, 3];
        assert_eq!(
            check_solid_invariants(&m).unwrap_err(),
            MeshError::DegenerateTriangles { count: 2, first: 4 }
        );
    }
}
