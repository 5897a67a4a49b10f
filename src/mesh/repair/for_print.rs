//! The repairs in the order a print needs them: [`repair_topology`] (duplicates,
//! orientation, holes), then, where the mesh is still not closed, [`repair_for_print`]'s
//! rebuild from the winding number ([`rebuild_from_winding`]).

use super::{
    drop_duplicates, fill_holes, orient, orient_consistently, solid_from_winding, MAX_EVALUATIONS,
};
use crate::mesh::Mesh;

/// The grid spacing of the winding-number rebuild, mm of the mesh (at life size, which is
/// print size for a mesh printed at its own size): 0.2 mm, the layer of a common FDM print
/// and coarser than the finest printers, so that a rebuild stays within seconds.
pub const PRINT_RESOLUTION_MM: f64 = 0.2;

/// A repaired mesh and what was done to it.
#[derive(Clone, Debug, Default)]
pub struct Repaired {
    /// The mesh after the repairs.
    pub mesh: Mesh,
    /// What was done, one note per repair, for the print report (empty when nothing was).
    pub notes: Vec<String>,
    /// Whether the mesh is closed (every edge of two triangles, traversed once each way).
    pub closed: bool,
}

/// Duplicates dropped ([`drop_duplicates`]), triangles made to agree
/// ([`orient_consistently`]), holes filled
/// ([`fill_holes`]) and the shells oriented again now that they are closed. Topology only:
/// no vertex moves.
pub fn repair_topology(mesh: &Mesh) -> Repaired {
    let mut m = mesh.clone();
    let duplicates = drop_duplicates(&mut m);
    let agreed = orient_consistently(&mut m);
    let holes = fill_holes(&mut m);
    // A fill that only doubles a surface back on itself (a lone triangle's hole) encloses
    // nothing: its triangles repeat the old ones reversed and are dropped again.
    let _ = drop_duplicates(&mut m);
    let mut flipped = orient(&mut m);
    flipped.flipped_triangles += agreed;
    let notes = [duplicates.note(), flipped.note(), holes.note()]
        .into_iter()
        .flatten()
        .collect();
    let topo = m.topology();
    Repaired {
        closed: topo.is_watertight() && topo.is_consistently_oriented(),
        mesh: m,
        notes,
    }
}

/// [`repair_topology`], then, when the mesh is still not closed,
/// [`rebuild_from_winding`]. `unit_mm` is the length of one unit of the mesh in millimetres
/// (1 for a mesh in mm), for the spacing and the notes.
pub fn repair_for_print(mesh: &Mesh, unit_mm: f64) -> Repaired {
    let r = repair_topology(mesh);
    if r.closed || r.mesh.is_empty() {
        return r;
    }
    rebuild_from_winding(r, unit_mm)
}

/// The last resort after [`repair_topology`] (for a mesh still open, or that the boolean
/// engine will not take): the solid where the winding number of `repaired.mesh` exceeds 1/2,
/// at [`PRINT_RESOLUTION_MM`] or a hundredth of the mesh's longest side, whichever is finer
/// (a small model keeps its shape), coarsened for a large soup (see [`MAX_EVALUATIONS`]).
/// `unit_mm` is the length of one unit of the mesh in millimetres. Its note is added to
/// those of the topology repairs.
pub fn rebuild_from_winding(mut repaired: Repaired, unit_mm: f64) -> Repaired {
    let unit_mm = if crate::units::is_positive_finite(unit_mm) {
        unit_mm
    } else {
        1.0
    };
    let longest = repaired.mesh.bounding_box().map_or(0.0, |b| b.size().max());
    let spacing = (PRINT_RESOLUTION_MM / unit_mm).min(longest / 100.0);
    let rebuilt = solid_from_winding(&repaired.mesh, spacing, MAX_EVALUATIONS);
    repaired.notes.push(format!(
        "rebuilt from the winding number at {:.2} mm",
        rebuilt.spacing * unit_mm
    ));
    repaired.closed = !rebuilt.mesh.is_empty();
    repaired.mesh = rebuilt.mesh;
    repaired
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn a_closed_mesh_is_left_as_it_is() {
        let m = box_mesh([0.0; 3], [1.0; 3]);
        let r = repair_for_print(&m, 1.0);
        assert!(r.closed && r.notes.is_empty());
        assert_eq!(r.mesh, m);
    }

    #[test]
    fn an_open_inverted_box_is_filled_and_turned() {
        let mut m = box_mesh([0.0; 3], [10.0; 3]);
        m.triangles
            .retain(|t| !t.iter().all(|&i| m.positions[i as usize].x == 0.0));
        m.flip_winding();
        let r = repair_for_print(&m, 1.0);
        assert!(r.closed, "{:?}", r.notes);
        assert!((r.mesh.signed_volume() - 1000.0).abs() < 1e-9);
        assert_eq!(
            r.notes,
            [
                "turned 1 inside-out shell the right way out",
                "filled 1 hole (largest 4 edges)"
            ]
        );
    }

    #[test]
    fn a_box_with_a_fin_falls_back_to_the_winding_number() {
        // A fin on one edge of a closed box: that edge has three triangles.
        let mut m = box_mesh([0.0; 3], [10.0; 3]);
        let [a, b, _] = m.triangles[0];
        m.positions.push(nalgebra::Point3::new(-5.0, -5.0, -5.0));
        m.triangles.push([a, b, 8]);
        let r = repair_for_print(&m, 1.0);
        assert!(r.closed);
        assert!(r.mesh.is_watertight() && r.mesh.is_outward());
        assert!((r.mesh.signed_volume() - 1000.0).abs() < 50.0);
        assert_eq!(
            r.notes.last().unwrap(),
            "rebuilt from the winding number at 0.15 mm"
        );
    }
}
