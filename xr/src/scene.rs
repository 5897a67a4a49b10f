//! Scenes the viewer shows: any GLB (or other mesh file) that mosculp writes, its parts sorted
//! into part groups, key timings and the two sets of a comparison.
//!
//! Parts are grouped, keyed and put in their set by their [`PartRole`], which mosculp's GLB
//! writer keeps in the node extras and the reader returns; names are only shown. The title
//! comes from the file's metadata, read in the same pass. Files without roles (GLBs written
//! before roles, other programs' files) fall back to the part names of `mosculp::sculpt` and
//! `mosculp::volumes`, parsed in one place ([`role_from_name`]): `sculpture (...)`,
//! `figure N (frame F, T s)`, `volume <part>`, `key K primary take T`,
//! `key K secondary take T`, `tube <part> take T`, `arrows <part>`,
//! `orientation volumes <part>`, and for a comparison the same with a `compared ` prefix.
//! A part of no known role is a group of its own, named after it.

use std::path::{Path, PathBuf};

use mosculp::export::{read_glb_with_metadata, read_mesh_file, ExportError, GlbMetadata};
use mosculp::mesh::{Aabb, Part, PartKind, PartRole, Scene};
use nalgebra::Point3;

/// Which set of a comparison a part belongs to (the set of its [`PartRole`]).
pub use mosculp::mesh::PartSet as ComparisonSet;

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
    pub bounds: Aabb,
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
    let read_error = |cause| SceneError::Read {
        path: path.to_path_buf(),
        cause,
    };
    let gltf = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("glb") || e.eq_ignore_ascii_case("gltf"));
    let (scene, meta) = if gltf {
        read_glb_with_metadata(path).map_err(read_error)?
    } else {
        let scene = read_mesh_file(path).map_err(read_error)?;
        (scene, GlbMetadata::default())
    };
    let title = if meta.title.is_empty() {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    } else {
        meta.title
    };
    group_scene(scene, title).ok_or_else(|| SceneError::NoMeshes {
        path: path.to_path_buf(),
    })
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
        let c = classify(&part);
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
        bounds: Aabb::new(lo, hi),
        triangles,
    })
}

/// Where the viewer puts a part.
#[derive(Clone, Debug, PartialEq)]
struct Classified {
    group: String,
    key: Option<(usize, String)>,
    set: ComparisonSet,
}

/// Group, key and set of a part: from its role, or from its name when it has none.
fn classify(part: &Part) -> Classified {
    if part.role.is_known() {
        place(&part.role, &part.name)
    } else {
        let (role, rest) = role_from_name(&part.name);
        place(&role, rest)
    }
}

/// Group, key and set of a role; a part of no known role is a group named `own_group`.
fn place(role: &PartRole, own_group: &str) -> Classified {
    let (group, key) = match &role.kind {
        PartKind::Sculpture => ("sculpture", None),
        PartKind::Figure { index, time_s, .. } => (
            "figures",
            Some((*index, format!("figure {}, {time_s:.2} s", index + 1))),
        ),
        PartKind::Volume { .. } => ("volumes", None),
        PartKind::Keypose { key, .. } => ("keyposes", Some((*key, format!("key {}", key + 1)))),
        PartKind::Tube { .. } => ("tubes", None),
        PartKind::Arrows { .. } => ("arrows", None),
        PartKind::OrientationVolumes { .. } => ("orientation volumes", None),
        _ => (own_group, None),
    };
    Classified {
        group: group.to_owned(),
        key,
        set: role.set,
    }
}

/// The role a part name of `mosculp::sculpt` or `mosculp::volumes` stands for (see the
/// [module docs](self)), for files without roles; and the name without its `compared `
/// prefix. Body parts become the name's words joined by `-` (`right-hand`, `chest`). The one
/// place where part names are parsed.
pub fn role_from_name(name: &str) -> (PartRole, &str) {
    let (set, rest) = match name.strip_prefix("compared ") {
        Some(r) => (ComparisonSet::Compared, r),
        None => (ComparisonSet::Reference, name),
    };
    let words: Vec<&str> = rest.split_whitespace().collect();
    let number = |i: usize| -> Option<usize> {
        words
            .get(i)
            .and_then(|w| w.trim_end_matches(',').parse::<usize>().ok())
    };
    let from_one = |i: usize| number(i).filter(|&n| n >= 1).map(|n| n - 1);
    let slug = |w: &[&str]| w.join("-");
    let kind = match words.first().copied() {
        Some("key") if from_one(1).is_some() => PartKind::Keypose {
            key: from_one(1).unwrap_or(0),
            primary: words.get(2) == Some(&"primary"),
            take: from_one(4).unwrap_or(0),
        },
        // `figure N (frame F, T s)`
        Some("figure") if from_one(1).is_some() => PartKind::Figure {
            index: from_one(1).unwrap_or(0),
            frame: number(3).unwrap_or(0),
            time_s: rest
                .split(", ")
                .nth(1)
                .and_then(|t| t.trim_end_matches(')').trim_end_matches(" s").parse().ok())
                .unwrap_or(0.0),
        },
        Some("volume") => PartKind::Volume {
            part: slug(&words[1..]),
        },
        Some("tube") => {
            let end = words
                .iter()
                .rposition(|w| *w == "take")
                .unwrap_or(words.len());
            PartKind::Tube {
                part: slug(&words[1..end.max(1)]),
                take: from_one(end + 1).unwrap_or(0),
            }
        }
        Some("arrows") => PartKind::Arrows {
            part: slug(&words[1..]),
        },
        Some("orientation") if words.get(1) == Some(&"volumes") => PartKind::OrientationVolumes {
            part: slug(&words[2..]),
        },
        Some("sculpture") => PartKind::Sculpture,
        _ => PartKind::Other,
    };
    (PartRole { kind, set }, rest)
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

    /// How the viewer places a part of no role named `name` (an old file's).
    fn named(name: &str) -> Classified {
        classify(&Part::new(name, tri(0.0), [1.0; 4]))
    }

    #[test]
    fn volume_names_group_by_kind_key_and_set() {
        let c = named("key 3 secondary take 2");
        assert_eq!(c.group, "keyposes");
        assert_eq!(c.key, Some((2, "key 3".to_owned())));
        assert_eq!(c.set, ComparisonSet::Reference);
        let c = named("compared tube right hand take 1");
        assert_eq!(
            (c.group.as_str(), c.set),
            ("tubes", ComparisonSet::Compared)
        );
        assert_eq!(
            named("orientation volumes pelvis").group,
            "orientation volumes"
        );
        let c = named("figure 2 (frame 40, 0.33 s)");
        assert_eq!(c.key, Some((1, "figure 2, 0.33 s".to_owned())));
        assert_eq!(named("my mesh").group, "my mesh");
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
        assert_eq!(v.bounds.max.z, 2.0);
        assert!(!v.has_comparison);
    }

    /// A scene as `mosculp volumes` makes it, with roles, under `names`.
    fn roled_scene(names: [&str; 5]) -> Scene {
        let roles = [
            PartRole::new(PartKind::Volume {
                part: "right-hand".into(),
            }),
            PartRole::new(PartKind::Keypose {
                key: 1,
                primary: true,
                take: 0,
            }),
            PartRole::new(PartKind::Figure {
                index: 0,
                frame: 3,
                time_s: 0.025,
            }),
            PartRole::compared(PartKind::Tube {
                part: "torso".into(),
                take: 2,
            }),
            PartRole::default(),
        ];
        Scene {
            parts: names
                .iter()
                .zip(roles)
                .enumerate()
                .map(|(i, (n, r))| Part::new(*n, tri(i as f64), [1.0; 4]).with_role(r))
                .collect(),
        }
    }

    /// What grouping decided, part by part.
    fn placement(v: &ViewerScene) -> Vec<(String, Option<usize>, ComparisonSet)> {
        v.parts
            .iter()
            .map(|p| (v.groups[p.group].clone(), p.key, p.set))
            .collect()
    }

    #[test]
    fn roles_drive_the_grouping_not_names() {
        // Names that say something else (a "volume" that is a keypose, ...).
        let v = group_scene(
            roled_scene([
                "key 9 primary take 9",
                "volume pelvis",
                "tube head take 1",
                "figure 5 (frame 1, 9.00 s)",
                "orientation volumes pelvis",
            ]),
            "t".into(),
        )
        .unwrap();
        assert_eq!(
            v.groups,
            [
                "volumes",
                "keyposes",
                "figures",
                "tubes",
                "orientation volumes"
            ]
        );
        assert_eq!(
            v.keys,
            [
                KeyTiming {
                    index: 0,
                    label: "figure 1, 0.03 s".into()
                },
                KeyTiming {
                    index: 1,
                    label: "key 2".into()
                }
            ]
        );
        assert!(v.has_comparison);
        assert_eq!(v.parts[3].set, ComparisonSet::Compared);
        // Renaming the labels changes no group, key or set (the part of no role is named
        // after itself, as ever).
        let renamed = group_scene(
            roled_scene(["A", "B", "C", "D", "orientation volumes pelvis"]),
            "t".into(),
        )
        .unwrap();
        assert_eq!(placement(&renamed), placement(&v));
        assert_eq!(renamed.keys, v.keys);
    }

    #[test]
    fn names_give_the_roles_mosculp_writes() {
        let (role, rest) = role_from_name("compared tube right hand take 3");
        assert_eq!(rest, "tube right hand take 3");
        assert_eq!(
            role,
            PartRole::compared(PartKind::Tube {
                part: "right-hand".into(),
                take: 2
            })
        );
        assert_eq!(
            role_from_name("figure 2 (frame 40, 0.33 s)").0.kind,
            PartKind::Figure {
                index: 1,
                frame: 40,
                time_s: 0.33
            }
        );
        assert_eq!(
            role_from_name("key 1 secondary take 4").0.kind,
            PartKind::Keypose {
                key: 0,
                primary: false,
                take: 3
            }
        );
        assert!(!role_from_name("key 0 primary take 1").0.is_known());
    }
}
