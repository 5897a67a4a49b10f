//! Checks the writers run on their input at the boundary, so that no file is written from a
//! mesh its format cannot represent. The mesh's own invariants are [`Mesh::validate`]'s (and,
//! for a solid, [`crate::mesh::check_solid_invariants`]'s, which the 3MF writer's
//! [`crate::mesh::SolidMm`] has passed): this adds only what a file format needs besides.

use std::path::Path;

use super::ExportError;
use crate::mesh::Mesh;

/// Checks what every writer needs: the mesh well-formed ([`Mesh::validate`]: triangle
/// indices in range, finite positions, one colour per position) and its colours, if any,
/// finite.
pub(crate) fn check_mesh(mesh: &Mesh, path: &Path, what: &str) -> Result<(), ExportError> {
    mesh.validate()
        .map_err(|e| ExportError::invalid(path, format!("{what}: {e}")))?;
    if let Some(colours) = &mesh.colours {
        if let Some(i) = colours
            .iter()
            .position(|c| !c.iter().all(|x| x.is_finite()))
        {
            return Err(ExportError::invalid(
                path,
                format!(
                    "{what}: vertex {i} has a non-finite colour {:?}",
                    colours[i]
                ),
            ));
        }
    }
    Ok(())
}

/// Checks that every coordinate of `mesh` fits an `f32`, for the formats that store single
/// precision (binary STL, glTF).
pub(crate) fn check_f32_range(mesh: &Mesh, path: &Path, what: &str) -> Result<(), ExportError> {
    match mesh
        .positions
        .iter()
        .position(|p| p.coords.iter().any(|c| c.abs() > f64::from(f32::MAX)))
    {
        Some(i) => Err(ExportError::invalid(
            path,
            format!("{what}: vertex {i} lies beyond the f32 range"),
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::tetra;

    #[test]
    fn tetrahedron_passes_and_its_defects_fail() {
        let p = Path::new("t.3mf");
        let m = tetra();
        check_mesh(&m, p, "mesh").unwrap();

        let mut nan = m.clone();
        nan.positions[2].y = f64::NAN;
        assert!(check_mesh(&nan, p, "mesh")
            .unwrap_err()
            .to_string()
            .contains("vertex 2"));
        let mut range = m.clone();
        range.triangles[1][2] = 4;
        assert!(check_mesh(&range, p, "mesh")
            .unwrap_err()
            .to_string()
            .contains("triangle 1"));
        let mut colours = m.clone();
        colours.colours = Some(vec![[1.0; 4]; 3]);
        assert!(check_mesh(&colours, p, "mesh").is_err());
        let mut colours = m;
        colours.colours = Some(vec![[1.0, f32::NAN, 1.0, 1.0]; 4]);
        assert!(check_mesh(&colours, p, "mesh")
            .unwrap_err()
            .to_string()
            .contains("non-finite colour"));
        let mut far = tetra();
        far.positions[3].z = 1e300;
        check_f32_range(&tetra(), p, "mesh").unwrap();
        assert!(check_f32_range(&far, p, "mesh")
            .unwrap_err()
            .to_string()
            .contains("mesh: vertex 3 lies beyond the f32 range"));
    }
}
