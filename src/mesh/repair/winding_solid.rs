//! The last resort for a soup that encloses nothing by its edges: the solid where its
//! generalized winding number exceeds one half, sampled on a grid and meshed by marching
//! cubes. Holes, gaps and stray triangles no longer matter; detail under the grid's spacing
//! is lost.

use crate::mesh::winding::winding_number;
use crate::mesh::{marching_cubes, Mesh, ScalarGrid};

/// Most solid-angle evaluations (grid samples times triangles) that print preparation spends
/// on one rebuild: about ten seconds on two cores. A finer spacing asked of a larger soup is
/// coarsened to fit.
pub const MAX_EVALUATIONS: f64 = 4e8;

/// Empty cells kept around the soup's box, so that the surface closes inside the grid.
const MARGIN_CELLS: usize = 2;

/// A solid rebuilt by [`solid_from_winding`].
#[derive(Clone, Debug)]
pub struct WindingSolid {
    /// The closed, outward surface of `{winding number > 1/2}` (empty when nothing is
    /// enclosed), in the soup's units.
    pub mesh: Mesh,
    /// The grid spacing used (the soup's units): the one asked for, or coarser to stay
    /// within the budget of evaluations.
    pub spacing: f64,
}

/// The region where the generalized winding number of `soup` exceeds 1/2, meshed at
/// `spacing` (the soup's units; coarsened so that samples times triangles stays under
/// `max_evaluations`, [`MAX_EVALUATIONS`] in print preparation). A closed outward surface gives back itself to within the spacing;
/// an open one gives what it almost encloses.
pub fn solid_from_winding(soup: &Mesh, spacing: f64, max_evaluations: f64) -> WindingSolid {
    let Some(bounds) = soup.bounding_box() else {
        return WindingSolid {
            mesh: Mesh::default(),
            spacing,
        };
    };
    let size = bounds.size();
    let budget = (max_evaluations / soup.triangles.len().max(1) as f64).max(8.0);
    let mut h = if crate::units::is_positive_finite(spacing) {
        spacing
    } else {
        size.max() / 64.0
    };
    let samples = |h: f64| {
        size.iter()
            .map(|s| (s / h).ceil() + (2 * MARGIN_CELLS + 1) as f64)
            .product::<f64>()
    };
    while samples(h) > budget {
        h *= 1.1;
    }
    let frame = ScalarGrid::covering(&bounds, h, MARGIN_CELLS);
    let grid = ScalarGrid::sample(frame.origin, h, frame.dims, |p| {
        0.5 - winding_number(soup, &p)
    });
    WindingSolid {
        mesh: marching_cubes(&grid, 0.0).mesh,
        spacing: h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn an_open_box_is_rebuilt_closed_at_about_its_volume() {
        let mut m = box_mesh([0.0; 3], [1.0; 3]);
        m.triangles.truncate(10);
        let s = solid_from_winding(&m, 0.05, MAX_EVALUATIONS);
        assert_eq!(s.spacing, 0.05);
        assert!(s.mesh.is_watertight() && s.mesh.is_outward());
        let v = s.mesh.signed_volume();
        assert!((v - 1.0).abs() < 0.1, "{v}");
        let coarse = solid_from_winding(&m, 1e-4, 1e6);
        assert!(coarse.spacing > 1e-4);
        assert!(coarse.mesh.is_watertight());
        assert!(solid_from_winding(&Mesh::default(), 0.1, 1e6)
            .mesh
            .is_empty());
    }
}
