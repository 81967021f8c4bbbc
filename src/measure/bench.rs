//! The crowd workload: N fighters standing under control along flat
//! ground. The clock is passed in, so the core never reads one.

use crate::arena::{Arena, Spawn};
use crate::physics::Terrain;
use crate::play::{Level, Mode, Play};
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

/// The cost of saving and restoring a crowd's whole state (rollback's unit).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SnapshotReport {
    /// Fighters in the arena.
    pub fighters: usize,
    /// The snapshot's size, bytes.
    pub bytes: usize,
    /// Median over blocks of ten, microseconds to snapshot the arena.
    pub us_per_snapshot: f64,
    /// Median over blocks of ten, microseconds to restore it from that snapshot.
    pub us_per_restore: f64,
}

/// `fighters` fighters 1.5 m apart, all facing +x, centred on flat ground
/// that reaches 5 m past the outermost.
pub fn crowd(fighters: usize) -> Arena {
    let half = 0.5 * SPACING * fighters as f32;
    let spawns: Vec<Spawn> = (0..fighters).map(|i| Spawn::new(-half + SPACING * (i as f32 + 0.5), 1.0)).collect();
    Arena::new(Terrain::flat(half + 5.0), &spawns)
}

/// Steps the crowd for `seconds` of game time; `now_ms` reads a clock.
pub fn run(fighters: usize, seconds: f64, now_ms: &mut dyn FnMut() -> f64) -> BenchReport {
    let mut arena = crowd(fighters);
    timed_steps(fighters, seconds, now_ms, || arena.step())
}

/// Ticks a session as the page runs one, for `seconds` of game time: against
/// the CPU at the title's level (easy), under the rules, on the flat, player
/// 1 idle. A tick is the step and what the page adds to it: the buttons,
/// the CPU's choice, the referee, and the scene captured for drawing. Timed
/// as `run` times the bare step, with `now_ms` reading a clock.
pub fn session(seconds: f64, now_ms: &mut dyn FnMut() -> f64) -> BenchReport {
    let mut play = Play::new(Mode::Cpu);
    play.set_cpu(1, Level::EASY);
    timed_steps(2, seconds, now_ms, || play.tick([0, 0]))
}

/// `seconds` of game time of `step`, timed in blocks of `BLOCK`: the median
/// block's µs a step, and the mean.
fn timed_steps(fighters: usize, seconds: f64, now_ms: &mut dyn FnMut() -> f64, mut step: impl FnMut()) -> BenchReport {
    let steps = ((seconds / crate::tick::DT_F64).round() as u64).max(BLOCK);
    let mut blocks = Vec::new();
    let mut done = 0;
    while done < steps {
        let n = BLOCK.min(steps - done);
        let start = now_ms();
        for _ in 0..n {
            step();
        }
        blocks.push((now_ms() - start) * 1000.0 / n as f64);
        done += n;
    }
    let mean = blocks.iter().sum::<f64>() / blocks.len() as f64;
    BenchReport { fighters, steps, us_per_step: median(&mut blocks), us_per_step_mean: mean }
}

/// Times snapshot and restore of the crowd after one second of standing
/// (contacts made, servos warm); `now_ms` reads a clock.
pub fn snapshots(fighters: usize, now_ms: &mut dyn FnMut() -> f64) -> SnapshotReport {
    let mut arena = crowd(fighters);
    for _ in 0..crate::tick::HZ {
        arena.step();
    }
    let snapshot = arena.snapshot();
    let us_per_snapshot = timed(now_ms, || drop(std::hint::black_box(arena.snapshot())));
    let us_per_restore = timed(now_ms, || arena.restore(std::hint::black_box(&snapshot)).expect("its own snapshot"));
    SnapshotReport { fighters, bytes: snapshot.len(), us_per_snapshot, us_per_restore }
}

/// Snapshot and restore are timed over this many blocks of `BLOCK` calls.
const SNAPSHOT_BLOCKS: usize = 20;

/// The median over `SNAPSHOT_BLOCKS` blocks of `BLOCK` calls of `f`, µs per call.
fn timed(now_ms: &mut dyn FnMut() -> f64, mut f: impl FnMut()) -> f64 {
    let mut blocks: Vec<f64> = (0..SNAPSHOT_BLOCKS)
        .map(|_| {
            let start = now_ms();
            for _ in 0..BLOCK {
                f();
            }
            (now_ms() - start) * 1000.0 / BLOCK as f64
        })
        .collect();
    median(&mut blocks)
}

fn median(xs: &mut [f64]) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}
