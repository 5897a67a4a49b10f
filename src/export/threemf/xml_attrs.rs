//! Helpers of the 3MF reader's XML: the attributes of one element, parsed on demand, and the
//! line of a byte offset for error messages.

use std::borrow::Cow;

use nalgebra::Matrix4;
use quick_xml::events::BytesStart;
use quick_xml::name::ResolveResult;

use super::names::PRODUCTION_NS;
use crate::export::ExportError;

/// 1-based line of byte `pos` in `text`.
pub(super) fn line_of(text: &str, pos: u64) -> usize {
    let pos = (pos as usize).min(text.len());
    text.as_bytes()[..pos]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The unprefixed attributes of one element, borrowed from the XML text where they need no
/// unescaping (numbers never do): the reader's hot path allocates one small vector per
/// element and nothing per attribute.
pub(super) struct Attrs<'a> {
    values: Vec<(&'a [u8], Cow<'a, str>)>,
    /// Whether the element has the production extension's `p:path` (a reference into
    /// another model part, which is not supported).
    pub(super) has_production_path: bool,
}

impl<'a> Attrs<'a> {
    pub(super) fn read(
        e: &'a BytesStart<'_>,
        reader: &quick_xml::NsReader<&[u8]>,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<Self, ExportError> {
        let mut values = Vec::with_capacity(6);
        let mut has_production_path = false;
        for a in e.attributes() {
            let a = a.map_err(|e| err(e.to_string()))?;
            let key = a.key.into_inner();
            if key.contains(&b':') {
                // Prefixed: only the production extension's p:path matters (to refuse it).
                if a.key.local_name().as_ref() == b"path" {
                    let (ns, _) = reader.resolve_attribute(a.key);
                    has_production_path |= matches!(ns, ResolveResult::Bound(n) if n.as_ref() == PRODUCTION_NS.as_bytes());
                }
                continue;
            }
            let value = match a.value {
                Cow::Borrowed(v) if !v.contains(&b'&') => Cow::Borrowed(
                    std::str::from_utf8(v).map_err(|e| err(format!("attribute value: {e}")))?,
                ),
                _ => Cow::Owned(
                    a.unescape_value()
                        .map_err(|e| err(e.to_string()))?
                        .into_owned(),
                ),
            };
            values.push((key, value));
        }
        Ok(Self {
            values,
            has_production_path,
        })
    }

    pub(super) fn get(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(k, _)| *k == name.as_bytes())
            .map(|(_, v)| v.as_ref())
    }

    pub(super) fn opt_index(
        &self,
        name: &str,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<Option<u32>, ExportError> {
        self.get(name)
            .map(|v| {
                v.trim().parse::<u32>().map_err(|_| {
                    err(format!(
                        "attribute {name}={v:?} is not a non-negative integer"
                    ))
                })
            })
            .transpose()
    }

    pub(super) fn index(
        &self,
        name: &str,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<u32, ExportError> {
        self.opt_index(name, err)?
            .ok_or_else(|| err(format!("missing attribute {name}")))
    }

    pub(super) fn id(
        &self,
        name: &str,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<u32, ExportError> {
        self.index(name, err)
    }

    pub(super) fn num(
        &self,
        name: &str,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<f64, ExportError> {
        let v = self
            .get(name)
            .ok_or_else(|| err(format!("missing attribute {name}")))?;
        v.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| err(format!("attribute {name}={v:?} is not a finite number")))
    }

    /// The `transform` attribute as a column-vector matrix (identity when absent).
    pub(super) fn matrix(
        &self,
        err: &dyn Fn(String) -> ExportError,
    ) -> Result<Matrix4<f64>, ExportError> {
        let Some(v) = self.get("transform") else {
            return Ok(Matrix4::identity());
        };
        let m: Vec<f64> = v
            .split_whitespace()
            .map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect::<Option<_>>()
            .filter(|m: &Vec<f64>| m.len() == 12)
            .ok_or_else(|| err(format!("transform {v:?} is not 12 finite numbers")))?;
        // 3MF matrices act on row vectors: p' = [x y z 1] M, M's rows being (m00 m01 m02),
        // (m10 m11 m12), (m20 m21 m22), (m30 m31 m32). As a column-vector matrix that is the
        // transpose, with the translation in the last column.
        Ok(Matrix4::new(
            m[0], m[3], m[6], m[9], //
            m[1], m[4], m[7], m[10], //
            m[2], m[5], m[8], m[11], //
            0.0, 0.0, 0.0, 1.0,
        ))
    }
}
