//! Flat arrows (Oshita et al., sec. 4.4) and their convex hulls (sec. 4.5).
//!
//! A flat arrow shows a full 3D orientation: it points along the part's forward axis and
//! lies in the plane of the forward and left axes, so its tilt shows the roll about the
//! forward axis (up to 180 degrees, as in the paper). It is a kite with four corners: the
//! tip `0.7 L` ahead of the point, the tail `0.3 L` behind, and two wings `W / 2` to either
//! side of the point (`L` length, `W` width). To print, the kite is thickened by `T` along
//! its normal (the part's up axis): the solid arrow is the convex prism of these eight
//! corners.
//!
//! An orientational volume is the convex hull of the eight corners of every take's arrow at
//! one sample of the action, all placed at the centre trajectory's point so that the hull
//! shows the spread of orientation, not of position. Thickened corners keep the hull solid
//! even when all takes agree.

use nalgebra::{Point3, UnitQuaternion, Vector3};
use parry3d_f64::transformation::try_convex_hull;

use crate::mesh::Mesh;

/// Size of a flat arrow (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrowSize {
    /// Tip to tail. Default 0.12 m.
    pub length: f64,
    /// Wing to wing. Default 0.06 m.
    pub width: f64,
    /// Thickness of the printed arrow. Default 0.006 m.
    pub thickness: f64,
}

impl Default for ArrowSize {
    fn default() -> Self {
        ArrowSize {
            length: 0.12,
            width: 0.06,
            thickness: 0.006,
        }
    }
}

/// The eight corners of a thickened flat arrow at `at`, turned by `rotation` from the rest
/// axes `forward` and `up` (unit, perpendicular): first the four kite corners (tip, left
/// wing, tail, right wing) raised by `T / 2` along the turned up axis, then the same four
/// lowered by `T / 2`.
pub fn arrow_corners(
    at: &Point3<f64>,
    rotation: &UnitQuaternion<f64>,
    forward: &Vector3<f64>,
    up: &Vector3<f64>,
    size: &ArrowSize,
) -> [Point3<f64>; 8] {
    let f = rotation * forward;
    let u = rotation * up;
    let left = u.cross(&f);
    let kite = [
        at + 0.7 * size.length * f,
        at + 0.5 * size.width * left,
        at - 0.3 * size.length * f,
        at - 0.5 * size.width * left,
    ];
    let h = 0.5 * size.thickness * u;
    [
        kite[0] + h,
        kite[1] + h,
        kite[2] + h,
        kite[3] + h,
        kite[0] - h,
        kite[1] - h,
        kite[2] - h,
        kite[3] - h,
    ]
}

/// The convex hull of `points` as a closed, outward mesh (parry's quickhull). Points closer
/// than 1e-9 m to an earlier one are dropped first.
///
/// # Errors
/// A message when the points are fewer than four, not finite, or all (nearly) coplanar, or
/// when the hull comes out open.
pub fn convex_hull_mesh(points: &[Point3<f64>]) -> Result<Mesh, String> {
    if points
        .iter()
        .any(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return Err("a corner is not finite".into());
    }
    let mut unique: Vec<Point3<f64>> = Vec::with_capacity(points.len());
    for p in points {
        if !unique.iter().any(|q| (p - q).norm_squared() < 1e-18) {
            unique.push(*p);
        }
    }
    if unique.len() < 4 {
        return Err(format!("{} distinct corners; a hull needs 4", unique.len()));
    }
    let (verts, tris) = try_convex_hull(&unique).map_err(|e| format!("{e:?}"))?;
    let mut mesh = Mesh::new(verts, tris);
    mesh.remove_unreferenced_vertices();
    let topo = mesh.topology();
    if !topo.is_watertight() || !topo.is_edge_manifold() {
        return Err("the hull is not closed".into());
    }
    let v = mesh.signed_volume();
    if v < 0.0 {
        mesh.flip_winding();
    }
    if v.abs() < 1e-15 {
        return Err("the corners are coplanar".into());
    }
    Ok(mesh)
}

/// Whether `p` lies in the convex solid `mesh` (outward, closed), up to `tolerance` metres:
/// on the inner side of, or within `tolerance` of, the plane of every triangle.
pub fn convex_contains(mesh: &Mesh, p: &Point3<f64>, tolerance: f64) -> bool {
    (0..mesh.triangle_count()).all(|t| {
        let Some([a, b, c]) = mesh.triangle_points(t) else {
            return true;
        };
        match (b - a).cross(&(c - a)).try_normalize(1e-300) {
            Some(n) => n.dot(&(p - a)) <= tolerance,
            None => true,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::winding_number;

    #[test]
    fn arrow_at_rest_points_forward_and_lies_flat() {
        let s = ArrowSize::default();
        let c = arrow_corners(
            &Point3::new(1.0, 2.0, 3.0),
            &UnitQuaternion::identity(),
            &Vector3::x(),
            &Vector3::z(),
            &s,
        );
        assert!(
            (c[0] - Point3::new(1.0 + 0.7 * s.length, 2.0, 3.0 + s.thickness / 2.0)).norm() < 1e-12
        );
        // Left wing is +y for forward +x and up +z.
        assert!(c[1].y > 2.0 && c[3].y < 2.0);
        assert!((c[4].z - (3.0 - s.thickness / 2.0)).abs() < 1e-12);
    }

    #[test]
    fn arrow_prism_volume_is_kite_area_times_thickness() {
        let s = ArrowSize::default();
        let r = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.1);
        let c = arrow_corners(&Point3::origin(), &r, &Vector3::x(), &Vector3::z(), &s);
        let m = convex_hull_mesh(&c).unwrap();
        assert!(m.is_watertight() && m.is_outward());
        let kite = 0.5 * s.length * s.width;
        assert!((m.signed_volume() - kite * s.thickness).abs() < 1e-12);
    }

    #[test]
    fn hull_contains_its_points_and_rejects_flat_input() {
        let pts: Vec<Point3<f64>> = (0..40)
            .map(|i| {
                let t = i as f64 * 0.37;
                Point3::new(t.sin(), (2.0 * t).cos(), (3.1 * t).sin() * 0.5)
            })
            .collect();
        let m = convex_hull_mesh(&pts).unwrap();
        let centroid = Point3::from(pts.iter().map(|q| q.coords).sum::<Vector3<f64>>() / 40.0);
        for p in &pts {
            assert!(convex_contains(&m, p, 1e-12));
            // Just inside is inside by the independent winding-number test too.
            let inner = centroid + (p - centroid) * 0.999;
            assert!(winding_number(&m, &inner) > 0.99);
        }
        assert!(!convex_contains(&m, &Point3::new(0.0, 0.0, 2.0), 1e-12));
        let flat: Vec<Point3<f64>> = (0..6)
            .map(|i| Point3::new(i as f64, (i * i) as f64, 0.0))
            .collect();
        assert!(convex_hull_mesh(&flat).is_err());
        assert!(convex_hull_mesh(&pts[..3]).is_err());
    }
}
