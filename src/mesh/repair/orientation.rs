//! Orientation of a mesh from elsewhere: triangles wound against their neighbours turned to
//! agree, then every shell turned to face outward.

use crate::mesh::{Aabb, EdgeTopology, Mesh};
use std::collections::VecDeque;

/// What [`orient`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Orientation {
    /// Triangles turned to agree with their neighbours across shared edges.
    pub flipped_triangles: usize,
    /// Shells (edge-connected pieces) turned the right way out, having enclosed negative
    /// volume.
    pub turned_shells: usize,
}

impl Orientation {
    /// A note for the print report, or `None` when nothing was turned.
    pub fn note(&self) -> Option<String> {
        let mut parts = Vec::new();
        if self.flipped_triangles > 0 {
            parts.push(format!(
                "turned {} triangle{} to agree with {} neighbours",
                self.flipped_triangles,
                plural(self.flipped_triangles),
                if self.flipped_triangles == 1 {
                    "its"
                } else {
                    "their"
                }
            ));
        }
        if self.turned_shells > 0 {
            parts.push(format!(
                "turned {} inside-out shell{} the right way out",
                self.turned_shells,
                plural(self.turned_shells)
            ));
        }
        (!parts.is_empty()).then(|| parts.join(", "))
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// Orients `mesh`: across every edge shared by exactly two triangles, the second is turned to
/// traverse it opposite to the first (breadth first from the lowest triangle of each shell;
/// on a one-sided surface the last disagreement stays), then each shell whose signed volume
/// (about its own box centre) is negative is turned inside out. Meaningful for closed
/// shells: before [`super::fill_holes`], use [`orient_consistently`].
pub fn orient(mesh: &mut Mesh) -> Orientation {
    let (flipped_triangles, shell, shells) = agree(mesh);
    Orientation {
        flipped_triangles,
        turned_shells: turn_outward(mesh, &shell, shells),
    }
}

/// The first half of [`orient`]: triangles turned to agree with their neighbours, shells
/// left facing as they are (an open shell has no outside yet). Returns the triangles turned.
pub fn orient_consistently(mesh: &mut Mesh) -> usize {
    agree(mesh).0
}

/// Turns triangles to agree across two-triangle edges; returns how many, and each
/// triangle's shell (edge-connected piece) and the number of shells.
fn agree(mesh: &mut Mesh) -> (usize, Vec<u32>, u32) {
    let n = mesh.triangles.len();
    let topo = EdgeTopology::new(mesh);
    // Neighbours across two-triangle edges: (triangle, whether both traverse it alike).
    let mut neighbours: Vec<Vec<(u32, bool)>> = vec![Vec::new(); n];
    for e in 0..topo.edge_count() {
        if let [h1, h2] = *topo.half_edges(e) {
            let (t1, t2) = (h1 as usize / 3, h2 as usize / 3);
            let from = |h: u32| mesh.triangles[h as usize / 3][h as usize % 3];
            let alike = from(h1) == from(h2);
            neighbours[t1].push((t2 as u32, alike));
            neighbours[t2].push((t1 as u32, alike));
        }
    }
    let mut flip = vec![false; n];
    let mut shell = vec![u32::MAX; n];
    let mut shells = 0u32;
    let mut queue = VecDeque::new();
    for seed in 0..n {
        if shell[seed] != u32::MAX {
            continue;
        }
        shell[seed] = shells;
        queue.push_back(seed);
        while let Some(t) = queue.pop_front() {
            for &(u, alike) in &neighbours[t] {
                let u = u as usize;
                if shell[u] == u32::MAX {
                    shell[u] = shells;
                    flip[u] = flip[t] ^ alike;
                    queue.push_back(u);
                }
            }
        }
        shells += 1;
    }
    for (t, tri) in mesh.triangles.iter_mut().enumerate() {
        if flip[t] {
            tri.swap(1, 2);
        }
    }
    (flip.iter().filter(|&&f| f).count(), shell, shells)
}

/// Turns inside out every shell of negative signed volume; returns how many.
fn turn_outward(mesh: &mut Mesh, shell: &[u32], shells: u32) -> usize {
    // Signed volume per shell, about the shell's box centre.
    let mut boxes: Vec<Option<Aabb>> = vec![None; shells as usize];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let s = shell[t] as usize;
        for &i in tri {
            let p = mesh.positions[i as usize];
            match &mut boxes[s] {
                Some(b) => b.include(&p),
                slot => *slot = Some(Aabb::new(p, p)),
            }
        }
    }
    let mut volume = vec![0.0; shells as usize];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let s = shell[t] as usize;
        let c = boxes[s]
            .as_ref()
            .map_or(nalgebra::Point3::origin(), Aabb::center);
        let [a, b, d] = tri.map(|i| mesh.positions[i as usize] - c);
        volume[s] += a.dot(&b.cross(&d)) / 6.0;
    }
    for (t, tri) in mesh.triangles.iter_mut().enumerate() {
        if volume[shell[t] as usize] < 0.0 {
            tri.swap(1, 2);
        }
    }
    volume.iter().filter(|&&v| v < 0.0).count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::{box_mesh, uv_sphere};

    #[test]
    fn scrambled_and_inverted_shells_come_out_outward() {
        let mut m = box_mesh([0.0; 3], [1.0; 3]);
        for t in [1, 4, 7] {
            m.triangles[t].swap(1, 2);
        }
        let mut s = uv_sphere([5.0, 0.0, 0.0], 1.0, 6, 8);
        s.flip_winding();
        m.append(&s);
        let o = orient(&mut m);
        assert!(m.is_consistently_oriented() && m.is_outward());
        assert_eq!(o.turned_shells, 1);
        assert!(
            o.flipped_triangles == 3 || o.flipped_triangles == 9,
            "{o:?}"
        );
        assert!(o.note().unwrap().contains("inside-out shell"));
        let again = orient(&mut m);
        assert_eq!(again, Orientation::default());
        assert!(again.note().is_none());
    }
}
