//! [`ByteReader`]: a checked little-endian cursor over the body asset's bytes. Every read that
//! would run past the end is an error naming the offset, never a panic.

use super::HumanError;

/// A cursor over bytes that reads little-endian numbers and names its position in errors.
pub(super) struct ByteReader<'a> {
    bytes: &'a [u8],
    at: usize,
    source: &'a str,
}

impl<'a> ByteReader<'a> {
    /// A reader at the start of `bytes`; `source` names them in errors.
    pub(super) fn new(bytes: &'a [u8], source: &'a str) -> Self {
        ByteReader {
            bytes,
            at: 0,
            source,
        }
    }

    /// Bytes not read yet.
    pub(super) fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }

    /// An error at the current offset.
    pub(super) fn error(&self, message: impl Into<String>) -> HumanError {
        HumanError::BadAsset {
            source_name: self.source.to_string(),
            offset: self.at,
            message: message.into(),
        }
    }

    /// The next `n` bytes.
    pub(super) fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], HumanError> {
        if n > self.remaining() {
            return Err(self.error(format!(
                "{what}: needs {n} bytes, {} left",
                self.remaining()
            )));
        }
        let out = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(out)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], HumanError> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N, what)?);
        Ok(out)
    }

    /// One byte.
    pub(super) fn u8(&mut self, what: &str) -> Result<u8, HumanError> {
        Ok(self.array::<1>(what)?[0])
    }

    /// A little-endian u16.
    pub(super) fn u16(&mut self, what: &str) -> Result<u16, HumanError> {
        Ok(u16::from_le_bytes(self.array(what)?))
    }

    /// A little-endian u32 as a count or index.
    pub(super) fn u32(&mut self, what: &str) -> Result<usize, HumanError> {
        Ok(u32::from_le_bytes(self.array(what)?) as usize)
    }

    /// A little-endian i32.
    pub(super) fn i32(&mut self, what: &str) -> Result<i32, HumanError> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }

    /// A little-endian f32, widened.
    pub(super) fn f32(&mut self, what: &str) -> Result<f64, HumanError> {
        Ok(f64::from(f32::from_le_bytes(self.array(what)?)))
    }

    /// A little-endian f64 that must be finite.
    pub(super) fn f64(&mut self, what: &str) -> Result<f64, HumanError> {
        let v = f64::from_le_bytes(self.array(what)?);
        if !v.is_finite() {
            return Err(self.error(format!("{what}: {v} is not finite")));
        }
        Ok(v)
    }

    /// A name: one length byte, then that many UTF-8 bytes.
    pub(super) fn name(&mut self, what: &str) -> Result<String, HumanError> {
        let n = self.u8(what)? as usize;
        let bytes = self.take(n, what)?;
        String::from_utf8(bytes.to_vec()).map_err(|_| self.error(format!("{what}: not UTF-8")))
    }

    /// Three f64 as a point.
    pub(super) fn point(&mut self, what: &str) -> Result<nalgebra::Point3<f64>, HumanError> {
        Ok(nalgebra::Point3::new(
            self.f64(what)?,
            self.f64(what)?,
            self.f64(what)?,
        ))
    }
}
