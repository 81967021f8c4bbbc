//! Seeded deterministic random numbers (SplitMix64).
//!
//! Integer-only state updates give bit-identical streams on every target,
//! and the whole generator is one `u64`, so snapshots are trivial.

/// A SplitMix64 generator: its whole state is one `u64`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng { state: seed }
    }

    /// Restores a generator saved with [`Rng::state`].
    pub fn from_state(state: u64) -> Rng {
        Rng { state }
    }

    /// The generator's state, for snapshots (`Rng::from_state` restores it).
    pub fn state(&self) -> u64 {
        self.state
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): 24 bits is exactly an f32 mantissa, so every value
    /// is representable and 1.0 can never come out.
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// Uniform in [lo, hi); returns `lo` when the range is empty (or NaN).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let f = self.next_f32();
        if hi <= lo || hi.is_nan() || lo.is_nan() {
            return lo;
        }
        // `lo + (hi - lo) * f` can round up to `hi` (or overflow to NaN for
        // huge spans), so pull the result back inside the half-open range.
        let r = (lo + (hi - lo) * f).max(lo);
        if r < hi {
            r
        } else {
            hi.next_down().max(lo)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_reference_splitmix64_for_seed_zero() {
        let mut r = Rng::new(0);
        assert_eq!(r.next_u64(), 0xe220a8397b1dcdaf);
        assert_eq!(r.next_u64(), 0x6e789e6aa1b965f4);
        assert_eq!(r.next_u64(), 0x06c45d188009454f);
    }

    #[test]
    fn state_round_trips_for_snapshots() {
        let mut a = Rng::new(12345);
        a.next_u64();
        let mut b = Rng::from_state(a.state());
        for _ in 0..10 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        assert_eq!(a, b);
    }

    #[test]
    fn next_f32_is_in_unit_interval_and_uses_top_bits() {
        let mut r = Rng::new(7);
        let mut copy = r;
        let f = r.next_f32();
        assert_eq!(f, (copy.next_u64() >> 40) as f32 / 16_777_216.0);
        for _ in 0..10_000 {
            let f = r.next_f32();
            assert!((0.0..1.0).contains(&f), "{f}");
        }
    }

    #[test]
    fn range_stays_within_bounds() {
        let mut r = Rng::new(99);
        let (mut min, mut max) = (f32::MAX, f32::MIN);
        for _ in 0..10_000 {
            let v = r.range(-2.5, 4.0);
            assert!((-2.5..4.0).contains(&v), "{v}");
            min = min.min(v);
            max = max.max(v);
        }
        // The draws actually cover the range.
        assert!(min < -2.4 && max > 3.9, "{min} {max}");
        // A span where rounding would otherwise produce `hi` itself.
        for _ in 0..10_000 {
            let v = r.range(1.0, 1.0 + f32::EPSILON);
            assert!((1.0..1.0 + f32::EPSILON).contains(&v), "{v}");
        }
        let huge = r.range(-f32::MAX, f32::MAX);
        assert!(huge.is_finite());
        assert_eq!(r.range(3.0, 3.0), 3.0);
        assert_eq!(r.range(3.0, -1.0), 3.0);
    }

    #[test]
    fn same_seed_same_stream_different_seed_different_stream() {
        let mut a = Rng::new(42);
        let mut b = Rng::new(42);
        let mut c = Rng::new(43);
        let xs: Vec<u64> = (0..5).map(|_| a.next_u64()).collect();
        let ys: Vec<u64> = (0..5).map(|_| b.next_u64()).collect();
        let zs: Vec<u64> = (0..5).map(|_| c.next_u64()).collect();
        assert_eq!(xs, ys);
        assert_ne!(xs, zs);
    }
}
