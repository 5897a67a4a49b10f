//! Morphological closing of the solid that a sampled distance field describes: the solid grown
//! by a ball and shrunk back, which fills the crevices, slits and necks that the ball cannot
//! enter and leaves the rest of the surface where it was.
//!
//! Why a print needs it: a swept solid passes close to where it has been, and marching cubes
//! turns a gap narrower than a voxel into a row of air slits and bubbles with skins a few
//! hundredths of a millimetre thick; two limbs that only just overlap meet in a neck far
//! thinner than either. A printer can build neither, and thickening them afterwards on the
//! mesh costs a boolean per round; in the field it is one local pass.
//!
//! How (by hand: no crate works on our banded fields): the air that the closing keeps is the
//! union of the balls of radius `r` that fit in the air. In a field that is an exact distance
//! outside the solid, every air sample `y` with `d(y) >= r` is the centre of such a ball, of
//! radius `d(y)` (it touches the solid and crosses nothing). So the closed solid's field at
//! `x` is `max_y d(y) - |x - y|` over those samples, which is `d` itself wherever a ball
//! reaches the surface, and lies below it in the crevices. Taking the centres at the lattice
//! only keeps a little more solid than the exact closing: scallops between neighbouring balls
//! (under a tenth of a voxel on open surfaces), and, in gaps only just wider than `2 r`, some
//! of the gap filled, since few lattice points there are `r` from both sides. Whatever that
//! leaves thin is found and thickened by print preparation like any other wall.

use super::ScalarGrid;
use rayon::prelude::*;

impl ScalarGrid {
    /// Closes the solid `{value <= 0}` by a ball of `radius` (the grid's units).
    ///
    /// The values must be a signed distance (negative inside) that is exact outside the solid
    /// up to `exact_to` (values at or above it mean "at least `exact_to`"), with
    /// `exact_to > radius`; a sculpture's banded field is such a field. Values only decrease;
    /// samples deeper inside than a voxel or away from the surface, and those at least `radius`
    /// outside, keep theirs.
    ///
    /// # Panics
    /// If `radius` is not positive and finite or `exact_to <= radius`.
    pub fn close(&mut self, radius: f64, exact_to: f64) {
        assert!(
            radius.is_finite() && radius > 0.0 && exact_to > radius,
            "closing radius {radius} must be positive and below the exact band {exact_to}"
        );
        let spacing = self.spacing;
        // Values below this are not needed: marching cubes reads values only at the ends of
        // an edge that crosses the surface, and a 1-Lipschitz field is above -spacing there.
        let floor = -spacing;
        let [nx, ny, nz] = self.dims;
        let stencil = ball_stencil((exact_to - floor) / spacing, spacing, [nx, ny]);
        let reach_cells = stencil
            .iter()
            .map(|s| s.offset.iter().map(|o| o.unsigned_abs()).max().unwrap_or(0))
            .max()
            .unwrap_or(0);
        let layer = nx * ny;
        if layer == 0 || nz == 0 {
            return;
        }
        let source = &self.values;
        let mut closed = source.clone();
        closed
            .par_chunks_mut(layer)
            .enumerate()
            .for_each(|(k, out)| {
                for j in 0..ny {
                    for i in 0..nx {
                        let here = source[i + nx * (j + ny * k)];
                        if here >= radius || here <= floor {
                            continue;
                        }
                        // Closing only adds solid: a solid sample whose six neighbours are
                        // solid stays away from the surface, and its value is not read.
                        if here <= 0.0 && !touches_air(source, [nx, ny, nz], [i, j, k]) {
                            continue;
                        }
                        // Away from the grid's border every offset lands inside it.
                        let inside = [i, j, k]
                            .iter()
                            .zip([nx, ny, nz])
                            .all(|(&c, n)| c >= reach_cells && c + reach_cells < n);
                        let here_index = (i + nx * (j + ny * k)) as isize;
                        let mut best = floor;
                        for step in &stencil {
                            // No centre further away can raise `best`.
                            if exact_to - step.length <= best {
                                break;
                            }
                            let centre = if inside {
                                source[(here_index + step.linear) as usize]
                            } else {
                                let (Some(a), Some(b), Some(c)) = (
                                    i.checked_add_signed(step.offset[0]).filter(|&a| a < nx),
                                    j.checked_add_signed(step.offset[1]).filter(|&b| b < ny),
                                    k.checked_add_signed(step.offset[2]).filter(|&c| c < nz),
                                ) else {
                                    continue;
                                };
                                source[a + nx * (b + ny * c)]
                            };
                            if centre >= radius {
                                best = best.max(centre.min(exact_to) - step.length);
                            }
                        }
                        out[i + nx * j] = here.min(best);
                    }
                }
            });
        self.values = closed;
    }
}

/// Whether one of the six lattice neighbours of sample `at` is outside (positive); samples off
/// the grid count as outside.
fn touches_air(values: &[f64], [nx, ny, nz]: [usize; 3], [i, j, k]: [usize; 3]) -> bool {
    let at = |a: usize, b: usize, c: usize| values[a + nx * (b + ny * c)] > 0.0;
    i == 0
        || j == 0
        || k == 0
        || i + 1 == nx
        || j + 1 == ny
        || k + 1 == nz
        || at(i - 1, j, k)
        || at(i + 1, j, k)
        || at(i, j - 1, k)
        || at(i, j + 1, k)
        || at(i, j, k - 1)
        || at(i, j, k + 1)
}

/// One lattice offset of the stencil, as a linear index offset too, and its length (the
/// grid's units).
struct Step {
    offset: [isize; 3],
    linear: isize,
    length: f64,
}

/// The lattice offsets within `cells` voxels of the centre, shortest first, for a grid of
/// `nx * ny` samples a layer.
fn ball_stencil(cells: f64, spacing: f64, [nx, ny]: [usize; 2]) -> Vec<Step> {
    let n = cells.ceil() as isize;
    let mut steps = Vec::new();
    for z in -n..=n {
        for y in -n..=n {
            for x in -n..=n {
                let cells_away = ((x * x + y * y + z * z) as f64).sqrt();
                if cells_away <= cells {
                    steps.push(Step {
                        offset: [x, y, z],
                        linear: x + nx as isize * (y + ny as isize * z),
                        length: cells_away * spacing,
                    });
                }
            }
        }
    }
    steps.sort_by(|a, b| a.length.total_cmp(&b.length));
    steps
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, Vector3};

    /// Two balls of radius `r` at `(±c, 0, 0)`: their union's exact distance outside (capped
    /// at `band`), on a lattice with a sample at the origin.
    fn two_balls(r: f64, c: f64, spacing: f64, band: f64) -> ScalarGrid {
        let m = ((c + r) / spacing).ceil() as usize + 4;
        let origin = Point3::from(Vector3::repeat(-(m as f64) * spacing));
        ScalarGrid::sample(origin, spacing, [2 * m + 1; 3], |p| {
            let a = (p - Point3::new(-c, 0.0, 0.0)).norm() - r;
            let b = (p - Point3::new(c, 0.0, 0.0)).norm() - r;
            a.min(b).min(band)
        })
    }

    /// The field at `(0, y, 0)`, linearly interpolated along y.
    fn on_the_mid_plane(g: &ScalarGrid, y: f64) -> f64 {
        let centre = (g.dims[0] - 1) / 2;
        let fy = (y - g.origin.y) / g.spacing;
        let j = fy.floor() as usize;
        let t = fy - j as f64;
        let a = g.get(centre, j, centre).unwrap();
        let b = g.get(centre, j + 1, centre).unwrap();
        a + t * (b - a)
    }

    #[test]
    fn a_lone_ball_is_left_as_it_is() {
        let (r, s, band) = (1.0, 0.1, 0.3);
        let mut g = two_balls(r, 0.0, s, band);
        let before = g.clone();
        g.close(0.15, band);
        for (a, b) in g.values.iter().zip(&before.values) {
            // Scallops only: within a tenth of a voxel below the exact distance.
            assert!(*a <= *b + 1e-12 && *a >= b.min(-s) - 0.1 * s, "{a} vs {b}");
        }
    }

    #[test]
    fn the_neck_between_two_touching_balls_is_filled_as_the_closed_form_says() {
        // Balls of radius 1 that touch at the origin. Closing by a ball of radius R fills the
        // neck out to where an R-ball touches both: its centre is at distance 1 + R from both
        // centres, at height sqrt((1 + R)^2 - 1) over the axis, so on the plane between them
        // the neck's radius is that height less R.
        let (r, s, band) = (1.0, 0.05, 0.5);
        let radius = 0.3;
        let mut g = two_balls(r, 1.0, s, band);
        // Before: the balls touch in a point, so the plane x = 0 is air a voxel off the axis.
        assert!(on_the_mid_plane(&g, 2.0 * s) > 0.0);
        g.close(radius, band);
        let neck = ((1.0f64 + radius).powi(2) - 1.0).sqrt() - radius;
        // Solid inside the neck, air beyond it, to within the voxel.
        assert!(on_the_mid_plane(&g, neck - s) < 0.0, "neck radius {neck}");
        assert!(on_the_mid_plane(&g, neck + s) > 0.0, "neck radius {neck}");
    }

    #[test]
    fn a_slit_narrower_than_the_ball_is_filled_and_a_wide_gap_kept() {
        // Two slabs |x| >= w/2 with the gap between them: closed for w < 2R, open for w > 2R.
        let (s, band, radius) = (0.1, 0.6, 0.4);
        let slabs = |w: f64| {
            ScalarGrid::sample(Point3::new(-2.0, -1.0, -1.0), s, [41, 21, 21], |p| {
                (0.5 * w - p.x.abs()).min(band)
            })
        };
        let mut narrow = slabs(0.25);
        narrow.close(radius, band);
        assert!(narrow
            .values
            .iter()
            .all(|&v| v <= 1e-12 || v >= radius - 1e-12));
        assert!(
            narrow.get(20, 10, 10).unwrap() < 0.0,
            "the slit's middle is solid"
        );
        let mut wide = slabs(1.2);
        let before = wide.clone();
        wide.close(radius, band);
        assert_eq!(
            wide.get(20, 10, 10),
            before.get(20, 10, 10),
            "the gap's middle stays air"
        );
    }

    #[test]
    #[should_panic(expected = "closing radius")]
    fn a_radius_beyond_the_exact_band_is_refused() {
        let mut g = two_balls(1.0, 0.0, 0.1, 0.3);
        g.close(0.3, 0.3);
    }
}
