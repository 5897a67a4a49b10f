//! Merging coincident vertices and dropping unused ones.

use super::Mesh;
use std::collections::HashMap;

impl Mesh {
    /// Merges vertices closer than `tolerance` (units of the positions; `0.0` merges only
    /// exact duplicates), drops triangles that collapse (two equal indices), and removes the
    /// vertices no longer used.
    ///
    /// Vertices are visited in order; each merges into the first earlier kept vertex within
    /// `tolerance` (found by hashing on a grid of cell `tolerance`), so the result is
    /// deterministic and keeps the position and colour of that first vertex. Vertices with
    /// non-finite coordinates are never merged.
    pub fn weld_vertices(&mut self, tolerance: f64) {
        let tol = if tolerance.is_finite() {
            tolerance.max(0.0)
        } else {
            0.0
        };
        let n = self.positions.len();
        let mut remap = vec![u32::MAX; n];
        let mut kept: Vec<u32> = Vec::new();
        if tol == 0.0 {
            let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(n);
            for (i, p) in self.positions.iter().enumerate() {
                // -0.0 and 0.0 are the same point.
                let key = [p.x + 0.0, p.y + 0.0, p.z + 0.0].map(f64::to_bits);
                let finite = p.coords.iter().all(|c| c.is_finite());
                let id = if finite {
                    *seen.entry(key).or_insert_with(|| {
                        kept.push(i as u32);
                        kept.len() as u32 - 1
                    })
                } else {
                    kept.push(i as u32);
                    kept.len() as u32 - 1
                };
                remap[i] = id;
            }
        } else {
            let cell = |x: f64| (x / tol).floor() as i64;
            let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::with_capacity(n);
            let tol2 = tol * tol;
            for (i, p) in self.positions.iter().enumerate() {
                if !p.coords.iter().all(|c| c.is_finite()) {
                    kept.push(i as u32);
                    remap[i] = kept.len() as u32 - 1;
                    continue;
                }
                let c = [cell(p.x), cell(p.y), cell(p.z)];
                let mut best: Option<u32> = None;
                for dz in -1..=1 {
                    for dy in -1..=1 {
                        for dx in -1..=1 {
                            let Some(list) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                                continue;
                            };
                            for &k in list {
                                let q = &self.positions[kept[k as usize] as usize];
                                if (q - p).norm_squared() <= tol2 && best.is_none_or(|b| k < b) {
                                    best = Some(k);
                                }
                            }
                        }
                    }
                }
                remap[i] = match best {
                    Some(k) => k,
                    None => {
                        kept.push(i as u32);
                        let k = kept.len() as u32 - 1;
                        grid.entry(c).or_default().push(k);
                        k
                    }
                };
            }
        }
        self.positions = kept.iter().map(|&i| self.positions[i as usize]).collect();
        if let Some(colours) = &mut self.colours {
            if colours.len() == n {
                *colours = kept.iter().map(|&i| colours[i as usize]).collect();
            }
        }
        let len = self.positions.len() as u32;
        self.triangles = self
            .triangles
            .iter()
            .map(|t| t.map(|i| remap.get(i as usize).copied().unwrap_or(len)))
            .filter(|[a, b, c]| a != b && b != c && a != c)
            .collect();
        self.remove_unreferenced_vertices();
    }

    /// Removes vertices (and their colours) that no triangle uses, keeping the order of the
    /// rest and renumbering the triangles. Triangles with out-of-range indices are dropped.
    pub fn remove_unreferenced_vertices(&mut self) {
        let n = self.positions.len();
        self.triangles
            .retain(|t| t.iter().all(|&i| (i as usize) < n));
        let mut used = vec![false; n];
        for &i in self.triangles.iter().flatten() {
            used[i as usize] = true;
        }
        let mut remap = vec![u32::MAX; n];
        let mut next = 0u32;
        for i in 0..n {
            if used[i] {
                remap[i] = next;
                next += 1;
            }
        }
        if next as usize == n {
            return;
        }
        let mut k = 0;
        self.positions.retain(|_| {
            k += 1;
            used[k - 1]
        });
        if let Some(colours) = &mut self.colours {
            if colours.len() == n {
                let mut k = 0;
                colours.retain(|_| {
                    k += 1;
                    used[k - 1]
                });
            }
        }
        for t in &mut self.triangles {
            *t = t.map(|i| remap[i as usize]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::topology::tests::cube;
    use super::*;
    use nalgebra::Point3;

    /// The cube as a triangle soup (three vertices per triangle), as STL gives it.
    fn soup(m: &Mesh, jitter: f64) -> Mesh {
        let mut positions = Vec::new();
        let mut triangles = Vec::new();
        for (t, tri) in m.triangles.iter().enumerate() {
            let base = positions.len() as u32;
            for (k, &i) in tri.iter().enumerate() {
                let s = ((t * 3 + k) % 7) as f64 / 7.0 - 0.5;
                positions.push(m.positions[i as usize] + nalgebra::Vector3::repeat(s * jitter));
            }
            triangles.push([base, base + 1, base + 2]);
        }
        Mesh::new(positions, triangles)
    }

    #[test]
    fn weld_soup_restores_topology() {
        let c = cube([0.0; 3], 1.0);
        let mut s = soup(&c, 0.0);
        assert!(!s.is_watertight());
        s.weld_vertices(0.0);
        assert_eq!(s.positions.len(), 8);
        assert!(s.is_watertight() && s.is_outward());
        let mut j = soup(&c, 1e-6);
        j.colours = Some(
            (0..j.positions.len())
                .map(|i| [i as f32, 0.0, 0.0, 1.0])
                .collect(),
        );
        j.weld_vertices(1e-5);
        assert_eq!(j.positions.len(), 8);
        assert!(j.is_watertight());
        // The first soup vertex (corner 0 of triangle 0) keeps its colour.
        assert_eq!(j.colours.as_ref().unwrap()[0][0], 0.0);
        assert_eq!(j.colours.as_ref().unwrap().len(), 8);
    }

    #[test]
    fn weld_drops_collapsed_triangles() {
        let mut m = Mesh::new(
            vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(1.0, 1e-9, 0.0),
                Point3::new(5.0, 5.0, 5.0),
            ],
            vec![[0, 1, 2], [0, 3, 1], [1, 3, 2]],
        );
        m.weld_vertices(1e-6);
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        assert_eq!(m.positions.len(), 3);
    }

    #[test]
    fn remove_unreferenced() {
        let mut m = cube([0.0; 3], 1.0);
        m.positions.insert(0, Point3::new(9.0, 9.0, 9.0));
        for t in &mut m.triangles {
            *t = t.map(|i| i + 1);
        }
        m.colours = Some(vec![[0.5; 4]; 9]);
        m.remove_unreferenced_vertices();
        assert_eq!(m.positions.len(), 8);
        assert_eq!(m.colours.as_ref().unwrap().len(), 8);
        assert_eq!(m, {
            let mut c = cube([0.0; 3], 1.0);
            c.colours = Some(vec![[0.5; 4]; 8]);
            c
        });
    }
}
