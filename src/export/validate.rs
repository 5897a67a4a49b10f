//! Checks the writers run on their input at the boundary, so that no file is written from a
//! mesh its format cannot represent.

use std::collections::HashMap;
use std::path::Path;

use super::ExportError;
use crate::mesh::Mesh;

/// Checks what every writer needs: finite positions, triangle indices in range, colours (if
/// any) one per position and finite.
pub(crate) fn check_mesh(mesh: &Mesh, path: &Path, what: &str) -> Result<(), ExportError> {
    if let Some(i) = mesh
        .positions
        .iter()
        .position(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return Err(ExportError::invalid(
            path,
            format!(
                "{what}: vertex {i} has a non-finite coordinate {:?}",
                mesh.positions[i]
            ),
        ));
    }
    let n = mesh.positions.len();
    if let Some((t, tri)) = mesh
        .triangles
        .iter()
        .enumerate()
        .find(|(_, tri)| tri.iter().any(|&i| i as usize >= n))
    {
        return Err(ExportError::invalid(
            path,
            format!("{what}: triangle {t} {tri:?} indexes past the {n} vertices"),
        ));
    }
    if let Some(colors) = &mesh.colors {
        if colors.len() != n {
            return Err(ExportError::invalid(
                path,
                format!("{what}: {} vertex colours for {n} vertices", colors.len()),
            ));
        }
        if let Some(i) = colors.iter().position(|c| !c.iter().all(|x| x.is_finite())) {
            return Err(ExportError::invalid(
                path,
                format!("{what}: vertex {i} has a non-finite colour {:?}", colors[i]),
            ));
        }
    }
    Ok(())
}

/// Checks that `mesh` (already through [`check_mesh`]) is a closed, consistently oriented
/// edge-manifold surface, as 3MF requires of objects of type "model": no triangle repeats a
/// vertex, and every directed edge occurs exactly once with its reverse occurring exactly
/// once.
pub(crate) fn check_closed_manifold(mesh: &Mesh, path: &Path) -> Result<(), ExportError> {
    let bad = |m: String| {
        Err(ExportError::invalid(
            path,
            format!("not a closed manifold: {m}"),
        ))
    };
    if mesh.triangles.len() < 4 {
        return bad(format!(
            "{} triangles, a solid needs at least 4",
            mesh.triangles.len()
        ));
    }
    let mut directed: HashMap<(u32, u32), usize> = HashMap::with_capacity(mesh.triangles.len() * 3);
    for (t, &[a, b, c]) in mesh.triangles.iter().enumerate() {
        if a == b || b == c || a == c {
            return bad(format!("triangle {t} [{a}, {b}, {c}] repeats a vertex"));
        }
        for e in [(a, b), (b, c), (c, a)] {
            if let Some(first) = directed.insert(e, t) {
                return bad(format!(
                    "edge {} -> {} is used in the same direction by triangles {first} and {t} \
                     (flipped or non-manifold)",
                    e.0, e.1
                ));
            }
        }
    }
    // Report the lowest offending edge so the message does not depend on hash order.
    let open = directed
        .iter()
        .filter(|(&(a, b), _)| !directed.contains_key(&(b, a)))
        .min();
    if let Some((&(a, b), &t)) = open {
        return bad(format!(
            "edge {a} -> {b} of triangle {t} has no opposite (a hole)"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::*;

    fn tetra() -> Mesh {
        Mesh {
            positions: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(0.0, 0.0, 1.0),
            ],
            triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
            colors: None,
        }
    }

    #[test]
    fn tetrahedron_passes_and_its_defects_fail() {
        let p = Path::new("t.3mf");
        let m = tetra();
        check_mesh(&m, p, "mesh").unwrap();
        check_closed_manifold(&m, p).unwrap();

        let mut hole = m.clone();
        hole.triangles.pop();
        assert!(check_closed_manifold(&hole, p)
            .unwrap_err()
            .to_string()
            .contains("at least 4"));
        let mut open = m.clone();
        open.triangles[3] = [0, 3, 1];
        assert!(check_closed_manifold(&open, p).is_err());
        let mut flipped = m.clone();
        flipped.triangles[0] = [0, 1, 2];
        assert!(check_closed_manifold(&flipped, p)
            .unwrap_err()
            .to_string()
            .contains("same direction"));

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
        let mut colors = m;
        colors.colors = Some(vec![[1.0; 4]; 3]);
        assert!(check_mesh(&colors, p, "mesh").is_err());
    }
}
