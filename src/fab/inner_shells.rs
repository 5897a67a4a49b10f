//! Shells that are not material to print: enclosed cavities and flat slivers.
//!
//! A sweep leaves an inner shell (negative signed volume: its triangles face inward) where
//! the body passed around a pocket of air. A printer would fill such a cavity with trapped
//! support, and it would count as a floating piece, so sculptures are made solid. Coplanar
//! faces in the booleans can leave flat, closed shells of almost no volume (slivers).
//! Both are removed on the engine's solid ([`fill_cavities`]) or on an indexed mesh
//! ([`drop_cavities_and_slivers`], which costs a fraction of the engine's decomposition).

use super::manifold_io::signed_volume;
use crate::mesh::Mesh;
use manifold_rust::manifold::Manifold;
use rayon::prelude::*;

/// Fills the enclosed cavities of `solid` (its shells of negative volume, when it has some
/// of positive volume too). Returns the solid and how many cavities were filled.
pub(crate) fn fill_cavities(solid: Manifold) -> (Manifold, usize) {
    let shells = solid.decompose();
    // The engine's `volume()` is unsigned; a cavity's shell faces inward.
    let signed: Vec<f64> = shells.iter().map(signed_volume).collect();
    let cavities = signed.iter().filter(|&&v| v < 0.0).count();
    if cavities == 0 || cavities == shells.len() {
        return (solid, 0);
    }
    let kept: Vec<Manifold> = shells
        .into_iter()
        .zip(&signed)
        .filter(|(_, &v)| v >= 0.0)
        .map(|(s, _)| s)
        .collect();
    (Manifold::compose(&kept), cavities)
}

/// Removes from `mesh` its enclosed cavities (shells of negative volume) and its slivers
/// (shells of |volume| under `min_shell_volume`, in the mesh's units cubed; 0 keeps them
/// all). Shells are connected components by shared vertices. Only a closed, edge-manifold,
/// consistently oriented mesh of positive total volume has shells with a meaningful sign;
/// any other (a triangle soup, an inside-out or open surface) is returned as it is, as is
/// one that would lose every shell. Returns the mesh and the counts of cavities and slivers
/// removed.
pub(crate) fn drop_cavities_and_slivers(mesh: Mesh, min_shell_volume: f64) -> (Mesh, usize, usize) {
    let shells = mesh.connected_components();
    if shells.len() < 2 {
        return (mesh, 0, 0);
    }
    let topology = mesh.topology();
    if !(topology.is_watertight()
        && topology.is_edge_manifold()
        && topology.is_consistently_oriented())
    {
        return (mesh, 0, 0);
    }
    let p = &mesh.positions;
    let volumes: Vec<f64> = shells
        .par_iter()
        .map(|tris| {
            tris.iter()
                .map(|&t| {
                    let [a, b, c] = mesh.triangles[t].map(|i| p[i as usize].coords);
                    a.dot(&b.cross(&c)) / 6.0
                })
                .sum()
        })
        .collect();
    if volumes.iter().sum::<f64>() <= 0.0 {
        return (mesh, 0, 0);
    }
    let sliver = |v: f64| v.abs() < min_shell_volume;
    let cavity = |v: f64| v < 0.0 && !sliver(v);
    let cavities = volumes.iter().filter(|&&v| cavity(v)).count();
    let slivers = volumes.iter().filter(|&&v| sliver(v)).count();
    if cavities + slivers == 0 || cavities + slivers == shells.len() {
        return (mesh, 0, 0);
    }
    let mut keep = vec![false; mesh.triangles.len()];
    for (tris, &v) in shells.iter().zip(&volumes) {
        if !sliver(v) && !cavity(v) {
            for &t in tris {
                keep[t] = true;
            }
        }
    }
    let mut out = mesh;
    let mut k = keep.iter();
    out.triangles.retain(|_| *k.next().unwrap_or(&false));
    out.remove_unreferenced_vertices();
    (out, cavities, slivers)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    /// A 4 mm cube with a 2 mm cavity (an inward copy of a smaller cube) and a flat sliver.
    fn cube_with_cavity_and_sliver() -> Mesh {
        let mut m = box_mesh([0.0; 3], [4.0; 3]);
        let mut add = |b: Mesh, inward: bool| {
            let n = m.positions.len() as u32;
            m.positions.extend(b.positions);
            m.triangles.extend(b.triangles.iter().map(|t| {
                let t = t.map(|v| v + n);
                if inward {
                    [t[0], t[2], t[1]]
                } else {
                    t
                }
            }));
        };
        add(box_mesh([1.0; 3], [3.0; 3]), true);
        add(box_mesh([10.0, 0.0, 0.0], [11.0, 1.0, 1e-4]), false);
        m
    }

    #[test]
    fn cavities_and_slivers_are_removed_and_the_body_kept() {
        let m = cube_with_cavity_and_sliver();
        let (out, cavities, slivers) = drop_cavities_and_slivers(m.clone(), 1e-2);
        assert_eq!((cavities, slivers), (1, 1));
        assert_eq!(out.triangles.len(), 12);
        assert!((out.signed_volume() - 64.0).abs() < 1e-9);
        // With no sliver limit only the cavity goes.
        let (out, cavities, slivers) = drop_cavities_and_slivers(m, 0.0);
        assert_eq!((cavities, slivers), (1, 0));
        assert_eq!(out.triangles.len(), 24);
    }

    #[test]
    fn a_triangle_soup_is_left_alone() {
        // Unwelded, every triangle is a shell of its own, half of them "negative".
        let m = cube_with_cavity_and_sliver();
        let p = &m.positions;
        let soup = Mesh {
            positions: m
                .triangles
                .iter()
                .flat_map(|t| t.map(|i| p[i as usize]))
                .collect(),
            triangles: (0..m.triangles.len() as u32)
                .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
                .collect(),
            colours: None,
        };
        let (out, cavities, slivers) = drop_cavities_and_slivers(soup.clone(), 1e-2);
        assert_eq!((cavities, slivers), (0, 0));
        assert_eq!(out.triangles, soup.triangles);
    }

    #[test]
    fn an_inside_out_mesh_is_left_alone() {
        let mut m = cube_with_cavity_and_sliver();
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
        let (out, cavities, slivers) = drop_cavities_and_slivers(m.clone(), 1e-2);
        assert_eq!((cavities, slivers), (0, 0));
        assert_eq!(out.triangles, m.triangles);
    }
}
