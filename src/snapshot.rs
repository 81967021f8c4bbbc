//! Plain little-endian byte encoding for snapshots, and the state hash.
//!
//! A snapshot is the whole future-relevant state; the hash is FNV-1a over its
//! bytes, so "what is hashed" and "what is saved" can never drift apart.

use crate::math::{Rot, Vec2};
use std::fmt;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SnapshotError(pub String);

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "bad snapshot: {}", self.0)
    }
}

impl std::error::Error for SnapshotError {}

#[derive(Default)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    pub fn new() -> Writer {
        Writer::default()
    }

    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }

    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }

    /// NaN payloads differ between platforms: write one canonical NaN.
    pub fn f32(&mut self, v: f32) {
        self.u32(if v.is_nan() { 0x7fc0_0000 } else { v.to_bits() });
    }

    pub fn vec2(&mut self, v: Vec2) {
        self.f32(v.x);
        self.f32(v.y);
    }

    pub fn rot(&mut self, q: Rot) {
        self.f32(q.c);
        self.f32(q.s);
    }

    pub fn len(&mut self, n: usize) {
        self.u32(n as u32);
    }

    pub fn bytes(&mut self, b: &[u8]) {
        self.len(b.len());
        self.buf.extend_from_slice(b);
    }
}

pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    pub fn new(buf: &'a [u8]) -> Reader<'a> {
        Reader { buf, pos: 0 }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let end = end.ok_or_else(|| SnapshotError(format!("truncated at byte {}", self.pos)))?;
        let out = &self.buf[self.pos..end];
        self.pos = end;
        Ok(out)
    }

    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take(1)?[0])
    }

    pub fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    pub fn bool(&mut self) -> Result<bool, SnapshotError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(SnapshotError(format!("bad bool {b}"))),
        }
    }

    /// Reads a float and refuses anything non-finite: a snapshot never holds NaN.
    pub fn f32(&mut self) -> Result<f32, SnapshotError> {
        let v = f32::from_bits(self.u32()?);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(SnapshotError(format!("non-finite number before byte {}", self.pos)))
        }
    }

    pub fn vec2(&mut self) -> Result<Vec2, SnapshotError> {
        Ok(Vec2::new(self.f32()?, self.f32()?))
    }

    pub fn rot(&mut self) -> Result<Rot, SnapshotError> {
        Ok(Rot { c: self.f32()?, s: self.f32()? })
    }

    /// A count, bounded by the bytes left so a hostile length cannot make us allocate.
    pub fn len(&mut self, min_item_bytes: usize) -> Result<usize, SnapshotError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(min_item_bytes.max(1)) > self.buf.len() - self.pos {
            return Err(SnapshotError(format!("length {n} exceeds the data")));
        }
        Ok(n)
    }

    pub fn bytes(&mut self) -> Result<&'a [u8], SnapshotError> {
        let n = self.len(1)?;
        self.take(n)
    }

    pub fn finish(self) -> Result<(), SnapshotError> {
        if self.pos == self.buf.len() {
            Ok(())
        } else {
            Err(SnapshotError(format!("{} trailing bytes", self.buf.len() - self.pos)))
        }
    }
}

/// 64-bit FNV-1a: simple, portable, and plenty for detecting divergence.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_rejects_damage() {
        let mut w = Writer::new();
        w.u32(7);
        w.f32(-1.5);
        w.vec2(Vec2::new(3.0, 4.0));
        w.bool(true);
        let bytes = w.into_bytes();
        let mut r = Reader::new(&bytes);
        assert_eq!(r.u32().unwrap(), 7);
        assert_eq!(r.f32().unwrap(), -1.5);
        assert_eq!(r.vec2().unwrap(), Vec2::new(3.0, 4.0));
        assert!(r.bool().unwrap());
        r.finish().unwrap();
        assert!(Reader::new(&bytes[..5]).u64().is_err());
        let mut huge = Writer::new();
        huge.u32(u32::MAX);
        assert!(Reader::new(&huge.into_bytes()).len(8).is_err());
    }

    #[test]
    fn nan_is_canonical_and_refused_on_read() {
        let mut w = Writer::new();
        w.f32(f32::from_bits(0x7fc0_1234));
        let bytes = w.into_bytes();
        assert_eq!(bytes, 0x7fc0_0000u32.to_le_bytes());
        assert!(Reader::new(&bytes).f32().is_err());
    }

    #[test]
    fn fnv_matches_reference_vectors() {
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    }
}
