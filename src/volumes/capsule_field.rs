//! Solids as unions of capsules (segments with a radius), sampled as a signed distance on a
//! grid and meshed by [`marching_cubes`]: the spatial volumes
//! (eq. 4 with trajectories taken as segments), the centre-trajectory tubes and the stick
//! figures all come from here, so they are closed, edge-manifold and outward by
//! construction.
//!
//! # The field
//!
//! `f(p) = min_c (dist(p, segment_c) - radius_c)`, negative inside. It is evaluated only in
//! a band: each capsule writes the samples of its bounding box grown by one grid spacing, so
//! a sample keeps its exact value wherever `f <= spacing`, and every other sample holds
//! `spacing` (outside). Marching cubes only interpolates along edges with one end inside
//! (`f < 0`); the other end is one spacing away, so `f < spacing` there too and both ends are
//! exact: the surface is that of the full field. Work is split over z slices with rayon.

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::mesh::{marching_cubes, Aabb, Mesh, ScalarGrid};
use crate::units::is_positive_finite;

use super::VolumeError;

/// Most samples a grid may have (64 Mi, 512 MiB of `f64`).
pub const MAX_GRID_SAMPLES: usize = 1 << 26;

/// A segment with a radius (a sphere when `a == b`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// One end.
    pub a: Point3<f64>,
    /// The other end.
    pub b: Point3<f64>,
    /// Radius (metres, > 0).
    pub radius: f64,
}

impl Capsule {
    /// A capsule from its ends and radius.
    pub fn new(a: Point3<f64>, b: Point3<f64>, radius: f64) -> Self {
        Capsule { a, b, radius }
    }
}

/// Distance from `p` to the segment `a b` (to `a` when the segment is a point).
#[inline]
pub fn segment_distance(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let ab = b - a;
    let ap = p - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        (ap.dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (ap - t * ab).norm()
}

/// Distance from `p` to the nearest segment of a polyline (a single point counts as one
/// degenerate segment); `INFINITY` when empty.
pub fn polyline_distance(p: &Point3<f64>, line: &[Point3<f64>]) -> f64 {
    match line.len() {
        0 => f64::INFINITY,
        1 => (p - line[0]).norm(),
        _ => line
            .windows(2)
            .map(|w| segment_distance(p, &w[0], &w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

/// The capsules of a polyline: one per pair of consecutive points (one sphere for a single
/// point). Consecutive repeats are kept: they make spheres, which change nothing.
pub fn polyline_capsules(line: &[Point3<f64>], radius: f64, out: &mut Vec<Capsule>) {
    match line.len() {
        0 => {}
        1 => out.push(Capsule::new(line[0], line[0], radius)),
        _ => out.extend(line.windows(2).map(|w| Capsule::new(w[0], w[1], radius))),
    }
}

/// The Douglas-Peucker simplification of a polyline: a subsequence of its points, first and
/// last kept, such that every dropped point lies within `tolerance` of the segment that
/// replaces it. Both polylines are then within `tolerance` of each other everywhere
/// (Hausdorff distance), so the distance to either differs by at most `tolerance`.
pub fn simplify_polyline(line: &[Point3<f64>], tolerance: f64) -> Vec<Point3<f64>> {
    let n = line.len();
    if n < 3 || tolerance.is_nan() || tolerance <= 0.0 {
        return line.to_vec();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (mut far, mut worst) = (a, -1.0);
        for i in a + 1..b {
            let d = segment_distance(&line[i], &line[a], &line[b]);
            if d > worst {
                worst = d;
                far = i;
            }
        }
        if worst > tolerance {
            keep[far] = true;
            stack.push((a, far));
            stack.push((far, b));
        }
    }
    line.iter()
        .zip(&keep)
        .filter_map(|(p, &k)| k.then_some(*p))
        .collect()
}

/// Samples the capsule-union field (see the [module docs](self)) on a grid of the given
/// spacing covering all capsules with two spare cells on every side.
///
/// # Errors
/// [`VolumeError::GridTooLarge`] when the grid would exceed [`MAX_GRID_SAMPLES`];
/// [`VolumeError::BadOption`] for a non-positive spacing or radius.
pub fn capsule_field(
    capsules: &[Capsule],
    spacing: f64,
    what: &str,
) -> Result<ScalarGrid, VolumeError> {
    if !is_positive_finite(spacing) {
        return Err(VolumeError::BadOption {
            name: "voxel",
            value: spacing.to_string(),
            message: "a voxel size above 0 m is needed".into(),
        });
    }
    if let Some(c) = capsules.iter().find(|c| !is_positive_finite(c.radius)) {
        return Err(VolumeError::BadOption {
            name: "radius",
            value: c.radius.to_string(),
            message: "a radius above 0 m is needed".into(),
        });
    }
    let Some(bounds) = capsules
        .iter()
        .map(|c| capsule_box(c, 0.0))
        .reduce(|a, b| a.union(&b))
    else {
        return Ok(ScalarGrid::new(
            Point3::origin(),
            spacing,
            [0, 0, 0],
            spacing,
        ));
    };
    let mut dims = [0usize; 3];
    let size = bounds.size();
    for k in 0..3 {
        let cells = (size[k] / spacing).ceil();
        if !(cells.is_finite() && cells < 1e7) {
            return Err(too_large(what, [usize::MAX; 3]));
        }
        dims[k] = cells as usize + 5;
    }
    if dims
        .iter()
        .try_fold(1usize, |acc, &d| acc.checked_mul(d))
        .is_none_or(|n| n > MAX_GRID_SAMPLES)
    {
        return Err(too_large(what, dims));
    }
    let mut grid = ScalarGrid::covering(&bounds, spacing, 2);
    grid.values.iter_mut().for_each(|v| *v = spacing);
    let [nx, ny, nz] = grid.dims;
    let origin = grid.origin;
    // Capsules by the z range (in slices) of their banded boxes.
    let ranges: Vec<(usize, usize, [usize; 4])> = capsules
        .iter()
        .map(|c| {
            let b = capsule_box(c, spacing);
            let lo = |k: usize, n: usize| {
                (((b.min[k] - origin[k]) / spacing).floor().max(0.0) as usize).min(n - 1)
            };
            let hi = |k: usize, n: usize| {
                (((b.max[k] - origin[k]) / spacing).ceil().max(0.0) as usize).min(n - 1)
            };
            (
                lo(2, nz),
                hi(2, nz),
                [lo(0, nx), hi(0, nx), lo(1, ny), hi(1, ny)],
            )
        })
        .collect();
    // Per capsule: a, b - a, 1 / |b - a|^2 (0 for a sphere).
    let pre: Vec<(Vector3<f64>, Vector3<f64>, f64)> = capsules
        .iter()
        .map(|c| {
            let ab = c.b - c.a;
            let l2 = ab.norm_squared();
            (c.a.coords, ab, if l2 > 0.0 { 1.0 / l2 } else { 0.0 })
        })
        .collect();
    grid.values
        .par_chunks_mut(nx * ny)
        .enumerate()
        .for_each(|(k, slice)| {
            let z = origin.z + spacing * k as f64;
            for ((c, &(z0, z1, [x0, x1, y0, y1])), &(a, ab, inv)) in
                capsules.iter().zip(&ranges).zip(&pre)
            {
                if k < z0 || k > z1 {
                    continue;
                }
                for j in y0..=y1 {
                    let y = origin.y + spacing * j as f64;
                    let row = &mut slice[nx * j..nx * (j + 1)];
                    for (i, v) in row.iter_mut().enumerate().take(x1 + 1).skip(x0) {
                        let ap = Vector3::new(origin.x + spacing * i as f64, y, z) - a;
                        let t = (ap.dot(&ab) * inv).clamp(0.0, 1.0);
                        let d2 = (ap - t * ab).norm_squared();
                        // Only take the root where it can improve the sample.
                        let reach = *v + c.radius;
                        if reach > 0.0 && d2 < reach * reach {
                            *v = d2.sqrt() - c.radius;
                        }
                    }
                }
            }
        });
    Ok(grid)
}

fn too_large(what: &str, dims: [usize; 3]) -> VolumeError {
    VolumeError::GridTooLarge {
        what: what.to_string(),
        nx: dims[0],
        ny: dims[1],
        nz: dims[2],
        limit: MAX_GRID_SAMPLES,
    }
}

/// Bounding box of a capsule grown by `band`.
fn capsule_box(c: &Capsule, band: f64) -> Aabb {
    let r = Vector3::repeat(c.radius + band);
    let mut b = Aabb::new(c.a, c.a);
    b.include(&c.b);
    Aabb::new(b.min - r, b.max + r)
}

/// The closed surface of a capsule union: [`capsule_field`] then marching cubes at 0.
///
/// # Errors
/// As [`capsule_field`].
pub fn capsule_solid(capsules: &[Capsule], spacing: f64, what: &str) -> Result<Mesh, VolumeError> {
    let grid = capsule_field(capsules, spacing, what)?;
    Ok(marching_cubes(&grid, 0.0).mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn segment_distance_closed_forms() {
        let a = Point3::new(0.0, 0.0, 0.0);
        let b = Point3::new(2.0, 0.0, 0.0);
        assert_eq!(segment_distance(&Point3::new(1.0, 3.0, 4.0), &a, &b), 5.0);
        assert_eq!(segment_distance(&Point3::new(-3.0, 4.0, 0.0), &a, &b), 5.0);
        assert_eq!(segment_distance(&Point3::new(5.0, 0.0, 4.0), &a, &b), 5.0);
        assert_eq!(segment_distance(&Point3::new(0.0, 0.0, 1.0), &a, &a), 1.0);
    }

    #[test]
    fn simplification_stays_within_tolerance() {
        let line: Vec<Point3<f64>> = (0..400)
            .map(|i| {
                let t = i as f64 * 0.01;
                Point3::new(t.cos(), (2.0 * t).sin() * 0.5, 0.001 * (37.0 * t).sin())
            })
            .collect();
        let tol = 0.002;
        let s = simplify_polyline(&line, tol);
        assert!(s.len() < line.len() / 4, "{}", s.len());
        assert_eq!((s[0], *s.last().unwrap()), (line[0], line[399]));
        // Both ways, at the points and at segment midpoints.
        for w in line.windows(2) {
            let mid = Point3::from((w[0].coords + w[1].coords) * 0.5);
            for p in [w[0], mid] {
                assert!(polyline_distance(&p, &s) <= tol + 1e-12);
            }
        }
        for w in s.windows(2) {
            for k in 0..=10 {
                let p = w[0] + (w[1] - w[0]) * (k as f64 / 10.0);
                assert!(polyline_distance(&p, &line) <= tol + 1e-12);
            }
        }
        assert_eq!(simplify_polyline(&line[..2], tol), line[..2].to_vec());
    }

    #[test]
    fn banded_field_is_exact_near_the_surface() {
        let caps = [
            Capsule::new(Point3::new(0.0, 0.0, 0.0), Point3::new(0.5, 0.2, 0.1), 0.1),
            Capsule::new(Point3::new(0.5, 0.2, 0.1), Point3::new(0.5, 0.6, 0.4), 0.07),
        ];
        let h = 0.02;
        let g = capsule_field(&caps, h, "test").unwrap();
        for (idx, v) in g.values.iter().enumerate() {
            let p = g.point_of(idx);
            let exact = caps
                .iter()
                .map(|c| segment_distance(&p, &c.a, &c.b) - c.radius)
                .fold(f64::INFINITY, f64::min);
            if exact <= h {
                assert!((v - exact).abs() < 1e-12, "{p} {v} {exact}");
            } else {
                assert_eq!(*v, h);
            }
        }
    }

    #[test]
    fn capsule_volume_matches_closed_form() {
        let (r, l) = (0.1, 0.6);
        let c = [Capsule::new(
            Point3::new(0.1, -0.2, 0.3),
            Point3::new(0.1 + l, -0.2, 0.3),
            r,
        )];
        let m = capsule_solid(&c, 0.01, "capsule").unwrap();
        assert!(m.is_watertight() && m.is_edge_manifold() && m.is_outward());
        let exact = PI * r * r * l + 4.0 / 3.0 * PI * r.powi(3);
        let v = m.signed_volume();
        assert!((v - exact).abs() / exact < 0.02, "{v} vs {exact}");
    }

    #[test]
    fn refuses_huge_grids_and_bad_sizes() {
        let c = [Capsule::new(
            Point3::origin(),
            Point3::new(100.0, 100.0, 100.0),
            0.1,
        )];
        assert!(matches!(
            capsule_field(&c, 0.001, "huge"),
            Err(VolumeError::GridTooLarge { .. })
        ));
        assert!(capsule_field(&c, 0.0, "zero").is_err());
        let bad = [Capsule::new(Point3::origin(), Point3::origin(), -1.0)];
        assert!(capsule_field(&bad, 0.1, "neg").is_err());
        assert!(capsule_field(&[], 0.1, "empty").unwrap().is_empty());
    }
}
