//! Closed triangle surfaces (the posed human body) written into a [`LabelledField`].
//!
//! Round cones and thick triangles know their own distance; a posed body of some 25 000
//! triangles evaluated that way at every pose would cost a thousand times more than the
//! sweep of its bones. So each pose is scan-converted instead, as a voxeliser does: along
//! each axis, every grid line through the surface's box meets the surface at crossings
//! (points inside a triangle's projection, found exactly), and between the first and second,
//! third and fourth... crossing the line is inside. A sample's distance along that line to
//! its nearest crossing bounds its distance to the surface from above; the least of the
//! three axes' bounds is within a factor of sqrt(3) of the true distance, exact where the
//! surface faces an axis, and its zero set is the surface itself, which is what marching
//! cubes needs. Inside and outside come from the z lines (every sample inside the surface
//! lies between two z crossings). Each sample is labelled with the part of the triangle of
//! its nearest crossing.
//!
//! Poses are scan-converted in parallel, each into a small field over its own box, then
//! merged into the shared field by minimum (ties keep the earlier pose), so the result does
//! not depend on the thread count.

use nalgebra::Point3;
use rayon::prelude::*;

use super::labelled_field::LabelledField;

/// One posed closed surface to write.
#[derive(Clone, Copy, Debug)]
pub struct ClosedSurface<'a> {
    /// Vertex positions, world metres.
    pub vertices: &'a [Point3<f64>],
    /// Triangles (vertex indices), outward-facing; the surface must be closed.
    pub triangles: &'a [[u32; 3]],
    /// Part label of each triangle.
    pub triangle_parts: &'a [u16],
    /// Time label of every sample it sets, seconds.
    pub time: f32,
}

/// Poses scan-converted at once before they are merged: enough to keep both cores busy,
/// few enough that their small fields stay a few tens of megabytes.
const POSES_PER_BATCH: usize = 32;

impl LabelledField {
    /// Writes the union of `surfaces` (each closed) into the field: minimum of distances,
    /// labels of the nearest surface (the earlier on ties). Samples whose nearest triangle's
    /// part is not `kept` (indexed by part label) count as just outside, so that only the
    /// kept parts' regions of each surface remain, closed where they meet the others.
    pub fn add_closed_surfaces(&mut self, surfaces: &[ClosedSurface], kept: &[bool]) {
        for batch in surfaces.chunks(POSES_PER_BATCH) {
            let locals: Vec<Option<LocalField>> = batch
                .par_iter()
                .map(|s| LocalField::scan(self, s, kept))
                .collect();
            for local in locals.iter().flatten() {
                self.merge(local);
            }
        }
    }

    /// Minimum of the field and `local` (labels of the smaller), over `local`'s box.
    fn merge(&mut self, local: &LocalField) {
        let [nx, ny, _] = self.grid.dims;
        let [lx, ly, lz] = local.dims;
        let [ox, oy, oz] = local.offset;
        let rows: Vec<usize> = (0..lz).collect();
        // Each local z layer maps to one global layer: disjoint, so layers go in parallel.
        let layer = nx * ny;
        let values = &mut self.grid.values;
        let times = &mut self.time;
        let parts = &mut self.part;
        let mut slices: Vec<(&mut [f64], &mut [f32], &mut [u16])> = values
            .chunks_mut(layer)
            .zip(times.chunks_mut(layer))
            .zip(parts.chunks_mut(layer))
            .skip(oz)
            .take(lz)
            .map(|((v, t), p)| (v, t, p))
            .collect();
        slices
            .par_iter_mut()
            .zip(rows.par_iter())
            .for_each(|((v, t, p), &k)| {
                for j in 0..ly {
                    for i in 0..lx {
                        let l = i + lx * (j + ly * k);
                        let d = local.values[l];
                        let g = (ox + i) + nx * (oy + j);
                        if d < v[g] {
                            v[g] = d;
                            t[g] = local.time;
                            p[g] = local.parts[l];
                        }
                    }
                }
            });
    }
}

/// One pose's distances over its own box of the field's samples.
struct LocalField {
    /// Index of the box's first sample in the field.
    offset: [usize; 3],
    /// Samples along each axis.
    dims: [usize; 3],
    /// Signed distance estimate (see the module docs), clamped to the field's band.
    values: Vec<f64>,
    /// Part label per sample.
    parts: Vec<u16>,
    /// The pose's time.
    time: f32,
}

/// Whether a sample is inside the surface, as the first line through it that could tell says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    Unknown,
    Inside,
    Outside,
}

/// Where a grid line meets the surface: its coordinate along the line and the triangle.
#[derive(Clone, Copy)]
struct Crossing {
    line: u32,
    at: f64,
    triangle: u32,
}

impl LocalField {
    /// Scan-converts `surface` over its box (grown by the field's band) of `field`'s
    /// samples; `None` when the box misses the field.
    fn scan(field: &LabelledField, surface: &ClosedSurface, kept: &[bool]) -> Option<LocalField> {
        let grid = &field.grid;
        let band = field.band();
        let spacing = grid.spacing;
        let (lo, hi) = bounds(surface.vertices)?;
        let mut offset = [0usize; 3];
        let mut dims = [0usize; 3];
        for a in 0..3 {
            let first = ((lo[a] - band - grid.origin[a]) / spacing).ceil().max(0.0);
            let last = ((hi[a] + band - grid.origin[a]) / spacing)
                .floor()
                .min(grid.dims[a] as f64 - 1.0);
            if first.is_nan() || last.is_nan() || first > last {
                return None;
            }
            offset[a] = first as usize;
            dims[a] = last as usize - first as usize + 1;
        }
        let n = dims[0] * dims[1] * dims[2];
        let mut local = LocalField {
            offset,
            dims,
            values: vec![f64::INFINITY; n],
            parts: vec![0; n],
            time: surface.time,
        };
        let origin = Point3::from(
            grid.origin.coords + nalgebra::Vector3::from(offset.map(|o| o as f64)) * spacing,
        );
        // z first: it decides inside and outside (x and y where a z line was skipped); x and
        // y then shorten distances. Distances stay unclamped while the passes compare them,
        // so that deep samples still take the label of their nearest triangle.
        let mut inside = vec![Side::Unknown; n];
        for axis in [2, 0, 1] {
            let crossings = crossings(surface, &origin, spacing, dims, axis);
            local.apply(
                &crossings,
                surface,
                axis,
                &origin,
                spacing,
                band,
                &mut inside,
            );
        }
        for (k, value) in local.values.iter_mut().enumerate() {
            let part = local.parts[k] as usize;
            *value = match inside[k] {
                // Inside, nearest to a part left out: just outside, so the kept parts end
                // half a voxel into the others.
                Side::Inside if !kept.get(part).copied().unwrap_or(true) => 0.5 * spacing,
                Side::Inside => -value.min(band + spacing),
                Side::Outside | Side::Unknown => value.min(band),
            };
        }
        Some(local)
    }

    /// Updates the samples on the lines of `axis` from their sorted `crossings`.
    #[allow(clippy::too_many_arguments)]
    fn apply(
        &mut self,
        crossings: &[Crossing],
        surface: &ClosedSurface,
        axis: usize,
        origin: &Point3<f64>,
        spacing: f64,
        band: f64,
        inside: &mut [Side],
    ) {
        let (u, v) = other_axes(axis);
        let [d0, d1, _] = self.dims;
        let strides = [1, d0, d0 * d1];
        let len = self.dims[axis];
        let mut start = 0;
        while start < crossings.len() {
            let line = crossings[start].line;
            let end = start
                + crossings[start..]
                    .iter()
                    .take_while(|c| c.line == line)
                    .count();
            let on_line = &crossings[start..end];
            start = end;
            // An odd count is a grazing line: its inside is unknown, so it is skipped.
            if on_line.len() % 2 == 1 {
                continue;
            }
            let (iu, iv) = (line as usize % self.dims[u], line as usize / self.dims[u]);
            let base = iu * strides[u] + iv * strides[v];
            let first = on_line[0].at - band;
            let last = on_line[on_line.len() - 1].at + band;
            let s0 = ((first - origin[axis]) / spacing).ceil().max(0.0) as usize;
            let s1 = (((last - origin[axis]) / spacing).floor().max(-1.0) + 1.0).min(len as f64)
                as usize;
            let mut next = 0; // first crossing above the sample
            for s in s0..s1 {
                let at = origin[axis] + s as f64 * spacing;
                while next < on_line.len() && on_line[next].at <= at {
                    next += 1;
                }
                let within = next % 2 == 1;
                let below = next.checked_sub(1).map(|k| &on_line[k]);
                let above = on_line.get(next);
                let nearest = match (below, above) {
                    (Some(b), Some(a)) if at - b.at <= a.at - at => b,
                    (Some(b), None) => b,
                    (_, Some(a)) => a,
                    (None, None) => continue,
                };
                let distance = (at - nearest.at).abs();
                let k = base + s * strides[axis];
                let side = if within { Side::Inside } else { Side::Outside };
                if inside[k] == Side::Unknown {
                    inside[k] = side;
                } else if inside[k] != side {
                    continue; // a line that disagrees with an earlier pass: trust the earlier
                }
                if distance < self.values[k] {
                    self.values[k] = distance;
                    self.parts[k] = surface.triangle_parts[nearest.triangle as usize];
                }
            }
        }
    }
}

/// The other two axes of `axis`, in order: lines of `axis` are indexed by `(u, v)`.
fn other_axes(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// The box of `points`, or `None` for none or a non-finite one.
fn bounds(points: &[Point3<f64>]) -> Option<(Point3<f64>, Point3<f64>)> {
    let first = points.first()?;
    let (lo, hi) = points
        .iter()
        .fold((*first, *first), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
    (lo.iter().chain(hi.iter()).all(|c| c.is_finite())).then_some((lo, hi))
}

/// Every crossing of the lines of `axis` (through the local box's samples) with the
/// surface's triangles, sorted by line, then along it.
///
/// A line through `(pu, pv)` crosses a triangle when the point lies inside the triangle's
/// projection; points on an edge shared by two triangles are counted once, by the
/// top-left rule of rasterisers (an edge owns the points on it only from one side).
fn crossings(
    surface: &ClosedSurface,
    origin: &Point3<f64>,
    spacing: f64,
    dims: [usize; 3],
    axis: usize,
) -> Vec<Crossing> {
    let (u, v) = other_axes(axis);
    let mut found: Vec<Crossing> = surface
        .triangles
        .par_iter()
        .enumerate()
        .fold(Vec::new, |mut out, (t, tri)| {
            let p = tri.map(|i| surface.vertices[i as usize]);
            let q = p.map(|p| [(p[u] - origin[u]) / spacing, (p[v] - origin[v]) / spacing]);
            let area = cross(q[0], q[1], q[2]);
            if area == 0.0 {
                return out; // seen edge-on from this axis: no line crosses it inside
            }
            let umin = q
                .iter()
                .map(|c| c[0])
                .fold(f64::INFINITY, f64::min)
                .ceil()
                .max(0.0);
            let umax = q
                .iter()
                .map(|c| c[0])
                .fold(f64::NEG_INFINITY, f64::max)
                .floor()
                .min(dims[u] as f64 - 1.0);
            let vmin = q
                .iter()
                .map(|c| c[1])
                .fold(f64::INFINITY, f64::min)
                .ceil()
                .max(0.0);
            let vmax = q
                .iter()
                .map(|c| c[1])
                .fold(f64::NEG_INFINITY, f64::max)
                .floor()
                .min(dims[v] as f64 - 1.0);
            if umin > umax || vmin > vmax {
                return out;
            }
            // Orient the projection counter-clockwise for the edge rule.
            let (a, b, c) = if area > 0.0 { (0, 1, 2) } else { (0, 2, 1) };
            let (qa, qb, qc) = (q[a], q[b], q[c]);
            for iv in vmin as usize..=vmax as usize {
                for iu in umin as usize..=umax as usize {
                    let s = [iu as f64, iv as f64];
                    let w0 = cross(qb, qc, s);
                    let w1 = cross(qc, qa, s);
                    let w2 = cross(qa, qb, s);
                    if !(owns(w0, qb, qc) && owns(w1, qc, qa) && owns(w2, qa, qb)) {
                        continue;
                    }
                    let total = w0 + w1 + w2;
                    let at = (w0 * p[a][axis] + w1 * p[b][axis] + w2 * p[c][axis]) / total;
                    out.push(Crossing {
                        line: (iu + iv * dims[u]) as u32,
                        at,
                        triangle: t as u32,
                    });
                }
            }
            out
        })
        .reduce(Vec::new, |mut a, mut b| {
            a.append(&mut b);
            a
        });
    found.par_sort_unstable_by(|x, y| {
        x.line
            .cmp(&y.line)
            .then(x.at.total_cmp(&y.at))
            .then(x.triangle.cmp(&y.triangle))
    });
    found
}

/// Twice the signed area of the triangle `(a, b, s)`: positive when `s` is left of `a -> b`.
/// Its sign is exact (Shewchuk's adaptive predicate, the `robust` crate): two triangles that
/// share an edge then always agree on which side of it a grid point lies, so a line through
/// a shared edge or vertex is counted once, never twice or not at all.
fn cross(a: [f64; 2], b: [f64; 2], s: [f64; 2]) -> f64 {
    let c = |p: [f64; 2]| robust::Coord { x: p[0], y: p[1] };
    robust::orient2d(c(a), c(b), c(s))
}

/// Whether the edge `a -> b` of a counter-clockwise triangle owns a point with edge
/// function `w`: inside, or on the edge when the edge is a top or left one.
fn owns(w: f64, a: [f64; 2], b: [f64; 2]) -> bool {
    if w != 0.0 {
        return w > 0.0;
    }
    let (du, dv) = (b[0] - a[0], b[1] - a[1]);
    // Left edges go down (dv < 0); top edges are horizontal and go left (du < 0).
    dv < 0.0 || (dv == 0.0 && du < 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    /// A closed sphere written into a field meshes to a sphere of the same radius.
    #[test]
    fn a_sphere_scans_to_its_own_distance_field() {
        let sphere = shapes::uv_sphere([0.01, -0.02, 0.03], 0.2, 24, 48);
        let spacing = 0.01;
        let mut field = LabelledField::new(Point3::new(-0.3, -0.3, -0.3), spacing, [61, 61, 61]);
        let parts = vec![3u16; sphere.triangles.len()];
        let surface = ClosedSurface {
            vertices: &sphere.positions,
            triangles: &sphere.triangles,
            triangle_parts: &parts,
            time: 1.5,
        };
        field.add_closed_surfaces(&[surface], &[true; 4]);
        let centre = Point3::new(0.01, -0.02, 0.03);
        let mut worst: f64 = 0.0;
        for k in 0..61 {
            for j in 0..61 {
                for i in 0..61 {
                    let p = Point3::new(
                        -0.3 + i as f64 * spacing,
                        -0.3 + j as f64 * spacing,
                        -0.3 + k as f64 * spacing,
                    );
                    let exact = (p - centre).norm() - 0.2;
                    let value = field.grid.values[i + 61 * (j + 61 * k)];
                    if exact.abs() < field.band() - spacing {
                        // Signs agree away from the surface's own facets (a polygon, within
                        // 2 mm of the sphere), and the estimate is within sqrt(3) of the truth.
                        if exact.abs() > 0.003 {
                            assert_eq!(value < 0.0, exact < 0.0, "{p}: {value} vs {exact}");
                            assert!(
                                value.abs() <= 3f64.sqrt() * exact.abs() + 0.003,
                                "{p}: {value} vs {exact}"
                            );
                            assert!(
                                value.abs() + 0.003 >= exact.abs(),
                                "{p}: {value} vs {exact}"
                            );
                        }
                        worst = worst.max((value - exact).abs());
                    }
                }
            }
        }
        assert!(worst < 0.02, "{worst}");
        let (surface, times, parts) = field.mesh();
        assert!(surface.mesh.is_watertight());
        assert!(times.iter().all(|&t| t == 1.5));
        assert!(parts.iter().all(|&p| p == 3));
        let volume = surface.mesh.signed_volume();
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.2f64.powi(3);
        assert!((volume / exact - 1.0).abs() < 0.03, "{volume} vs {exact}");
    }

    /// Parts left out are carved off: the kept half of a two-part cube is half its volume.
    #[test]
    fn parts_left_out_are_carved_off() {
        let cube = shapes::box_mesh([-0.1; 3], [0.1; 3]);
        let spacing = 0.005;
        let parts: Vec<u16> = cube
            .triangles
            .iter()
            .map(|t| u16::from(t.iter().all(|&i| cube.positions[i as usize].x > 0.0)))
            .collect();
        let mut field = LabelledField::new(Point3::new(-0.15, -0.15, -0.15), spacing, [61, 61, 61]);
        let surface = ClosedSurface {
            vertices: &cube.positions,
            triangles: &cube.triangles,
            triangle_parts: &parts,
            time: 0.0,
        };
        field.add_closed_surfaces(&[surface], &[false, true]);
        let (surface, _, parts) = field.mesh();
        assert!(surface.mesh.is_watertight());
        assert!(parts.iter().all(|&p| p == 1));
        let volume = surface.mesh.signed_volume();
        // The kept part's region: x > 0 faces are nearest for x > |y|, |z| (a pyramid of a
        // sixth of the cube), carved at half a voxel beyond its boundary.
        let cube_volume = 0.2f64.powi(3);
        assert!(
            volume > cube_volume / 6.0 * 0.8 && volume < cube_volume / 6.0 * 1.3,
            "{volume}"
        );
    }
}
