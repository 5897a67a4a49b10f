//! Marching cubes: the closed surface `{value < iso}` of a [`ScalarGrid`].
//!
//! Choices, and why:
//! - **Closed by construction.** Samples outside the grid, and NaN samples, count as
//!   outside, so the surface is always closed; where the inside touches the grid boundary the
//!   surface closes a hair (`EDGE_EPS` of a cell) beyond the last sample.
//! - **No holes.** The case table is derived in code (see `marching_cubes_table`): ambiguous
//!   faces are resolved by the asymptotic decider on the face's own four samples, so the two
//!   cubes sharing a face always agree; inside a cube each boundary loop is capped by a disc
//!   (no tunnels). The result is watertight, edge-manifold and vertex-manifold, wound
//!   counter-clockwise seen from outside.
//! - **No degenerate triangles.** A sample exactly at `iso` is outside, and the
//!   interpolation parameter is clamped to `[EDGE_EPS, 1 - EDGE_EPS]`, so every vertex lies
//!   strictly inside its grid edge, no two vertices coincide, and no three vertices of a
//!   triangle (on three different edges of a cube) are collinear.
//! - **One vertex per grid edge**, shared by the four cubes around it. The only other
//!   vertices are the rare cube-centre vertices of a few doubly ambiguous configurations
//!   (see `marching_cubes_table`), numbered after all edge vertices.
//! - **Fast and deterministic.** Work is split over z slabs with rayon; vertex numbers come
//!   from per-slice counts and a prefix sum, so the output is the same for any thread count.
//!   Vertices are ordered by slice, then x-edges, y-edges, z-edges, each in row order;
//!   triangles by cube layer and row.

use super::marching_cubes_table::{table, CENTRE, EDGE_AXIS_CORNER, FACE_CORNERS};
use super::{Mesh, ScalarGrid};
use nalgebra::Point3;
use rayon::prelude::*;

/// Bit marking a layer-local id of a cube-centre vertex until the final numbering.
const EXTRA: u32 = 1 << 31;

/// Smallest interpolation parameter along a grid edge (fraction of a cell); keeps vertices
/// off the samples so no triangle degenerates.
const EDGE_EPS: f64 = 1e-3;

/// Where a marching-cubes vertex came from: it lies on the grid edge from sample `a` to
/// sample `b` (linear indices into [`ScalarGrid::values`], `a < b`), at
/// `(1 - t) * point(a) + t * point(b)`. Interpolate per-sample attributes (time, colour) the
/// same way. For the closing cap where the inside meets the grid boundary, `a == b` is the
/// boundary sample and `t == 0` (the vertex itself lies `EDGE_EPS` of a cell beyond it). A
/// cube-centre vertex (rare, see [`marching_cubes`]) takes the source of the nearest vertex
/// of the loop it fans.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeSample {
    /// Linear index of the lower sample of the edge.
    pub a: usize,
    /// Linear index of the upper sample of the edge.
    pub b: usize,
    /// Interpolation parameter from `a` to `b`, in `[0, 1]`.
    pub t: f64,
}

/// The output of [`marching_cubes`]: the mesh and, for each vertex, the grid edge it lies on.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IsoSurface {
    /// The surface: closed, edge-manifold, wound outward (normals toward larger values).
    pub mesh: Mesh,
    /// One entry per vertex of `mesh` (same order).
    pub sources: Vec<EdgeSample>,
}

/// Extracts the boundary of `{value < iso}` from `grid` (distance fields: negative inside).
///
/// Samples outside the grid and NaN samples count as outside (so are samples equal to
/// `iso`); a `values` vector shorter than the grid is read as NaN past its end. The result is
/// watertight, edge-manifold, consistently oriented and outward, with no zero-area
/// triangles; empty when nothing is inside. Positions are in the grid's units.
///
/// ```
/// use mosculp::mesh::{marching_cubes, ScalarGrid};
/// use nalgebra::Point3;
/// let g = ScalarGrid::sample(Point3::new(-1.2, -1.2, -1.2), 0.1, [25, 25, 25], |p| {
///     p.coords.norm() - 1.0
/// });
/// let s = marching_cubes(&g, 0.0);
/// assert!(s.mesh.is_watertight() && s.mesh.genus() == Some(0));
/// assert!((s.mesh.signed_volume() - 4.0 / 3.0 * std::f64::consts::PI).abs() < 0.05);
/// ```
pub fn marching_cubes(grid: &ScalarGrid, iso: f64) -> IsoSurface {
    let [nx, ny, nz] = grid.dims;
    if nx == 0 || ny == 0 || nz == 0 {
        return IsoSurface::default();
    }
    let ctx = Ctx::new(grid, iso);
    let pz = nz + 2;
    // Inside flags on the padded lattice, one byte per sample.
    let mut flags = vec![0u8; ctx.px * ctx.py * pz];
    flags
        .par_chunks_mut(ctx.px * ctx.py)
        .enumerate()
        .for_each(|(k, s)| ctx.fill_flags(k, s));
    let flags = &flags;
    // Pass 1: vertex counts per padded slice.
    let counts: Vec<[usize; 3]> = (0..pz)
        .into_par_iter()
        .map(|k| ctx.count(flags, k))
        .collect();
    let mut base = Vec::with_capacity(pz + 1);
    let mut total = 0usize;
    for c in &counts {
        base.push(total);
        total += c[0] + c[1] + c[2];
    }
    base.push(total);
    assert!(
        total < EXTRA as usize,
        "marching cubes: too many vertices for 32-bit indices"
    );
    // Pass 2: vertices of slice k and triangles of the cube layer between slices k and k+1.
    let parts: Vec<Layer> = (0..pz - 1)
        .into_par_iter()
        .map_init(
            || Scratch::new(ctx.px * ctx.py),
            |scratch, k| ctx.layer(flags, k, &base, &counts, scratch),
        )
        .collect();
    let ntri: usize = parts.iter().map(|p| p.triangles.len()).sum();
    let nextra: usize = parts.iter().map(|p| p.extra_positions.len()).sum();
    let mut mesh = Mesh {
        positions: Vec::with_capacity(total + nextra),
        triangles: Vec::with_capacity(ntri),
        colours: None,
    };
    let mut sources = Vec::with_capacity(total + nextra);
    for p in &parts {
        mesh.positions.extend_from_slice(&p.positions);
        sources.extend_from_slice(&p.sources);
    }
    debug_assert_eq!(mesh.positions.len(), total);
    for p in &parts {
        let off = mesh.positions.len() as u32;
        mesh.positions.extend_from_slice(&p.extra_positions);
        sources.extend_from_slice(&p.extra_sources);
        if p.extra_positions.is_empty() {
            mesh.triangles.extend_from_slice(&p.triangles);
        } else {
            mesh.triangles.extend(p.triangles.iter().map(|t| {
                t.map(|v| {
                    if v & EXTRA != 0 {
                        off + (v & !EXTRA)
                    } else {
                        v
                    }
                })
            }));
        }
    }
    IsoSurface { mesh, sources }
}

/// Per-task index arrays (padded slice size), reused across layers.
struct Scratch {
    /// Global vertex ids of x-, y- and z-edges of the lower slice, x and y of the upper.
    ids: [Vec<u32>; 5],
}

impl Scratch {
    fn new(n: usize) -> Self {
        Scratch {
            ids: std::array::from_fn(|_| vec![u32::MAX; n]),
        }
    }
}

struct Layer {
    positions: Vec<Point3<f64>>,
    sources: Vec<EdgeSample>,
    triangles: Vec<[u32; 3]>,
    extra_positions: Vec<Point3<f64>>,
    extra_sources: Vec<EdgeSample>,
}

struct Ctx<'a> {
    grid: &'a ScalarGrid,
    iso: f64,
    nx: usize,
    ny: usize,
    nz: usize,
    /// Padded sizes along x and y (one outside layer on each side).
    px: usize,
    py: usize,
}

impl<'a> Ctx<'a> {
    fn new(grid: &'a ScalarGrid, iso: f64) -> Self {
        let [nx, ny, nz] = grid.dims;
        Ctx {
            grid,
            iso,
            nx,
            ny,
            nz,
            px: nx + 2,
            py: ny + 2,
        }
    }

    /// Whether padded coordinates are a real sample.
    #[inline]
    fn real(&self, i: usize, j: usize, k: usize) -> bool {
        (1..=self.nx).contains(&i) && (1..=self.ny).contains(&j) && (1..=self.nz).contains(&k)
    }

    /// Linear grid index of real padded coordinates.
    #[inline]
    fn gidx(&self, i: usize, j: usize, k: usize) -> usize {
        (i - 1) + self.nx * ((j - 1) + self.ny * (k - 1))
    }

    /// Value at real padded coordinates (NaN past the end of `values`).
    #[inline]
    fn value(&self, i: usize, j: usize, k: usize) -> f64 {
        self.grid
            .values
            .get(self.gidx(i, j, k))
            .copied()
            .unwrap_or(f64::NAN)
    }

    fn fill_flags(&self, k: usize, s: &mut [u8]) {
        if k == 0 || k > self.nz {
            return;
        }
        let row = self.nx;
        let start = self.nx * self.ny * (k - 1);
        for j in 1..=self.ny {
            let r0 = start + row * (j - 1);
            for i in 1..=self.nx {
                let v = self
                    .grid
                    .values
                    .get(r0 + i - 1)
                    .copied()
                    .unwrap_or(f64::NAN);
                s[i + self.px * j] = (v < self.iso) as u8;
            }
        }
    }

    /// Crossing counts of x-edges and y-edges in slice `k`, and z-edges from `k` to `k+1`.
    fn count(&self, flags: &[u8], k: usize) -> [usize; 3] {
        let n = self.px * self.py;
        let s0 = &flags[k * n..(k + 1) * n];
        let mut c = [0usize; 3];
        for j in 0..self.py {
            for i in 0..self.px - 1 {
                c[0] += (s0[i + self.px * j] != s0[i + 1 + self.px * j]) as usize;
            }
        }
        for j in 0..self.py - 1 {
            for i in 0..self.px {
                c[1] += (s0[i + self.px * j] != s0[i + self.px * (j + 1)]) as usize;
            }
        }
        if (k + 1) * n < flags.len() {
            let s1 = &flags[(k + 1) * n..(k + 2) * n];
            c[2] = s0.iter().zip(s1).filter(|(a, b)| a != b).count();
        }
        c
    }

    /// Numbers the x- and y-edge crossings of slice `k` from `base` (x first, then y).
    fn number_xy(&self, s: &[u8], base: usize, ix: &mut [u32], iy: &mut [u32]) {
        let mut next = base as u32;
        for j in 0..self.py {
            for i in 0..self.px - 1 {
                let p = i + self.px * j;
                if s[p] != s[p + 1] {
                    ix[p] = next;
                    next += 1;
                }
            }
        }
        for j in 0..self.py - 1 {
            for i in 0..self.px {
                let p = i + self.px * j;
                if s[p] != s[p + self.px] {
                    iy[p] = next;
                    next += 1;
                }
            }
        }
    }

    /// The vertex on the edge from padded point `(i, j, k)` one step along `axis`.
    fn vertex(&self, i: usize, j: usize, k: usize, axis: usize) -> (Point3<f64>, EdgeSample) {
        let lo = [i, j, k];
        let mut hi = lo;
        hi[axis] += 1;
        let (ra, rb) = (
            self.real(lo[0], lo[1], lo[2]),
            self.real(hi[0], hi[1], hi[2]),
        );
        let h = self.grid.spacing;
        // Position of padded point `p` moved by `d` cells along the axis.
        let at = |p: [usize; 3], d: f64| {
            let mut q = self.grid.origin;
            for a in 0..3 {
                let c = p[a] as f64 - 1.0 + if a == axis { d } else { 0.0 };
                q[a] += h * c;
            }
            q
        };
        if ra && rb {
            let (a, b) = (
                self.gidx(lo[0], lo[1], lo[2]),
                self.gidx(hi[0], hi[1], hi[2]),
            );
            let (va, vb) = (
                self.value(lo[0], lo[1], lo[2]),
                self.value(hi[0], hi[1], hi[2]),
            );
            let mut t = (self.iso - va) / (vb - va);
            if !t.is_finite() {
                t = 0.5;
            }
            let t = t.clamp(EDGE_EPS, 1.0 - EDGE_EPS);
            (at(lo, t), EdgeSample { a, b, t })
        } else if ra {
            let a = self.gidx(lo[0], lo[1], lo[2]);
            (at(lo, EDGE_EPS), EdgeSample { a, b: a, t: 0.0 })
        } else {
            let b = self.gidx(hi[0], hi[1], hi[2]);
            (at(hi, -EDGE_EPS), EdgeSample { a: b, b, t: 0.0 })
        }
    }

    /// Connected-face bits of an ambiguous cube with lower corner `(i, j, k)` (padded).
    fn decide(&self, i: usize, j: usize, k: usize, amb: u8, case: u8) -> u8 {
        let mut mask = 0;
        for (f, q) in FACE_CORNERS.iter().enumerate() {
            if amb >> f & 1 == 0 {
                continue;
            }
            // Ambiguous faces never touch the padding (their outside corners are diagonal).
            let val = |c: u8| {
                let (x, y, z) = (
                    i + (c & 1) as usize,
                    j + (c >> 1 & 1) as usize,
                    k + (c >> 2 & 1) as usize,
                );
                if self.real(x, y, z) {
                    self.value(x, y, z) - self.iso
                } else {
                    f64::INFINITY
                }
            };
            let (f0, f1, f2, f3) = (val(q[0]), val(q[1]), val(q[2]), val(q[3]));
            // Inside corners joined iff the bilinear saddle value is below iso.
            let connected = if case >> q[0] & 1 == 1 {
                f0 * f2 > f1 * f3
            } else {
                f1 * f3 > f0 * f2
            };
            if connected {
                mask |= 1 << f;
            }
        }
        mask
    }

    fn layer(
        &self,
        flags: &[u8],
        k: usize,
        base: &[usize],
        counts: &[[usize; 3]],
        scratch: &mut Scratch,
    ) -> Layer {
        let (px, py) = (self.px, self.py);
        let n = px * py;
        let s0 = &flags[k * n..(k + 1) * n];
        let s1 = &flags[(k + 1) * n..(k + 2) * n];
        let [ix0, iy0, iz, ix1, iy1] = &mut scratch.ids;
        // Vertices owned by slice k: x, y, then z edges.
        let own = counts[k][0] + counts[k][1] + counts[k][2];
        let mut positions = Vec::with_capacity(own);
        let mut sources = Vec::with_capacity(own);
        self.number_xy(s0, base[k], ix0, iy0);
        self.number_xy(s1, base[k + 1], ix1, iy1);
        for j in 0..py {
            for i in 0..px - 1 {
                let p = i + px * j;
                if s0[p] != s0[p + 1] {
                    let (q, e) = self.vertex(i, j, k, 0);
                    positions.push(q);
                    sources.push(e);
                }
            }
        }
        for j in 0..py - 1 {
            for i in 0..px {
                let p = i + px * j;
                if s0[p] != s0[p + px] {
                    let (q, e) = self.vertex(i, j, k, 1);
                    positions.push(q);
                    sources.push(e);
                }
            }
        }
        let mut next = (base[k] + counts[k][0] + counts[k][1]) as u32;
        for j in 0..py {
            for i in 0..px {
                let p = i + px * j;
                if s0[p] != s1[p] {
                    iz[p] = next;
                    next += 1;
                    let (q, e) = self.vertex(i, j, k, 2);
                    positions.push(q);
                    sources.push(e);
                }
            }
        }
        debug_assert_eq!(positions.len(), own);
        // Triangles of the cube layer.
        let tab = table();
        let mut triangles = Vec::new();
        let mut extra_positions = Vec::new();
        let mut extra_sources = Vec::new();
        for j in 0..py - 1 {
            let r = px * j;
            for i in 0..px - 1 {
                let p = r + i;
                let case = s0[p]
                    | s0[p + 1] << 1
                    | s0[p + px] << 2
                    | s0[p + px + 1] << 3
                    | s1[p] << 4
                    | s1[p + 1] << 5
                    | s1[p + px] << 6
                    | s1[p + px + 1] << 7;
                if case == 0 || case == 255 {
                    continue;
                }
                let amb = tab.ambiguous[case as usize];
                let mask = if amb == 0 {
                    0
                } else {
                    self.decide(i, j, k, amb, case)
                };
                let mut centre_id = 0;
                if amb != 0 {
                    let lp = tab.centre_loop(case, mask);
                    if lp != 0 {
                        let (q, e) = self.centre_vertex(i, j, k, lp);
                        centre_id = EXTRA | extra_positions.len() as u32;
                        extra_positions.push(q);
                        extra_sources.push(e);
                    }
                }
                for tri in tab.get(case, mask) {
                    triangles.push(tri.map(|e| {
                        if e == CENTRE {
                            return centre_id;
                        }
                        let (axis, c) = EDGE_AXIS_CORNER[e as usize];
                        let (dx, dy, dz) =
                            ((c & 1) as usize, (c >> 1 & 1) as usize, (c >> 2) as usize);
                        let q = p + dx + px * dy;
                        match (axis, dz) {
                            (0, 0) => ix0[q],
                            (0, _) => ix1[q],
                            (1, 0) => iy0[q],
                            (1, _) => iy1[q],
                            _ => iz[q],
                        }
                    }));
                }
            }
        }
        Layer {
            positions,
            sources,
            triangles,
            extra_positions,
            extra_sources,
        }
    }

    /// The centroid of the vertices on cube edges `lp` (bit per edge) of the cube with lower
    /// corner `(i, j, k)` (padded), with the source of the loop vertex nearest to it.
    fn centre_vertex(&self, i: usize, j: usize, k: usize, lp: u16) -> (Point3<f64>, EdgeSample) {
        let verts: Vec<(Point3<f64>, EdgeSample)> = (0..12)
            .filter(|e| lp >> e & 1 == 1)
            .map(|e| {
                let (axis, c) = EDGE_AXIS_CORNER[e];
                let (dx, dy, dz) = ((c & 1) as usize, (c >> 1 & 1) as usize, (c >> 2) as usize);
                self.vertex(i + dx, j + dy, k + dz, axis as usize)
            })
            .collect();
        let mut sum = nalgebra::Vector3::zeros();
        for (q, _) in &verts {
            sum += q.coords;
        }
        let centroid = Point3::from(sum / verts.len() as f64);
        let src = verts
            .iter()
            .min_by(|a, b| {
                (a.0 - centroid)
                    .norm_squared()
                    .total_cmp(&(b.0 - centroid).norm_squared())
            })
            .map(|v| v.1)
            .unwrap_or(EdgeSample { a: 0, b: 0, t: 0.0 });
        (centroid, src)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Small deterministic generator (SplitMix64) for test noise.
    pub(crate) struct Rng(u64);
    impl Rng {
        pub(crate) fn new(seed: u64) -> Self {
            Rng(seed)
        }
        pub(crate) fn next_f64(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Asserts every structural property promised by [`marching_cubes`].
    pub(crate) fn assert_solid_surface(s: &IsoSurface, grid: &ScalarGrid, what: &str) {
        let m = &s.mesh;
        assert_eq!(s.sources.len(), m.positions.len(), "{what}");
        if m.is_empty() {
            return;
        }
        let topo = m.topology();
        assert!(
            topo.is_watertight(),
            "{what}: {} boundary edges",
            topo.boundary_edges
        );
        assert!(
            topo.is_edge_manifold(),
            "{what}: {} non-manifold",
            topo.non_manifold_edges
        );
        assert!(
            topo.is_consistently_oriented(),
            "{what}: {}",
            topo.misoriented_edges
        );
        assert_eq!(
            topo.referenced_vertices,
            m.positions.len(),
            "{what}: unused vertex"
        );
        assert!(
            m.non_manifold_vertices().is_empty(),
            "{what}: pinched vertex"
        );
        assert!(m.is_outward(), "{what}: not outward");
        let h = grid.spacing;
        assert!(
            m.degenerate_triangles(1e-9 * h * h).is_empty(),
            "{what}: degenerate"
        );
        let mut w = m.clone();
        w.weld_vertices(1e-6 * h);
        assert_eq!(
            w.positions.len(),
            m.positions.len(),
            "{what}: coincident vertices"
        );
        // Sources reproduce the positions (cube-centre vertices: within a cell).
        for (p, e) in m.positions.iter().zip(&s.sources) {
            let q = grid.point_of(e.a) + e.t * (grid.point_of(e.b) - grid.point_of(e.a));
            assert!((p - q).norm() <= 1.8 * h, "{what}: source");
        }
        let on_edge = m
            .positions
            .iter()
            .zip(&s.sources)
            .filter(|(p, e)| {
                let q = grid.point_of(e.a) + e.t * (grid.point_of(e.b) - grid.point_of(e.a));
                (*p - q).norm() <= 1.01 * EDGE_EPS * h
            })
            .count();
        let extra = m.positions.len() - on_edge;
        if extra > 0 {
            eprintln!("{what}: {extra} centre vertices of {}", m.positions.len());
        }
        assert!(
            extra * 100 <= m.positions.len().max(100),
            "{what}: {extra} centre vertices"
        );
    }

    fn sphere(c: Point3<f64>, r: f64) -> impl Fn(Point3<f64>) -> f64 + Sync {
        move |p| (p - c).norm() - r
    }

    #[test]
    fn every_single_cube_case_is_closed() {
        let mut rng = Rng::new(7);
        for case in 1..=255u32 {
            for trial in 0..6 {
                let mut g = ScalarGrid::new(Point3::origin(), 1.0, [4, 4, 4], 1.0);
                for c in 0..8u32 {
                    let (x, y, z) = (
                        1 + (c & 1) as usize,
                        1 + (c >> 1 & 1) as usize,
                        1 + (c >> 2 & 1) as usize,
                    );
                    let mag = if trial == 0 {
                        1.0
                    } else {
                        0.05 + rng.next_f64()
                    };
                    let idx = g.index(x, y, z);
                    g.values[idx] = if case >> c & 1 == 1 { -mag } else { mag };
                }
                let s = marching_cubes(&g, 0.0);
                assert!(!s.mesh.is_empty());
                assert_solid_surface(&s, &g, &format!("case {case} trial {trial}"));
                // Each inside corner is its own closed component or joined; the surface lies
                // in the grid's interior cube neighbourhood.
                let b = s.mesh.bounding_box().unwrap();
                assert!(b.min.x > 0.0 && b.max.x < 3.0);
            }
        }
    }

    #[test]
    fn random_noise_grids_are_solid() {
        for seed in 0..40u64 {
            let mut rng = Rng::new(seed);
            let n = 12 + (seed as usize % 9);
            let mut g = ScalarGrid::new(Point3::new(-1.0, 2.0, 0.5), 0.1, [n, n + 1, n + 2], 0.0);
            for v in &mut g.values {
                *v = rng.next_f64() - 0.5;
            }
            let s = marching_cubes(&g, 0.0);
            assert_solid_surface(&s, &g, &format!("seed {seed}"));
            assert!(s.mesh.triangle_count() > 1000);
        }
    }

    #[test]
    fn exact_iso_values_and_nan() {
        // Values in {-1, 0, 1} at iso 0: many samples exactly on the iso level.
        for seed in 0..20u64 {
            let mut rng = Rng::new(100 + seed);
            let mut g = ScalarGrid::new(Point3::origin(), 0.5, [10, 9, 8], 0.0);
            for v in &mut g.values {
                let r = rng.next_f64();
                *v = if r < 0.4 {
                    -1.0
                } else if r < 0.7 {
                    0.0
                } else if r < 0.95 {
                    1.0
                } else {
                    f64::NAN
                };
            }
            let s = marching_cubes(&g, 0.0);
            assert_solid_surface(&s, &g, &format!("integers seed {seed}"));
        }
        // Everything inside: a closed box hugging the grid.
        let g = ScalarGrid::new(Point3::origin(), 1.0, [3, 4, 5], -1.0);
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "all inside");
        assert!((s.mesh.signed_volume() - 2.0 * 3.0 * 4.0).abs() < 0.1);
        assert_eq!(s.mesh.genus(), Some(0));
        // Nothing inside, or an empty grid: no triangles.
        let g = ScalarGrid::new(Point3::origin(), 1.0, [3, 4, 5], 0.0);
        assert!(marching_cubes(&g, 0.0).mesh.is_empty());
        let g = ScalarGrid::new(Point3::origin(), 1.0, [0, 4, 5], -1.0);
        assert!(marching_cubes(&g, 0.0).mesh.is_empty());
    }

    #[test]
    fn sphere_volume_and_genus() {
        let r = 0.8;
        let h = 2.0 * 1.1 * r / 63.0;
        let o = Point3::new(0.3, -0.2, 1.0);
        let org = o - nalgebra::Vector3::repeat(1.1 * r);
        let g = ScalarGrid::sample(org, h, [64, 64, 64], sphere(o, r));
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "sphere");
        let exact = 4.0 / 3.0 * PI * r * r * r;
        let rel = (s.mesh.signed_volume() - exact).abs() / exact;
        eprintln!(
            "sphere 64^3: volume error {rel:.2e}, {} triangles",
            s.mesh.triangle_count()
        );
        assert!(rel < 0.01, "sphere volume error {rel}");
        assert_eq!(s.mesh.genus(), Some(0));
        let area = 4.0 * PI * r * r;
        assert!((s.mesh.area() - area).abs() / area < 0.02);
        // Sources interpolate the field to (almost) iso.
        for e in &s.sources {
            let v = (1.0 - e.t) * g.values[e.a] + e.t * g.values[e.b];
            assert!(v.abs() < 2e-3 * h);
        }
    }

    #[test]
    fn torus_volume_and_genus() {
        let (big, small) = (0.7, 0.25);
        let f = move |p: Point3<f64>| {
            let q = (p.x * p.x + p.y * p.y).sqrt() - big;
            (q * q + p.z * p.z).sqrt() - small
        };
        let ext = big + small + 0.05;
        let h = 2.0 * ext / 63.0;
        let g = ScalarGrid::sample(Point3::new(-ext, -ext, -ext), h, [64, 64, 64], f);
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "torus");
        let exact = 2.0 * PI * PI * big * small * small;
        let rel = (s.mesh.signed_volume() - exact).abs() / exact;
        eprintln!("torus 64^3: volume error {rel:.2e}");
        assert!(rel < 0.01, "torus volume error {rel}");
        assert_eq!(s.mesh.genus(), Some(1));
        assert_eq!(s.mesh.connected_components().len(), 1);
    }

    #[test]
    fn capsule_volume_and_genus() {
        let (a, b, r) = (
            Point3::new(-0.5, -0.2, 0.1),
            Point3::new(0.6, 0.3, -0.2),
            0.3,
        );
        let f = move |p: Point3<f64>| {
            let ab = b - a;
            let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            (p - (a + t * ab)).norm() - r
        };
        let h = 2.0 / 63.0;
        let g = ScalarGrid::sample(Point3::new(-1.0, -1.0, -1.0), h, [64, 64, 64], f);
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "capsule");
        let len = (b - a).norm();
        let exact = PI * r * r * len + 4.0 / 3.0 * PI * r * r * r;
        let rel = (s.mesh.signed_volume() - exact).abs() / exact;
        eprintln!("capsule 64^3: volume error {rel:.2e}");
        assert!(rel < 0.01, "capsule volume error {rel}");
        assert_eq!(s.mesh.genus(), Some(0));
    }

    #[test]
    fn truncated_by_grid_is_closed() {
        // A sphere cut by the grid boundary: closed, volume of the clipped part.
        let g = ScalarGrid::sample(
            Point3::new(0.0, -1.2, -1.2),
            0.05,
            [25, 49, 49],
            sphere(Point3::origin(), 1.0),
        );
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "half sphere");
        let exact = 2.0 / 3.0 * PI;
        assert!((s.mesh.signed_volume() - exact).abs() / exact < 0.01);
        assert!(s.mesh.bounding_box().unwrap().min.x > -0.001 * 0.05 * 1.01);
    }

    #[test]
    fn two_spheres_with_cavity() {
        // Shell: outside a sphere of radius 0.4, inside radius 1: a cavity component.
        let f = |p: Point3<f64>| {
            let d = p.coords.norm();
            (d - 1.0).max(0.4 - d)
        };
        let g = ScalarGrid::sample(Point3::new(-1.2, -1.2, -1.2), 0.05, [49, 49, 49], f);
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "shell");
        assert_eq!(s.mesh.connected_components().len(), 2);
        assert_eq!(s.mesh.genus(), Some(0));
        let exact = 4.0 / 3.0 * PI * (1.0 - 0.064);
        assert!((s.mesh.signed_volume() - exact).abs() / exact < 0.01);
    }

    #[test]
    fn ambiguous_face_follows_the_saddle() {
        // One slice of four samples, inside on a diagonal. Strong inside values put the
        // bilinear saddle inside (one blob); strong outside values split it (two blobs).
        let grid = |inside: f64, outside: f64| {
            let mut g = ScalarGrid::new(Point3::origin(), 1.0, [2, 2, 1], outside);
            g.values[0] = inside;
            g.values[3] = inside;
            g
        };
        let joined = grid(-1.0, 0.1);
        let s = marching_cubes(&joined, 0.0);
        assert_solid_surface(&s, &joined, "joined");
        assert_eq!(s.mesh.connected_components().len(), 1);
        assert_eq!(s.mesh.genus(), Some(0));
        let split = grid(-0.1, 1.0);
        let s = marching_cubes(&split, 0.0);
        assert_solid_surface(&s, &split, "split");
        assert_eq!(s.mesh.connected_components().len(), 2);
        // The same saddle across a face shared by two real cubes.
        let mut g = ScalarGrid::new(Point3::origin(), 1.0, [2, 2, 3], 1.0);
        for (i, j) in [(0, 0), (1, 1)] {
            let idx = g.index(i, j, 1);
            g.values[idx] = -2.0;
        }
        let s = marching_cubes(&g, 0.0);
        assert_solid_surface(&s, &g, "interior face");
        assert_eq!(s.mesh.connected_components().len(), 1);
    }

    #[test]
    fn output_is_deterministic() {
        let g = ScalarGrid::sample(Point3::origin(), 0.1, [20, 21, 22], |p| {
            (p.x * 3.0).sin() + (p.y * 2.0).cos() * (p.z * 4.0).sin()
        });
        let a = marching_cubes(&g, 0.1);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let b = pool.install(|| marching_cubes(&g, 0.1));
        assert_eq!(a, b);
        assert_solid_surface(&a, &g, "trig");
    }
}
