//! The body asset's binary format (layout in `assets/human/SOURCE.md`), read by
//! [`HumanModel::parse`] with every count, index and value checked: bad bytes give
//! [`HumanError::BadAsset`] naming the byte, never a panic. [`HumanModel::bundled`] is the
//! asset built into the crate (`include_bytes!`), so the main command needs no file.

use std::sync::OnceLock;

use nalgebra::{Point3, Vector3};

use super::byte_reader::ByteReader;
use super::model::{DeltaBlock, Feature, HumanJoint, HumanModel, MorphTarget};
use super::{HumanError, HumanShape};

/// The bundled asset's bytes: the MakeHuman body with the `cmu_mb` rig (see
/// `assets/human/SOURCE.md`).
pub const BUNDLED_ASSET: &[u8] = include_bytes!("../../../assets/human/makehuman_cmu_mb.bin");

/// Source name of [`HumanModel::bundled`].
pub const BUNDLED_ASSET_SOURCE: &str = "assets/human/makehuman_cmu_mb.bin";

const MAGIC: &[u8; 8] = b"MOSCHUM\0";
const FORMAT_VERSION: usize = 1;
const END: &[u8; 4] = b"END\0";
/// Marks a target that does not depend on a feature.
const ANY_ANCHOR: u8 = 255;

/// Counts from the header.
struct Header {
    vertices: usize,
    triangles: usize,
    joints: usize,
    features: usize,
    targets: usize,
    blocks: usize,
    unit: f64,
    delta_unit: f64,
}

impl HumanModel {
    /// The bundled body model, parsed once.
    pub fn bundled() -> &'static HumanModel {
        static MODEL: OnceLock<HumanModel> = OnceLock::new();
        // The bundled bytes are fixed at compile time and checked by the tests.
        MODEL.get_or_init(|| {
            HumanModel::parse(BUNDLED_ASSET, BUNDLED_ASSET_SOURCE)
                .expect("the bundled body asset is valid")
        })
    }

    /// Reads a body asset; `source` names it in errors.
    ///
    /// # Errors
    /// [`HumanError::BadAsset`] with the byte offset when the bytes are short, the magic or
    /// version differ, a count, index or value is out of range, or bytes are left over.
    pub fn parse(bytes: &[u8], source: &str) -> Result<HumanModel, HumanError> {
        let mut r = ByteReader::new(bytes, source);
        let h = header(&mut r)?;
        let rest_vertices = (0..h.vertices)
            .map(|_| {
                let p = [r.i32("vertex")?, r.i32("vertex")?, r.i32("vertex")?];
                Ok(Point3::from(p.map(|c| f64::from(c) * h.unit)))
            })
            .collect::<Result<Vec<_>, HumanError>>()?;
        let triangles = read_triangles(&mut r, &h)?;
        let joints = read_joints(&mut r, &h)?;
        let rest_joints = (0..h.joints)
            .map(|_| r.point("joint position"))
            .collect::<Result<Vec<_>, _>>()?;
        let (skin_joints, skin_weights) = read_skin(&mut r, &h, &joints)?;
        let features = read_features(&mut r, &h)?;
        let targets = read_targets(&mut r, &h, &features)?;
        let blocks = (0..h.blocks)
            .map(|_| read_block(&mut r, &h))
            .collect::<Result<Vec<_>, _>>()?;
        if r.take(END.len(), "end mark")? != END {
            return Err(r.error("no end mark"));
        }
        if r.remaining() != 0 {
            return Err(r.error(format!("{} bytes after the end mark", r.remaining())));
        }
        Ok(HumanModel {
            source: source.to_string(),
            rest_vertices,
            triangles,
            joints,
            rest_joints,
            skin_joints,
            skin_weights,
            features,
            targets,
            blocks,
        })
    }
}

fn header(r: &mut ByteReader) -> Result<Header, HumanError> {
    if r.take(MAGIC.len(), "magic")? != MAGIC {
        return Err(r.error("not a mosculp body asset (magic differs)"));
    }
    let version = r.u32("version")?;
    if version != FORMAT_VERSION {
        return Err(r.error(format!(
            "format version {version}, this build reads {FORMAT_VERSION}"
        )));
    }
    let h = Header {
        vertices: r.u32("vertex count")?,
        triangles: r.u32("triangle count")?,
        joints: r.u32("joint count")?,
        features: r.u32("feature count")?,
        targets: r.u32("target count")?,
        blocks: r.u32("delta block count")?,
        unit: r.f64("length unit")?,
        delta_unit: r.f64("delta unit")?,
    };
    if !(1..=usize::from(u16::MAX) + 1).contains(&h.vertices) || h.triangles == 0 {
        return Err(r.error(format!(
            "{} vertices (1..=65536) and {} triangles",
            h.vertices, h.triangles
        )));
    }
    if !(1..=usize::from(u8::MAX)).contains(&h.joints) {
        return Err(r.error(format!("{} joints (1..=255)", h.joints)));
    }
    if h.features != HumanShape::NAMES.len() {
        return Err(r.error(format!(
            "{} features, expected {}",
            h.features,
            HumanShape::NAMES.len()
        )));
    }
    if !(crate::units::is_positive_finite(h.unit) && crate::units::is_positive_finite(h.delta_unit))
    {
        return Err(r.error("length units must be positive"));
    }
    Ok(h)
}

fn read_triangles(r: &mut ByteReader, h: &Header) -> Result<Vec<[u32; 3]>, HumanError> {
    (0..h.triangles)
        .map(|_| {
            let mut t = [0u32; 3];
            for c in &mut t {
                let v = r.u16("triangle")?;
                if usize::from(v) >= h.vertices {
                    return Err(r.error(format!("triangle vertex {v} >= {}", h.vertices)));
                }
                *c = u32::from(v);
            }
            Ok(t)
        })
        .collect()
}

fn read_joints(r: &mut ByteReader, h: &Header) -> Result<Vec<HumanJoint>, HumanError> {
    (0..h.joints)
        .map(|j| {
            let name = r.name("joint name")?;
            let parent = r.i32("joint parent")?;
            let parent = match (j, parent) {
                (0, -1) => None,
                (j, p) if j > 0 && p >= 0 && (p as usize) < j => Some(p as usize),
                _ => {
                    return Err(r.error(format!(
                        "joint {j} ({name}): parent {parent} (the root first, then parents first)"
                    )))
                }
            };
            let is_end_site = match r.u8("end-site flag")? {
                0 => false,
                1 => true,
                f => return Err(r.error(format!("end-site flag {f}"))),
            };
            Ok(HumanJoint {
                name,
                parent,
                is_end_site,
            })
        })
        .collect()
}

/// Skin joints (checked) and weights (renormalised in f64 to sum 1).
#[allow(clippy::type_complexity)]
fn read_skin(
    r: &mut ByteReader,
    h: &Header,
    joints: &[HumanJoint],
) -> Result<(Vec<[u8; 4]>, Vec<[f64; 4]>), HumanError> {
    let mut skin_joints = Vec::with_capacity(h.vertices);
    for _ in 0..h.vertices {
        let mut js = [0u8; 4];
        for j in &mut js {
            *j = r.u8("skin joint")?;
            if usize::from(*j) >= h.joints || joints[usize::from(*j)].is_end_site {
                return Err(r.error(format!("skin joint {j} is not a bone of the rig")));
            }
        }
        skin_joints.push(js);
    }
    let mut skin_weights = Vec::with_capacity(h.vertices);
    for _ in 0..h.vertices {
        let mut ws = [0f64; 4];
        for w in &mut ws {
            *w = r.f32("skin weight")?;
            if !(w.is_finite() && *w >= 0.0) {
                return Err(r.error(format!("skin weight {w}")));
            }
        }
        let sum: f64 = ws.iter().sum();
        if sum <= 0.0 {
            return Err(r.error("a vertex with no skin weight"));
        }
        skin_weights.push(ws.map(|w| w / sum));
    }
    Ok((skin_joints, skin_weights))
}

fn read_features(r: &mut ByteReader, h: &Header) -> Result<Vec<Feature>, HumanError> {
    (0..h.features)
        .map(|f| {
            let name = r.name("feature name")?;
            if name != HumanShape::NAMES[f] {
                return Err(r.error(format!(
                    "feature {f} is {name:?}, expected {:?}",
                    HumanShape::NAMES[f]
                )));
            }
            let default = r.f64("feature default")?;
            let n = usize::from(r.u8("anchor count")?);
            let anchors = (0..n)
                .map(|_| r.f64("anchor"))
                .collect::<Result<Vec<_>, _>>()?;
            let increasing = anchors.windows(2).all(|w| w[0] < w[1]);
            if n < 2 || !increasing || !(anchors[0]..=anchors[n - 1]).contains(&default) {
                return Err(r.error(format!(
                    "feature {name}: anchors {anchors:?} (two or more, increasing, around the default {default})"
                )));
            }
            Ok(Feature { name, anchors })
        })
        .collect()
}

fn read_targets(
    r: &mut ByteReader,
    h: &Header,
    features: &[Feature],
) -> Result<Vec<MorphTarget>, HumanError> {
    (0..h.targets)
        .map(|_| {
            let mut anchors = Vec::with_capacity(features.len());
            for f in features {
                anchors.push(match r.u8("target anchor")? {
                    ANY_ANCHOR => None,
                    a if usize::from(a) < f.anchors.len() => Some(usize::from(a)),
                    a => return Err(r.error(format!("feature {} has no anchor {a}", f.name))),
                });
            }
            let factor = r.f64("target factor")?;
            let block = r.u32("target block")?;
            if block >= h.blocks {
                return Err(r.error(format!("delta block {block} >= {}", h.blocks)));
            }
            Ok(MorphTarget {
                anchors,
                factor,
                block,
            })
        })
        .collect()
}

fn read_block(r: &mut ByteReader, h: &Header) -> Result<DeltaBlock, HumanError> {
    let n = r.u32("delta count")?;
    if n > h.vertices {
        return Err(r.error(format!("{n} deltas for {} vertices", h.vertices)));
    }
    let joints = (0..h.joints)
        .map(|_| r.point("joint delta").map(|p| p.coords))
        .collect::<Result<Vec<_>, _>>()?;
    // Bulk reads: these two arrays are most of the asset.
    let vertices: Vec<u32> = r
        .take(2 * n, "delta vertices")?
        .chunks_exact(2)
        .map(|c| u32::from(u16::from_le_bytes([c[0], c[1]])))
        .collect();
    let increasing = vertices.windows(2).all(|w| w[0] < w[1]);
    if !increasing || vertices.last().is_some_and(|&v| v as usize >= h.vertices) {
        return Err(r.error("delta vertices out of range or not increasing"));
    }
    let deltas = r
        .take(6 * n, "deltas")?
        .chunks_exact(6)
        .map(|c| {
            let d = [0, 2, 4].map(|k| f64::from(i16::from_le_bytes([c[k], c[k + 1]])));
            Vector3::from(d.map(|x| x * h.delta_unit))
        })
        .collect();
    Ok(DeltaBlock {
        joints,
        vertices,
        deltas,
    })
}
