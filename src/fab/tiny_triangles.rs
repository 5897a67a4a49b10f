//! Collapsing the tiny triangles that booleans leave where surfaces cross almost at a vertex.
//!
//! A triangle of (near) zero area is removed by collapsing its shortest edge: one end moves
//! onto the other, the two triangles on that edge disappear, and the rest of the fan follows.
//! An edge is collapsed only when it is shorter than a length limit (so the surface moves by
//! less than that) and when the two ends share exactly the two neighbours opposite the edge
//! (the link condition), so a closed, oriented, edge-manifold mesh stays one. Lengths are in
//! the mesh's units (mm for a print job).

use crate::mesh::Mesh;

/// Collapses triangles of `mesh` with less area than `min_area` whose shortest edge is under
/// `max_edge`; returns how many triangles were removed. Vertices left unused are dropped.
pub(crate) fn collapse_tiny_triangles(mesh: &mut Mesh, min_area: f64, max_edge: f64) -> usize {
    let area = |m: &Mesh, t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        0.5 * (b - a).cross(&(c - a)).norm()
    };
    let tiny: Vec<usize> = (0..mesh.triangles.len())
        .filter(|&t| area(mesh, &mesh.triangles[t]) < min_area)
        .collect();
    if tiny.is_empty() {
        return 0;
    }
    let mut fans: Vec<Vec<u32>> = vec![Vec::new(); mesh.positions.len()];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for &v in tri {
            fans[v as usize].push(t as u32);
        }
    }
    let mut removed = vec![false; mesh.triangles.len()];
    let mut count = 0;
    for t in tiny {
        if removed[t] || area(mesh, &mesh.triangles[t]) >= min_area {
            continue;
        }
        let tri = mesh.triangles[t];
        let Some((u, v)) = (0..3).map(|k| (tri[k], tri[(k + 1) % 3])).min_by(|a, b| {
            let la = (mesh.positions[a.0 as usize] - mesh.positions[a.1 as usize]).norm();
            let lb = (mesh.positions[b.0 as usize] - mesh.positions[b.1 as usize]).norm();
            la.total_cmp(&lb)
        }) else {
            continue;
        };
        if (mesh.positions[u as usize] - mesh.positions[v as usize]).norm() >= max_edge {
            continue;
        }
        let alive = |f: &Vec<u32>| -> Vec<u32> {
            f.iter()
                .copied()
                .filter(|&s| !removed[s as usize])
                .collect()
        };
        let (fu, fv) = (alive(&fans[u as usize]), alive(&fans[v as usize]));
        let on_edge: Vec<u32> = fu
            .iter()
            .copied()
            .filter(|&s| mesh.triangles[s as usize].contains(&v))
            .collect();
        if on_edge.len() != 2 {
            continue;
        }
        let ring = |f: &[u32], me: u32| -> Vec<u32> {
            let mut r: Vec<u32> = f
                .iter()
                .flat_map(|&s| mesh.triangles[s as usize])
                .filter(|&w| w != me)
                .collect();
            r.sort_unstable();
            r.dedup();
            r
        };
        let (ru, rv) = (ring(&fu, u), ring(&fv, v));
        let shared = ru.iter().filter(|w| rv.binary_search(w).is_ok()).count();
        // The ends share the two opposite vertices and nothing else (v is in u's ring and u
        // in v's, but not in their own).
        if shared != 2 {
            continue;
        }
        for &s in &on_edge {
            removed[s as usize] = true;
            count += 1;
        }
        for &s in &fu {
            if removed[s as usize] {
                continue;
            }
            for w in &mut mesh.triangles[s as usize] {
                if *w == u {
                    *w = v;
                }
            }
            fans[v as usize].push(s);
        }
        fans[u as usize].clear();
    }
    if count > 0 {
        let mut k = removed.iter();
        mesh.triangles.retain(|_| !*k.next().unwrap_or(&true));
        mesh.remove_unreferenced_vertices();
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fab::test_shapes::box_mesh;
    use nalgebra::Point3;

    #[test]
    fn a_tiny_triangle_in_a_closed_box_is_collapsed_and_the_box_stays_closed() {
        // A box whose top face has a vertex split into a tiny triangle near one corner.
        let mut m = box_mesh([0.0; 3], [1.0; 3]);
        // Split triangle 0 at a point 1e-9 from its first corner.
        let [a, b, c] = m.triangles[0];
        let pa = m.positions[a as usize];
        let p = Point3::from(
            pa.coords
                + (m.positions[b as usize] - pa) * 1e-9
                + (m.positions[c as usize] - pa) * 1e-9,
        );
        m.positions.push(p);
        let n = m.positions.len() as u32 - 1;
        m.triangles[0] = [a, b, n];
        m.triangles.push([b, c, n]);
        m.triangles.push([c, a, n]);
        assert!(m.is_watertight());
        let before = m.signed_volume();
        let removed = collapse_tiny_triangles(&mut m, 1e-8, 1e-3);
        assert_eq!(removed, 2, "{:?}", m.triangles);
        assert!(m.is_watertight() && m.is_edge_manifold());
        assert_eq!(m.triangles.len(), 12);
        assert!((m.signed_volume() - before).abs() < 1e-9);
        assert!(m.degenerate_triangles(1e-8).is_empty());
    }
}
