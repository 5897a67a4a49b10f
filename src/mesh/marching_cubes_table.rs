//! The marching-cubes case table, derived in code (not copied from a published table).
//!
//! Cube corner `c` (0..8) sits at `(c & 1, c >> 1 & 1, c >> 2 & 1)`. Cube edge ids: x-edges
//! `0 + y + 2z`, y-edges `4 + x + 2z`, z-edges `8 + x + 2y`, where the other two coordinates
//! of the edge are given. Face `f = 2 * axis + side` is the face at `coordinate[axis] = side`.
//!
//! Derivation, for each inside/outside pattern of the 8 corners (bit `c` set = corner `c`
//! inside) and each choice of how ambiguous faces connect:
//! 1. On each face, walk its corners counter-clockwise seen from outside the cube; the
//!    surface crosses the face boundary where the walk enters the inside ("enter") and
//!    leaves it ("exit"). Each face segment runs from an enter to an exit, so the loops come
//!    out counter-clockwise seen from the outside region (outward normals).
//! 2. A face with two diagonally opposite inside corners is ambiguous: its two segments
//!    either cut off the two inside corners ("separated") or the two outside corners
//!    ("connected"). The choice is a bit of the table index; at run time it comes from the
//!    face's own four samples (asymptotic decider), so the two cubes sharing a face always
//!    agree and the surface has no holes.
//! 3. Chaining the segments gives closed loops on the cube boundary. Each loop is capped by
//!    a disc (no tunnels through the cube interior), triangulated by dynamic programming
//!    over the polygon, choosing the best-shaped triangles (on edge midpoints) among those
//!    whose diagonals join two cube edges that share no face, or share only an upper face
//!    (`coordinate = 1`). Such a diagonal belongs to this cube alone (the cube across that
//!    face sees it as a lower face), so every mesh edge is used by exactly two triangles.
//! 4. A few loops with two connected ambiguous lower faces (12 of the 1,000-odd entries)
//!    admit no such triangulation; they are fanned around an extra vertex ([`CENTRE`]) at the
//!    centroid of the loop.

use std::sync::OnceLock;

/// Corners of each face, counter-clockwise seen from outside the cube.
pub(crate) const FACE_CORNERS: [[u8; 4]; 6] = face_corners();

const fn face_corners() -> [[u8; 4]; 6] {
    let mut out = [[0u8; 4]; 6];
    let mut a = 0;
    while a < 3 {
        let u = (a + 1) % 3;
        let v = (a + 2) % 3;
        let mut s = 0;
        while s < 2 {
            // (u, v) = (0,0), (1,0), (1,1), (0,1) is counter-clockwise about +axis.
            let uv = [(0, 0), (1, 0), (1, 1), (0, 1)];
            let mut q = 0;
            while q < 4 {
                let (cu, cv) = if s == 1 { uv[q] } else { uv[3 - q] };
                out[2 * a + s][q] = ((s << a) | (cu << u) | (cv << v)) as u8;
                q += 1;
            }
            s += 1;
        }
        a += 1;
    }
    out
}

/// Id of the cube edge joining corners `a` and `b` (which differ in one coordinate).
pub(crate) const fn edge_between(a: u8, b: u8) -> u8 {
    let d = a ^ b;
    let lo = if a < b { a } else { b };
    let (x, y, z) = (lo & 1, (lo >> 1) & 1, (lo >> 2) & 1);
    match d {
        1 => y + 2 * z,
        2 => 4 + x + 2 * z,
        _ => 8 + x + 2 * y,
    }
}

/// For each cube edge: `(axis, lower corner)`.
pub(crate) const EDGE_AXIS_CORNER: [(u8, u8); 12] = edge_axis_corner();

const fn edge_axis_corner() -> [(u8, u8); 12] {
    let mut out = [(0u8, 0u8); 12];
    let mut e = 0;
    while e < 12 {
        let axis = e / 4;
        let o = e % 4;
        let (b0, b1) = (o & 1, (o >> 1) & 1);
        let corner = match axis {
            0 => (b0 << 1) | (b1 << 2),
            1 => b0 | (b1 << 2),
            _ => b0 | (b1 << 1),
        };
        out[e] = (axis as u8, corner as u8);
        e += 1;
    }
    out
}

/// Pseudo edge id of the extra vertex at the centre of a loop that has no valid
/// triangulation on its own vertices (see [`case_triangles`]).
pub(crate) const CENTRE: u8 = 12;

/// Lower faces (side 0) as bits of a face mask.
const LOWER_FACES: u8 = 0b01_0101;

/// Bit mask of the two faces an edge lies on (none for [`CENTRE`]).
fn edge_faces(e: u8) -> u8 {
    if e >= 12 {
        return 0;
    }
    let (axis, c) = EDGE_AXIS_CORNER[e as usize];
    let mut m = 0;
    for a in 0..3u8 {
        if a != axis {
            let side = (c >> a) & 1;
            m |= 1 << (2 * a + side);
        }
    }
    m
}

fn inside(case: u8, c: u8) -> bool {
    case >> c & 1 == 1
}

/// Faces whose inside corners are diagonally opposite (two inside, two outside).
pub(crate) fn ambiguous_faces(case: u8) -> u8 {
    let mut m = 0;
    for (f, q) in FACE_CORNERS.iter().enumerate() {
        let ins: Vec<bool> = q.iter().map(|&c| inside(case, c)).collect();
        if ins[0] == ins[2] && ins[1] == ins[3] && ins[0] != ins[1] {
            m |= 1 << f;
        }
    }
    m
}

/// Directed face segments `(from edge, to edge)` of a case; `connected` has a bit per face
/// that joins the inside corners of an ambiguous face.
pub(crate) fn face_segments(case: u8, connected: u8) -> Vec<(u8, u8)> {
    let mut segs = Vec::new();
    for (f, q) in FACE_CORNERS.iter().enumerate() {
        let ins = |i: usize| inside(case, q[i % 4]);
        let edge = |i: usize| edge_between(q[i % 4], q[(i + 1) % 4]);
        let amb = ambiguous_faces(case) >> f & 1 == 1;
        for i in 0..4 {
            // Corner i is inside with an outside corner before it: the walk enters at edge
            // (i-1, i). Follow the inside run to the next exit, unless the face is ambiguous
            // and connected, in which case the segment cuts off the outside corner instead.
            let prev = (i + 3) % 4;
            if amb && connected >> f & 1 == 1 {
                // Outside corner i: exit at (i-1, i), enter at (i, i+1); segment enter -> exit.
                if !ins(i) {
                    segs.push((edge(i), edge(prev)));
                }
            } else if ins(i) && !ins(prev) {
                let mut j = i;
                while ins(j + 1) {
                    j += 1;
                }
                segs.push((edge(prev), edge(j)));
            }
        }
    }
    segs
}

/// Midpoint of cube edge `e`, in cube units.
fn midpoint(e: u8) -> [f64; 3] {
    let (axis, c) = EDGE_AXIS_CORNER[e as usize];
    let mut p = [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64];
    p[axis as usize] += 0.5;
    p
}

/// Shape cost of a triangle: sum of squared sides over area (smallest for equilateral).
fn shape_cost(a: u8, b: u8, c: u8) -> f64 {
    let (p, q, r) = (midpoint(a), midpoint(b), midpoint(c));
    let sub = |x: [f64; 3], y: [f64; 3]| [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
    let (u, v, w) = (sub(q, p), sub(r, p), sub(r, q));
    let n2 = |x: [f64; 3]| x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    let cr = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let area = 0.5 * n2(cr).sqrt();
    (n2(u) + n2(v) + n2(w)) / area
}

/// Triangulates a loop of cube edges (counter-clockwise) into triangles of edge ids, using
/// only diagonals between edges that share no face. `None` if impossible.
fn triangulate(lp: &[u8]) -> Option<Vec<[u8; 3]>> {
    let n = lp.len();
    if n == 3 {
        return Some(vec![[lp[0], lp[1], lp[2]]]);
    }
    let allowed = |i: usize, j: usize| -> bool {
        let d = i.abs_diff(j);
        // A diagonal across an upper face (side 1) belongs to this cube: the neighbour sees
        // that face as a lower one and never uses a diagonal across it.
        d == 1 || d == n - 1 || edge_faces(lp[i]) & edge_faces(lp[j]) & LOWER_FACES == 0
    };
    // best[i][j]: cost of triangulating the sub-polygon i..=j (chord i-j given).
    let mut best = vec![vec![f64::INFINITY; n]; n];
    let mut split = vec![vec![usize::MAX; n]; n];
    for i in 0..n - 1 {
        best[i][i + 1] = 0.0;
    }
    for len in 2..n {
        for i in 0..n - len {
            let j = i + len;
            if !allowed(i, j) {
                continue;
            }
            for k in i + 1..j {
                // Triangles lying flat in a face plane are legal but a last resort.
                let flat = edge_faces(lp[i]) & edge_faces(lp[k]) & edge_faces(lp[j]) != 0;
                let c = best[i][k]
                    + best[k][j]
                    + shape_cost(lp[i], lp[k], lp[j])
                    + if flat { 1e3 } else { 0.0 };
                if c < best[i][j] {
                    best[i][j] = c;
                    split[i][j] = k;
                }
            }
        }
    }
    if !best[0][n - 1].is_finite() {
        return None;
    }
    let mut out = Vec::new();
    let mut stack = vec![(0, n - 1)];
    while let Some((i, j)) = stack.pop() {
        if j <= i + 1 {
            continue;
        }
        let k = split[i][j];
        out.push([lp[i], lp[k], lp[j]]);
        stack.push((i, k));
        stack.push((k, j));
    }
    Some(out)
}

/// Triangles (as cube edge ids, counter-clockwise seen from outside) of one case and one
/// choice of connected ambiguous faces.
pub(crate) fn case_triangles(case: u8, connected: u8) -> Vec<[u8; 3]> {
    let segs = face_segments(case, connected & ambiguous_faces(case));
    let mut next = [u8::MAX; 12];
    for &(a, b) in &segs {
        debug_assert_eq!(next[a as usize], u8::MAX, "edge {a} starts two segments");
        next[a as usize] = b;
    }
    let mut done = [false; 12];
    let mut tris = Vec::new();
    for start in 0..12u8 {
        if next[start as usize] == u8::MAX || done[start as usize] {
            continue;
        }
        let mut lp = Vec::new();
        let mut e = start;
        while !done[e as usize] {
            done[e as usize] = true;
            lp.push(e);
            e = next[e as usize];
        }
        match triangulate(&lp) {
            Some(t) => tris.extend(t),
            None => {
                let n = lp.len();
                tris.extend((0..n).map(|i| [lp[i], lp[(i + 1) % n], CENTRE]));
            }
        }
    }
    tris
}

/// The whole table: for case `c` and connected-face mask `m` (only bits of ambiguous faces
/// set), the triangles are `tris[offsets[64 c + m]..offsets[64 c + m + 1]]`.
pub(crate) struct CaseTable {
    pub(crate) offsets: Vec<u32>,
    pub(crate) tris: Vec<[u8; 3]>,
    /// For each entry, the cube edges of the loop around the [`CENTRE`] vertex (bit per
    /// edge), or 0 when the entry has none.
    pub(crate) centre: Vec<u16>,
    /// Ambiguous faces of each case.
    pub(crate) ambiguous: [u8; 256],
}

impl CaseTable {
    fn build() -> Self {
        let mut offsets = Vec::with_capacity(256 * 64 + 1);
        let mut tris = Vec::new();
        let mut ambiguous = [0u8; 256];
        let mut centre = Vec::with_capacity(256 * 64);
        for (case, amb) in ambiguous.iter_mut().enumerate() {
            *amb = ambiguous_faces(case as u8);
            for mask in 0..64u8 {
                offsets.push(tris.len() as u32);
                let mut c = 0u16;
                if mask & !*amb == 0 {
                    for t in case_triangles(case as u8, mask) {
                        if t[2] == CENTRE {
                            c |= 1 << t[0] | 1 << t[1];
                        }
                        tris.push(t);
                    }
                }
                centre.push(c);
            }
        }
        offsets.push(tris.len() as u32);
        CaseTable {
            offsets,
            tris,
            centre,
            ambiguous,
        }
    }

    /// Triangles of case `case` with connected ambiguous faces `mask`.
    #[inline]
    pub(crate) fn get(&self, case: u8, mask: u8) -> &[[u8; 3]] {
        let i = 64 * case as usize + mask as usize;
        &self.tris[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// Edges of the loop around the centre vertex of this entry (0 when none).
    #[inline]
    pub(crate) fn centre_loop(&self, case: u8, mask: u8) -> u16 {
        self.centre[64 * case as usize + mask as usize]
    }
}

/// The table, built on first use (a few milliseconds).
pub(crate) fn table() -> &'static CaseTable {
    static TABLE: OnceLock<CaseTable> = OnceLock::new();
    TABLE.get_or_init(CaseTable::build)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    #[test]
    fn faces_and_edges_are_consistent() {
        for (f, q) in FACE_CORNERS.iter().enumerate() {
            let (axis, side) = (f / 2, f % 2);
            let n = if side == 1 { 1.0 } else { -1.0 };
            let pos = |c: u8| [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64];
            for &c in q {
                assert_eq!((c >> axis) & 1, side as u8);
            }
            // Counter-clockwise about the outward normal.
            let (a, b, c) = (pos(q[0]), pos(q[1]), pos(q[2]));
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let cr = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            assert_eq!(cr[axis], n);
            for i in 0..4 {
                let e = edge_between(q[i], q[(i + 1) % 4]);
                assert!(edge_faces(e) >> f & 1 == 1);
            }
        }
        for e in 0..12u8 {
            let (axis, c) = EDGE_AXIS_CORNER[e as usize];
            assert_eq!(edge_between(c, c | (1 << axis)), e);
            assert_eq!(edge_faces(e).count_ones(), 2);
        }
    }

    /// Every (case, ambiguity choice) gives triangles whose boundary is exactly the face
    /// segments, each once in its direction; interior edges are used once each way; no
    /// triangle repeats an edge or uses a diagonal between edges on a common face.
    #[test]
    fn all_cases_close_up() {
        let t = table();
        let mut total = 0;
        let mut centred = 0;
        for case in 0..=255u8 {
            let amb = ambiguous_faces(case);
            for mask in 0..64u8 {
                if mask & !amb != 0 {
                    continue;
                }
                total += 1;
                let tris = t.get(case, mask);
                if case == 0 || case == 255 {
                    assert!(tris.is_empty());
                }
                let mut directed: HashMap<(u8, u8), i32> = HashMap::new();
                for tri in tris {
                    assert!(tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]);
                    for k in 0..3 {
                        *directed.entry((tri[k], tri[(k + 1) % 3])).or_default() += 1;
                    }
                }
                let segs: Vec<(u8, u8)> = face_segments(case, mask);
                for &(a, b) in &segs {
                    assert_eq!(directed.get(&(a, b)), Some(&1), "case {case} mask {mask}");
                    assert_eq!(directed.get(&(b, a)), None, "case {case} mask {mask}");
                }
                for (&(a, b), &n) in &directed {
                    assert_eq!(n, 1, "case {case}: edge {a}-{b} used {n} times one way");
                    if !segs.contains(&(a, b)) {
                        assert_eq!(directed.get(&(b, a)), Some(&1), "case {case} {a}-{b}");
                        let common = edge_faces(a) & edge_faces(b);
                        assert_eq!(common & LOWER_FACES, 0, "case {case} {a}-{b}");
                    }
                }
                if tris.iter().any(|t| t.contains(&CENTRE)) {
                    centred += 1;
                    assert_ne!(t.centre_loop(case, mask), 0);
                }
                // Crossing edges are exactly the edges with a sign change.
                for e in 0..12u8 {
                    let (axis, c) = EDGE_AXIS_CORNER[e as usize];
                    let cross = inside(case, c) != inside(case, c | (1 << axis));
                    assert_eq!(cross, segs.iter().any(|s| s.0 == e), "case {case} edge {e}");
                }
            }
        }
        // 256 cases plus the extra ambiguity choices; few need a centre vertex.
        assert!(total > 256);
        assert!(centred <= 12, "{centred} entries with a centre vertex");
    }

    /// Outward: each triangle's normal (on midpoints) points away from the inside corners
    /// on average, checked for the single-corner cases in closed form.
    #[test]
    fn single_corner_normals_point_away() {
        for c in 0..8u8 {
            let tris = table().get(1 << c, 0);
            assert_eq!(tris.len(), 1);
            let [a, b, d] = tris[0].map(midpoint);
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let v = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
            let n = [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ];
            let corner = [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64];
            let away: f64 = (0..3).map(|k| n[k] * (a[k] - corner[k])).sum();
            assert!(away > 0.0, "corner {c}");
        }
    }
}
