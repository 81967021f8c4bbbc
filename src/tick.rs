//! The fixed tick: the physics, the controllers, scenarios and the page all
//! advance in whole steps of one hundredth of a second (the seed's 0.01 s).

/// Ticks per second.
pub const HZ: u32 = 100;
/// Seconds per tick.
pub const DT: f32 = 1.0 / HZ as f32;
/// Seconds per tick, for times read as `f64` (scenario JSON, the bench).
pub const DT_F64: f64 = 1.0 / HZ as f64;

/// The whole number of ticks nearest to `seconds`.
pub fn ticks(seconds: f32) -> u64 {
    (seconds / DT).round() as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tick_is_exactly_the_literal_hundredth() {
        assert_eq!(DT.to_bits(), 0.01f32.to_bits());
        assert_eq!(DT_F64.to_bits(), 0.01f64.to_bits());
        assert_eq!(ticks(1.0), 100);
        assert_eq!(ticks(0.25), 25);
    }
}
