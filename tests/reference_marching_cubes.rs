//! The crate's marching cubes against libigl's and scikit-image's on the corpus grids.
//!
//! What is implementation-independent, and checked tightly: one vertex per grid edge whose
//! ends lie on opposite sides of the level, at the linear interpolation along that edge
//! (libigl's vertices, keyed by their edge). What depends on the case table (how each cube's
//! polygon is cut into triangles, how ambiguous faces connect) is checked loosely: volume,
//! area, Euler characteristic on grids without ambiguous cubes.

mod common;

use std::collections::HashMap;

use common::corpus::{self, assert_close, Tol};
use common::facts;
use mosculp::mesh::{marching_cubes, ScalarGrid};
use nalgebra::Point3;

/// The crate clamps the interpolation parameter to [1e-3, 1 - 1e-3] of a cell
/// (`EDGE_EPS` in src/mesh/marching_cubes.rs) so no triangle degenerates; libigl does not.
const EDGE_EPS: f64 = 1e-3;

fn grid_of(c: &corpus::Case) -> (ScalarGrid, f64) {
    let g = corpus::read_grid(c);
    assert!(
        g.spacing[0] == g.spacing[1] && g.spacing[1] == g.spacing[2],
        "{}: ScalarGrid has one spacing",
        c.name
    );
    (
        ScalarGrid {
            origin: Point3::new(g.origin[0], g.origin[1], g.origin[2]),
            spacing: g.spacing[0],
            dims: g.dims,
            values: g.values,
        },
        g.iso,
    )
}

#[test]
fn vertices_lie_where_libigl_puts_them() {
    for c in corpus::cases(Some("grid")) {
        let (grid, iso) = grid_of(&c);
        let s = marching_cubes(&grid, iso);
        let h = grid.spacing;
        // the crate's vertices by grid edge (cube-centre vertices share a source with an
        // edge vertex; the one on the edge is the nearest to libigl's)
        let mut by_edge: HashMap<(usize, usize), Vec<Point3<f64>>> = HashMap::new();
        for (k, src) in s.sources.iter().enumerate() {
            by_edge
                .entry((src.a, src.b))
                .or_default()
                .push(s.mesh.positions[k]);
        }
        let reference = c
            .expected
            .pointer("/libigl/edge_vertices")
            .and_then(|v| v.as_array())
            .expect("edge_vertices");
        assert_eq!(
            by_edge.len() as u64,
            c.u64("/libigl/crossing_edge_count"),
            "{}: one vertex per crossing edge",
            c.name
        );
        for row in reference {
            let r = corpus::f64s_of(row);
            let (a, b) = (r[0] as usize, r[1] as usize);
            let p = Point3::new(r[2], r[3], r[4]);
            let ours = by_edge
                .get(&(a, b))
                .unwrap_or_else(|| panic!("{}: no vertex on edge {a}-{b}", c.name));
            let pa = grid.point_of(a);
            let t = (p - pa).norm() / h;
            // interpolation by another formula: rounding of coordinates (scale of origin +
            // extent); where libigl's parameter is inside the crate's clamp, the crate's
            // vertex is moved by at most EDGE_EPS of a cell
            let extent = grid.origin.coords.abs().max()
                + h * grid.dims[0].max(grid.dims[1]).max(grid.dims[2]) as f64;
            let mut tol = 1e-12 * extent;
            if !(EDGE_EPS..=1.0 - EDGE_EPS).contains(&t) {
                tol += EDGE_EPS * h;
            }
            let best = ours
                .iter()
                .map(|q| (q - p).norm())
                .fold(f64::INFINITY, f64::min);
            assert!(
                best <= tol,
                "{}: vertex on edge {a}-{b} is {best:.3e} from libigl's (tolerance {tol:.3e})",
                c.name
            );
        }
    }
}

#[test]
fn surfaces_are_closed_and_match_the_libraries() {
    for c in corpus::cases(Some("grid")) {
        let (grid, iso) = grid_of(&c);
        let s = marching_cubes(&grid, iso);
        let name = &c.name;
        facts::assert_solid(&s.mesh, name);
        assert!(s.mesh.is_watertight() && s.mesh.non_manifold_vertices().is_empty());
        let igl_volume = c.f64("/libigl/volume");
        let sk_volume = c.f64("/skimage/volume");
        let v = s.mesh.signed_volume();
        let bound = triangulation_bound(&grid, &s);
        eprintln!(
            "{name}: volume {v:.12} libigl {igl_volume:.12} scikit-image {sk_volume:.12}; \
             |diff| {:.2e} <= bound {bound:.2e}?",
            (v - igl_volume).abs()
        );
        if name == "noise_ambiguous" {
            // ambiguous cubes connect differently in each implementation (libigl's table
            // leaves them unresolved, scikit-image adds centre vertices): only the vertices
            // above are comparable
            continue;
        }
        assert_eq!(
            s.mesh.euler_characteristic(),
            c.i64("/libigl/euler_characteristic"),
            "{name}: Euler characteristic"
        );
        assert!(
            (v - igl_volume).abs() <= bound + 1e-12 * igl_volume,
            "{name}: volume {v} vs libigl {igl_volume}: |diff| {:.3e} > {bound:.3e}, the sum \
             over cubes of the convex hull volume of the cube's surface vertices",
            (v - igl_volume).abs()
        );
        assert_close(
            &format!("{name}: area"),
            s.mesh.area(),
            c.f64("/libigl/area"),
            MC_AREA,
        );
        if let Some(exact) = c.get("/analytic_volume").and_then(|v| v.as_f64()) {
            if name == "single_vertex" {
                // an octahedron with vertices at the cell midpoints: exact
                assert_close(&format!("{name}: octahedron"), v, exact, corpus::EXACT);
            }
        }
    }
}

/// An upper bound on how far the enclosed volume can move when only the triangulation inside
/// each cube changes: the two surfaces share every vertex, and inside a cube both patches lie
/// in the convex hull of the vertices on that cube's edges (with the same traces on the
/// cube's faces, as here where no face is ambiguous), so the region enclosed by one and not
/// the other lies in those hulls. For a cube cut by one skew quad the bound is exactly the
/// volume between its two triangulations.
fn triangulation_bound(grid: &ScalarGrid, s: &mosculp::mesh::IsoSurface) -> f64 {
    let [nx, ny, _] = grid.dims;
    let mut cubes: HashMap<[usize; 3], Vec<Point3<f64>>> = HashMap::new();
    for (k, src) in s.sources.iter().enumerate() {
        let [i, j, l] = grid.coords(src.a);
        let d = src.b - src.a;
        let axis = if d == 1 {
            0
        } else if d == nx {
            1
        } else {
            assert_eq!(d, nx * ny, "an edge joins neighbouring samples");
            2
        };
        // the four cubes around the edge: offsets 0 or -1 on the two other axes
        for o1 in 0..2usize {
            for o2 in 0..2usize {
                let mut c = [i, j, l];
                let (a1, a2) = ((axis + 1) % 3, (axis + 2) % 3);
                if c[a1] < o1 || c[a2] < o2 {
                    continue;
                }
                c[a1] -= o1;
                c[a2] -= o2;
                cubes.entry(c).or_default().push(s.mesh.positions[k]);
            }
        }
    }
    cubes
        .values()
        .filter(|pts| pts.len() >= 4)
        .map(
            |pts| match parry3d_f64::transformation::try_convex_hull(pts) {
                Ok((v, t)) => facts::signed_volume(&mosculp::mesh::Mesh::new(v, t)).abs(),
                Err(_) => 0.0, // coplanar: both triangulations lie in one plane
            },
        )
        .sum()
}

/// Areas: the same freedom moves the area by second-order amounts; libigl and scikit-image
/// differ by up to 1.2e-5 relative here (the crate likewise), so 1e-4.
const MC_AREA: Tol = Tol {
    rel: 1e-4,
    abs: 0.0,
    why: "same vertices, different triangulation of each cube's polygon",
};
