//! STL: binary writer, binary and ASCII reader.
//!
//! Written by hand rather than with `stl_io` (which the tests use as an independent reader):
//! `stl_io` 0.8 writes an all-zero header (we name mosculp there), tells ASCII from binary by
//! the word "solid" alone (binary files whose header starts with "solid" exist and are then
//! misread), does not check a binary file's size against its triangle count, and reports
//! ASCII errors without line numbers.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::io::{self, BufWriter, Write};
use std::path::Path;

use nalgebra::Point3;

use super::validate::{check_f32_range, check_mesh};
use super::{write_atomic, ExportError, STREAM_LABEL};
use crate::mesh::Mesh;

/// Size of the binary header plus the triangle count.
const PREAMBLE: usize = 84;
/// Size of one binary triangle record: normal, three corners (12 `f32`), attribute `u16`.
const RECORD: usize = 50;

/// Writes `mesh` as binary STL to `path`, atomically.
///
/// Coordinates are written as given (STL has no unit; print jobs are in millimetres), rounded
/// to `f32`. Each facet normal is the unit normal of the triangle's counter-clockwise winding
/// (zero for a degenerate triangle). The 80-byte header names mosculp and its version, and
/// does not start with "solid", so no reader mistakes the file for ASCII STL. Vertex colours
/// are not written (STL has no standard colour).
///
/// # Errors
/// [`ExportError::InvalidInput`] for non-finite coordinates, coordinates beyond the `f32`
/// range, indices out of range or more than `u32::MAX` triangles; [`ExportError::Io`] if the
/// file cannot be written.
pub fn write_stl(mesh: &Mesh, path: &Path) -> Result<(), ExportError> {
    check_stl(mesh, path)?;
    write_atomic(path, |w| write_binary(mesh, w))
}

/// [`write_stl`] to any writer (errors name the file `<stream>`).
///
/// # Errors
/// As [`write_stl`].
pub fn write_stl_to(mesh: &Mesh, w: impl Write) -> Result<(), ExportError> {
    let label = Path::new(STREAM_LABEL);
    check_stl(mesh, label)?;
    write_binary(mesh, w).map_err(|e| ExportError::io(label, e))
}

fn check_stl(mesh: &Mesh, path: &Path) -> Result<(), ExportError> {
    check_mesh(mesh, path, "mesh")?;
    check_f32_range(mesh, path, "mesh")?;
    if u32::try_from(mesh.triangles.len()).is_err() {
        return Err(ExportError::invalid(path, "more than 2^32 - 1 triangles"));
    }
    Ok(())
}

fn write_binary(mesh: &Mesh, w: impl Write) -> io::Result<()> {
    let mut w = BufWriter::new(w);
    let mut header = [b' '; 80];
    let text = concat!("mosculp ", env!("CARGO_PKG_VERSION"), " binary STL");
    header[..text.len()].copy_from_slice(text.as_bytes());
    w.write_all(&header)?;
    w.write_all(&(mesh.triangles.len() as u32).to_le_bytes())?;
    let mut rec = [0u8; RECORD];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let n = mesh.triangle_normal(t);
        let corners = tri.map(|i| mesh.positions[i as usize].coords);
        let floats = [n, corners[0], corners[1], corners[2]];
        for (k, v) in floats.iter().enumerate() {
            for j in 0..3 {
                let at = 12 * k + 4 * j;
                rec[at..at + 4].copy_from_slice(&(v[j] as f32).to_le_bytes());
            }
        }
        w.write_all(&rec)?;
    }
    w.flush()
}

/// Reads a binary or ASCII STL file, welding corners with bit-identical coordinates into
/// shared vertices so the mesh's topology is visible. Coordinates are returned as stored (no
/// unit); facet normals in the file are ignored, the winding is trusted.
///
/// The format is told by content, not by the first word alone: a file whose size is exactly
/// `84 + 50 n` for the `n` in its header is binary (binary headers may begin with "solid");
/// otherwise a file that starts with "solid" is parsed as ASCII; anything else is binary.
///
/// # Errors
/// [`ExportError::Io`] if the file cannot be read; [`ExportError::Malformed`] for a binary
/// file that is too short, truncated, or has a non-finite coordinate (naming the triangle and
/// byte offset); [`ExportError::Parse`] for an ASCII file that does not parse (naming the
/// line).
pub fn read_stl(path: &Path) -> Result<Mesh, ExportError> {
    let bytes = std::fs::read(path).map_err(|e| ExportError::io(path, e))?;
    parse_stl(&bytes, path)
}

/// Parses STL bytes; `path` names the source in errors.
pub(crate) fn parse_stl(bytes: &[u8], path: &Path) -> Result<Mesh, ExportError> {
    if binary_size_matches(bytes) || !starts_with_solid(bytes) {
        return parse_binary(bytes, path);
    }
    match parse_ascii(bytes, path) {
        Ok(m) => Ok(m),
        // A binary file whose header begins with "solid" but whose size is wrong (truncated):
        // the binary diagnosis is the useful one when the body is not text.
        Err(e) if bytes.len() >= PREAMBLE && looks_binary(&bytes[PREAMBLE..]) => {
            parse_binary(bytes, path).and(Err(e))
        }
        Err(e) => Err(e),
    }
}

fn binary_count(bytes: &[u8]) -> Option<u64> {
    let c = bytes.get(80..PREAMBLE)?;
    Some(u64::from(u32::from_le_bytes([c[0], c[1], c[2], c[3]])))
}

fn binary_size_matches(bytes: &[u8]) -> bool {
    binary_count(bytes).is_some_and(|n| PREAMBLE as u64 + RECORD as u64 * n == bytes.len() as u64)
}

/// Whether the file begins (after an optional UTF-8 byte-order mark and blanks) with the
/// word "solid", in any case, followed by a blank or the end.
fn starts_with_solid(bytes: &[u8]) -> bool {
    let b = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let start = b
        .iter()
        .position(|c| !c.is_ascii_whitespace())
        .unwrap_or(b.len());
    let b = &b[start..];
    b.len() >= 5
        && b[..5].eq_ignore_ascii_case(b"solid")
        && b.get(5).is_none_or(|c| c.is_ascii_whitespace())
}

fn looks_binary(body: &[u8]) -> bool {
    body.iter()
        .take(4096)
        .any(|&c| c == 0 || (c < 0x20 && !c.is_ascii_whitespace()))
}

fn parse_binary(bytes: &[u8], path: &Path) -> Result<Mesh, ExportError> {
    let Some(n) = binary_count(bytes) else {
        return Err(ExportError::malformed(
            path,
            "header",
            format!(
                "{} bytes is too short for binary STL (header and count need 84) and it is \
                 not ASCII STL (no leading \"solid\")",
                bytes.len()
            ),
        ));
    };
    let need = PREAMBLE as u64 + RECORD as u64 * n;
    if (bytes.len() as u64) < need {
        let whole = (bytes.len() - PREAMBLE) / RECORD;
        return Err(ExportError::malformed(
            path,
            format!("triangle {whole} (byte {})", PREAMBLE + whole * RECORD),
            format!(
                "truncated binary STL: the header announces {n} triangles ({need} bytes), the \
                 file has {} bytes",
                bytes.len()
            ),
        ));
    }
    // Trailing bytes beyond the announced triangles are ignored: the count is explicit.
    let mut weld = Welder::default();
    for t in 0..n as usize {
        let at = PREAMBLE + t * RECORD;
        let f = |k: usize| {
            let o = at + 4 * k;
            f32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]])
        };
        let mut corners = [[0f32; 3]; 3];
        for (j, c) in corners.iter_mut().enumerate() {
            *c = [f(3 + 3 * j), f(4 + 3 * j), f(5 + 3 * j)];
            if !c.iter().all(|x| x.is_finite()) {
                return Err(ExportError::malformed(
                    path,
                    format!("triangle {t} (byte {at})"),
                    format!("corner {j} has a non-finite coordinate {c:?}"),
                ));
            }
        }
        weld.push_polygon(&corners);
    }
    Ok(weld.mesh)
}

/// Whitespace-separated words of a text with their 1-based line numbers.
struct Words<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    line: usize,
    words: std::str::SplitWhitespace<'a>,
}

impl<'a> Words<'a> {
    fn new(text: &'a str) -> Self {
        Self {
            lines: text.lines().enumerate(),
            line: 0,
            words: "".split_whitespace(),
        }
    }

    fn next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            if let Some(w) = self.words.next() {
                return Some((self.line, w));
            }
            let (i, l) = self.lines.next()?;
            self.line = i + 1;
            self.words = l.split_whitespace();
        }
    }

    /// Drops the rest of the current line (a solid's name).
    fn skip_line(&mut self) {
        self.words = "".split_whitespace();
    }

    fn line(&self) -> usize {
        self.line.max(1)
    }
}

fn parse_ascii(bytes: &[u8], path: &Path) -> Result<Mesh, ExportError> {
    let text = String::from_utf8_lossy(bytes);
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(&text);
    let mut words = Words::new(text);
    let mut weld = Welder::default();
    let mut solids = 0usize;
    let err = |line: usize, m: String| ExportError::parse(path, line, m);
    loop {
        match words.next() {
            None if solids > 0 => return Ok(weld.mesh),
            None => return Err(err(words.line(), "empty file".into())),
            Some((_, w)) if w.eq_ignore_ascii_case("solid") => words.skip_line(),
            Some((l, w)) => return Err(err(l, format!("expected \"solid\", found {w:?}"))),
        }
        solids += 1;
        loop {
            let (l, w) = words.next().ok_or_else(|| {
                err(
                    words.line(),
                    "file ends inside a solid (no endsolid)".into(),
                )
            })?;
            if w.eq_ignore_ascii_case("endsolid") {
                words.skip_line();
                break;
            }
            if !w.eq_ignore_ascii_case("facet") {
                return Err(err(
                    l,
                    format!("expected \"facet\" or \"endsolid\", found {w:?}"),
                ));
            }
            expect(&mut words, "normal", path)?;
            for _ in 0..3 {
                // Facet normals are read for syntax only; writers emit NaN for degenerate
                // facets, and the winding decides the orientation anyway.
                number(&mut words, path, true)?;
            }
            expect(&mut words, "outer", path)?;
            expect(&mut words, "loop", path)?;
            let mut corners: Vec<[f32; 3]> = Vec::with_capacity(3);
            let loop_line = words.line();
            loop {
                let (l, w) = words
                    .next()
                    .ok_or_else(|| err(words.line(), "file ends inside a facet".into()))?;
                if w.eq_ignore_ascii_case("endloop") {
                    if corners.len() < 3 {
                        return Err(err(
                            l,
                            format!("facet has {} vertices, needs 3", corners.len()),
                        ));
                    }
                    break;
                }
                if !w.eq_ignore_ascii_case("vertex") {
                    return Err(err(
                        l,
                        format!("expected \"vertex\" or \"endloop\", found {w:?}"),
                    ));
                }
                let mut c = [0f32; 3];
                for x in &mut c {
                    *x = number(&mut words, path, false)?;
                }
                corners.push(c);
            }
            debug_assert!(loop_line > 0);
            expect(&mut words, "endfacet", path)?;
            weld.push_polygon(&corners);
        }
    }
}

fn expect(words: &mut Words, keyword: &str, path: &Path) -> Result<(), ExportError> {
    match words.next() {
        Some((_, w)) if w.eq_ignore_ascii_case(keyword) => Ok(()),
        Some((l, w)) => Err(ExportError::parse(
            path,
            l,
            format!("expected {keyword:?}, found {w:?}"),
        )),
        None => Err(ExportError::parse(
            path,
            words.line(),
            format!("file ends, expected {keyword:?}"),
        )),
    }
}

fn number(words: &mut Words, path: &Path, allow_non_finite: bool) -> Result<f32, ExportError> {
    let Some((l, w)) = words.next() else {
        return Err(ExportError::parse(
            path,
            words.line(),
            "file ends, expected a number",
        ));
    };
    let x: f32 = w
        .parse()
        .map_err(|_| ExportError::parse(path, l, format!("expected a number, found {w:?}")))?;
    if !allow_non_finite && !x.is_finite() {
        return Err(ExportError::parse(
            path,
            l,
            format!("non-finite coordinate {w:?}"),
        ));
    }
    Ok(x)
}

/// Builds an indexed mesh from STL corners.
///
/// Corners are welded by exact equality of their `f32` bits (after mapping -0 to +0), not by a
/// distance tolerance: an STL writer converts each shared vertex to `f32` once and emits that
/// same value in every facet around it, so equal bits recover the original sharing exactly,
/// while a tolerance could merge distinct nearby vertices and change the topology.
#[derive(Default)]
struct Welder {
    mesh: Mesh,
    index: HashMap<[u32; 3], u32, BuildHasherDefault<WeldHasher>>,
}

/// A multiply-rotate hash (as rustc's FxHash) for the welding map, about three times faster
/// than the default SipHash on millions of corners. Its weakness against crafted collisions
/// costs at worst time, never correctness, on a file the user chose to read.
#[derive(Default)]
struct WeldHasher(u64);

impl Hasher for WeldHasher {
    fn write(&mut self, bytes: &[u8]) {
        for c in bytes.chunks(4) {
            let mut w = [0u8; 4];
            w[..c.len()].copy_from_slice(c);
            self.write_u32(u32::from_le_bytes(w));
        }
    }

    fn write_u32(&mut self, x: u32) {
        self.0 = (self.0.rotate_left(5) ^ u64::from(x)).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl Welder {
    /// Adds a polygon (three or more corners) as a triangle fan.
    fn push_polygon(&mut self, corners: &[[f32; 3]]) {
        let ids: Vec<u32> = corners.iter().map(|c| self.vertex(*c)).collect();
        for k in 1..ids.len() - 1 {
            self.mesh.triangles.push([ids[0], ids[k], ids[k + 1]]);
        }
    }

    fn vertex(&mut self, c: [f32; 3]) -> u32 {
        let key = c.map(|x| (x + 0.0).to_bits());
        let positions = &mut self.mesh.positions;
        *self.index.entry(key).or_insert_with(|| {
            positions.push(Point3::new(
                f64::from(c[0]),
                f64::from(c[1]),
                f64::from(c[2]),
            ));
            (positions.len() - 1) as u32
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::tetra;

    fn p() -> &'static Path {
        Path::new("m.stl")
    }

    fn binary(mesh: &Mesh) -> Vec<u8> {
        let mut v = Vec::new();
        write_stl_to(mesh, &mut v).unwrap();
        v
    }

    #[test]
    fn binary_layout_and_normals() {
        let bytes = binary(&tetra());
        assert_eq!(bytes.len(), 84 + 4 * 50);
        assert!(bytes.starts_with(b"mosculp "));
        assert_eq!(u32::from_le_bytes(bytes[80..84].try_into().unwrap()), 4);
        // Triangle 0 = [0, 2, 1] lies in z = 0 and winds clockwise seen from +z: normal -z.
        let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap());
        assert_eq!([f(84), f(88), f(92)], [0.0, 0.0, -1.0]);
        // Triangle 2 = [1, 2, 3]: the slanted face, normal (1,1,1)/sqrt 3.
        let s = 1.0 / 3f32.sqrt();
        let at = 84 + 2 * 50;
        for k in 0..3 {
            assert!((f(at + 4 * k) - s).abs() < 1e-6);
        }
    }

    #[test]
    fn binary_round_trip_welds_back_to_the_same_topology() {
        // Welding numbers vertices in order of first use, so compare triangles by their
        // corner positions, and the vertex count (4 = fully shared).
        let m = tetra();
        let back = parse_stl(&binary(&m), p()).unwrap();
        let corners = |m: &Mesh| -> Vec<[Point3<f64>; 3]> {
            m.triangles
                .iter()
                .map(|t| t.map(|i| m.positions[i as usize]))
                .collect()
        };
        assert_eq!(back.positions.len(), 4);
        assert_eq!(corners(&back), corners(&m));
    }

    #[test]
    fn binary_header_starting_with_solid_is_still_binary() {
        let mut bytes = binary(&tetra());
        bytes[..6].copy_from_slice(b"solid ");
        assert_eq!(parse_stl(&bytes, p()).unwrap().triangles.len(), 4);
        // Truncated too: the binary diagnosis wins over an ASCII one.
        bytes.truncate(84 + 50 * 3 + 7);
        let e = parse_stl(&bytes, p()).unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("triangle 3"), "{e}");
    }

    #[test]
    fn ascii_with_polygons_names_and_crlf() {
        let text =
            "solid my part\r\n facet normal nan nan nan\r\n  outer loop\r\n   vertex 0 0 0\r\n\
                    vertex 1 0 0\r\n vertex 1 1 0\r\n vertex 0 1 0\r\n endloop\r\n endfacet\r\n\
                    endsolid my part\r\nsolid second\nfacet normal 0 0 1 outer loop vertex 0 0 0 \
                    vertex -0 1 0 vertex 0 0 1e0 endloop endfacet endsolid\n";
        let m = parse_stl(text.as_bytes(), p()).unwrap();
        // The quad fans into two triangles; the second solid's corners weld with the first's
        // (including -0 with +0).
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        assert_eq!(m.positions.len(), 5);
    }

    #[test]
    fn ascii_errors_name_the_line() {
        let text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n";
        let e = parse_stl(text.as_bytes(), p()).unwrap_err();
        assert!(matches!(e, ExportError::Parse { line: 5, .. }), "{e}");
        assert!(e.to_string().starts_with("m.stl: line 5:"), "{e}");
        let text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n";
        let e = parse_stl(text.as_bytes(), p()).unwrap_err();
        assert!(matches!(e, ExportError::Parse { line: 6, .. }), "{e}");
        let e = parse_stl(b"solid x\nfacet normal 0 0 1\nouter lop\n", p()).unwrap_err();
        assert!(matches!(e, ExportError::Parse { line: 3, .. }), "{e}");
    }

    #[test]
    fn binary_errors_name_the_place() {
        let e = parse_stl(b"tiny", p()).unwrap_err().to_string();
        assert!(e.contains("too short"), "{e}");
        let mut bytes = binary(&tetra());
        // Corner 1 of triangle 2, y coordinate.
        let at = 84 + 2 * 50 + 12 + 12 + 4;
        bytes[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let e = parse_stl(&bytes, p()).unwrap_err().to_string();
        assert!(
            e.contains("triangle 2 (byte 184)") && e.contains("corner 1"),
            "{e}"
        );
    }

    #[test]
    fn writer_refuses_unrepresentable_meshes() {
        let mut m = tetra();
        m.positions[1].x = 1e300;
        assert!(write_stl_to(&m, Vec::new()).is_err());
        m.positions[1].x = f64::INFINITY;
        assert!(write_stl_to(&m, Vec::new()).is_err());
    }
}
