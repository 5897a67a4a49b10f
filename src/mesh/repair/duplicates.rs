//! Duplicates in a mesh from elsewhere: coincident vertices (an STL gives every triangle its
//! own three), repeated triangles and triangles that collapse to an edge or a point.

use crate::mesh::Mesh;
use std::collections::HashSet;

/// What [`drop_duplicates`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Duplicates {
    /// Vertices merged into an earlier one at the same position (or dropped unused).
    pub merged_vertices: usize,
    /// Triangles dropped: a repeat of an earlier one (the same three vertices, either
    /// winding) or collapsed (two corners the same vertex).
    pub dropped_triangles: usize,
}

impl Duplicates {
    /// A note for the print report, or `None` when nothing was done. Merging the vertices of a
    /// triangle soup is routine and is not named unless triangles were dropped too.
    pub fn note(&self) -> Option<String> {
        (self.dropped_triangles > 0).then(|| {
            format!(
                "dropped {} duplicate or collapsed triangle{}",
                self.dropped_triangles,
                if self.dropped_triangles == 1 { "" } else { "s" }
            )
        })
    }
}

/// Merges vertices at exactly the same position ([`Mesh::weld_vertices`] with tolerance 0),
/// then drops triangles that collapse or repeat an earlier triangle's three vertices (in
/// either winding: a wall and its back face enclose nothing), keeping the first.
pub fn drop_duplicates(mesh: &mut Mesh) -> Duplicates {
    let (vertices, triangles) = (mesh.positions.len(), mesh.triangles.len());
    mesh.weld_vertices(0.0);
    let mut seen: HashSet<[u32; 3]> = HashSet::with_capacity(mesh.triangles.len());
    mesh.triangles.retain(|t| {
        let mut key = *t;
        key.sort_unstable();
        key[0] != key[1] && key[1] != key[2] && seen.insert(key)
    });
    mesh.remove_unreferenced_vertices();
    Duplicates {
        merged_vertices: vertices - mesh.positions.len(),
        dropped_triangles: triangles - mesh.triangles.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    #[test]
    fn a_soup_with_a_repeated_and_a_reversed_triangle_is_welded_to_the_box() {
        let cube = box_mesh([0.0; 3], [1.0; 3]);
        let mut soup = Mesh::default();
        for t in cube
            .triangles
            .iter()
            .chain([&cube.triangles[0], &cube.triangles[3]])
        {
            let base = soup.positions.len() as u32;
            soup.positions.extend(t.map(|i| cube.positions[i as usize]));
            soup.triangles.push([base, base + 1, base + 2]);
        }
        // The repeat of triangle 3 reversed.
        let last = soup.triangles.len() - 1;
        soup.triangles[last].swap(1, 2);
        let d = drop_duplicates(&mut soup);
        assert_eq!(d.dropped_triangles, 2);
        assert_eq!(soup.positions.len(), 8);
        assert_eq!(d.merged_vertices, 3 * 14 - 8);
        assert!(soup.is_watertight() && soup.is_outward());
        assert_eq!(
            d.note().unwrap(),
            "dropped 2 duplicate or collapsed triangles"
        );
    }
}
