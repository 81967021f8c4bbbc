//! Plain little-endian byte encoding for snapshots, and the state hash.
//!
//! A snapshot is the whole future-relevant state; the hash is FNV-1a over its
//! bytes, so "what is hashed" and "what is saved" can never drift apart. Each
//! snapshot opens with a four-byte kind and `FORMAT_VERSION`.

use crate::math::{Rot, Vec2};
use std::fmt;

/// The snapshot layout's version. Bump it with any change to what a
/// snapshot holds or in what order (the default fighter's def hash too); the
/// golden snapshots (`tests/golden/*.snapshot`) fail until the bump, and
/// `make bless` rewrites them.
pub const FORMAT_VERSION: u32 = 6;

/// Why a snapshot was refused: truncated, of another kind or version, or
/// holding a value no state can have.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SnapshotError(pub String);

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "bad snapshot: {}", self.0)
    }
}

impl std::error::Error for SnapshotError {}

/// Appends values to a snapshot, little-endian.
#[derive(Default)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    /// An empty snapshot.
    pub fn new() -> Writer {
        Writer::default()
    }

    /// Opens a snapshot of `kind` (`b"KNKA"` an arena, `b"KNKW"` a world):
    /// the kind, then `FORMAT_VERSION`.
    pub fn header(&mut self, kind: &[u8; 4]) {
        self.buf.extend_from_slice(kind);
        self.u32(FORMAT_VERSION);
    }

    /// The bytes written.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }

    /// A byte.
    #[inline]
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    /// A 32-bit unsigned integer.
    #[inline]
    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A 64-bit unsigned integer.
    #[inline]
    pub fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A flag, as one byte 0 or 1.
    #[inline]
    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }

    /// NaN payloads differ between platforms: write one canonical NaN.
    #[inline]
    pub fn f32(&mut self, v: f32) {
        self.u32(if v.is_nan() { 0x7fc0_0000 } else { v.to_bits() });
    }

    /// A vector, x then y.
    #[inline]
    pub fn vec2(&mut self, v: Vec2) {
        self.f32(v.x);
        self.f32(v.y);
    }

    /// A rotation, cosine then sine.
    #[inline]
    pub fn rot(&mut self, q: Rot) {
        self.f32(q.c);
        self.f32(q.s);
    }

    /// A count of the items that follow.
    #[inline]
    pub fn len(&mut self, n: usize) {
        self.u32(n as u32);
    }

    /// Bytes, their count first (another snapshot inside this one).
    pub fn bytes(&mut self, b: &[u8]) {
        self.len(b.len());
        self.buf.extend_from_slice(b);
    }
}

/// Reads a snapshot back, refusing whatever is truncated or out of range.
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// Reads `buf` from its start.
    pub fn new(buf: &'a [u8]) -> Reader<'a> {
        Reader { buf, pos: 0 }
    }

    /// Checks the header `Writer::header` wrote: the snapshot is a `what`
    /// (of `kind`) in this build's `FORMAT_VERSION`.
    pub fn header(&mut self, kind: &[u8; 4], what: &str) -> Result<(), SnapshotError> {
        if self.take(4)? != kind {
            return Err(SnapshotError(format!("not a Knockabout {what} snapshot")));
        }
        match self.u32()? {
            FORMAT_VERSION => Ok(()),
            v => Err(SnapshotError(format!(
                "a {what} snapshot of format version {v}; this build reads version {FORMAT_VERSION}"
            ))),
        }
    }

    #[inline(always)]
    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let end = self.pos.checked_add(n).filter(|&e| e <= self.buf.len());
        let end = end.ok_or_else(|| truncated(self.pos))?;
        let out = &self.buf[self.pos..end];
        self.pos = end;
        Ok(out)
    }

    /// A byte.
    #[inline(always)]
    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take(1)?[0])
    }

    /// A 32-bit unsigned integer.
    #[inline(always)]
    pub fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    /// A 64-bit unsigned integer.
    #[inline(always)]
    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    /// A flag; any byte but 0 or 1 is refused.
    #[inline(always)]
    pub fn bool(&mut self) -> Result<bool, SnapshotError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(SnapshotError(format!("bad bool {b}"))),
        }
    }

    /// Reads a float and refuses anything non-finite: a snapshot never holds NaN.
    #[inline(always)]
    pub fn f32(&mut self) -> Result<f32, SnapshotError> {
        let v = f32::from_bits(self.u32()?);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(non_finite(self.pos))
        }
    }

    /// A vector of finite numbers.
    #[inline(always)]
    pub fn vec2(&mut self) -> Result<Vec2, SnapshotError> {
        Ok(Vec2::new(self.f32()?, self.f32()?))
    }

    /// A rotation of finite numbers.
    #[inline(always)]
    pub fn rot(&mut self) -> Result<Rot, SnapshotError> {
        Ok(Rot { c: self.f32()?, s: self.f32()? })
    }

    /// A count, bounded by the bytes left so a hostile length cannot make us allocate.
    #[inline]
    pub fn len(&mut self, min_item_bytes: usize) -> Result<usize, SnapshotError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(min_item_bytes.max(1)) > self.buf.len() - self.pos {
            return Err(SnapshotError(format!("length {n} exceeds the data")));
        }
        Ok(n)
    }

    /// Bytes written by `Writer::bytes`.
    pub fn bytes(&mut self) -> Result<&'a [u8], SnapshotError> {
        let n = self.len(1)?;
        self.take(n)
    }

    /// Ends the read: every byte must have been taken.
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

/// The error for a snapshot cut short, kept out of line (as `non_finite`).
#[cold]
#[inline(never)]
fn truncated(pos: usize) -> SnapshotError {
    SnapshotError(format!("truncated at byte {pos}"))
}

/// The error for a non-finite number, kept out of line so that reading a
/// float stays small enough to inline.
#[cold]
#[inline(never)]
fn non_finite(pos: usize) -> SnapshotError {
    SnapshotError(format!("non-finite number before byte {pos}"))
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
    fn a_header_names_the_kind_and_the_version() {
        let mut w = Writer::new();
        w.header(b"KNKA");
        let bytes = w.into_bytes();
        assert!(Reader::new(&bytes).header(b"KNKA", "arena").is_ok());
        let other = Reader::new(&bytes).header(b"KNKW", "world").unwrap_err();
        assert!(other.0.contains("not a Knockabout world"), "{other}");
        let mut old = bytes.clone();
        old[4..8].copy_from_slice(&(FORMAT_VERSION - 1).to_le_bytes());
        let old = Reader::new(&old).header(b"KNKA", "arena").unwrap_err();
        assert!(old.0.contains(&format!("version {}", FORMAT_VERSION - 1)), "{old}");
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
