//! Laplacian and Taubin smoothing with the uniform ("umbrella") operator.
//!
//! One step moves every vertex toward the mean of its edge neighbours:
//! `p_i <- p_i + f * (mean_{j in N(i)} p_j - p_i)`, all vertices at once (Jacobi). This is
//! the operator of trimesh's `filter_laplacian` / `filter_taubin` with
//! `laplacian_operator = laplacian_calculation(mesh, equal_weight=True)`, so
//! `laplacian_smooth(m, n, l)` matches `filter_laplacian(m, lamb=l, iterations=n,
//! volume_constraint=False)`, and `taubin_smooth(m, n, l, mu)` matches
//! `filter_taubin(m, lamb=l, nu=-mu, iterations=2 * n)` (trimesh counts the two half-steps
//! separately). Vertices without neighbours stay put; connectivity never changes.

use super::Mesh;
use nalgebra::Point3;
use rayon::prelude::*;

/// Smoothing of a meshed surface, one type for every stage that smooths (sculptures,
/// motion volumes). Smoothing moves vertices only; connectivity never changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Smoothing {
    /// No smoothing: the marching-cubes surface.
    None,
    /// Laplacian (umbrella) smoothing ([`laplacian_smooth`]); shrinks a little every
    /// iteration, most where a solid is thin.
    Laplacian {
        /// Number of iterations.
        iterations: usize,
        /// Step factor in `(0, 1)`.
        lambda: f64,
    },
    /// Taubin's lambda/mu smoothing ([`taubin_smooth`]), which does not shrink.
    Taubin {
        /// Number of iterations (each a shrinking and an inflating step).
        iterations: usize,
        /// Shrinking factor in `(0, 1)`.
        lambda: f64,
        /// Inflating factor, negative with `|mu| > lambda`.
        mu: f64,
    },
}

impl Default for Smoothing {
    /// Taubin, 10 iterations, `lambda` 0.5, `mu` -0.53.
    fn default() -> Self {
        Smoothing::taubin(10)
    }
}

impl Smoothing {
    /// Taubin smoothing of `iterations` passes at `lambda` 0.5, `mu` -0.53 (the `--smooth`
    /// passes of the command line; 0 passes leave the surface as it is).
    pub fn taubin(iterations: usize) -> Self {
        Smoothing::Taubin {
            iterations,
            lambda: 0.5,
            mu: -0.53,
        }
    }

    /// Smooths `mesh` in place.
    pub fn apply(&self, mesh: &mut Mesh) {
        match *self {
            Smoothing::None => {}
            Smoothing::Laplacian { iterations, lambda } => {
                laplacian_smooth(mesh, iterations, lambda)
            }
            Smoothing::Taubin {
                iterations,
                lambda,
                mu,
            } => taubin_smooth(mesh, iterations, lambda, mu),
        }
    }
}

/// Vertex neighbours in compressed rows.
struct Neighbours {
    start: Vec<u32>,
    list: Vec<u32>,
}

impl Neighbours {
    fn new(mesh: &Mesh) -> Self {
        let topo = mesh.topology();
        let n = mesh.positions.len();
        let mut start = vec![0u32; n + 1];
        let valid = |e: &&[u32; 2]| e[0] != e[1] && (e[1] as usize) < n;
        for e in topo.edges.iter().filter(valid) {
            start[e[0] as usize + 1] += 1;
            start[e[1] as usize + 1] += 1;
        }
        for i in 0..n {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut list = vec![0u32; start[n] as usize];
        for e in topo.edges.iter().filter(valid) {
            for (a, b) in [(e[0], e[1]), (e[1], e[0])] {
                list[fill[a as usize] as usize] = b;
                fill[a as usize] += 1;
            }
        }
        Neighbours { start, list }
    }

    fn step(&self, from: &[Point3<f64>], to: &mut [Point3<f64>], f: f64) {
        to.par_iter_mut().enumerate().for_each(|(i, out)| {
            let nb = &self.list[self.start[i] as usize..self.start[i + 1] as usize];
            let p = from[i];
            if nb.is_empty() {
                *out = p;
                return;
            }
            let mut s = nalgebra::Vector3::zeros();
            for &j in nb {
                s += from[j as usize].coords;
            }
            let mean = s / nb.len() as f64;
            *out = p + f * (mean - p.coords);
        });
    }
}

/// Applies `factors` in turn, `iterations` times.
fn run(mesh: &mut Mesh, iterations: usize, factors: &[f64]) {
    if iterations == 0 || mesh.positions.is_empty() {
        return;
    }
    let nb = Neighbours::new(mesh);
    let mut a = std::mem::take(&mut mesh.positions);
    let mut b = a.clone();
    for _ in 0..iterations {
        for &f in factors {
            nb.step(&a, &mut b, f);
            std::mem::swap(&mut a, &mut b);
        }
    }
    mesh.positions = a;
}

/// Plain Laplacian smoothing: `iterations` umbrella steps of factor `lambda` (0.5 is usual).
/// Shrinks the mesh; see the module doc for the trimesh equivalent.
pub fn laplacian_smooth(mesh: &mut Mesh, iterations: usize, lambda: f64) {
    run(mesh, iterations, &[lambda]);
}

/// Taubin's lambda/mu smoothing: each iteration is a step of `lambda > 0` then one of
/// `mu < -lambda`, which removes noise without the shrinking of [`laplacian_smooth`].
pub fn taubin_smooth(mesh: &mut Mesh, iterations: usize, lambda: f64, mu: f64) {
    run(mesh, iterations, &[lambda, mu]);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{marching_cubes, ScalarGrid};
    use std::f64::consts::PI;

    fn sphere_mesh() -> Mesh {
        let g = ScalarGrid::sample(Point3::new(-1.2, -1.2, -1.2), 0.08, [31, 31, 31], |p| {
            p.coords.norm() - 1.0
        });
        marching_cubes(&g, 0.0).mesh
    }

    #[test]
    fn umbrella_step_closed_form() {
        // A vertex at the apex of a square pyramid moves to lambda of the way to the mean of
        // its four neighbours; each base vertex toward the mean of its three.
        let mut m = Mesh::new(
            vec![
                Point3::new(0.0, 0.0, 1.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(-1.0, 0.0, 0.0),
                Point3::new(0.0, -1.0, 0.0),
            ],
            vec![
                [0, 1, 2],
                [0, 2, 3],
                [0, 3, 4],
                [0, 4, 1],
                [1, 4, 3],
                [1, 3, 2],
            ],
        );
        let before = m.positions.clone();
        laplacian_smooth(&mut m, 1, 0.5);
        assert!((m.positions[0] - Point3::new(0.0, 0.0, 0.5)).norm() < 1e-15);
        // Vertex 1's neighbours: 0, 2, 3, 4 (edge 1-3 is the base diagonal).
        let mean =
            (before[0].coords + before[2].coords + before[3].coords + before[4].coords) / 4.0;
        let want = before[1] + 0.5 * (mean - before[1].coords);
        assert!((m.positions[1] - want).norm() < 1e-15);
    }

    #[test]
    fn laplacian_shrinks_taubin_keeps_volume() {
        let m0 = sphere_mesh();
        let v0 = m0.signed_volume();
        assert!((v0 - 4.0 / 3.0 * PI).abs() / v0 < 0.02);
        let mut lap = m0.clone();
        laplacian_smooth(&mut lap, 50, 0.5);
        let mut tau = m0.clone();
        taubin_smooth(&mut tau, 50, 0.5, -0.53);
        let lap_loss = 1.0 - lap.signed_volume() / v0;
        let tau_loss = (1.0 - tau.signed_volume() / v0).abs();
        eprintln!(
            "50 iterations: laplacian volume loss {lap_loss:.4}, taubin change {tau_loss:.4}"
        );
        assert!(lap_loss > 0.05, "laplacian lost only {lap_loss}");
        assert!(tau_loss < 0.02, "taubin changed volume by {tau_loss}");
        assert!(lap_loss > 5.0 * tau_loss);
        for m in [&lap, &tau] {
            assert_eq!(m.triangles, m0.triangles);
            assert!(m.is_watertight() && m.is_outward());
            assert_eq!(m.genus(), Some(0));
        }
        // On a sphere roughened by radial noise, smoothing reduces the spread of the radii.
        let spread = |m: &Mesh| {
            let r: Vec<f64> = m.positions.iter().map(|p| p.coords.norm()).collect();
            let mean = r.iter().sum::<f64>() / r.len() as f64;
            (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / r.len() as f64).sqrt() / mean
        };
        let mut noisy = m0.clone();
        let mut seed = 1u64;
        for p in &mut noisy.positions {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            p.coords *= 1.0 + 0.04 * (u - 0.5);
        }
        let rough = spread(&noisy);
        taubin_smooth(&mut noisy, 10, 0.5, -0.53);
        assert!(
            spread(&noisy) < 0.5 * rough,
            "{} vs {rough}",
            spread(&noisy)
        );
        let mut d = m0.clone();
        Smoothing::default().apply(&mut d);
        let mut e = m0.clone();
        taubin_smooth(&mut e, 10, 0.5, -0.53);
        assert_eq!(d, e);
        let mut n = m0.clone();
        Smoothing::taubin(0).apply(&mut n);
        Smoothing::None.apply(&mut n);
        assert_eq!(n, m0);
    }
}
