//! Orienting a solid for printing and placing it on the tray.
//!
//! The tray frame: origin at a corner of the tray, +x along its width, +y along its depth,
//! +z up; the build volume is `[0, tray_x] x [0, tray_y] x [0, tray_z]` (mm). A placed solid
//! rests on the tray (`min z = 0`) and is centred on it in x and y.

use super::manifold_io::{bounds, to_mesh, transform};
use crate::mesh::Mesh;
use manifold_rust::manifold::Manifold;
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use serde::{Deserialize, Serialize};

/// How to turn the solid before placing it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Orient {
    /// Keep the sculpture's own up (+z) (default: the artwork's up is part of the work).
    #[default]
    AsIs,
    /// Rest the solid on the largest flat face of its convex hull (most contact with the
    /// tray; steadiest on FDM beds).
    LargestBase,
    /// Choose, among the hull's larger faces and the six axis directions, the one that leaves
    /// the least downward-facing area steeper than 45 degrees (least support material).
    LeastSupport,
}

/// Overhangs steeper than this from vertical need support (45 degrees).
const OVERHANG_COS: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Candidate "down" directions: the normals of the convex hull's faces, grouped by
/// direction (within about 1 degree) and weighted by area, largest first.
fn hull_faces(solid: &Manifold) -> Vec<(Vector3<f64>, f64)> {
    let hull = to_mesh(&solid.convex_hull());
    let mut groups: Vec<(Vector3<f64>, f64)> = Vec::new();
    for t in &hull.triangles {
        let [a, b, c] = t.map(|i| hull.positions[i as usize]);
        let n = (b - a).cross(&(c - a));
        let area = 0.5 * n.norm();
        let Some(n) = n.try_normalize(1e-300) else {
            continue;
        };
        match groups.iter_mut().find(|(g, _)| g.dot(&n) > 0.99985) {
            Some(g) => g.1 += area,
            None => groups.push((n, area)),
        }
    }
    groups.sort_by(|a, b| b.1.total_cmp(&a.1));
    groups
}

/// The rotation that turns direction `down` to -z.
fn rotation_to_floor(down: &Vector3<f64>) -> Rotation3<f64> {
    let target = -Vector3::z();
    Rotation3::rotation_between(down, &target).unwrap_or_else(|| {
        // `down` is +z: turn half a turn about x.
        Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::x()), std::f64::consts::PI)
    })
}

/// Area (mesh units squared) of the surface that faces down more steeply than 45 degrees once
/// `down` points to the floor, except what lies within `floor_band` of the lowest point (it
/// rests on the tray).
fn support_area(mesh: &Mesh, down: &Vector3<f64>, floor_band: f64) -> f64 {
    let low = mesh
        .positions
        .iter()
        .map(|p| p.coords.dot(down))
        .fold(f64::NEG_INFINITY, f64::max);
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            let n = (b - a).cross(&(c - a));
            let area = 0.5 * n.norm();
            let Some(n) = n.try_normalize(1e-300) else {
                return 0.0;
            };
            let depth = ((a.coords + b.coords + c.coords) / 3.0).dot(down);
            if n.dot(down) > OVERHANG_COS && low - depth > floor_band {
                area
            } else {
                0.0
            }
        })
        .sum()
}

/// The rotation that `orient` asks for (identity for `AsIs`).
pub(crate) fn orientation(solid: &Manifold, orient: Orient, floor_band: f64) -> Rotation3<f64> {
    match orient {
        Orient::AsIs => Rotation3::identity(),
        Orient::LargestBase => hull_faces(solid)
            .first()
            .map_or_else(Rotation3::identity, |(n, _)| rotation_to_floor(n)),
        Orient::LeastSupport => {
            let mesh = to_mesh(solid);
            let mut candidates: Vec<Vector3<f64>> = vec![-Vector3::z()];
            candidates.extend(hull_faces(solid).into_iter().take(24).map(|(n, _)| n));
            candidates.extend([
                Vector3::z(),
                Vector3::x(),
                -Vector3::x(),
                Vector3::y(),
                -Vector3::y(),
            ]);
            let mut best = (f64::INFINITY, -Vector3::z());
            for d in candidates {
                let a = support_area(&mesh, &d, floor_band);
                // Strictly less: ties keep the earlier candidate (as is first).
                if a < best.0 * (1.0 - 1e-9) {
                    best = (a, d);
                }
            }
            rotation_to_floor(&best.1)
        }
    }
}

/// Rotates `solid` by `rot`, then translates it to rest on the tray (`min z = 0`) centred in x
/// and y on a tray of `tray` mm. Returns the moved solid and its size.
pub(crate) fn place(
    solid: &Manifold,
    rot: &Matrix3<f64>,
    tray: &Vector3<f64>,
) -> (Manifold, Vector3<f64>) {
    let turned = transform(solid, rot, &Vector3::zeros());
    let Some(b) = bounds(&turned) else {
        return (turned, Vector3::zeros());
    };
    let centre = b.center();
    let shift = Vector3::new(0.5 * tray.x - centre.x, 0.5 * tray.y - centre.y, -b.min.z);
    (transform(&turned, &Matrix3::identity(), &shift), b.size())
}

/// Whether a box of `size` fits in `tray`, possibly turned a quarter about z; returns the
/// quarter turn needed (`false`: as is) or `None`. A side may exceed the tray by
/// [`FIT_TOLERANCE`] of it: a size scaled to fill the tray exactly lands a rounding step
/// either side of it.
pub(crate) fn fits(size: &Vector3<f64>, tray: &Vector3<f64>) -> Option<bool> {
    let within = |s: f64, t: f64| s <= t * (1.0 + FIT_TOLERANCE);
    if !within(size.z, tray.z) {
        return None;
    }
    if within(size.x, tray.x) && within(size.y, tray.y) {
        Some(false)
    } else if within(size.y, tray.x) && within(size.x, tray.y) {
        Some(true)
    } else {
        None
    }
}

/// Relative slack of [`fits`] (1e-9: a nanometre on a metre-wide tray, far below any layer).
pub(crate) const FIT_TOLERANCE: f64 = 1e-9;

/// The largest factor (<= 1) by which `size` must shrink to fit `tray`, allowing a quarter
/// turn about z.
pub(crate) fn shrink_to_fit(size: &Vector3<f64>, tray: &Vector3<f64>) -> f64 {
    let ratio = |s: f64, t: f64| if s > 0.0 { t / s } else { f64::INFINITY };
    let z = ratio(size.z, tray.z);
    let straight = ratio(size.x, tray.x).min(ratio(size.y, tray.y));
    let turned = ratio(size.y, tray.x).min(ratio(size.x, tray.y));
    z.min(straight.max(turned)).min(1.0)
}

/// A quarter turn about z.
pub(crate) fn quarter_turn() -> Matrix3<f64> {
    Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shrink_allows_a_quarter_turn() {
        let tray = Vector3::new(490.0, 390.0, 200.0);
        // 380 wide, 480 deep: fits turned.
        assert_eq!(
            shrink_to_fit(&Vector3::new(380.0, 480.0, 100.0), &tray),
            1.0
        );
        assert_eq!(fits(&Vector3::new(380.0, 480.0, 100.0), &tray), Some(true));
        assert_eq!(fits(&Vector3::new(480.0, 380.0, 100.0), &tray), Some(false));
        // 400 x 480 fits neither way: 390 / 400 turned.
        let k = shrink_to_fit(&Vector3::new(400.0, 480.0, 100.0), &tray);
        assert!((k - 390.0 / 400.0).abs() < 1e-12, "{k}");
        // 300 tall: shrink by 200/300.
        let k = shrink_to_fit(&Vector3::new(100.0, 100.0, 300.0), &tray);
        assert!((k - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(fits(&Vector3::new(100.0, 100.0, 300.0), &tray), None);
        // 980 x 100: half.
        let k = shrink_to_fit(&Vector3::new(980.0, 100.0, 10.0), &tray);
        assert!((k - 0.5).abs() < 1e-12);
    }

    #[test]
    fn rotation_to_floor_sends_the_direction_down() {
        for d in [
            Vector3::z(),
            -Vector3::z(),
            Vector3::new(1.0, 2.0, 3.0).normalize(),
        ] {
            let r = rotation_to_floor(&d);
            assert!((r * d + Vector3::z()).norm() < 1e-12, "{d:?}");
        }
    }

    fn solid(boxes: &[([f64; 3], [f64; 3])]) -> Manifold {
        use crate::fab::manifold_io::import_strict;
        use crate::mesh::shapes::box_mesh;
        crate::fab::union_parts::union_all(
            boxes
                .iter()
                .map(|(lo, hi)| import_strict(&box_mesh(*lo, *hi), [1.0; 4]))
                .collect(),
        )
    }

    #[test]
    fn largest_base_lies_a_brick_on_its_broadest_face() {
        let brick = solid(&[([0.0; 3], [1.0, 2.0, 3.0])]);
        let r = orientation(&brick, Orient::LargestBase, 1e-3);
        let (placed, size) = place(&brick, r.matrix(), &Vector3::new(100.0, 100.0, 100.0));
        assert!((size.z - 1.0).abs() < 1e-9, "{size:?}");
        assert!(bounds(&placed).unwrap().min.z.abs() < 1e-12);
        assert_eq!(
            orientation(&brick, Orient::AsIs, 1e-3),
            Rotation3::identity()
        );
    }

    #[test]
    fn least_support_turns_a_mushroom_onto_its_cap() {
        // A stem standing on the tray carrying a broad cap: as is, the cap's underside
        // overhangs; upside down nothing does.
        let mushroom = solid(&[
            ([-0.5, -0.5, 0.0], [0.5, 0.5, 4.5]),
            ([-3.0, -3.0, 4.0], [3.0, 3.0, 5.0]),
        ]);
        let m = to_mesh(&mushroom);
        assert!(support_area(&m, &-Vector3::z(), 1e-3) > 34.0);
        assert!(support_area(&m, &Vector3::z(), 1e-3) < 1e-9);
        let r = orientation(&mushroom, Orient::LeastSupport, 1e-3);
        assert!((r * Vector3::z() + Vector3::z()).norm() < 1e-9, "{r:?}");
    }
}
