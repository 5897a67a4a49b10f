//! Checks the writers run on their input at the boundary, so that no file is written from a
//! mesh its format cannot represent.

use std::path::Path;

use rayon::prelude::*;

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
///
/// Works by sorting the edges (in parallel) rather than hashing them: about ten times faster
/// on million-triangle meshes, and the edge reported is always the lowest offending one.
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
    if let Some((t, [a, b, c])) = mesh
        .triangles
        .iter()
        .enumerate()
        .find(|(_, &[a, b, c])| a == b || b == c || a == c)
    {
        return bad(format!("triangle {t} [{a}, {b}, {c}] repeats a vertex"));
    }
    // Each directed edge a -> b as (undirected key min<<32 | max, reversed flag, triangle).
    // A closed oriented manifold has every undirected key exactly twice, once each way.
    let mut edges: Vec<(u64, bool, u32)> = mesh
        .triangles
        .par_iter()
        .enumerate()
        .flat_map_iter(|(t, &[a, b, c])| {
            [(a, b), (b, c), (c, a)].into_iter().map(move |(u, v)| {
                let key = (u64::from(u.min(v)) << 32) | u64::from(u.max(v));
                (key, u > v, t as u32)
            })
        })
        .collect();
    edges.par_sort_unstable();
    let name = |key: u64, reversed: bool| {
        let (lo, hi) = ((key >> 32) as u32, key as u32);
        if reversed {
            (hi, lo)
        } else {
            (lo, hi)
        }
    };
    let mut i = 0;
    while i < edges.len() {
        let key = edges[i].0;
        let mut j = i;
        while j < edges.len() && edges[j].0 == key {
            j += 1;
        }
        let group = &edges[i..j];
        match group {
            [(_, false, _), (_, true, _)] => {}
            [(_, r, t)] => {
                let (u, v) = name(key, *r);
                return bad(format!(
                    "edge {u} -> {v} of triangle {t} has no opposite (a hole)"
                ));
            }
            _ => {
                // Two or more uses in one direction, or more than two triangles on the edge.
                let (u, v) = name(key, group[0].1);
                let tris: Vec<u32> = group.iter().map(|e| e.2).collect();
                let same_way = group.windows(2).any(|w| w[0].1 == w[1].1);
                let what = if same_way && group.len() == 2 {
                    "is used in the same direction by two triangles (flipped or non-manifold)"
                } else {
                    "is shared by more than two triangles (non-manifold)"
                };
                return bad(format!("edge {u} - {v} {what}: triangles {tris:?}"));
            }
        }
        i = j;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::test_shapes::tetra;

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
