//! The reference corpus: `reference/corpus/index.json` lists the cases; each case is a JSON
//! file `{case, kind, description, input, expected}` beside its input files (paths in
//! `input` are relative to the JSON's folder). See `reference/README.md`.

use std::fs;
use std::path::{Path, PathBuf};

use mosculp::mesh::Mesh;
use nalgebra::Point3;
use serde_json::Value;

/// The corpus folder of this checkout.
pub fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("reference")
        .join("corpus")
}

/// One reference case.
#[derive(Clone, Debug)]
pub struct Case {
    /// The case's JSON file.
    pub json: PathBuf,
    /// The case name (the JSON's stem).
    pub name: String,
    /// `mesh`, `stl`, `boolean`, `grid`, `smoothing`, `swept` or `threemf`.
    pub kind: String,
    /// What the case is, in words.
    pub description: String,
    /// What the case was computed from.
    pub input: Value,
    /// The references.
    pub expected: Value,
}

impl Case {
    /// Reads one case JSON.
    pub fn load(json: &Path) -> Case {
        let text = fs::read_to_string(json)
            .unwrap_or_else(|e| panic!("{}: cannot read: {e}", json.display()));
        let v: Value = serde_json::from_str(&text)
            .unwrap_or_else(|e| panic!("{}: bad JSON: {e}", json.display()));
        Case {
            json: json.to_path_buf(),
            name: v["case"].as_str().expect("case name").to_string(),
            kind: v["kind"].as_str().expect("case kind").to_string(),
            description: v["description"].as_str().unwrap_or("").to_string(),
            input: v["input"].clone(),
            expected: v["expected"].clone(),
        }
    }

    /// The path of the input file named by `input[key]`.
    pub fn input_path(&self, key: &str) -> PathBuf {
        let rel = self.input[key]
            .as_str()
            .unwrap_or_else(|| panic!("{}: input.{key} is not a path", self.name));
        self.json.parent().expect("case folder").join(rel)
    }

    /// `expected` at a JSON pointer, read by `read` (one of `Value::as_*`); `what` names
    /// the type in the panic message of a missing or mistyped entry.
    fn typed<T>(&self, pointer: &str, read: fn(&Value) -> Option<T>, what: &str) -> T {
        self.expected
            .pointer(pointer)
            .and_then(read)
            .unwrap_or_else(|| panic!("{}: expected{pointer} is not {what}", self.name))
    }

    /// `expected` at a JSON pointer (`"/union/volume"`), as f64.
    pub fn f64(&self, pointer: &str) -> f64 {
        self.typed(pointer, Value::as_f64, "a number")
    }

    /// `expected` at a JSON pointer, as an integer.
    pub fn u64(&self, pointer: &str) -> u64 {
        self.typed(pointer, Value::as_u64, "an integer")
    }

    /// `expected` at a JSON pointer, as an integer that may be negative.
    pub fn i64(&self, pointer: &str) -> i64 {
        self.typed(pointer, Value::as_i64, "an integer")
    }

    /// `expected` at a JSON pointer, as a bool.
    pub fn bool(&self, pointer: &str) -> bool {
        self.typed(pointer, Value::as_bool, "a bool")
    }

    /// `expected` at a JSON pointer, if present and not null.
    pub fn get(&self, pointer: &str) -> Option<&Value> {
        self.expected.pointer(pointer).filter(|v| !v.is_null())
    }

    /// `expected` at a JSON pointer, as a list of points.
    pub fn points(&self, pointer: &str) -> Vec<Point3<f64>> {
        points_of(
            self.expected
                .pointer(pointer)
                .unwrap_or_else(|| panic!("{}: no expected{pointer}", self.name)),
        )
    }

    /// `expected` at a JSON pointer, as a list of numbers.
    pub fn f64s(&self, pointer: &str) -> Vec<f64> {
        f64s_of(
            self.expected
                .pointer(pointer)
                .unwrap_or_else(|| panic!("{}: no expected{pointer}", self.name)),
        )
    }
}

/// A JSON array of `[x, y, z]` as points.
pub fn points_of(v: &Value) -> Vec<Point3<f64>> {
    v.as_array()
        .expect("array of points")
        .iter()
        .map(|p| {
            let c = f64s_of(p);
            assert_eq!(c.len(), 3, "a point has 3 coordinates");
            Point3::new(c[0], c[1], c[2])
        })
        .collect()
}

/// A JSON array of numbers.
pub fn f64s_of(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array of numbers")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// All cases listed in `index.json`, of one kind (or all with `None`).
pub fn cases(kind: Option<&str>) -> Vec<Case> {
    let dir = corpus_dir();
    let index: Value = serde_json::from_str(
        &fs::read_to_string(dir.join("index.json")).expect("reference/corpus/index.json"),
    )
    .expect("index.json is JSON");
    index["cases"]
        .as_array()
        .expect("index.json: cases")
        .iter()
        .filter(|c| kind.is_none_or(|k| c["kind"].as_str() == Some(k)))
        .map(|c| Case::load(&dir.join(c["json"].as_str().expect("case path"))))
        .collect()
}

/// The cases of one kind, at least `min` of them: a test that loops over the cases then
/// cannot pass on a corpus that lost them.
#[track_caller]
pub fn cases_at_least(kind: &str, min: usize) -> Vec<Case> {
    let cases = cases(Some(kind));
    assert!(
        cases.len() >= min,
        "{} {kind} cases in the corpus, fewer than {min}",
        cases.len()
    );
    cases
}

/// The `mesh` cases (at least `min`) with their meshes, read by [`read_obj_plain`].
#[track_caller]
pub fn meshes_at_least(min: usize) -> Vec<(Case, Mesh)> {
    cases_at_least("mesh", min)
        .into_iter()
        .map(|c| {
            let m = read_obj_plain(&c.input_path("mesh"));
            (c, m)
        })
        .collect()
}

/// The case `group/name` (for example `"meshes/cube_unit"`).
pub fn case(rel: &str) -> Case {
    Case::load(&corpus_dir().join(format!("{rel}.json")))
}

/// Reads an OBJ of the corpus (only `v` and `f` lines; polygons fanned) with Rust's exact
/// float parsing: the numbers are the file's, as the Python side wrote them with repr().
/// This reader is the tests' own, so a bug in the crate's OBJ reader cannot hide here.
pub fn read_obj_plain(path: &Path) -> Mesh {
    let text =
        fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: cannot read: {e}", path.display()));
    let mut mesh = Mesh::default();
    for (n, line) in text.lines().enumerate() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f64> = it
                    .take(3)
                    .map(|s| {
                        s.parse()
                            .unwrap_or_else(|_| panic!("{}:{}", path.display(), n + 1))
                    })
                    .collect();
                mesh.positions.push(Point3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let idx: Vec<u32> = it
                    .map(|s| {
                        let i: u32 =
                            s.split('/')
                                .next()
                                .unwrap_or("")
                                .parse()
                                .unwrap_or_else(|_| {
                                    panic!("{}:{}: bad face index", path.display(), n + 1)
                                });
                        i - 1
                    })
                    .collect();
                for k in 1..idx.len() - 1 {
                    mesh.triangles.push([idx[0], idx[k], idx[k + 1]]);
                }
            }
            _ => {}
        }
    }
    mesh
}

/// Reads a binary STL (the tests' own reader): one `[a, b, c]` of float32 corners per
/// triangle, widened to f64.
pub fn read_stl_soup(path: &Path) -> Vec<[Point3<f64>; 3]> {
    let bytes = fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let n = u32::from_le_bytes(bytes[80..84].try_into().expect("4 bytes")) as usize;
    assert_eq!(
        bytes.len(),
        84 + 50 * n,
        "{}: size of a binary STL",
        path.display()
    );
    let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes")) as f64;
    (0..n)
        .map(|t| {
            let base = 84 + 50 * t + 12;
            let p = |k: usize| {
                Point3::new(f(base + 12 * k), f(base + 12 * k + 4), f(base + 12 * k + 8))
            };
            [p(0), p(1), p(2)]
        })
        .collect()
}

/// A scalar grid of the corpus, as the JSON and the raw file give it.
#[derive(Clone, Debug)]
pub struct GridInput {
    /// Samples along x, y, z.
    pub dims: [usize; 3],
    /// Position of sample (0, 0, 0).
    pub origin: [f64; 3],
    /// Distance between samples along x, y, z.
    pub spacing: [f64; 3],
    /// Samples, index `x + nx * (y + ny * z)`.
    pub values: Vec<f64>,
    /// The level: the surface bounds `{value < iso}`.
    pub iso: f64,
}

/// Reads a grid case's input (raw little-endian f64 beside the JSON).
pub fn read_grid(case: &Case) -> GridInput {
    let dims: Vec<usize> = case.input["dims"]
        .as_array()
        .expect("dims")
        .iter()
        .map(|d| d.as_u64().expect("dim") as usize)
        .collect();
    let arr3 = |key: &str| {
        let v = f64s_of(&case.input[key]);
        [v[0], v[1], v[2]]
    };
    let bytes = fs::read(case.input_path("values")).expect("grid values");
    let values: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    assert_eq!(
        values.len(),
        dims.iter().product::<usize>(),
        "{}: grid size",
        case.name
    );
    GridInput {
        dims: [dims[0], dims[1], dims[2]],
        origin: arr3("origin"),
        spacing: arr3("spacing"),
        values,
        iso: case.input["iso"].as_f64().expect("iso"),
    }
}

/// A tolerance: `|actual - expected| <= abs + rel * |expected|`, with the reason for it.
#[derive(Clone, Copy, Debug)]
pub struct Tol {
    /// Relative part.
    pub rel: f64,
    /// Absolute part (in the quantity's unit).
    pub abs: f64,
    /// Why this tolerance: shown when a check fails.
    pub why: &'static str,
}

/// The tolerance for results whose arithmetic is exact up to rounding of a short sum.
pub const EXACT: Tol = Tol {
    rel: 1e-9,
    abs: 1e-12,
    why: "same arithmetic up to rounding and summation order",
};

/// The tolerance of a winding number against libigl's: both sum the same atan2 terms
/// (Van Oosterom-Strackee) in the same order, so rounding only. Absolute, because 0
/// (outside) is a common value.
pub const WINDING: Tol = Tol {
    rel: 0.0,
    abs: 1e-10,
    why: "same solid-angle sum, rounding only",
};

/// Checks `at(point)` against `expected/samples/<key>` at each of the case's
/// `expected/samples/points`; `label` names the quantity in a failure (`"{case}: {label} at
/// point {i}"`).
#[track_caller]
pub fn assert_at_samples(
    c: &Case,
    key: &str,
    label: &str,
    tol: Tol,
    mut at: impl FnMut(&Point3<f64>) -> f64,
) {
    let expected = c.f64s(&format!("/samples/{key}"));
    for (i, p) in c.points("/samples/points").iter().enumerate() {
        assert_close(
            &format!("{}: {label} at point {i}", c.name),
            at(p),
            expected[i],
            tol,
        );
    }
}

/// Checks one number against its reference.
#[track_caller]
pub fn assert_close(what: &str, actual: f64, expected: f64, tol: Tol) {
    let bound = tol.abs + tol.rel * expected.abs();
    assert!(
        (actual - expected).abs() <= bound,
        "{what}: {actual:?} vs reference {expected:?} (|diff| {:.3e} > {bound:.3e}; tolerance: {})",
        (actual - expected).abs(),
        tol.why
    );
}
