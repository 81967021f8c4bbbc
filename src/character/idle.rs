//! Life-like idle (seed §11, Kenwright 2012): smooth, seeded noise on the
//! neck and arm targets, so a fighter in guard never stands frozen. It is a
//! pure function of the seed and the time, so it needs no state of its own.

use crate::math::{sin, PI};
use crate::rng::Rng;

/// Peak offsets, degrees, for neck, shoulder_l, elbow_l, shoulder_r, elbow_r.
const AMPLITUDE_DEG: [f32; 5] = [1.5, 2.0, 2.5, 2.0, 2.5];

/// One fighter's idle noise: two sine waves on each of the five joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdleNoise {
    /// Per joint: two (frequency Hz, phase) pairs.
    waves: [[(f32, f32); 2]; 5],
}

impl IdleNoise {
    /// Waves drawn from `seed`: per joint a slow one (0.15–0.4 Hz) and a
    /// faster one (0.5–1.1 Hz), each at a random phase.
    pub fn new(seed: u64) -> IdleNoise {
        let mut rng = Rng::new(seed);
        let mut waves = [[(0.0, 0.0); 2]; 5];
        for joint in &mut waves {
            joint[0] = (rng.range(0.15, 0.4), rng.range(0.0, 2.0 * PI));
            joint[1] = (rng.range(0.5, 1.1), rng.range(0.0, 2.0 * PI));
        }
        IdleNoise { waves }
    }

    /// Offsets in radians for the first five joints at time `t` seconds.
    pub fn offsets(&self, t: f32) -> [f32; 5] {
        let mut out = [0.0; 5];
        for (j, waves) in self.waves.iter().enumerate() {
            let [(f1, p1), (f2, p2)] = *waves;
            let v = (sin(2.0 * PI * f1 * t + p1) + 0.5 * sin(2.0 * PI * f2 * t + p2)) / 1.5;
            out[j] = (AMPLITUDE_DEG[j] * v).to_radians();
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_is_small_smooth_seeded_and_alive() {
        let a = IdleNoise::new(1);
        assert_eq!(a, IdleNoise::new(1));
        assert_ne!(a, IdleNoise::new(2));
        let (mut lo, mut hi) = (f32::MAX, f32::MIN);
        for k in 0..1000 {
            let t = k as f32 * crate::tick::DT;
            let (now, next) = (a.offsets(t), a.offsets(t + crate::tick::DT));
            for j in 0..5 {
                assert!(now[j].abs() <= AMPLITUDE_DEG[j].to_radians() + 1e-6);
                // No jumps: at most ~0.1° per tick.
                assert!((next[j] - now[j]).abs() < 0.002, "joint {j} jumps at {t}");
            }
            lo = lo.min(now[1]);
            hi = hi.max(now[1]);
        }
        assert!(hi - lo > 1.0f32.to_radians(), "the shoulder should visibly move");
    }
}
