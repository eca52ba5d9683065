//! Plain-bytes encoding of subsystem states (no pointers, so a state serialised in one
//! process can be restored in another; FMI 2.0.5 §2.1.8). A state starts with a magic tag
//! and a format version, then little-endian values.

use crate::{Result, SubsystemError};

/// Appends values to a state buffer.
pub struct StateWriter<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> StateWriter<'a> {
    /// Start a state with a 4-byte model tag and a version number.
    pub fn new(out: &'a mut Vec<u8>, tag: [u8; 4], version: u32) -> Self {
        out.extend_from_slice(&tag);
        out.extend_from_slice(&version.to_le_bytes());
        StateWriter { out }
    }
    /// Go on appending to a state begun earlier (no tag: a model that rewrites only part of
    /// a state keeps its head and appends the rest again).
    pub fn append(out: &'a mut Vec<u8>) -> Self {
        StateWriter { out }
    }
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.out.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.out.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn i32(&mut self, v: i32) -> &mut Self {
        self.out.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn bool(&mut self, v: bool) -> &mut Self {
        self.out.push(v as u8);
        self
    }
    /// A length-prefixed f64 slice.
    pub fn f64s(&mut self, v: &[f64]) -> &mut Self {
        self.u64(v.len() as u64);
        extend_f64s(self.out, v);
        self
    }
    /// f64s without a length prefix (the parts of a block whose length was written).
    pub fn raw_f64s(&mut self, v: &[f64]) -> &mut Self {
        extend_f64s(self.out, v);
        self
    }
    /// A length-prefixed f64 slice made of `parts` one after the other (one prefix: the
    /// same bytes as [`StateWriter::f64s`] of their concatenation, without building it).
    pub fn f64s_parts(&mut self, parts: &[&[f64]]) -> &mut Self {
        self.u64(parts.iter().map(|p| p.len()).sum::<usize>() as u64);
        for p in parts {
            extend_f64s(self.out, p);
        }
        self
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.u64(s.len() as u64);
        self.out.extend_from_slice(s.as_bytes());
        self
    }
}

/// Write `v` as little-endian f64s over the first `8 · v.len()` bytes of `out` (a model
/// that updates a state in place rewrites a block of it).
#[inline]
pub fn put_f64s(out: &mut [u8], v: &[f64]) {
    #[cfg(target_endian = "little")]
    out[..8 * v.len()].copy_from_slice(bytemuck::cast_slice(v));
    #[cfg(not(target_endian = "little"))]
    for (c, &x) in out.chunks_exact_mut(8).zip(v) {
        c.copy_from_slice(&x.to_le_bytes());
    }
}

/// Append `v` as little-endian f64s (one copy on a little-endian machine: states are
/// written every coupling step by an iterating master).
#[inline]
fn extend_f64s(out: &mut Vec<u8>, v: &[f64]) {
    #[cfg(target_endian = "little")]
    out.extend_from_slice(bytemuck::cast_slice(v));
    #[cfg(not(target_endian = "little"))]
    for &x in v {
        out.extend_from_slice(&x.to_le_bytes());
    }
}

/// Decode little-endian f64s from `b` into `out` (as many as fit).
#[inline]
pub fn get_f64s(b: &[u8], out: &mut [f64]) {
    #[cfg(target_endian = "little")]
    {
        let n = out.len().min(b.len() / 8);
        bytemuck::cast_slice_mut::<f64, u8>(&mut out[..n]).copy_from_slice(&b[..8 * n]);
    }
    #[cfg(not(target_endian = "little"))]
    for (x, c) in out.iter_mut().zip(b.chunks_exact(8)) {
        *x = f64::from_le_bytes(c.try_into().expect("8 bytes"));
    }
}

/// Reads values back in the order they were written; every read checks bounds.
pub struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// Check the tag and version and position after them.
    pub fn new(bytes: &'a [u8], tag: [u8; 4], version: u32) -> Result<Self> {
        if bytes.len() < 8 || bytes[..4] != tag {
            return Err(SubsystemError::State(format!(
                "not a state of this model (expected tag {:?})",
                String::from_utf8_lossy(&tag)
            )));
        }
        let v = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
        if v != version {
            return Err(SubsystemError::State(format!(
                "state format version {v}, this model reads version {version}"
            )));
        }
        Ok(StateReader { bytes, pos: 8 })
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        if self.pos + n > self.bytes.len() {
            return Err(SubsystemError::State(format!(
                "state truncated at byte {} (needed {n} more)",
                self.pos
            )));
        }
        let s = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    /// Position of the next read (bytes from the start of the state).
    pub fn pos(&self) -> usize {
        self.pos
    }
    /// Skip `n` bytes.
    pub fn skip(&mut self, n: usize) -> Result<()> {
        self.take(n).map(|_| ())
    }
    pub fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    pub fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    pub fn i32(&mut self) -> Result<i32> {
        Ok(i32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    pub fn bool(&mut self) -> Result<bool> {
        Ok(self.take(1)?[0] != 0)
    }
    /// A length-prefixed f64 slice, written into `out` (its length must match).
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<()> {
        let n = self.u64()? as usize;
        if n != out.len() {
            return Err(SubsystemError::State(format!(
                "state holds {n} values where the model has {}",
                out.len()
            )));
        }
        let b = self.take(8 * n)?;
        get_f64s(b, out);
        Ok(())
    }
    /// Skip a length-prefixed f64 slice; where its values start and how many there are
    /// (to be read later with [`get_f64s`], once a whole state has been checked).
    pub fn f64s_place(&mut self) -> Result<(usize, usize)> {
        let n = self.u64()? as usize;
        let at = self.pos;
        self.skip(
            n.checked_mul(8)
                .ok_or_else(|| SubsystemError::State(format!("state truncated at byte {at}")))?,
        )?;
        Ok((at, n))
    }
    /// A length-prefixed f64 slice into `out`, replacing its contents (reusing its buffer).
    pub fn f64s_into_vec(&mut self, out: &mut Vec<f64>) -> Result<()> {
        let n = self.u64()? as usize;
        if n > (self.bytes.len() - self.pos) / 8 {
            return Err(SubsystemError::State("state truncated".into()));
        }
        let b = self.take(8 * n)?;
        out.resize(n, 0.0);
        get_f64s(b, out);
        Ok(())
    }
    /// A length-prefixed f64 vector.
    pub fn f64s(&mut self) -> Result<Vec<f64>> {
        let n = self.u64()? as usize;
        if n > (self.bytes.len() - self.pos) / 8 {
            return Err(SubsystemError::State("state truncated".into()));
        }
        let b = self.take(8 * n)?;
        Ok(b.chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }
    pub fn string(&mut self) -> Result<String> {
        let n = self.u64()? as usize;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| SubsystemError::State("bad UTF-8".into()))
    }
    /// Error unless every byte was read.
    pub fn finish(&self) -> Result<()> {
        if self.pos == self.bytes.len() {
            Ok(())
        } else {
            Err(SubsystemError::State(format!(
                "{} unread bytes at the end of the state",
                self.bytes.len() - self.pos
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_truncation() {
        let mut buf = Vec::new();
        StateWriter::new(&mut buf, *b"TEST", 1)
            .f64(1.5)
            .f64s(&[1.0, 2.0])
            .str("abc")
            .bool(true);
        let mut r = StateReader::new(&buf, *b"TEST", 1).unwrap();
        assert_eq!(r.f64().unwrap(), 1.5);
        assert_eq!(r.f64s().unwrap(), vec![1.0, 2.0]);
        assert_eq!(r.string().unwrap(), "abc");
        assert!(r.bool().unwrap());
        r.finish().unwrap();
        assert!(StateReader::new(&buf, *b"NOPE", 1).is_err());
        assert!(StateReader::new(&buf, *b"TEST", 2).is_err());
        let mut r = StateReader::new(&buf[..12], *b"TEST", 1).unwrap();
        assert!(r.f64().is_err());
    }
}
