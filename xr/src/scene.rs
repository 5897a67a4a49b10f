//! Scenes the viewer shows: any GLB (or other mesh file) that mosculp writes, its parts sorted
//! into part groups, key timings and the two sets of a comparison.
//!
//! Part names follow the writers in `mosculp::sculpt` and `mosculp::volumes`:
//! `sculpture (...)`, `figure N (frame F, T s)`, `volume <part>`, `key K primary take T`,
//! `key K secondary take T`, `tube <part> take T`, `arrows <part>`,
//! `orientation volumes <part>`, and for a comparison the same with a `compared ` prefix.
//! A part with any other name is a group of its own.

use std::path::{Path, PathBuf};

use mosculp::export::{read_mesh_file, ExportError};
use mosculp::mesh::{Part, Scene};
use nalgebra::Point3;

/// Which set of a comparison a part belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ComparisonSet {
    /// The reference takes (or the only set).
    Reference,
    /// The compared takes (parts named `compared ...`).
    Compared,
}

/// One part of the scene with what the viewer knows about it.
#[derive(Clone, Debug)]
pub struct ScenePart {
    /// The part (name, mesh in world metres Z-up, colour).
    pub part: Part,
    /// Index into [`ViewerScene::groups`].
    pub group: usize,
    /// Key timing (from 0) the part shows, for keyposes and stroboscopic figures.
    pub key: Option<usize>,
    /// Comparison set.
    pub set: ComparisonSet,
}

/// A key timing the thumbstick steps to.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyTiming {
    /// From 0.
    pub index: usize,
    /// For the panel: `key 2` or `figure 2, 0.53 s`.
    pub label: String,
}

/// A loaded scene, grouped.
#[derive(Clone, Debug)]
pub struct ViewerScene {
    /// Title from the file's metadata, else the file name.
    pub title: String,
    /// Parts in file order.
    pub parts: Vec<ScenePart>,
    /// Part group names (`volumes`, `keyposes`, `tubes`, ...), in order of first appearance.
    pub groups: Vec<String>,
    /// Key timings in order.
    pub keys: Vec<KeyTiming>,
    /// Whether the scene holds a comparison (some part is in [`ComparisonSet::Compared`]).
    pub has_comparison: bool,
    /// Bounding box of all parts (metres).
    pub bounds: (Point3<f64>, Point3<f64>),
    /// Total triangle count.
    pub triangles: usize,
}

/// Why a scene cannot be shown.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read or parsed.
    #[error("cannot read the scene {path}: {cause}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The reader's error (already in the message, so not a `source`).
        cause: ExportError,
    },
    /// The file holds no triangles.
    #[error("the scene {path} has no meshes with triangles: nothing to show")]
    NoMeshes {
        /// The file.
        path: PathBuf,
    },
}

/// Reads a scene file (GLB, glTF, STL, OBJ, 3MF) and groups its parts.
///
/// # Errors
/// [`SceneError::Read`] for a missing or malformed file, [`SceneError::NoMeshes`] when no
/// part has triangles.
pub fn load_scene(path: &Path) -> Result<ViewerScene, SceneError> {
    let scene = read_mesh_file(path).map_err(|cause| SceneError::Read {
        path: path.to_path_buf(),
        cause,
    })?;
    let title = glb_title(path).unwrap_or_else(|| {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    });
    group_scene(scene, title).ok_or_else(|| SceneError::NoMeshes {
        path: path.to_path_buf(),
    })
}

/// The glTF scene name mosculp writes as the title, if any.
fn glb_title(path: &Path) -> Option<String> {
    let gltf = gltf::Gltf::open(path).ok()?;
    let scene = gltf.default_scene().or_else(|| gltf.scenes().next())?;
    scene.name().map(str::to_owned)
}

/// Groups an in-memory scene; `None` when it has no triangles.
pub fn group_scene(scene: Scene, title: String) -> Option<ViewerScene> {
    let mut groups: Vec<String> = Vec::new();
    let mut keys: Vec<KeyTiming> = Vec::new();
    let mut parts = Vec::new();
    let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = -lo;
    let mut triangles = 0;
    for part in scene.parts {
        if part.mesh.triangles.is_empty() {
            continue;
        }
        triangles += part.mesh.triangles.len();
        for p in &part.mesh.positions {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let c = classify(&part.name);
        let group = match groups.iter().position(|g| *g == c.group) {
            Some(i) => i,
            None => {
                groups.push(c.group.clone());
                groups.len() - 1
            }
        };
        if let Some((k, label)) = &c.key {
            if !keys.iter().any(|t| t.index == *k) {
                keys.push(KeyTiming {
                    index: *k,
                    label: label.clone(),
                });
            }
        }
        parts.push(ScenePart {
            part,
            group,
            key: c.key.map(|k| k.0),
            set: c.set,
        });
    }
    if parts.is_empty() {
        return None;
    }
    keys.sort_by_key(|k| k.index);
    Some(ViewerScene {
        title,
        has_comparison: parts.iter().any(|p| p.set == ComparisonSet::Compared),
        parts,
        groups,
        keys,
        bounds: (lo, hi),
        triangles,
    })
}

/// What a part's name says.
#[derive(Clone, Debug, PartialEq)]
struct Classified {
    group: String,
    key: Option<(usize, String)>,
    set: ComparisonSet,
}

fn classify(name: &str) -> Classified {
    let (set, rest) = match name.strip_prefix("compared ") {
        Some(r) => (ComparisonSet::Compared, r),
        None => (ComparisonSet::Reference, name),
    };
    let words: Vec<&str> = rest.split_whitespace().collect();
    let number = |i: usize| -> Option<usize> {
        words
            .get(i)
            .and_then(|w| w.parse::<usize>().ok())
            .filter(|&n| n >= 1)
    };
    let (group, key) = match words.first().copied() {
        Some("key") if number(1).is_some() => {
            let k = number(1).unwrap_or(1) - 1;
            ("keyposes".to_owned(), Some((k, format!("key {}", k + 1))))
        }
        Some("figure") if number(1).is_some() => {
            let k = number(1).unwrap_or(1) - 1;
            // `figure N (frame F, T s)`
            let time = rest
                .split(", ")
                .nth(1)
                .map(|t| t.trim_end_matches(')').to_owned());
            let label = match time {
                Some(t) => format!("figure {}, {t}", k + 1),
                None => format!("figure {}", k + 1),
            };
            ("figures".to_owned(), Some((k, label)))
        }
        Some("volume") => ("volumes".to_owned(), None),
        Some("tube") => ("tubes".to_owned(), None),
        Some("arrows") => ("arrows".to_owned(), None),
        Some("orientation") if words.get(1) == Some(&"volumes") => {
            ("orientation volumes".to_owned(), None)
        }
        Some("sculpture") => ("sculpture".to_owned(), None),
        _ => (rest.to_owned(), None),
    };
    Classified { group, key, set }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mosculp::mesh::Mesh;

    fn tri(z: f64) -> Mesh {
        Mesh::new(
            vec![
                Point3::new(0.0, 0.0, z),
                Point3::new(1.0, 0.0, z),
                Point3::new(0.0, 1.0, z),
            ],
            vec![[0, 1, 2]],
        )
    }

    #[test]
    fn volume_names_group_by_kind_key_and_set() {
        let c = classify("key 3 secondary take 2");
        assert_eq!(c.group, "keyposes");
        assert_eq!(c.key, Some((2, "key 3".to_owned())));
        assert_eq!(c.set, ComparisonSet::Reference);
        let c = classify("compared tube right hand take 1");
        assert_eq!(
            (c.group.as_str(), c.set),
            ("tubes", ComparisonSet::Compared)
        );
        assert_eq!(
            classify("orientation volumes pelvis").group,
            "orientation volumes"
        );
        let c = classify("figure 2 (frame 40, 0.33 s)");
        assert_eq!(c.key, Some((1, "figure 2, 0.33 s".to_owned())));
        assert_eq!(classify("my mesh").group, "my mesh");
    }

    #[test]
    fn empty_scene_is_none_and_groups_are_shared() {
        assert!(group_scene(Scene::default(), String::new()).is_none());
        let scene = Scene {
            parts: vec![
                Part::new("volume right hand", tri(0.0), [1.0; 4]),
                Part::new("volume left hand", tri(1.0), [1.0; 4]),
                Part::new("key 1 primary take 1", tri(2.0), [1.0; 4]),
                Part::new("empty", Mesh::default(), [1.0; 4]),
            ],
        };
        let v = group_scene(scene, "t".into()).unwrap();
        assert_eq!(v.groups, ["volumes", "keyposes"]);
        assert_eq!(v.parts.len(), 3);
        assert_eq!(v.keys.len(), 1);
        assert_eq!(v.triangles, 3);
        assert_eq!(v.bounds.1.z, 2.0);
        assert!(!v.has_comparison);
    }
}
