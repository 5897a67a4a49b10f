//! Thickening walls that are thinner than the printer's minimum.
//!
//! Thin regions are found by [`super::wall_thickness`]'s inward rays; each thin sample gives a
//! point of the medial surface (half way through the wall), and the thin part of the surface
//! around the sample, moved half way through the wall, is one too ([`patch_points`]), so that
//! coarse triangles are covered up to their edges. The medial surface of the thin
//! regions is dilated by a ball of radius `target / 2`: thin triangles are gathered in
//! connected patches of about `2 * target` across, and each patch gives the convex hull of
//! balls around its medial points (a rounded slab piece; for a rod, whose medial points fall
//! on the axis, a capsule piece). Hulls of neighbouring patches overlap where the patches
//! share triangles' vertices, so the dilation has no gaps; a hull may overfill a curved
//! patch by its sagitta, `(2 target)^2 / (8 R)` for medial curvature radius `R`. The pieces are united as a balanced tree,
//! then with the solid in one boolean, so the wall there becomes at least `target` thick while thick
//! regions are untouched. Lengths are in the solid's units (mm).

use super::manifold_io::{bounds, vec3, with_colour};
use super::union_parts::union_into;
use super::wall_thickness::{Sample, SampleSite, ThicknessMap};
use crate::mesh::{Aabb, Mesh, Rgba};
use manifold_rust::linalg::Vec3;
use manifold_rust::manifold::Manifold;
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;
use std::collections::{BTreeMap, HashSet};

/// Unit directions of a once-subdivided icosahedron (42 points) and the inradius of their
/// hull, so that a ball of radius `r` is covered by the hull of `dirs * r / inradius`.
fn ball_directions() -> (Vec<Vector3<f64>>, f64) {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<Vector3<f64>> = [
        [-1.0, g, 0.0],
        [1.0, g, 0.0],
        [-1.0, -g, 0.0],
        [1.0, -g, 0.0],
        [0.0, -1.0, g],
        [0.0, 1.0, g],
        [0.0, -1.0, -g],
        [0.0, 1.0, -g],
        [g, 0.0, -1.0],
        [g, 0.0, 1.0],
        [-g, 0.0, -1.0],
        [-g, 0.0, 1.0],
    ]
    .iter()
    .map(|p| Vector3::from(*p).normalize())
    .collect();
    let faces: [[usize; 3]; 20] = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let mut mid = std::collections::BTreeMap::new();
    let mut sub = Vec::new();
    for f in faces {
        let mut m = [0usize; 3];
        for k in 0..3 {
            let (a, b) = (f[k].min(f[(k + 1) % 3]), f[k].max(f[(k + 1) % 3]));
            m[k] = *mid.entry((a, b)).or_insert_with(|| {
                v.push((v[a] + v[b]).normalize());
                v.len() - 1
            });
        }
        sub.extend([
            [f[0], m[0], m[2]],
            [f[1], m[1], m[0]],
            [f[2], m[2], m[1]],
            [m[0], m[1], m[2]],
        ]);
    }
    let inradius = sub
        .iter()
        .map(|t| {
            let n = (v[t[1]] - v[t[0]]).cross(&(v[t[2]] - v[t[0]])).normalize();
            n.dot(&v[t[0]]).abs()
        })
        .fold(1.0, f64::min);
    (v, inradius)
}

/// One dilation piece: hull of balls around medial points, with a colour.
struct Piece {
    medial: Vec<Point3<f64>>,
    colour: Rgba,
}

/// Builds the pieces that dilate the thin regions of `mesh` (whose thickness samples are
/// `map`): the thin triangles are binned by where their medial points fall, in cubic cells
/// of side `cell`; within a cell, triangles connected through shared vertices or shared
/// medial points form one piece (so two sheets that pass through one cell stay apart, while
/// the two faces of one sheet go together), whose points are its triangles'
/// [`patch_points`]. Piece count thus follows the thin area, not the tessellation.
/// Pieces take the colour of their first triangle's first vertex.
fn pieces(mesh: &Mesh, map: &ThicknessMap, threshold: f64, cell: f64) -> Vec<Piece> {
    let thin = |s: &Sample| s.thickness < threshold && s.thickness.is_finite();
    let colour_of = |v: u32| {
        mesh.colours
            .as_ref()
            .and_then(|c| c.get(v as usize).copied())
            .unwrap_or([0.8, 0.8, 0.8, 1.0])
    };
    // Thin triangles by cell of their mean medial point.
    let mut cells: BTreeMap<[i64; 3], Vec<usize>> = BTreeMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let face = &map.faces[t];
        debug_assert_eq!(face.site, SampleSite::Face(t as u32));
        let medial: Vec<Point3<f64>> = tri
            .iter()
            .map(|&v| &map.vertices[v as usize])
            .chain(std::iter::once(face))
            .chain(map.interior_of(t).iter().map(|i| &i.sample))
            .filter(|s| thin(s))
            .map(|s| s.medial)
            .collect();
        if medial.is_empty() {
            continue;
        }
        let mean = medial.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / medial.len() as f64;
        let key = [mean.x, mean.y, mean.z].map(|c| (c / cell).floor() as i64);
        cells.entry(key).or_default().push(t);
    }
    let mut out = Vec::new();
    for tris in cells.values() {
        // Connected groups of this cell's triangles (union-find over shared vertices).
        let mut parent: Vec<usize> = (0..tris.len()).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        // Triangles are joined when they share a vertex, or a medial point (to within
        // `snap`: the two faces of one sheet share their medial surface).
        let snap = 0.05 * cell;
        let mut owner: BTreeMap<(bool, [i64; 3]), usize> = BTreeMap::new();
        for (k, &t) in tris.iter().enumerate() {
            let tri = mesh.triangles[t];
            let vertex_keys = tri.iter().map(|&v| (false, [i64::from(v), 0, 0]));
            let medial_keys = tri
                .iter()
                .map(|&v| &map.vertices[v as usize])
                .chain(std::iter::once(&map.faces[t]))
                .filter(|s| thin(s))
                .map(|s| {
                    (
                        true,
                        [s.medial.x, s.medial.y, s.medial.z].map(|c| (c / snap).round() as i64),
                    )
                })
                .collect::<Vec<_>>();
            for key in vertex_keys.chain(medial_keys) {
                match owner.get(&key) {
                    Some(&o) => {
                        let (a, b) = (find(&mut parent, o), find(&mut parent, k));
                        parent[a.max(b)] = a.min(b);
                    }
                    None => {
                        owner.insert(key, k);
                    }
                }
            }
        }
        let mut groups: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        for (k, &t) in tris.iter().enumerate() {
            let root = find(&mut parent, k);
            groups.entry(root).or_default().push(t);
        }
        for group in groups.values() {
            let mut seen = HashSet::new();
            let mut medial = Vec::new();
            for &t in group {
                for q in patch_points(mesh, map, t, &thin) {
                    let snapped = [q.x, q.y, q.z].map(|c| (c / (0.02 * cell)).round() as i64);
                    if seen.insert(snapped) {
                        medial.push(q);
                    }
                }
            }
            out.push(Piece {
                medial,
                colour: colour_of(mesh.triangles[group[0]][0]),
            });
        }
    }
    out
}

/// The points whose balls must be in the piece of thin triangle `t`: the medial points of its
/// thin samples (a vertex's is its corner moved half way along its own ray), and, on a
/// triangle longer than the sampling spacing, the sub-triangle around each thin interior
/// sample moved half the sample's thickness inward along the face normal (a triangle no
/// longer than the spacing is within it of its samples' medial points already). The
/// triangle itself is then within
/// `thickness / 2 < target / 2` of the piece's core everywhere it is thin, so the dilation
/// swallows it up to its edges (medial points alone leave the rims of coarse triangles, far
/// from every sample, at their old thickness), and the wall behind it, `thickness` deep, too.
fn patch_points(
    mesh: &Mesh,
    map: &ThicknessMap,
    t: usize,
    thin: &impl Fn(&Sample) -> bool,
) -> Vec<Point3<f64>> {
    let tri = mesh.triangles[t];
    let p = tri.map(|v| mesh.positions[v as usize]);
    let n = (p[1] - p[0])
        .cross(&(p[2] - p[0]))
        .try_normalize(0.0)
        .unwrap_or_else(Vector3::zeros);
    let inward = |q: &Point3<f64>, s: &Sample| q - n * (0.5 * s.thickness);
    let mut out = Vec::new();
    // A vertex's ray runs along its own normal: its medial point is its part moved inward.
    for &v in &tri {
        let s = &map.vertices[v as usize];
        if thin(s) {
            out.push(s.medial);
        }
    }
    let interior = map.interior_of(t);
    let face = &map.faces[t];
    if thin(face) {
        out.push(face.medial);
    }
    for i in interior.iter().filter(|i| thin(&i.sample)) {
        out.push(i.sample.medial);
        out.extend(i.corners.iter().map(|q| inward(q, &i.sample)));
    }
    out
}

/// The plane `(unit normal, offset)` that `pts` lie within `tol` of, when they span one (at
/// least three points, not all within `tol` of a line); the normal's largest component is
/// positive, so that one plane has one description.
fn flat_plane(pts: &[Point3<f64>], tol: f64) -> Option<(Vector3<f64>, f64)> {
    if pts.len() < 3 {
        return None;
    }
    let c = pts.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / pts.len() as f64;
    let cov = pts.iter().fold(nalgebra::Matrix3::zeros(), |a, p| {
        let d = p.coords - c;
        a + d * d.transpose()
    }) / pts.len() as f64;
    let eig = nalgebra::SymmetricEigen::new(cov);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    // Spread along the middle axis: a line of points has no plane.
    let spread = eig.eigenvalues[order[1]].max(0.0).sqrt();
    if spread.is_nan() || spread <= tol {
        return None;
    }
    let mut n: Vector3<f64> = eig.eigenvectors.column(order[0]).into_owned();
    n = n.try_normalize(0.0)?;
    if n[n.iamax()] < 0.0 {
        n = -n;
    }
    let flat = pts.iter().all(|p| (p.coords - c).dot(&n).abs() <= tol);
    flat.then(|| (n, n.dot(&c)))
}

/// Merges pieces that lie flat in one plane (within `tol`) and overlap (their points'
/// bounds, grown by `reach`, meet) into one piece. Their hulls would otherwise have faces in
/// one plane, and a boolean of coincident faces leaves slivers, crossing triangles and
/// walls a micrometre thin where the pieces meet; their union's hull is the same slab.
fn merge_coplanar(pieces: Vec<Piece>, tol: f64, reach: f64) -> Vec<Piece> {
    let mut out = Vec::new();
    let mut by_plane: BTreeMap<[i64; 4], Vec<Piece>> = BTreeMap::new();
    for p in pieces {
        match flat_plane(&p.medial, tol) {
            Some((n, d)) => {
                let key = [
                    (n.x * 256.0).round() as i64,
                    (n.y * 256.0).round() as i64,
                    (n.z * 256.0).round() as i64,
                    (d / (4.0 * tol)).round() as i64,
                ];
                by_plane.entry(key).or_default().push(p);
            }
            None => out.push(p),
        }
    }
    let bounds = |p: &Piece| {
        p.medial.iter().fold(
            (
                Vector3::repeat(f64::INFINITY),
                Vector3::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), q| (lo.inf(&q.coords), hi.sup(&q.coords)),
        )
    };
    for group in by_plane.into_values() {
        let boxes: Vec<_> = group.iter().map(bounds).collect();
        let mut parent: Vec<usize> = (0..group.len()).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for a in 0..group.len() {
            for b in a + 1..group.len() {
                let meet = (0..3).all(|k| {
                    boxes[a].0[k] - reach <= boxes[b].1[k] && boxes[b].0[k] - reach <= boxes[a].1[k]
                });
                if meet {
                    let (x, y) = (find(&mut parent, a), find(&mut parent, b));
                    parent[x.max(y)] = x.min(y);
                }
            }
        }
        let mut merged: BTreeMap<usize, Piece> = BTreeMap::new();
        for (i, p) in group.into_iter().enumerate() {
            let root = find(&mut parent, i);
            match merged.get_mut(&root) {
                Some(m) => m.medial.extend(p.medial),
                None => {
                    merged.insert(root, p);
                }
            }
        }
        out.extend(merged.into_values());
    }
    out
}

/// What [`thicken`] did.
#[derive(Clone)]
pub(crate) struct Thickened {
    /// The solid with the thin regions dilated.
    pub solid: Manifold,
    /// Dilation pieces united.
    pub pieces: usize,
    /// The pieces' bounds: the only places where the surface changed.
    pub regions: Vec<Aabb>,
}

/// Dilates the thin regions of `solid` (given also as `mesh`, with thickness samples `map`):
/// every sample thinner than `threshold` gets the wall around its medial point grown to
/// `target` (>= threshold). Returns `None` when nothing is thin.
pub(crate) fn thicken(
    solid: &Manifold,
    mesh: &Mesh,
    map: &ThicknessMap,
    threshold: f64,
    target: f64,
) -> Option<Thickened> {
    let (dirs, inradius) = ball_directions();
    let radius = 0.5 * target / inradius;
    let pieces = merge_coplanar(
        pieces(mesh, map, threshold, 2.0 * target),
        1e-3 * target,
        2.0 * radius,
    );
    if pieces.is_empty() {
        return None;
    }
    let hulls: Vec<Manifold> = pieces
        .par_iter()
        .map(|p| {
            let pts: Vec<Vec3> = p
                .medial
                .iter()
                .flat_map(|m| dirs.iter().map(move |d| vec3(&(m + d * radius))))
                .collect();
            with_colour(&Manifold::hull(&pts), p.colour)
        })
        .filter(|h| !h.is_empty())
        .collect();
    let n = hulls.len();
    // The hulls are not empty: each has its bounds.
    let regions = hulls.iter().filter_map(bounds).collect();
    Some(Thickened {
        solid: union_into(solid, hulls),
        pieces: n,
        regions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ball_hull_covers_the_unit_ball() {
        let (dirs, inradius) = ball_directions();
        assert_eq!(dirs.len(), 42);
        // A once-subdivided icosahedron's faces lie between 0.93 and 1 from the centre.
        assert!(inradius > 0.9 && inradius < 0.99, "{inradius}");
        let pts: Vec<Vec3> = dirs
            .iter()
            .map(|d| Vec3::new(d.x, d.y, d.z) * (1.0 / inradius))
            .collect();
        let hull = Manifold::hull(&pts);
        // Volume at least the unit ball's.
        assert!(
            hull.volume() >= 4.0 / 3.0 * std::f64::consts::PI,
            "{}",
            hull.volume()
        );
    }
}

#[cfg(test)]
mod sheet_tests {
    use super::*;
    use crate::fab::manifold_io::{import_strict, to_mesh};
    use crate::fab::wall_thickness::{summarise, thickness_map};
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn a_thin_sheet_is_grown_to_the_target_and_thick_parts_are_kept() {
        let sheet = box_mesh([0.0, 0.0, 0.0], [20.0, 20.0, 0.3]);
        let solid = import_strict(&sheet, [1.0; 4]);
        let map = thickness_map(&sheet, 1.0);
        let t = thicken(&solid, &sheet, &map, 1.0, 1.1).expect("the sheet is thin");
        let out = to_mesh(&t.solid);
        let after = summarise(&thickness_map(&out, 1.0), 1.0);
        assert!(after.passes(), "{after:?}");
        // The slab is about 1.1 thick over 20 x 20 (plus rounded rims).
        let v = t.solid.volume();
        assert!(v > 20.0 * 20.0 * 1.1 && v < 22.0 * 22.0 * 1.2, "{v}");
        // A thick cube is left alone.
        let cube = box_mesh([0.0; 3], [5.0; 3]);
        let map = thickness_map(&cube, 1.0);
        assert!(thicken(&import_strict(&cube, [1.0; 4]), &cube, &map, 1.0, 1.1).is_none());
    }
}
