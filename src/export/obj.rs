//! Wavefront OBJ: a reader for user meshes and a writer for the reference corpus.
//!
//! Only geometry is kept: `v` (with the common `v x y z r g b` vertex-colour extension, read
//! as sRGB) and `f` (any of the `v`, `v/vt`, `v//vn`, `v/vt/vn` forms, negative indices
//! relative to the vertices so far, polygons fan-triangulated). Texture coordinates,
//! normals, groups, materials and other statements are ignored.

use std::fmt::Write as _;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use nalgebra::Point3;

use super::srgb::{linear_to_srgb, srgb_to_linear};
use super::validate::check_mesh;
use super::{write_atomic, ExportError, STREAM_LABEL};
use crate::mesh::{Mesh, Rgba};

/// Reads an OBJ file into one mesh (all groups and objects together), coordinates as stored.
///
/// Vertex colours are kept only when every vertex has one; they are taken to be sRGB in
/// `[0, 1]` (as MeshLab and trimesh write them) and converted to linear.
///
/// # Errors
/// [`ExportError::Io`] if the file cannot be read; [`ExportError::Parse`] naming the line for
/// a malformed number, a vertex with the wrong number of values, a face with fewer than three
/// corners, or a face index that is zero or out of range.
pub fn read_obj(path: &Path) -> Result<Mesh, ExportError> {
    let bytes = std::fs::read(path).map_err(|e| ExportError::io(path, e))?;
    parse_obj(&String::from_utf8_lossy(&bytes), path)
}

pub(crate) fn parse_obj(text: &str, path: &Path) -> Result<Mesh, ExportError> {
    let mut positions = Vec::new();
    let mut colours: Vec<Option<Rgba>> = Vec::new();
    // Triangles with positive indices are checked once all vertices are known (some writers
    // put faces before the vertices they use); the line is kept for the error.
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut triangle_lines: Vec<usize> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("");
        let mut words = content.split_whitespace();
        let Some(keyword) = words.next() else {
            continue;
        };
        let err = |m: String| ExportError::parse(path, line, m);
        match keyword {
            "v" => {
                let vals = words
                    .map(|w| {
                        w.parse::<f64>()
                            .ok()
                            .filter(|x| x.is_finite())
                            .ok_or_else(|| err(format!("expected a finite number, found {w:?}")))
                    })
                    .collect::<Result<Vec<f64>, _>>()?;
                // 3: x y z; 4: x y z w (the weight is ignored); 6: x y z r g b.
                let colour = match vals.len() {
                    3 | 4 => None,
                    6 => Some([
                        srgb_to_linear(vals[3] as f32),
                        srgb_to_linear(vals[4] as f32),
                        srgb_to_linear(vals[5] as f32),
                        1.0,
                    ]),
                    n => return Err(err(format!("a vertex needs 3, 4 or 6 numbers, found {n}"))),
                };
                positions.push(Point3::new(vals[0], vals[1], vals[2]));
                colours.push(colour);
            }
            "f" => {
                let mut corners = Vec::with_capacity(4);
                for w in words {
                    let first = w.split('/').next().unwrap_or("");
                    let k: i64 = first
                        .parse()
                        .map_err(|_| err(format!("expected a vertex index, found {w:?}")))?;
                    let index = if k > 0 {
                        k - 1
                    } else if k < 0 {
                        let r = positions.len() as i64 + k;
                        if r < 0 {
                            return Err(err(format!(
                                "relative index {k} reaches before the first vertex ({} so far)",
                                positions.len()
                            )));
                        }
                        r
                    } else {
                        return Err(err("vertex index 0 (OBJ indices start at 1)".into()));
                    };
                    let index = u32::try_from(index)
                        .map_err(|_| err(format!("vertex index {k} is too large")))?;
                    corners.push(index);
                }
                if corners.len() < 3 {
                    return Err(err(format!(
                        "a face needs 3 corners, found {}",
                        corners.len()
                    )));
                }
                for k in 1..corners.len() - 1 {
                    triangles.push([corners[0], corners[k], corners[k + 1]]);
                    triangle_lines.push(line);
                }
            }
            _ => {}
        }
    }
    let n = positions.len();
    if let Some((t, tri)) = triangles
        .iter()
        .enumerate()
        .find(|(_, tri)| tri.iter().any(|&i| i as usize >= n))
    {
        let bad = tri.iter().find(|&&i| i as usize >= n).copied().unwrap_or(0);
        return Err(ExportError::parse(
            path,
            triangle_lines[t],
            format!(
                "vertex index {} is out of range ({n} vertices in the file)",
                bad + 1
            ),
        ));
    }
    let colours = if !colours.is_empty() && colours.iter().all(Option::is_some) {
        Some(colours.into_iter().flatten().collect())
    } else {
        None
    };
    Ok(Mesh {
        positions,
        triangles,
        colours,
    })
}

/// Writes `mesh` as OBJ to `path`, atomically: `v x y z` lines (`v x y z r g b` with sRGB
/// colours when the mesh has vertex colours; alpha is dropped), then `f a b c` lines with
/// 1-based indices. Coordinates are written exactly (shortest round-trip decimal), as given.
///
/// # Errors
/// [`ExportError::InvalidInput`] for non-finite coordinates or colours, or indices out of
/// range; [`ExportError::Io`] if the file cannot be written.
pub fn write_obj(mesh: &Mesh, path: &Path) -> Result<(), ExportError> {
    check_mesh(mesh, path, "mesh")?;
    write_atomic(path, |w| write_text(mesh, w))
}

/// [`write_obj`] to any writer (errors name the file `<stream>`).
///
/// # Errors
/// As [`write_obj`].
pub fn write_obj_to(mesh: &Mesh, w: impl Write) -> Result<(), ExportError> {
    let label = Path::new(STREAM_LABEL);
    check_mesh(mesh, label, "mesh")?;
    write_text(mesh, w).map_err(|e| ExportError::io(label, e))
}

fn write_text(mesh: &Mesh, w: impl Write) -> io::Result<()> {
    let mut w = BufWriter::new(w);
    writeln!(w, "# mosculp {}", env!("CARGO_PKG_VERSION"))?;
    writeln!(
        w,
        "# {} vertices, {} triangles",
        mesh.positions.len(),
        mesh.triangles.len()
    )?;
    let mut line = String::new();
    for (i, p) in mesh.positions.iter().enumerate() {
        line.clear();
        let _ = write!(line, "v {} {} {}", p.x, p.y, p.z);
        if let Some(c) = mesh.colours.as_ref().and_then(|c| c.get(i)) {
            let [r, g, b] = [c[0], c[1], c[2]].map(linear_to_srgb);
            let _ = write!(line, " {r} {g} {b}");
        }
        writeln!(w, "{line}")?;
    }
    for [a, b, c] in &mesh.triangles {
        writeln!(w, "f {} {} {}", a + 1, b + 1, c + 1)?;
    }
    w.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> &'static Path {
        Path::new("m.obj")
    }

    #[test]
    fn faces_in_all_forms_with_negative_indices_and_polygons() {
        let text = "# a square and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n\
                    vt 0 0\nvn 0 0 1\ng quad\nf 1/1/1 2/1/1 3//1 4 # quad\nv 0 0 1\n\
                    f -1 -5 -4\nusemtl x\n";
        let m = parse_obj(text, p()).unwrap();
        assert_eq!(m.positions.len(), 5);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [4, 0, 1]]);
        assert!(m.colours.is_none());
    }

    #[test]
    fn vertex_colours_are_srgb() {
        let m = parse_obj(
            "v 0 0 0 1 0.5 0\nv 1 0 0 0 0 1\nv 0 1 0 1 1 1\nf 1 2 3\n",
            p(),
        )
        .unwrap();
        let c = m.colours.unwrap();
        assert!((c[0][1] - 0.214_041).abs() < 1e-5, "{:?}", c[0]);
        assert_eq!(c[1], [0.0, 0.0, 1.0, 1.0]);
    }

    #[test]
    fn errors_name_the_line() {
        let cases: [(&str, usize, &str); 5] = [
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "out of range"),
            ("v 0 0 0\nv 1 0 0\nf 1 2 0\n", 3, "index 0"),
            ("v 0 0 0\n\nf -2 1 1\n", 3, "before the first"),
            ("v 0 0\n", 1, "3, 4 or 6"),
            ("v 0 0 0\nv 1 x 0\n", 2, "\"x\""),
        ];
        for (text, line, needle) in cases {
            let e = parse_obj(text, p()).unwrap_err();
            let s = e.to_string();
            assert!(
                matches!(e, ExportError::Parse { line: l, .. } if l == line),
                "{s}"
            );
            assert!(s.starts_with("m.obj: line") && s.contains(needle), "{s}");
        }
    }

    #[test]
    fn round_trip_is_exact_in_geometry() {
        let m = Mesh {
            positions: vec![
                Point3::new(0.1, -2.5e-7, 3.0),
                Point3::new(1.0 / 3.0, 0.0, 1e12),
                Point3::new(-0.0, 7.0, 2.0),
            ],
            triangles: vec![[0, 1, 2]],
            colours: Some(vec![[0.5, 0.25, 1.0, 1.0]; 3]),
        };
        let mut v = Vec::new();
        write_obj_to(&m, &mut v).unwrap();
        let back = parse_obj(std::str::from_utf8(&v).unwrap(), p()).unwrap();
        assert_eq!(back.positions, m.positions);
        assert_eq!(back.triangles, m.triangles);
        for (a, b) in back.colours.unwrap().iter().zip(m.colours.unwrap()) {
            for k in 0..4 {
                assert!((a[k] - b[k]).abs() < 1e-5);
            }
        }
    }
}
