//! Writes the meshes the Rust side makes into `reference/corpus/rust/`, where
//! `reference/generate.py` computes their references (trimesh, libigl, manifold3d, scipy,
//! lib3mf):
//!
//! ```text
//! cargo run --release --example write_reference_corpus   # rewrite reference/corpus/rust
//! reference/.venv/bin/python reference/generate.py       # their references (JSON)
//! ```
//!
//! The corpus is committed; `tests/reference_rust_corpus.rs` builds the same meshes in the
//! test and checks they still match the committed files, so a change in the Rust output
//! shows as a failing test that asks for these two commands. The meshes are coarse (voxels
//! of 6-8 cm, CMU clips cropped to 2 s) to keep the files small.
//!
//! With no argument it writes to `reference/corpus/rust` of this checkout; a folder may be
//! given instead. The CMU clips of `assimp-testmodels` are used when present.

use std::path::{Path, PathBuf};

use mosculp::export::{write_3mf, write_obj, write_stl, ThreeMfMetadata};
use mosculp::fab::{prepare_with, union_parts, PrepareOptions, Profile};
use mosculp::mesh::{Mesh, Solid, SolidMm};
use mosculp::motion::{default_motion, read_bvh, FrameSpan, Motion};
use mosculp::sculpt::{sculpt_with, SculptOptions};

/// Where the CMU clips of Debian's `assimp-testmodels` live.
pub const CMU_DIR: &str = "/usr/share/assimp/models/BVH";

/// The file format a corpus mesh is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// OBJ, coordinates as shortest round-trip decimals (exact).
    Obj,
    /// Binary STL (float32 triangle soup).
    Stl,
    /// 3MF (millimetres), read by lib3mf.
    ThreeMf,
}

impl Format {
    /// The file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Stl => "stl",
            Format::ThreeMf => "3mf",
        }
    }
}

/// One mesh of the Rust-written corpus.
pub struct RustMesh {
    /// The file stem.
    pub name: &'static str,
    /// The format.
    pub format: Format,
    /// The mesh (metres for sculptures and unions, millimetres for print jobs).
    pub mesh: Mesh,
}

impl RustMesh {
    /// The file name.
    pub fn file_name(&self) -> String {
        format!("{}.{}", self.name, self.format.extension())
    }
}

/// A CMU clip of `assimp-testmodels`, cropped to its first `frames` frames, if installed.
pub fn cmu_clip(name: &str, frames: usize) -> Option<Motion> {
    let path = Path::new(CMU_DIR).join(name);
    if !path.exists() {
        return None;
    }
    let motion = read_bvh(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let span = FrameSpan::Frames {
        start: None,
        end: Some(frames),
    };
    Some(motion.slice(&span).expect("crop"))
}

fn coarse(voxel: f64) -> SculptOptions {
    SculptOptions {
        voxel: Some(voxel),
        ..SculptOptions::default()
    }
}

/// The meshes of the corpus, in a fixed order. The CMU sculptures are left out when the clips
/// are not installed.
pub fn corpus_meshes() -> Vec<RustMesh> {
    let mut out = Vec::new();
    let jump = default_motion();
    let sculpture = sculpt_with(&jump, &coarse(0.06)).expect("sculpt the bundled jump");
    out.push(RustMesh {
        name: "jump_sculpture",
        format: Format::Obj,
        mesh: sculpture.scene.parts[0].mesh.clone(),
    });
    for (name, clip) in [
        ("cmu_01_01_sculpture", "01_01.bvh"),
        ("cmu_01_03_sculpture", "01_03.bvh"),
    ] {
        if let Some(motion) = cmu_clip(clip, 240) {
            let s = sculpt_with(&motion, &coarse(0.08)).expect("sculpt a CMU clip");
            out.push(RustMesh {
                name,
                format: Format::Obj,
                mesh: s.scene.parts[0].mesh.clone(),
            });
        }
    }
    // A union: the sweep and three keyframe figures (standing out of it) as one solid.
    let with_figures = sculpt_with(
        &jump,
        &SculptOptions {
            figures: 3,
            ..coarse(0.08)
        },
    )
    .expect("sculpt with figures");
    let union = union_parts(&with_figures.scene.parts)
        .expect("union")
        .into_mesh();
    out.push(RustMesh {
        name: "jump_union_with_figures",
        format: Format::Obj,
        mesh: union.clone(),
    });
    // The same union as a binary STL (float32 soup; the references weld it).
    out.push(RustMesh {
        name: "jump_union_with_figures_soup",
        format: Format::Stl,
        mesh: union,
    });
    // A prepared print of the sweep (united, thickened where thin, placed): 150 mm tall on
    // the J750.
    let j750 = Profile::builtin("j750").expect("built-in profile");
    let options = PrepareOptions {
        height_mm: Some(150.0),
        ..PrepareOptions::default()
    };
    let job = prepare_with(&sculpture.scene, &j750, &options).expect("prepare");
    out.push(RustMesh {
        name: "jump_print_j750",
        format: Format::ThreeMf,
        mesh: job.solid_mm.into_mesh(),
    });
    out
}

/// Writes one corpus mesh into `dir`.
pub fn write(m: &RustMesh, dir: &Path) -> PathBuf {
    let path = dir.join(m.file_name());
    match m.format {
        Format::Obj => write_obj(&m.mesh, &path),
        Format::Stl => write_stl(&m.mesh, &path),
        Format::ThreeMf => write_3mf(
            &SolidMm::new(Solid::new(m.mesh.clone()).expect("a solid"), 1.0).expect("in mm"),
            &path,
            &ThreeMfMetadata {
                title: m.name.to_string(),
                source: "mosculp reference corpus".to_string(),
                description: String::new(),
            },
        ),
    }
    .unwrap_or_else(|e| panic!("{e}"));
    path
}

#[allow(dead_code)] // the test that includes this file has its own main
fn main() {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("reference/corpus/rust"));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let meshes = corpus_meshes();
    if meshes.iter().all(|m| !m.name.starts_with("cmu_")) {
        eprintln!("note: {CMU_DIR} not found: the CMU sculptures are not written");
    }
    for m in &meshes {
        let path = write(m, &dir);
        println!(
            "{}: {} vertices, {} triangles",
            path.display(),
            m.mesh.positions.len(),
            m.mesh.triangles.len()
        );
    }
}
