//! Closed, outward test meshes with known measures, shared by the unit tests of every stage
//! (tests only).

use crate::mesh::Mesh;
use nalgebra::Point3;

/// An axis-aligned box from `lo` to `hi`, outward, 8 vertices and 12 triangles.
pub(crate) fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let p = |i: usize| {
        Point3::new(
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        )
    };
    let quads = [
        [0, 2, 3, 1], // z = lo
        [4, 5, 7, 6], // z = hi
        [0, 1, 5, 4], // y = lo
        [2, 6, 7, 3], // y = hi
        [0, 4, 6, 2], // x = lo
        [1, 3, 7, 5], // x = hi
    ];
    Mesh {
        positions: (0..8).map(p).collect(),
        triangles: quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect(),
        colors: None,
    }
}

/// A latitude-longitude sphere of `rings` bands and `segments` meridians, outward.
pub(crate) fn uv_sphere(centre: [f64; 3], radius: f64, rings: usize, segments: usize) -> Mesh {
    use std::f64::consts::PI;
    let c = Point3::from(centre);
    let mut positions = vec![c + nalgebra::Vector3::z() * radius];
    for i in 1..rings {
        let th = PI * i as f64 / rings as f64;
        for j in 0..segments {
            let ph = 2.0 * PI * j as f64 / segments as f64;
            positions.push(
                c + nalgebra::Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos())
                    * radius,
            );
        }
    }
    positions.push(c - nalgebra::Vector3::z() * radius);
    let south = positions.len() as u32 - 1;
    let ring = |i: usize, j: usize| (1 + (i - 1) * segments + j % segments) as u32;
    let mut triangles = Vec::new();
    for j in 0..segments {
        triangles.push([0, ring(1, j), ring(1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c2, d) = (
                ring(i, j),
                ring(i, j + 1),
                ring(i + 1, j),
                ring(i + 1, j + 1),
            );
            triangles.push([a, c2, d]);
            triangles.push([a, d, b]);
        }
    }
    for j in 0..segments {
        triangles.push([south, ring(rings - 1, j + 1), ring(rings - 1, j)]);
    }
    Mesh {
        positions,
        triangles,
        colors: None,
    }
}

/// A closed cylinder along z from `z0` to `z1` of `radius`, with `segments` sides, outward.
pub(crate) fn cylinder(radius: f64, z0: f64, z1: f64, segments: usize) -> Mesh {
    use std::f64::consts::PI;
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
        colors: None,
    }
}

/// The unit corner tetrahedron (volume 1/6), outward.
pub(crate) fn tetra() -> Mesh {
    Mesh {
        positions: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
        colors: None,
    }
}
