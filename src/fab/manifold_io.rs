//! Moving meshes in and out of the boolean engine (`manifold-rust`), with colour carried as
//! vertex properties so that booleans interpolate it.
//!
//! Inside `fab` a solid in progress is a [`Manifold`] whose vertices carry seven properties:
//! position `x, y, z` and linear colour `r, g, b, a`. The engine keeps properties through
//! booleans (new vertices get interpolated values), so every piece added later (struts,
//! thickening, a base) is given a colour first with [`with_colour`].

use crate::mesh::{Aabb, Mesh, Rgba};
use manifold_rust::linalg::{Mat3x4, Vec3};
use manifold_rust::manifold::Manifold;
use manifold_rust::properties::Property;
use manifold_rust::types::{Error as EngineError, MeshGLP};
use nalgebra::{Matrix3, Point3, Vector3};

/// Properties per vertex inside the engine: position then linear RGBA.
pub(crate) const NUM_PROP: usize = 7;

/// A nalgebra point as the engine's vector.
pub(crate) fn vec3(p: &Point3<f64>) -> Vec3 {
    Vec3::new(p.x, p.y, p.z)
}

/// The engine's vector as a nalgebra point.
pub(crate) fn point(v: Vec3) -> Point3<f64> {
    Point3::new(v.x, v.y, v.z)
}

/// The engine's status as text for error messages.
pub(crate) fn status_text(e: EngineError) -> &'static str {
    e.to_str()
}

/// Builds the engine's mesh from `mesh`, with per-vertex colours where the mesh has them and
/// `colour` elsewhere. The result is not yet imported (see [`import_strict`]).
pub(crate) fn to_mesh_glp(mesh: &Mesh, colour: Rgba) -> MeshGLP<f64, u32> {
    let colours = mesh
        .colours
        .as_ref()
        .filter(|c| c.len() == mesh.positions.len());
    let mut vert_properties = Vec::with_capacity(mesh.positions.len() * NUM_PROP);
    for (i, p) in mesh.positions.iter().enumerate() {
        let c = colours.map_or(colour, |c| c[i]);
        vert_properties.extend_from_slice(&[
            p.x,
            p.y,
            p.z,
            f64::from(c[0]),
            f64::from(c[1]),
            f64::from(c[2]),
            f64::from(c[3]),
        ]);
    }
    MeshGLP {
        num_prop: NUM_PROP as u32,
        vert_properties,
        tri_verts: mesh.triangles.iter().flatten().copied().collect(),
        ..MeshGLP::default()
    }
}

/// Imports `mesh` into the engine, requiring a closed, oriented 2-manifold. The result's
/// `status()` says whether it succeeded.
pub(crate) fn import_strict(mesh: &Mesh, colour: Rgba) -> Manifold {
    Manifold::from_mesh_glp(&to_mesh_glp(mesh, colour))
}

/// The engine's solid as an indexed mesh: vertices that the engine split only because their
/// properties differ are merged back (taking the smallest of their colours, so the result
/// does not depend on the engine's order), so the mesh is edge-manifold by index.
pub(crate) fn to_mesh(m: &Manifold) -> Mesh {
    let gl: MeshGLP<f64, u32> = m.get_mesh_glp(-1);
    let np = gl.num_prop as usize;
    let nv = gl.vert_properties.len().checked_div(np).unwrap_or(0);
    let mut canonical: Vec<usize> = (0..nv).collect();
    for (&from, &to) in gl.merge_from_vert.iter().zip(&gl.merge_to_vert) {
        if (from as usize) < nv && (to as usize) < nv {
            canonical[from as usize] = to as usize;
        }
    }
    let mut new_index = vec![u32::MAX; nv];
    let mut positions = Vec::new();
    let mut colours = Vec::new();
    let mut take = |v: usize, positions: &mut Vec<Point3<f64>>, colours: &mut Vec<Rgba>| {
        let c = canonical[v];
        if new_index[c] == u32::MAX {
            new_index[c] = positions.len() as u32;
            let p = &gl.vert_properties[c * np..c * np + np];
            positions.push(Point3::new(p[0], p[1], p[2]));
            colours.push(if np >= NUM_PROP {
                [p[3] as f32, p[4] as f32, p[5] as f32, p[6] as f32]
            } else {
                [0.8, 0.8, 0.8, 1.0]
            });
        }
        new_index[c]
    };
    let triangles = gl
        .tri_verts
        .chunks_exact(3)
        .map(|t| {
            [
                take(t[0] as usize, &mut positions, &mut colours),
                take(t[1] as usize, &mut positions, &mut colours),
                take(t[2] as usize, &mut positions, &mut colours),
            ]
        })
        .collect();
    let has_colour = np >= NUM_PROP;
    if has_colour {
        // Which of the split copies is the merge target varies with the engine's parallel
        // order: the merged vertex takes the smallest of their colours, whatever the order.
        let key = |c: &Rgba| c.map(f32::to_bits);
        for v in 0..nv {
            let out = new_index[canonical[v]];
            if out == u32::MAX {
                continue;
            }
            let p = &gl.vert_properties[v * np..v * np + np];
            let colour = [p[3] as f32, p[4] as f32, p[5] as f32, p[6] as f32];
            let kept = &mut colours[out as usize];
            if key(&colour) < key(kept) {
                *kept = colour;
            }
        }
    }
    Mesh {
        positions,
        triangles,
        colours: has_colour.then_some(colours),
    }
}

/// `m` with every vertex coloured `colour`. The engine's `set_properties` counts the
/// properties after the position (unlike its mesh format's `num_prop`, which counts the
/// position too), so this sets the four colour channels only: the result exports as
/// [`NUM_PROP`] properties, like an imported coloured mesh, and unions with one keep their
/// channels aligned.
pub(crate) fn with_colour(m: &Manifold, colour: Rgba) -> Manifold {
    m.set_properties(NUM_PROP - 3, |out, _, _| {
        for (o, c) in out.iter_mut().zip(colour) {
            *o = f64::from(c);
        }
    })
}

/// Applies `p -> linear * p + shift` (rotation/scale then translation) to a solid.
pub(crate) fn transform(m: &Manifold, linear: &Matrix3<f64>, shift: &Vector3<f64>) -> Manifold {
    let col = |j: usize| Vec3::new(linear[(0, j)], linear[(1, j)], linear[(2, j)]);
    let t = Mat3x4 {
        x: col(0),
        y: col(1),
        z: col(2),
        w: Vec3::new(shift.x, shift.y, shift.z),
    };
    m.transform(&t)
}

/// The solid's axis-aligned bounds (its units), or `None` when it is empty.
pub(crate) fn bounds(m: &Manifold) -> Option<Aabb> {
    if m.is_empty() {
        return None;
    }
    let b = m.bounding_box();
    Some(Aabb::new(point(b.min), point(b.max)))
}

/// The engine's signed volume (its `volume()` is the absolute value).
pub(crate) fn signed_volume(m: &Manifold) -> f64 {
    m.as_impl().get_property(Property::Volume)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    /// A coloured primitive united with an imported coloured mesh keeps both colours, opaque
    /// (the engine's property count once read as xyz + xyzrgba gave alphas of 0.01).
    #[test]
    fn a_coloured_primitive_unites_with_an_imported_mesh_in_its_colours() {
        let red = [1.0, 0.0, 0.0, 1.0];
        let blue = [0.0, 0.0, 1.0, 1.0];
        let imported = import_strict(&box_mesh([0.0; 3], [1.0; 3]), red);
        let cube =
            Manifold::cube(Vec3::new(1.0, 1.0, 1.0), false).translate(Vec3::new(0.5, 0.0, 0.0));
        let union = crate::fab::union_parts::union_all(vec![imported, with_colour(&cube, blue)]);
        let mesh = to_mesh(&union);
        let colours = mesh.colours.expect("colours kept");
        assert!(colours.iter().all(|c| c[3] == 1.0), "alpha lost");
        for (p, c) in mesh.positions.iter().zip(&colours) {
            if p.x < 0.25 {
                assert_eq!(*c, red, "at {p}");
            }
            if p.x > 1.25 {
                assert_eq!(*c, blue, "at {p}");
            }
        }
    }
}
