//! Boolean union of many parts into one solid, as a balanced tree evaluated in parallel.
//!
//! Parts are imported one by one (a part that is not a closed, oriented 2-manifold, or that
//! intersects itself, is rebuilt from its winding numbers; one that is not closed is
//! rejected), sorted along a Morton curve so that neighbours meet early, and reduced pairwise
//! in a fixed balanced tree (`rayon::join` at each node). The tree shape depends only on the
//! input order, so the result is deterministic. A part is never added one at a time to a
//! growing solid.

use super::inner_shells::drop_cavities_and_slivers;
use super::manifold_io::{import_strict, signed_volume, status_text, to_mesh, to_mesh_glp};
use super::self_intersections::self_intersections;
use super::PrepareError;
use crate::mesh::repair::{rebuild_from_winding, repair_topology};
use crate::mesh::{Aabb, Mesh, Part, Solid};
use crate::units::MM_PER_M;
use manifold_rust::manifold::Manifold;
use manifold_rust::types::{Error as EngineError, WindingRule};
use nalgebra::Point3;

/// One part ready for the union, with what was done to it.
pub(crate) struct Imported {
    /// The solid (seven properties: position and colour).
    pub solid: Manifold,
    /// A repair that was needed, for the report (`None` when the part was clean).
    pub repair: Option<String>,
    /// Enclosed cavities filled (made solid) before the import.
    pub cavities: usize,
}

/// Imports one part, scaling its positions by `scale` (metres to millimetres, say).
///
/// Enclosed cavities of a closed part are filled first (its inner shells dropped: see
/// [`drop_cavities_and_slivers`]); a clean part is then imported as is. Otherwise, in
/// order: coincident vertices are merged; an inside-out part is turned outside-in; a part
/// that is closed but not manifold, or that intersects itself, is rebuilt from its winding
/// numbers (the region enclosed at least once is kept).
///
/// # Errors
/// [`PrepareError::BadPart`] when the part is empty, has non-finite positions, or is not
/// closed even after the repairs of `mesh::repair` (holes filled, or rebuilt from the
/// winding number).
pub(crate) fn import_part(part: &Part, scale: f64) -> Result<Imported, PrepareError> {
    let bad = |reason: String| PrepareError::BadPart {
        part: part.name.clone(),
        reason,
    };
    if part.mesh.triangles.is_empty() {
        return Err(bad("has no triangles".into()));
    }
    if let Some(i) = part
        .mesh
        .positions
        .iter()
        .position(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return Err(bad(format!("vertex {i} is not finite")));
    }
    let n = part.mesh.positions.len();
    if let Some(t) = part
        .mesh
        .triangles
        .iter()
        .position(|t| t.iter().any(|&v| v as usize >= n))
    {
        return Err(bad(format!(
            "triangle {t} indexes a vertex past the {n} there are"
        )));
    }
    let scaled = Mesh {
        positions: part
            .mesh
            .positions
            .iter()
            .map(|p| Point3::from(p.coords * scale))
            .collect(),
        triangles: part.mesh.triangles.clone(),
        colours: part.mesh.colours.clone(),
    };
    // Cavities are filled here, on the indexed mesh, which costs a fraction of splitting
    // the engine's solid into shells after it.
    let (scaled, cavities, _) = drop_cavities_and_slivers(scaled, 0.0);
    let mut repairs = Vec::new();
    // The engine's import runs on one thread, so the self-intersection test of the part as
    // given (needed unless a repair below changes it) runs beside it.
    let (mut solid, crossing_as_given) = rayon::join(
        || import_strict(&scaled, part.colour),
        || self_intersections(&scaled),
    );
    if solid.status() != EngineError::NoError {
        let mut gl = to_mesh_glp(&scaled, part.colour);
        if gl.merge() {
            let merged = Manifold::from_mesh_glp(&gl);
            if merged.status() == EngineError::NoError {
                repairs.push("merged coincident vertices".to_string());
                solid = merged;
            }
        }
    }
    if solid.status() != EngineError::NoError {
        // Not a manifold by index: keep it as a closed soup and rebuild it.
        let mut soup = Manifold::from_mesh_glp_robust(&to_mesh_glp(&scaled, part.colour));
        if soup.status() != EngineError::NoError {
            // Open, or wound every which way: repaired as a slicer would (mesh::repair),
            // rebuilt from the winding number where the engine still finds it open.
            let mut fixed = repair_topology(&scaled);
            soup = Manifold::from_mesh_glp_robust(&to_mesh_glp(&fixed.mesh, part.colour));
            if soup.status() != EngineError::NoError && !fixed.mesh.is_empty() {
                fixed = rebuild_from_winding(fixed, MM_PER_M / scale);
                soup = Manifold::from_mesh_glp_robust(&to_mesh_glp(&fixed.mesh, part.colour));
            }
            if soup.status() != EngineError::NoError {
                return Err(bad(format!(
                    "is not a closed surface and encloses no solid ({})",
                    status_text(soup.status())
                )));
            }
            repairs.extend(fixed.notes);
        } else {
            repairs.push("rebuilt a non-manifold surface from its winding numbers".into());
        }
        solid = rebuild(&soup, WindingRule::Nonzero, "is not a 2-manifold").map_err(bad)?;
    }
    if signed_volume(&solid) < 0.0 {
        let flipped = Mesh {
            triangles: scaled
                .triangles
                .iter()
                .map(|t| [t[0], t[2], t[1]])
                .collect(),
            ..scaled.clone()
        };
        let f = import_strict(&flipped, part.colour);
        if f.status() == EngineError::NoError {
            repairs.push("turned an inside-out surface the right way out".into());
            solid = f;
        }
    }
    // The print check's own test (a BVH of triangle boxes and exact-enough separating axes,
    // about 1.5x faster than the engine's on a 470k-triangle sculpture), again on the mesh
    // as the engine holds it when a repair above changed it.
    let crossing = if repairs.is_empty() {
        crossing_as_given
    } else {
        self_intersections(&to_mesh(&solid))
    };
    if crossing.pairs > 0 {
        solid = rebuild(&solid, WindingRule::Positive, "intersects itself").map_err(bad)?;
        repairs.push("resolved self-intersections from the winding numbers".into());
    }
    if solid.is_empty() {
        return Err(bad("encloses no volume".into()));
    }
    Ok(Imported {
        solid,
        repair: (!repairs.is_empty()).then(|| repairs.join(", ")),
        cavities,
    })
}

/// `solid` rebuilt from its winding numbers under `rule`, or why not (for
/// [`PrepareError::BadPart`]): `what` is wrong with the part, and the engine's status.
fn rebuild(solid: &Manifold, rule: WindingRule, what: &str) -> Result<Manifold, String> {
    let rebuilt = solid.rebuild_solid(rule);
    if rebuilt.status() != EngineError::NoError || rebuilt.is_empty() {
        return Err(format!(
            "{what} and could not be rebuilt ({})",
            status_text(rebuilt.status())
        ));
    }
    Ok(rebuilt)
}

/// The union of `solids`, reduced as a balanced binary tree in parallel after a Morton sort of
/// their bounding-box centres. Empty input gives an empty solid.
pub(crate) fn union_all(mut solids: Vec<Manifold>) -> Manifold {
    if solids.len() > 2 {
        let centres: Vec<Point3<f64>> = solids
            .iter()
            .map(|m| {
                let b = m.bounding_box();
                Point3::new(
                    0.5 * (b.min.x + b.max.x),
                    0.5 * (b.min.y + b.max.y),
                    0.5 * (b.min.z + b.max.z),
                )
            })
            .collect();
        let span = Aabb::from_points(&centres).unwrap_or(Aabb::new(centres[0], centres[0]));
        let (lo, hi) = (span.min.coords.into(), span.max.coords.into());
        let keys: Vec<u64> = centres
            .iter()
            .map(|c| morton(&c.coords.into(), &lo, &hi))
            .collect();
        let mut order: Vec<usize> = (0..solids.len()).collect();
        order.sort_by_key(|&i| (keys[i], i));
        let mut taken: Vec<Option<Manifold>> = solids.into_iter().map(Some).collect();
        solids = order.iter().filter_map(|&i| taken[i].take()).collect();
    }
    reduce(&solids)
}

/// The union of one large solid with many small ones (thickening pieces, struts, a base):
/// the small ones are united first, as a balanced tree, then with the large one in a single
/// boolean. In one tree the large solid would go through a boolean at every level, each
/// costing time in proportion to its triangles.
pub(crate) fn union_into(large: &Manifold, small: Vec<Manifold>) -> Manifold {
    if small.is_empty() {
        return large.clone();
    }
    large.union(&union_all(small))
}

fn reduce(solids: &[Manifold]) -> Manifold {
    match solids.len() {
        0 => Manifold::empty(),
        1 => solids[0].clone(),
        n => {
            let (a, b) = solids.split_at(n / 2);
            let (a, b) = rayon::join(|| reduce(a), || reduce(b));
            a.union(&b)
        }
    }
}

/// A 63-bit Morton key of `c` within the box `[lo, hi]`.
fn morton(c: &[f64; 3], lo: &[f64; 3], hi: &[f64; 3]) -> u64 {
    let mut key = 0u64;
    let q: Vec<u64> = (0..3)
        .map(|k| {
            let span = (hi[k] - lo[k]).max(f64::MIN_POSITIVE);
            (((c[k] - lo[k]) / span).clamp(0.0, 1.0) * 2_097_151.0) as u64
        })
        .collect();
    for bit in (0..21).rev() {
        for v in &q {
            key = (key << 1) | ((v >> bit) & 1);
        }
    }
    key
}

/// The boolean union of all `parts` into one checked [`Solid`], in the parts' own units, with
/// vertex colours carried from the parts (interpolated where surfaces cross).
///
/// Each part must enclose a solid: one that is not a 2-manifold or intersects itself is
/// rebuilt from its winding numbers; one with holes is rejected. The parts are reduced as a
/// balanced tree in parallel; the result is deterministic.
///
/// # Errors
/// [`PrepareError::EmptyScene`] for no parts, [`PrepareError::BadPart`] for a part that
/// encloses no solid, [`PrepareError::Engine`] if the boolean engine fails,
/// [`PrepareError::NotSolid`] if its result is not a solid (a bug of the engine).
pub fn union_parts(parts: &[Part]) -> Result<Solid, PrepareError> {
    if parts.is_empty() {
        return Err(PrepareError::EmptyScene);
    }
    let solids: Vec<Manifold> = {
        use rayon::prelude::*;
        parts
            .par_iter()
            .map(|p| import_part(p, 1.0).map(|i| i.solid))
            .collect::<Result<_, _>>()?
    };
    let u = union_all(solids);
    if u.status() != EngineError::NoError {
        return Err(PrepareError::Engine {
            stage: "union",
            status: status_text(u.status()).to_string(),
        });
    }
    // The same parts must give the same mesh, whatever order the parallel booleans chose.
    let mut mesh = to_mesh(&u);
    mesh.sort_canonically();
    Ok(Solid::new(mesh)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{box_mesh, uv_sphere};

    fn part(mesh: Mesh) -> Part {
        Part {
            name: "p".into(),
            mesh,
            colour: [1.0, 0.0, 0.0, 1.0],
            role: Default::default(),
        }
    }

    #[test]
    fn union_of_a_row_of_overlapping_cubes_is_the_closed_form() {
        // 9 unit cubes, each shifted 0.5 along x: one box 5 long.
        let parts: Vec<Part> = (0..9)
            .map(|i| {
                let x = 0.5 * i as f64;
                part(box_mesh([x, 0.0, 0.0], [x + 1.0, 1.0, 1.0]))
            })
            .collect();
        let solids = parts
            .iter()
            .map(|p| import_part(p, 2.0).unwrap().solid)
            .collect();
        let u = union_all(solids);
        // Scaled by 2: 10 x 2 x 2.
        assert!((u.volume() - 40.0).abs() < 1e-9, "{}", u.volume());
        assert_eq!(u.genus(), 0);
        let m = to_mesh(&u);
        assert_eq!(m.colours.as_ref().unwrap()[0], [1.0, 0.0, 0.0, 1.0]);
        assert!(m
            .positions
            .iter()
            .all(|p| p.x >= -1e-12 && p.x <= 10.0 + 1e-12));
    }

    #[test]
    fn inside_out_parts_are_turned_and_noted() {
        let mut m = uv_sphere([0.0; 3], 1.0, 8, 16);
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
        let i = import_part(&part(m), 1.0).unwrap();
        assert!(signed_volume(&i.solid) > 0.0);
        assert!(i.repair.unwrap().contains("inside-out"));
    }

    #[test]
    fn morton_keys_order_along_the_curve() {
        let lo = [0.0; 3];
        let hi = [1.0; 3];
        assert!(morton(&[0.0; 3], &lo, &hi) < morton(&[1.0; 3], &lo, &hi));
        assert_eq!(morton(&[0.0; 3], &lo, &hi), 0);
    }
}
