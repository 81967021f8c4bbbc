//! The crowd workload: N fighters standing under control along flat
//! ground. The clock is passed in, so the core never reads one.

use crate::arena::{Arena, Spawn};
use crate::character::Proportions;
use crate::physics::Terrain;
use serde::Serialize;

/// Fighters stand this far apart: close, but out of each other's reach.
const SPACING: f32 = 1.5;
/// Steps timed together; the median block is reported.
const BLOCK: u64 = 10;

/// What `knockabout bench` prints.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct BenchReport {
    /// Fighters in the crowd.
    pub fighters: usize,
    /// Steps timed.
    pub steps: u64,
    /// Median over blocks of ten steps, microseconds per step.
    pub us_per_step: f64,
    /// Mean over the same blocks, microseconds per step.
    pub us_per_step_mean: f64,
}

/// `fighters` fighters 1.5 m apart, all facing +x, centred on flat ground
/// that reaches 5 m past the outermost.
pub fn crowd(fighters: usize) -> Arena {
    let half = 0.5 * SPACING * fighters as f32;
    let spawns: Vec<Spawn> = (0..fighters).map(|i| Spawn::new(-half + SPACING * (i as f32 + 0.5), 1.0)).collect();
    Arena::new(Terrain::flat(half + 5.0), &spawns, &Proportions::default())
}

/// Steps the crowd for `seconds` of game time; `now_ms` reads a clock.
pub fn run(fighters: usize, seconds: f64, now_ms: &mut dyn FnMut() -> f64) -> BenchReport {
    let mut arena = crowd(fighters);
    let steps = ((seconds / crate::tick::DT_F64).round() as u64).max(BLOCK);
    let mut blocks = Vec::new();
    let mut done = 0;
    while done < steps {
        let n = BLOCK.min(steps - done);
        let start = now_ms();
        for _ in 0..n {
            arena.step();
        }
        blocks.push((now_ms() - start) * 1000.0 / n as f64);
        done += n;
    }
    let mean = blocks.iter().sum::<f64>() / blocks.len() as f64;
    blocks.sort_by(f64::total_cmp);
    BenchReport { fighters, steps, us_per_step: blocks[blocks.len() / 2], us_per_step_mean: mean }
}
