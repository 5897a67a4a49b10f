//! Local wall thickness by inward ray casts against the surface.
//!
//! At every vertex (along the angle-weighted vertex normal) and at every triangle centroid
//! (along the face normal) a ray is cast into the solid; the distance to the first surface it
//! leaves through is the local thickness there, and the point half way is a sample of the
//! medial surface, which [`super::thicken_walls`] dilates. Units are those of the mesh
//! (millimetres for a print job).
//!
//! Triangles longer than the sampling spacing (the wall threshold) are also sampled inside:
//! they are cut into `k x k` similar sub-triangles (`k` from the longest edge over the
//! spacing, at most [`MAX_SUBDIVISION`]) and a ray is cast along the face normal from each
//! sub-triangle's centroid, so that a thin spot between a coarse triangle's vertices and
//! centroid is seen too.

use super::spatial_groups::{group_count, SlabTriMesh};
use crate::mesh::{Aabb, Mesh};
use nalgebra::{Point3, Vector3};
use parry3d_f64::query::Ray;
use rayon::prelude::*;
use serde::Serialize;
use std::collections::HashMap;

/// Where one thickness sample was taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum SampleSite {
    /// At a vertex, along its normal.
    Vertex(u32),
    /// At a point of a triangle (its centroid, or a sub-triangle's centroid of a large
    /// triangle), along its normal.
    Face(u32),
}

/// Largest number of cuts of a triangle's edges for its interior samples (so at most
/// `MAX_SUBDIVISION^2` interior samples per triangle).
pub(crate) const MAX_SUBDIVISION: usize = 8;

/// One interior sample of a large triangle: the ray from a sub-triangle's centroid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Interior {
    /// The sample (its site is the triangle's).
    pub sample: Sample,
    /// The sub-triangle's corners, on the surface.
    pub corners: [Point3<f64>; 3],
}

/// One inward ray cast.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Sample {
    /// Where it was taken.
    pub site: SampleSite,
    /// The surface point the ray started from.
    pub surface: Point3<f64>,
    /// Thickness along the inward normal (mesh units); infinite if the ray left nowhere.
    pub thickness: f64,
    /// The medial point: half way along the ray.
    pub medial: Point3<f64>,
}

/// All thickness samples of a mesh: `vertices.len() == positions.len()`, `faces.len() ==
/// triangles.len()`.
#[derive(Clone, Debug, Default)]
pub(crate) struct ThicknessMap {
    /// One per vertex.
    pub vertices: Vec<Sample>,
    /// One per triangle.
    pub faces: Vec<Sample>,
    /// Interior samples per triangle (empty for triangles no longer than the spacing, or
    /// altogether when nothing was measured).
    pub interior: Vec<Vec<Interior>>,
}

impl ThicknessMap {
    /// Every sample, vertices first, then centroids, then interior samples.
    pub fn samples(&self) -> impl Iterator<Item = &Sample> + Clone {
        self.vertices
            .iter()
            .chain(&self.faces)
            .chain(self.interior.iter().flatten().map(|i| &i.sample))
    }

    /// The interior samples of triangle `t` (none if it has none).
    pub fn interior_of(&self, t: usize) -> &[Interior] {
        self.interior.get(t).map_or(&[], Vec::as_slice)
    }
}

/// The minimum-wall measurement of a mesh, for the print report (lengths in mm).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WallThickness {
    /// Rays cast (vertices, triangles, and interior points of large triangles).
    pub samples: usize,
    /// The smallest thickness measured, mm (`None` for an empty mesh).
    pub min_mm: Option<f64>,
    /// Where the smallest was measured (surface point, mm).
    pub min_at_mm: Option<[f64; 3]>,
    /// The threshold compared against, mm.
    pub threshold_mm: f64,
    /// Samples thinner than the threshold.
    pub below: usize,
    /// Up to ten surface points (mm) of thin samples, thinnest first.
    pub thin_at_mm: Vec<[f64; 3]>,
}

impl WallThickness {
    /// Whether no sample is thinner than the threshold.
    pub fn passes(&self) -> bool {
        self.below == 0
    }
}

/// Measures the local wall thickness of a closed, outward mesh by inward ray casts (see the
/// module doc; triangles longer than `threshold_mm` are sampled inside too) and compares it
/// with `threshold_mm`.
pub fn measure_wall_thickness(mesh: &Mesh, threshold_mm: f64) -> WallThickness {
    summarise(&thickness_map(mesh, threshold_mm), threshold_mm)
}

/// Summarises a map against a threshold.
pub(crate) fn summarise(map: &ThicknessMap, threshold: f64) -> WallThickness {
    summarise_samples(map.samples(), threshold)
}

/// Summarises samples (of one surface, from one map or several) against a threshold.
pub(crate) fn summarise_samples<'a>(
    samples: impl Iterator<Item = &'a Sample> + Clone,
    threshold: f64,
) -> WallThickness {
    let mut thin: Vec<&Sample> = samples
        .clone()
        .filter(|s| s.thickness < threshold)
        .collect();
    thin.sort_by(|a, b| a.thickness.total_cmp(&b.thickness));
    let min = samples
        .clone()
        .filter(|s| s.thickness.is_finite())
        .min_by(|a, b| a.thickness.total_cmp(&b.thickness));
    WallThickness {
        samples: samples.count(),
        min_mm: min.map(|s| s.thickness),
        min_at_mm: min.map(|s| s.surface.coords.into()),
        threshold_mm: threshold,
        below: thin.len(),
        thin_at_mm: thin
            .iter()
            .take(10)
            .map(|s| s.surface.coords.into())
            .collect(),
    }
}

/// Angle-weighted vertex normals and unit face normals (zero for degenerate triangles).
pub(crate) fn normals(mesh: &Mesh) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let p = &mesh.positions;
    let mut vn = vec![Vector3::zeros(); p.len()];
    let mut fnrm = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| p[i as usize]);
        let n = (b - a).cross(&(c - a));
        let n = n.try_normalize(0.0).unwrap_or_else(Vector3::zeros);
        fnrm.push(n);
        for (k, &v) in t.iter().enumerate() {
            let here = p[v as usize];
            let e1 = p[t[(k + 1) % 3] as usize] - here;
            let e2 = p[t[(k + 2) % 3] as usize] - here;
            let angle = e1.angle(&e2);
            if angle.is_finite() {
                vn[v as usize] += n * angle;
            }
        }
    }
    for n in &mut vn {
        *n = n.try_normalize(0.0).unwrap_or_else(Vector3::zeros);
    }
    (vn, fnrm)
}

/// Rays restarted past a hit on one of the start vertex's own triangles, at most.
const MAX_RESTARTS: usize = 4;

/// Casts the inward rays; see the module doc.
///
/// A vertex's ray that leaves through one of the vertex's own triangles (possible only within
/// a hair of the vertex, where its fan folds: the normal there is an average that points out
/// of one of them) is continued past that triangle, since no wall is that thin there.
/// Triangles longer than `spacing` get interior samples (none when `spacing` is not positive
/// and finite).
///
/// Rays look [`REACH_WALLS`] times `spacing` far, and walls thicker than that are left
/// unmeasured (infinitely thick), which takes two thirds of the time on the CMU 01_01
/// sculpture for the J750. The thinnest wall stays exact: when every wall is thicker than
/// the reach, the rays are cast again without it.
pub(crate) fn thickness_map(mesh: &Mesh, spacing: f64) -> ThicknessMap {
    let reach = REACH_WALLS * spacing;
    let within_reach = thickness_map_where(mesh, spacing, None, reach, |_| true);
    if reach.is_finite() && !within_reach.samples().any(|s| s.thickness.is_finite()) {
        return thickness_map_where(mesh, spacing, None, f64::INFINITY, |_| true);
    }
    within_reach
}

/// How far rays look, in thresholds: a wall at least this thick is left unmeasured (thick;
/// its thickness is not needed to judge it against the threshold), so rays through thick
/// parts stop early, and [`thickness_map_near`] takes only the triangles within reach.
pub(crate) const REACH_WALLS: f64 = 4.0;

/// Axis-aligned boxes grown by a margin, binned in a hash grid so that a point or a box is
/// tested against the few boxes of its cells only.
pub(crate) struct Regions<'a> {
    boxes: &'a [Aabb],
    margin: f64,
    cell: f64,
    /// The boxes (indices) whose grown extent touches each cell.
    cells: HashMap<[i64; 3], Vec<u32>>,
}

impl<'a> Regions<'a> {
    /// The `boxes` grown by `margin` (mesh units).
    pub fn new(boxes: &'a [Aabb], margin: f64) -> Self {
        let cell = boxes
            .iter()
            .map(|b| b.size().max())
            .fold(0.0, f64::max)
            .max(margin)
            .max(f64::MIN_POSITIVE);
        let mut regions = Regions {
            boxes,
            margin,
            cell,
            cells: HashMap::new(),
        };
        let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        for (i, b) in boxes.iter().enumerate() {
            regions.any_cell(b, margin, |c| {
                cells.entry(c).or_default().push(i as u32);
                false
            });
        }
        regions.cells = cells;
        regions
    }

    /// Calls `f` on the cells that the box `bounds` grown by `grow` touches, until it returns
    /// `true`; returns whether it did.
    fn any_cell(&self, bounds: &Aabb, grow: f64, mut f: impl FnMut([i64; 3]) -> bool) -> bool {
        let g = Vector3::repeat(grow);
        let (a, b) = (self.key(&(bounds.min - g)), self.key(&(bounds.max + g)));
        for i in a[0]..=b[0] {
            for j in a[1]..=b[1] {
                for k in a[2]..=b[2] {
                    if f([i, j, k]) {
                        return true;
                    }
                }
            }
        }
        false
    }

    fn key(&self, p: &Point3<f64>) -> [i64; 3] {
        [p.x, p.y, p.z].map(|c| (c / self.cell).floor() as i64)
    }

    /// The boxes binned in `cell`.
    fn in_cell(&self, cell: [i64; 3]) -> impl Iterator<Item = &Aabb> {
        self.cells
            .get(&cell)
            .into_iter()
            .flatten()
            .map(|&i| &self.boxes[i as usize])
    }

    /// Whether `p` lies in one of the grown boxes.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        self.in_cell(self.key(p))
            .any(|b| b.contains_within(p, self.margin))
    }

    /// Whether the box `query` overlaps one of the grown boxes.
    pub fn overlaps(&self, query: &Aabb) -> bool {
        // The cells hold the grown boxes: the query box's own cells are enough.
        self.any_cell(query, 0.0, |c| {
            self.in_cell(c)
                .any(|b| b.overlaps_within(query, self.margin))
        })
    }
}

/// [`thickness_map`] at the samples within `margin` of one of the boxes `regions` only; the
/// others are left unmeasured (infinitely thick). Rays look
/// [`REACH_WALLS`] times `spacing` far: a wall thicker than that is reported as
/// infinitely thick, and only the triangles within that reach are cast against, so the cost
/// follows the regions, not the mesh.
pub(crate) fn thickness_map_near(
    mesh: &Mesh,
    regions: &[Aabb],
    margin: f64,
    spacing: f64,
) -> ThicknessMap {
    let reach = REACH_WALLS * spacing;
    if !(reach.is_finite() && reach > 0.0) {
        let at = Regions::new(regions, margin);
        return thickness_map_where(mesh, spacing, None, reach, |p| at.contains(p));
    }
    let at = Regions::new(regions, margin);
    let around = Regions::new(regions, margin + reach);
    let p = &mesh.positions;
    let within: Vec<u32> = (0..mesh.triangles.len() as u32)
        .into_par_iter()
        .filter(|&t| {
            let [a, b, c] = mesh.triangles[t as usize].map(|v| p[v as usize]);
            around.overlaps(&Aabb::of_triangle(&a, &b, &c))
        })
        .collect();
    thickness_map_where(mesh, spacing, Some(&within), reach, |p| at.contains(p))
}

/// Cuts per edge of a triangle with corners `p` for interior samples at `spacing` (1: none).
fn subdivision(p: &[Point3<f64>; 3], spacing: f64) -> usize {
    let longest = (p[1] - p[0])
        .norm()
        .max((p[2] - p[1]).norm())
        .max((p[0] - p[2]).norm());
    if !(spacing.is_finite() && spacing > 0.0 && longest.is_finite()) {
        return 1;
    }
    ((longest / spacing).ceil() as usize).clamp(1, MAX_SUBDIVISION)
}

/// The `k * k` similar sub-triangles of a triangle with corners `p` (barycentric grid).
fn sub_triangles(p: &[Point3<f64>; 3], k: usize) -> Vec<[Point3<f64>; 3]> {
    let at = |i: usize, j: usize| {
        let (u, v) = (i as f64 / k as f64, j as f64 / k as f64);
        Point3::from(p[0].coords * (1.0 - u - v) + p[1].coords * u + p[2].coords * v)
    };
    let mut out = Vec::with_capacity(k * k);
    for i in 0..k {
        for j in 0..k - i {
            out.push([at(i, j), at(i + 1, j), at(i, j + 1)]);
            if i + j + 1 < k {
                out.push([at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
    }
    out
}

/// [`thickness_map`] at the samples whose surface point passes `wanted`, with rays looking
/// `reach` far (a wall at least that thick is left unmeasured; not positive and finite: no
/// limit). With `triangles`, rays are cast against those only: the caller guarantees that
/// every triangle within `reach` of a wanted sample is among them.
fn thickness_map_where(
    mesh: &Mesh,
    spacing: f64,
    triangles: Option<&[u32]>,
    reach: f64,
    wanted: impl Fn(&Point3<f64>) -> bool + Sync,
) -> ThicknessMap {
    if mesh.triangles.is_empty() || mesh.positions.is_empty() {
        return ThicknessMap::default();
    }
    let diag = Aabb::from_points(&mesh.positions).map_or(0.0, |b| b.diagonal());
    let eps = 1e-7 * diag.max(1e-12);
    // The triangles rays are cast against (by their index in `mesh`), and how far.
    let cast_against: Vec<u32> = match triangles {
        Some(t) => t.to_vec(),
        None => (0..mesh.triangles.len() as u32).collect(),
    };
    let max_ray = if reach.is_finite() && reach > 0.0 {
        reach.min(2.0 * diag)
    } else {
        2.0 * diag
    };
    // No triangle in reach: every sample is thick (left unmeasured).
    let tri = match cast_against.is_empty() {
        true => None,
        false => match SlabTriMesh::new(mesh, &cast_against, group_count(cast_against.len())) {
            Some(targets) => Some(targets),
            None => return ThicknessMap::default(),
        },
    };
    let (vn, fnrm) = normals(mesh);
    let fan = |v: u32, t: u32| mesh.triangles[t as usize].contains(&v);
    let cast = |site: SampleSite, surface: Point3<f64>, n: Vector3<f64>| {
        let none = Sample {
            site,
            surface,
            thickness: f64::INFINITY,
            medial: surface,
        };
        let Some(tri) = &tri else {
            return none;
        };
        if n == Vector3::zeros() || !wanted(&surface) {
            return none;
        }
        let mut from = surface - n * eps;
        let mut travelled = 0.0;
        let mut t = f64::INFINITY;
        for _ in 0..=MAX_RESTARTS {
            let ray = Ray::new(from, -n);
            let Some((time_of_impact, face)) = tri.cast_to_back_face(&ray, max_ray - travelled)
            else {
                break;
            };
            travelled += time_of_impact;
            match site {
                SampleSite::Vertex(v) if face != u32::MAX && fan(v, face) => {
                    travelled += eps;
                    from = ray.point_at(time_of_impact + eps);
                }
                _ => {
                    t = travelled + eps;
                    break;
                }
            }
        }
        if !t.is_finite() {
            return none;
        }
        Sample {
            site,
            surface,
            thickness: t,
            medial: surface - n * (0.5 * t),
        }
    };
    let vertices = (0..mesh.positions.len())
        .into_par_iter()
        .map(|i| cast(SampleSite::Vertex(i as u32), mesh.positions[i], vn[i]))
        .collect();
    let faces = (0..mesh.triangles.len())
        .into_par_iter()
        .map(|i| {
            let [a, b, c] = mesh.triangles[i].map(|v| mesh.positions[v as usize].coords);
            cast(
                SampleSite::Face(i as u32),
                Point3::from((a + b + c) / 3.0),
                fnrm[i],
            )
        })
        .collect();
    let interior = (0..mesh.triangles.len())
        .into_par_iter()
        .map(|i| {
            let p = mesh.triangles[i].map(|v| mesh.positions[v as usize]);
            let k = subdivision(&p, spacing);
            if k < 2 {
                return Vec::new();
            }
            sub_triangles(&p, k)
                .into_iter()
                .map(|corners| {
                    let c = Point3::from(
                        (corners[0].coords + corners[1].coords + corners[2].coords) / 3.0,
                    );
                    Interior {
                        sample: cast(SampleSite::Face(i as u32), c, fnrm[i]),
                        corners,
                    }
                })
                .collect()
        })
        .collect();
    ThicknessMap {
        vertices,
        faces,
        interior,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{box_mesh, cylinder};

    #[test]
    fn a_slab_measures_its_thickness_at_every_face() {
        let m = box_mesh([0.0, 0.0, 0.0], [20.0, 10.0, 0.3]);
        let map = thickness_map(&m, f64::INFINITY);
        for s in &map.faces {
            // Faces on the big sides see 0.3; on the rims they see the width or length.
            assert!(s.thickness.is_finite());
            assert!(s.thickness > 0.3 - 1e-6, "{s:?}");
        }
        let w = summarise(&map, 1.0);
        assert!((w.min_mm.unwrap() - 0.3).abs() < 1e-6, "{w:?}");
        // The four big-face triangles are thin, and every corner vertex too.
        assert!(w.below >= 4 + 8, "{w:?}");
        assert!(!w.passes());
        let medial_z: Vec<f64> = map
            .faces
            .iter()
            .filter(|s| s.thickness < 1.0)
            .map(|s| s.medial.z)
            .collect();
        for z in medial_z {
            assert!(
                (z - 0.15).abs() < 1e-6,
                "medial point off the mid-plane: {z}"
            );
        }
    }

    #[test]
    fn a_cube_is_as_thick_as_its_side() {
        let m = box_mesh([0.0; 3], [2.0; 3]);
        let w = measure_wall_thickness(&m, 1.0);
        assert!((w.min_mm.unwrap() - 2.0).abs() < 1e-6, "{w:?}");
        assert!(w.passes());
        // Edges of 2 and 2.83 are cut in 3 at a spacing of 1: 9 interior samples each.
        assert_eq!(w.samples, 8 + 12 + 12 * 9);
        let w = summarise(&thickness_map(&m, f64::INFINITY), 1.0);
        assert_eq!(w.samples, 8 + 12);
    }

    #[test]
    fn a_rod_measures_twice_its_apothem_with_medial_points_on_the_axis() {
        let m = cylinder(0.2, 0.0, 20.0, 16);
        let map = thickness_map(&m, f64::INFINITY);
        let apothem = 0.2 * (std::f64::consts::PI / 16.0).cos();
        let w = summarise(&map, 1.0);
        assert!((w.min_mm.unwrap() - 2.0 * apothem).abs() < 1e-6, "{w:?}");
        for s in map.samples().filter(|s| s.thickness < 1.0) {
            // Triangle centroids sit off the middle of their side: near the axis, not on it.
            assert!(s.medial.x.hypot(s.medial.y) < 0.1 * 0.2, "{s:?}");
        }
    }
}
