//! Collapsing the tiny triangles that booleans leave where surfaces cross almost at a vertex.
//!
//! A triangle of (near) zero area is removed by collapsing its shortest edge: one end moves
//! onto the other, the two triangles on that edge disappear, and the rest of the fan follows.
//! An edge is collapsed only when it is shorter than a length limit (so the surface moves by
//! less than that) and when the two ends share exactly the two neighbours opposite the edge
//! (the link condition), so a closed, oriented, edge-manifold mesh stays one; and only when
//! no triangle that stays turns over (the end that moves is chosen for that), so that no two
//! triangles come to cross. Lengths are in the mesh's units (mm for a print job).

use crate::mesh::Mesh;
use rayon::prelude::*;

/// Twice the vector area of triangle `t` of `m`.
fn normal(m: &Mesh, t: &[u32; 3]) -> nalgebra::Vector3<f64> {
    let [a, b, c] = t.map(|i| m.positions[i as usize]);
    (b - a).cross(&(c - a))
}

/// Flips away caps: triangles of less area than `min_area` whose edges are all at least
/// `max_edge` long (a corner lies almost on the opposite, longest edge, so no short edge can
/// be collapsed). The longest edge is flipped when the new edge is not in the mesh yet and
/// both new triangles have at least `min_area` and face the way the neighbour did; the
/// surface moves by the cap's height only. Returns the caps flipped away.
fn flip_caps(mesh: &mut Mesh, min_area: f64, max_edge: f64) -> usize {
    let area = |m: &Mesh, t: &[u32; 3]| 0.5 * normal(m, t).norm();
    let len = |m: &Mesh, a: u32, b: u32| (m.positions[a as usize] - m.positions[b as usize]).norm();
    let caps: Vec<usize> = (0..mesh.triangles.len())
        .into_par_iter()
        .filter(|&t| area(mesh, &mesh.triangles[t]) < min_area)
        .collect();
    // Most meshes have none: the edge map is built only for those that do.
    if caps.is_empty() {
        return 0;
    }
    let mut edges: std::collections::HashMap<(u32, u32), usize> =
        std::collections::HashMap::with_capacity(3 * mesh.triangles.len());
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            edges.insert((tri[k], tri[(k + 1) % 3]), t);
        }
    }
    let mut flipped = 0;
    for t in caps {
        let tri = mesh.triangles[t];
        if area(mesh, &tri) >= min_area {
            continue;
        }
        // The longest edge a -> b, opposite c.
        let Some(k) = (0..3).max_by(|&i, &j| {
            len(mesh, tri[i], tri[(i + 1) % 3]).total_cmp(&len(mesh, tri[j], tri[(j + 1) % 3]))
        }) else {
            continue;
        };
        let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        if len(mesh, b, c) < max_edge || len(mesh, c, a) < max_edge {
            continue;
        }
        let Some(&s) = edges.get(&(b, a)) else {
            continue;
        };
        let other = mesh.triangles[s];
        let Some(&d) = other.iter().find(|&&w| w != a && w != b) else {
            continue;
        };
        if d == c || edges.contains_key(&(c, d)) || edges.contains_key(&(d, c)) {
            continue;
        }
        let (n1, n2) = ([c, a, d], [d, b, c]);
        let facing = normal(mesh, &other);
        if area(mesh, &n1) < min_area
            || area(mesh, &n2) < min_area
            || normal(mesh, &n1).dot(&facing) <= 0.0
            || normal(mesh, &n2).dot(&facing) <= 0.0
        {
            continue;
        }
        for tri in [tri, other] {
            for k in 0..3 {
                edges.remove(&(tri[k], tri[(k + 1) % 3]));
            }
        }
        mesh.triangles[t] = n1;
        mesh.triangles[s] = n2;
        for (i, tri) in [(t, n1), (s, n2)] {
            for k in 0..3 {
                edges.insert((tri[k], tri[(k + 1) % 3]), i);
            }
        }
        flipped += 1;
    }
    flipped
}

/// Whether moving vertex `u` onto `v` turns a triangle of `fan` (the live triangles of `u`)
/// over: one that keeps at least `min_area` and whose normal then points against its normal
/// before, or, where it was tiny before (its normal is noise), against the mean normal of
/// the fan. A turned-over triangle folds onto its neighbours and crosses them (seen: a
/// sphere and a thin capsule joined by a strut, for the Form 3, where a second collapse
/// turned over a 7e-6 mm^2 sliver that the first had left). The two triangles on the edge
/// (those with `v` too) disappear and are not asked.
fn folds(mesh: &Mesh, fan: &[u32], u: u32, v: u32, min_area: f64) -> bool {
    let mean: nalgebra::Vector3<f64> = fan
        .iter()
        .map(|&s| normal(mesh, &mesh.triangles[s as usize]))
        .sum();
    fan.iter().any(|&s| {
        let before = mesh.triangles[s as usize];
        if before.contains(&v) {
            return false;
        }
        let after = before.map(|w| if w == u { v } else { w });
        let (n_before, n_after) = (normal(mesh, &before), normal(mesh, &after));
        let reference = if 0.5 * n_before.norm() >= min_area {
            n_before
        } else {
            mean
        };
        0.5 * n_after.norm() >= min_area && n_after.dot(&reference) <= 0.0
    })
}

/// Collapses the shortest edge of the triangles of `mesh` with less area than `min_area`, or
/// with an edge under `min_edge` (<= `max_edge`), where that edge is under `max_edge`; flips
/// away the tiny ones whose edges are all longer (caps, see [`flip_caps`]);
/// returns how many triangles were removed or flipped away. Vertices left unused are dropped.
pub(crate) fn collapse_tiny_triangles(
    mesh: &mut Mesh,
    min_area: f64,
    max_edge: f64,
    min_edge: f64,
) -> usize {
    let flipped = flip_caps(mesh, min_area, max_edge);
    let area = |m: &Mesh, t: &[u32; 3]| 0.5 * normal(m, t).norm();
    let shortest = |m: &Mesh, t: &[u32; 3]| {
        (0..3)
            .map(|k| (m.positions[t[k] as usize] - m.positions[t[(k + 1) % 3] as usize]).norm())
            .fold(f64::INFINITY, f64::min)
    };
    // Tiny in area, or with an edge so short that its ends could meet in a float STL (a
    // sliver can have a long side and an edge of a few nanometres, and still some area).
    let is_tiny = |m: &Mesh, t: &[u32; 3]| area(m, t) < min_area || shortest(m, t) < min_edge;
    let tiny: Vec<usize> = (0..mesh.triangles.len())
        .into_par_iter()
        .filter(|&t| is_tiny(mesh, &mesh.triangles[t]))
        .collect();
    if tiny.is_empty() {
        return flipped;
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
        if removed[t] || !is_tiny(mesh, &mesh.triangles[t]) {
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
        // u moves onto v, or v onto u where that would turn a triangle over (the link
        // condition is the same both ways); neither when both would.
        let (u, v, fu) = if !folds(mesh, &fu, u, v, min_area) {
            (u, v, fu)
        } else if !folds(mesh, &fv, v, u, min_area) {
            (v, u, fv)
        } else {
            continue;
        };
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
    count + flipped
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;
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
        let removed = collapse_tiny_triangles(&mut m, 1e-8, 1e-3, 0.0);
        assert_eq!(removed, 2, "{:?}", m.triangles);
        assert!(m.is_watertight() && m.is_edge_manifold());
        assert_eq!(m.triangles.len(), 12);
        assert!((m.signed_volume() - before).abs() < 1e-9);
        assert!(m.degenerate_triangles(1e-8).is_empty());
    }

    #[test]
    fn a_cap_in_a_closed_box_is_flipped_away_and_the_box_stays_closed() {
        // A vertex a hair off the middle of the top face's diagonal, inside one of its
        // triangles, which is split into a fan of three: one is a cap with long edges only.
        let mut m = box_mesh([0.0; 3], [1.0; 3]);
        let top: Vec<usize> = (0..m.triangles.len())
            .filter(|&t| {
                m.triangles[t]
                    .iter()
                    .all(|&v| m.positions[v as usize].z == 1.0)
            })
            .collect();
        assert_eq!(top.len(), 2);
        let [a, b, c] = m.triangles[top[0]];
        // The diagonal is the edge that the other top triangle shares reversed.
        let k = (0..3)
            .find(|&k| {
                let (u, v) = ([a, b, c][k], [a, b, c][(k + 1) % 3]);
                m.triangles[top[1]].contains(&u) && m.triangles[top[1]].contains(&v)
            })
            .unwrap();
        let (u, v, w) = ([a, b, c][k], [a, b, c][(k + 1) % 3], [a, b, c][(k + 2) % 3]);
        let x = *m.triangles[top[1]]
            .iter()
            .find(|&&q| q != u && q != v)
            .unwrap();
        let (pu, pv, pw) = (
            m.positions[u as usize],
            m.positions[v as usize],
            m.positions[w as usize],
        );
        let _ = x;
        let mid = Point3::from((pu.coords + pv.coords) / 2.0 + (pw - pu).normalize() * 1e-10);
        m.positions.push(mid);
        let n = m.positions.len() as u32 - 1;
        // A fan from the new vertex: u v n is the cap (area ~1e-10, edges ~0.7).
        m.triangles[top[0]] = [u, v, n];
        m.triangles.push([v, w, n]);
        m.triangles.push([w, u, n]);
        assert!(m.is_watertight(), "{:?}", m.triangles);
        let before = m.signed_volume();
        assert_eq!(m.degenerate_triangles(1e-8).len(), 1);
        assert_eq!(collapse_tiny_triangles(&mut m, 1e-8, 1e-3, 0.0), 1);
        assert!(m.is_watertight() && m.is_edge_manifold());
        assert!((m.signed_volume() - before).abs() < 1e-9);
        assert!(m.degenerate_triangles(1e-8).is_empty());
    }
}
