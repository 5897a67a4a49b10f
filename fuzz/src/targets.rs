//! The readers under fuzzing, one entry per target, called exactly as the `mosculp` command
//! line calls them: BVH through `parse_bvh` (what `read_bvh` does after reading the bytes),
//! meshes through `read_mesh_file` (what `mosculp print`/`check`/`render` of a mesh do), so
//! the file goes through the extension dispatch and the unit scaling, and printer profiles
//! through `Profile::from_toml` (what `Profile::load` does after reading the text).
//!
//! This file is shared: the fuzz targets (`fuzz/src/lib.rs`) and the regression tests
//! (`tests/fuzz_regressions.rs`, through `include!`) both call [`read_input`], so a committed
//! crash input is replayed through the same code that found it.

use std::path::{Path, PathBuf};

/// The readers, by the name of their fuzz target and corpus folder.
pub const TARGETS: [&str; 8] = [
    "bvh",
    "stl",
    "obj",
    "threemf",
    "threemf_model",
    "glb",
    "gltf",
    "profile",
];

/// The file extension each mesh target's input is written with (it picks the reader).
fn mesh_extension(target: &str) -> Option<&'static str> {
    match target {
        "stl" => Some("stl"),
        "obj" => Some("obj"),
        "threemf" | "threemf_model" => Some("3mf"),
        "glb" => Some("glb"),
        "gltf" => Some("gltf"),
        _ => None,
    }
}

/// A 3MF package (stored, not deflated) whose 3D model part is `model`, with the content
/// types and the relationship that names it: the `threemf_model` target fuzzes the model XML
/// itself, which mutations of a whole archive seldom reach (its CRC and deflate stand between).
pub fn package_model(model: &[u8]) -> Vec<u8> {
    use std::io::Write;
    const TYPES: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>"#;
    const RELS: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>"#;
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (name, data) in [
        ("[Content_Types].xml", TYPES.as_bytes()),
        ("_rels/.rels", RELS.as_bytes()),
        ("3D/3dmodel.model", model),
    ] {
        zip.start_file(name, stored).expect("zip entry in memory");
        zip.write_all(data).expect("zip entry in memory");
    }
    zip.finish().expect("zip in memory").into_inner()
}

/// Where inputs of mesh targets are written to be read back by path: a folder of this
/// process's own in RAM where the system has one (`/dev/shm`), else in the temp folder.
pub fn scratch_dir() -> PathBuf {
    let shm = Path::new("/dev/shm");
    let root = if shm.is_dir() {
        shm.to_path_buf()
    } else {
        std::env::temp_dir()
    };
    root.join(format!("mosculp-fuzz-{}", std::process::id()))
}

/// Feeds `data` to the reader of `target`; `Ok` with a short summary when the reader accepts
/// it, `Err` with the reader's message when it refuses it. Both are fine: only a panic, a hang
/// or a huge allocation is a finding. `name` is the file name the input is given (it appears
/// in the reader's errors).
///
/// # Panics
/// On an unknown target, or when the scratch file cannot be written (not the reader's fault).
pub fn read_input(target: &str, data: &[u8], name: &str) -> Result<String, String> {
    match target {
        "bvh" => {
            let text = String::from_utf8_lossy(data);
            mosculp::motion::parse_bvh(&text, name, &mosculp::motion::BvhOptions::default())
                .map(|m| format!("{} frames", m.frames().len()))
                .map_err(|e| e.to_string())
        }
        "profile" => {
            // Profile::load reads the file with read_to_string: text that is not UTF-8 is
            // refused there, before the parser sees it.
            let Ok(text) = std::str::from_utf8(data) else {
                return Err(format!("{name}: stream did not contain valid UTF-8"));
            };
            mosculp::fab::Profile::from_toml(text, name)
                .map(|p| format!("profile {}", p.name))
                .map_err(|e| e.to_string())
        }
        _ => {
            let ext = mesh_extension(target).unwrap_or_else(|| panic!("unknown target {target}"));
            let dir = scratch_dir();
            std::fs::create_dir_all(&dir).expect("create the scratch folder");
            let path = dir.join(format!("{name}.{ext}"));
            if target == "threemf_model" {
                std::fs::write(&path, package_model(data)).expect("write the scratch input");
            } else {
                std::fs::write(&path, data).expect("write the scratch input");
            }
            let result = mosculp::export::read_mesh_file(&path);
            let _ = std::fs::remove_file(&path);
            result
                .map(|s| format!("{} parts", s.parts.len()))
                .map_err(|e| e.to_string())
        }
    }
}
