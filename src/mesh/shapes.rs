//! Small closed shapes from closed forms, each a closed, outward, edge-manifold mesh with
//! shared vertices: fixtures for the tests of every stage (unit, integration, property
//! tests and benches share this one library), and simple solids for callers (a strut, a
//! marker ball). Their measures are known in closed form, so tests check against those.
//!
//! - [`cuboid`]: `[0,a] x [0,b] x [0,c]`, corner `i` at `(a*(i&1), b*(i>>1&1), c*(i>>2&1))`,
//!   triangles in a fixed order (bottom, top, front, back, left, right; two each), so tests
//!   may name facets by index; [`box_mesh`] is the same between two corners.
//! - [`coloured_cube`]: the cube, red at the bottom (z = 0) and blue at the top, linear.
//! - [`tetra`]: the unit corner tetrahedron (volume 1/6).
//! - [`uv_sphere`] and [`capsule`]: latitude-longitude tessellations (poles as single
//!   vertices), low-poly enough for property tests.
//! - [`cylinder`]: a closed cylinder along z (a rod).
//! - [`quad_grid_triangles`]: the two triangles a quad of a grid of vertices (the benches'
//!   tubes and spheres).

use std::f64::consts::PI;

use super::Mesh;
use nalgebra::{Point3, Rotation3, Vector3};

/// Axis-aligned box `[0,a] x [0,b] x [0,c]`: 8 shared corners, 12 outward triangles.
pub fn cuboid(a: f64, b: f64, c: f64) -> Mesh {
    box_mesh([0.0; 3], [a, b, c])
}

/// Axis-aligned box between corners `lo` and `hi`, laid out as [`cuboid`].
pub fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let positions = (0..8)
        .map(|i| {
            Point3::new(
                if i & 1 == 0 { lo[0] } else { hi[0] },
                if (i >> 1) & 1 == 0 { lo[1] } else { hi[1] },
                if (i >> 2) & 1 == 0 { lo[2] } else { hi[2] },
            )
        })
        .collect();
    let triangles = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    Mesh {
        positions,
        triangles,
        colours: None,
    }
}

/// The cube of side `side` at the origin, red (linear) at the bottom four corners and blue at
/// the top four.
pub fn coloured_cube(side: f64) -> Mesh {
    let mut m = cuboid(side, side, side);
    m.colours = Some(
        (0..8)
            .map(|i| {
                if i < 4 {
                    [1.0, 0.0, 0.0, 1.0]
                } else {
                    [0.0, 0.0, 1.0, 1.0]
                }
            })
            .collect(),
    );
    m
}

/// The tetrahedron with corners at the origin and the three unit points, outward.
pub fn tetra() -> Mesh {
    Mesh {
        positions: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        colours: None,
    }
}

/// A sphere of radius `r` about `centre`: `rings` latitude bands (>= 2), `segments`
/// longitudes (>= 3); `2 + (rings - 1) * segments` vertices, `2 * (rings - 1) * segments`
/// triangles.
pub fn uv_sphere(centre: [f64; 3], r: f64, rings: usize, segments: usize) -> Mesh {
    let c = Point3::from(centre);
    capsule_between(c, c, r, rings, segments)
}

/// A capsule of radius `r` around the segment `a`-`b`: two hemispheres of `rings / 2`
/// bands each (so `rings` even, >= 2) joined by a cylinder, `segments` longitudes.
pub fn capsule(a: [f64; 3], b: [f64; 3], r: f64, rings: usize, segments: usize) -> Mesh {
    capsule_between(Point3::from(a), Point3::from(b), r, rings, segments)
}

fn capsule_between(a: Point3<f64>, b: Point3<f64>, r: f64, rings: usize, segments: usize) -> Mesh {
    assert!(rings >= 2 && segments >= 3);
    let axis = b - a;
    // Local frame: z along the axis (any frame for a sphere).
    let rot = match axis.try_normalize(1e-300) {
        Some(z) => Rotation3::rotation_between(&Vector3::z(), &z)
            .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::x_axis(), PI)),
        None => Rotation3::identity(),
    };
    // Latitude rows from the top pole (theta = 0) down; the upper half sits on b, the lower
    // on a (a sphere when a == b).
    let mut positions = vec![b + rot * Vector3::z() * r];
    for i in 1..rings {
        let th = PI * i as f64 / rings as f64;
        let base = if 2 * i <= rings { b } else { a };
        for j in 0..segments {
            let ph = 2.0 * PI * j as f64 / segments as f64;
            let local = Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * r;
            positions.push(base + rot * local);
        }
    }
    positions.push(a - rot * Vector3::z() * r);
    // With a capsule of even rings, the equator row belongs to b; add a row on a below it.
    let mut rows: Vec<Vec<u32>> = Vec::new();
    for i in 1..rings {
        rows.push(
            (0..segments)
                .map(|j| (1 + (i - 1) * segments + j) as u32)
                .collect(),
        );
    }
    let south = positions.len() as u32 - 1;
    if a != b && rings % 2 == 0 {
        let equator = rings / 2 - 1;
        let extra: Vec<u32> = rows[equator]
            .iter()
            .map(|&v| {
                positions.push(positions[v as usize] - axis);
                positions.len() as u32 - 1
            })
            .collect();
        rows.insert(equator + 1, extra);
    }
    let mut triangles = Vec::new();
    let (first, last) = (&rows[0], &rows[rows.len() - 1]);
    for j in 0..segments {
        let k = (j + 1) % segments;
        triangles.push([0, first[j], first[k]]);
        triangles.push([south, last[k], last[j]]);
    }
    for w in rows.windows(2) {
        let (up, down) = (&w[0], &w[1]);
        for j in 0..segments {
            let k = (j + 1) % segments;
            triangles.push([up[j], down[j], down[k]]);
            triangles.push([up[j], down[k], up[k]]);
        }
    }
    Mesh {
        positions,
        triangles,
        colours: None,
    }
}

/// A closed cylinder of `radius` along z from `z0` to `z1` with `segments` sides, outward:
/// `2 + 2 * segments` vertices, `4 * segments` triangles.
pub fn cylinder(radius: f64, z0: f64, z1: f64, segments: usize) -> Mesh {
    let mut positions = vec![Point3::new(0.0, 0.0, z0), Point3::new(0.0, 0.0, z1)];
    for j in 0..segments {
        let ph = 2.0 * PI * j as f64 / segments as f64;
        positions.push(Point3::new(radius * ph.cos(), radius * ph.sin(), z0));
        positions.push(Point3::new(radius * ph.cos(), radius * ph.sin(), z1));
    }
    let lo = |j: usize| (2 + 2 * (j % segments)) as u32;
    let hi = |j: usize| (3 + 2 * (j % segments)) as u32;
    let mut triangles = Vec::new();
    for j in 0..segments {
        triangles.push([0, lo(j + 1), lo(j)]);
        triangles.push([1, hi(j), hi(j + 1)]);
        triangles.push([lo(j), lo(j + 1), hi(j + 1)]);
        triangles.push([lo(j), hi(j + 1), hi(j)]);
    }
    Mesh {
        positions,
        triangles,
        colours: None,
    }
}

/// The triangles of a grid of `rows x cols` quads, two a quad in the order `(i, j)`,
/// `(i + 1, j)`, `(i + 1, j + 1)` then `(i, j)`, `(i + 1, j + 1)`, `(i, j + 1)`, quad after
/// quad with `j` fastest. `vertex(i, j)` is the index of the grid vertex in row `i`
/// (`0..=rows`) and column `j` (`0..=cols`); a `vertex` that wraps `i` or `j` round closes the
/// grid into a tube (the benches' knot tube and UV sphere are made so).
pub fn quad_grid_triangles(
    rows: u32,
    cols: u32,
    vertex: impl Fn(u32, u32) -> u32,
) -> Vec<[u32; 3]> {
    let mut triangles = Vec::with_capacity(2 * rows as usize * cols as usize);
    for i in 0..rows {
        for j in 0..cols {
            triangles.push([vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)]);
            triangles.push([vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)]);
        }
    }
    triangles
}

#[cfg(test)]
mod tests {
    use super::quad_grid_triangles;

    #[test]
    fn quad_grid_two_triangles_a_quad_in_order() {
        // A 1 x 2 grid of quads: vertices 0 1 2 in row 0, 3 4 5 in row 1.
        let t = quad_grid_triangles(1, 2, |i, j| i * 3 + j);
        assert_eq!(t, vec![[0, 3, 4], [0, 4, 1], [1, 4, 5], [1, 5, 2]]);
        // Wrapping the columns closes a ring of two quads.
        let ring = quad_grid_triangles(1, 2, |i, j| i * 2 + j % 2);
        assert_eq!(ring, vec![[0, 2, 3], [0, 3, 1], [1, 3, 2], [1, 2, 0]]);
        assert!(quad_grid_triangles(0, 5, |i, j| i + j).is_empty());
    }
}
