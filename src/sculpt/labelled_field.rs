//! A sampled distance field of the union of many primitives, each sample labelled with the
//! time and body part of the primitive nearest to it, so the mesh can be coloured by either.
//!
//! Only samples inside a primitive's bounds (grown by a band, two voxels by default) are evaluated:
//! the union is the minimum of the primitives' distances, and marching cubes needs exact
//! values only next to the surface. Samples already deeper inside than the band are skipped,
//! since no later primitive can move the surface there.

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::primitive::Primitive;
use crate::mesh::{marching_cubes, IsoSurface, ScalarGrid};

/// A primitive with the labels its samples take.
#[derive(Clone, Copy, Debug)]
pub struct Labelled<P> {
    /// The shape.
    pub shape: P,
    /// Time the shape belongs to, seconds from the start of the motion.
    pub time: f32,
    /// Index of the body part (limb) it belongs to.
    pub part: u16,
}

/// A distance field with per-sample labels of the nearest primitive.
pub struct LabelledField {
    /// Signed distances of the union (negative inside), clamped to `[-band, band]` away from
    /// the surface.
    pub grid: ScalarGrid,
    /// Time label per sample, seconds.
    pub time: Vec<f32>,
    /// Part label per sample.
    pub part: Vec<u16>,
    /// Distance from the surface (metres) up to which the samples are exact; beyond it they
    /// hold the band itself (outside) or a little below its negative (inside).
    band: f64,
}

/// Number of z layers one parallel task owns; small enough to balance two cores, big enough
/// to amortise the per-slab bookkeeping.
const SLAB_LAYERS: usize = 4;

impl LabelledField {
    /// An empty field (every sample outside) over `dims` samples from `origin` at `spacing`
    /// metres, exact to two voxels from the surface (what marching cubes needs).
    pub fn new(origin: Point3<f64>, spacing: f64, dims: [usize; 3]) -> Self {
        Self::with_band(origin, spacing, dims, 2.0 * spacing)
    }

    /// As [`LabelledField::new`], exact to `band` metres from the surface (at least two
    /// voxels): a field to be closed by a radius `r` needs a band over `r`.
    pub fn with_band(origin: Point3<f64>, spacing: f64, dims: [usize; 3], band: f64) -> Self {
        let band = band.max(2.0 * spacing);
        let n = dims[0] * dims[1] * dims[2];
        LabelledField {
            grid: ScalarGrid {
                origin,
                spacing,
                dims,
                values: vec![band; n],
            },
            time: vec![0.0; n],
            part: vec![0; n],
            band,
        }
    }

    /// Distance from the surface (metres) up to which the samples are exact.
    pub fn band(&self) -> f64 {
        self.band
    }

    /// Closes the union by a ball of `radius` metres ([`ScalarGrid::close`]): slits, gaps
    /// and the necks where two limbs only just meet are filled, so that nothing joins by much
    /// less than the radius. The filled samples keep the labels of their nearest primitive.
    ///
    /// # Panics
    /// If `radius` is not below [`LabelledField::band`].
    pub fn close(&mut self, radius: f64) {
        self.grid.close(radius, self.band);
    }

    /// Writes the union of `primitives` into the field (minimum of distances; ties keep the
    /// earlier primitive). Deterministic: each slab of layers is owned by one task, which
    /// visits its primitives in input order.
    pub fn add<P: Primitive>(&mut self, primitives: &[Labelled<P>]) {
        let [nx, ny, nz] = self.grid.dims;
        let spacing = self.grid.spacing;
        let origin = self.grid.origin;
        let band = self.band;
        let slab_count = nz.div_ceil(SLAB_LAYERS);
        // Voxel index box of each primitive, and the primitives touching each slab.
        let boxes: Vec<Option<[[usize; 2]; 3]>> = primitives
            .par_iter()
            .map(|p| {
                let b = p.shape.bounds();
                let grow = Vector3::repeat(band);
                index_box(
                    &(b.min - grow),
                    &(b.max + grow),
                    &origin,
                    spacing,
                    self.grid.dims,
                )
            })
            .collect();
        let mut per_slab: Vec<Vec<u32>> = vec![Vec::new(); slab_count];
        for (i, b) in boxes.iter().enumerate() {
            if let Some(b) = b {
                for slab in per_slab
                    .iter_mut()
                    .take(b[2][1] / SLAB_LAYERS + 1)
                    .skip(b[2][0] / SLAB_LAYERS)
                {
                    slab.push(i as u32);
                }
            }
        }
        let layer = nx * ny;
        self.grid
            .values
            .par_chunks_mut(layer * SLAB_LAYERS)
            .zip(self.time.par_chunks_mut(layer * SLAB_LAYERS))
            .zip(self.part.par_chunks_mut(layer * SLAB_LAYERS))
            .enumerate()
            .for_each(|(slab, ((values, times), parts))| {
                let z0 = slab * SLAB_LAYERS;
                let z1 = (z0 + SLAB_LAYERS).min(nz) - 1;
                for &i in &per_slab[slab] {
                    let prim = &primitives[i as usize];
                    let b = boxes[i as usize].expect("binned primitives have boxes");
                    for z in b[2][0].max(z0)..=b[2][1].min(z1) {
                        let pz = origin.z + z as f64 * spacing;
                        for y in b[1][0]..=b[1][1] {
                            let py = origin.y + y as f64 * spacing;
                            let row = (z - z0) * layer + y * nx;
                            let (x0, x1) = match prim.shape.x_interval(py, pz, band) {
                                None => (b[0][0], b[0][1]),
                                Some((lo, hi)) => {
                                    let lo = ((lo - origin.x) / spacing).ceil().max(b[0][0] as f64);
                                    let hi =
                                        ((hi - origin.x) / spacing).floor().min(b[0][1] as f64);
                                    if lo.is_nan() || hi.is_nan() || lo > hi {
                                        continue;
                                    }
                                    (lo as usize, hi as usize)
                                }
                            };
                            for x in x0..=x1 {
                                let k = row + x;
                                if values[k] < -band {
                                    continue;
                                }
                                let p =
                                    origin + Vector3::new(x as f64, y as f64, z as f64) * spacing;
                                let d = prim.shape.signed_distance(&p);
                                if d < values[k] {
                                    values[k] = d.max(-band - spacing);
                                    times[k] = prim.time;
                                    parts[k] = prim.part;
                                }
                            }
                        }
                    }
                }
            });
    }

    /// Meshes the zero set; each vertex's labels are those of the inner end of its grid edge.
    pub fn mesh(&self) -> (IsoSurface, Vec<f32>, Vec<u16>) {
        let surface = marching_cubes(&self.grid, 0.0);
        let inner = |a: usize, b: usize| {
            if self.grid.values[a] <= self.grid.values[b] {
                a
            } else {
                b
            }
        };
        let (times, parts) = surface
            .sources
            .iter()
            .map(|s| {
                let k = inner(s.a, s.b);
                (self.time[k], self.part[k])
            })
            .unzip();
        (surface, times, parts)
    }
}

/// The inclusive index box of samples inside `[lo, hi]`, or `None` when it misses the grid.
fn index_box(
    lo: &Point3<f64>,
    hi: &Point3<f64>,
    origin: &Point3<f64>,
    spacing: f64,
    dims: [usize; 3],
) -> Option<[[usize; 2]; 3]> {
    let mut out = [[0usize; 2]; 3];
    for axis in 0..3 {
        let a = ((lo[axis] - origin[axis]) / spacing).ceil();
        let b = ((hi[axis] - origin[axis]) / spacing).floor();
        let last = dims[axis] as f64 - 1.0;
        if b < 0.0 || a > last || a > b || !a.is_finite() || !b.is_finite() {
            return None;
        }
        out[axis] = [a.max(0.0) as usize, b.min(last) as usize];
    }
    Some(out)
}
