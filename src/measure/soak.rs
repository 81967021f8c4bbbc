//! The soak: CPU against CPU at random levels on random stages, shoved at
//! random, match after match, watching for what must never happen — a
//! number that is not finite, a joint coming apart, a body flying off,
//! inside the floor, through the other fighter, or off the stage.

use serde::Serialize;

use crate::character::link;
use crate::game::{Phase, Stage};
use crate::math::{cos, sin, Vec2};
use crate::physics::World;
use crate::play::{Cpu, Level, Mode, Play};
use crate::rng::Rng;
use crate::tick::{ticks, HZ};

/// One shove every this many seconds on average.
const PUSH_EVERY: f32 = 3.0;
/// A shove on the torso, N·s (to a 60 kg fighter: 0.3–1.2 m/s).
const PUSH_IMPULSE: (f32, f32) = (20.0, 70.0);

/// What a soak saw (depths and gaps in metres, speeds in m/s and rad/s).
#[derive(Clone, Debug, Default, Serialize)]
pub struct SoakReport {
    /// Simulated minutes.
    pub minutes: f32,
    /// Matches finished.
    pub matches: u32,
    /// Shoves given.
    pub pushes: u32,
    /// Ticks on which some body's state was not finite.
    pub not_finite: u64,
    /// The widest a joint came apart.
    pub joint_gap: f32,
    /// The fastest a body moved.
    pub speed: f32,
    /// The fastest a body spun.
    pub spin: f32,
    /// The deepest a body's centre went under the ground's surface (0: never).
    pub under_floor: f32,
    /// The deepest two bodies of different fighters overlapped.
    pub overlap: f32,
    /// The farthest from the middle of the stage a body went, |x|.
    pub reach: f32,
}

impl SoakReport {
    /// Folds in one tick's world.
    fn watch(&mut self, play: &Play) {
        let arena = play.arena();
        let world = arena.world();
        let mut finite = true;
        for b in world.bodies() {
            let (p, v, w) = (b.position(), b.velocity(), b.angular_velocity());
            finite &= p.is_finite() && v.is_finite() && w.is_finite() && b.angle().is_finite();
            self.speed = self.speed.max(v.length());
            self.spin = self.spin.max(w.abs());
            self.reach = self.reach.max(p.x.abs());
            self.under_floor = self.under_floor.max(world.terrain().height_at(p.x) - p.y);
        }
        self.not_finite += !finite as u64;
        for j in world.joints() {
            self.joint_gap = self.joint_gap.max(j.separation(world.bodies()));
        }
        let owner = |id| arena.fighters().iter().position(|f| f.bodies().contains(&id));
        for (a, b, depth) in world.contact_depths() {
            if a != World::GROUND && owner(a) != owner(b) {
                self.overlap = self.overlap.max(depth);
            }
        }
    }
}

/// Soaks for `minutes` of simulated time from `seed`, calling `each_minute`
/// with the report so far at the end of every simulated minute.
pub fn soak(seed: u64, minutes: f32, mut each_minute: impl FnMut(u32, &SoakReport)) -> SoakReport {
    let mut rng = Rng::new(seed);
    let mut report = SoakReport::default();
    let total = ticks(60.0 * minutes);
    let mut tick = 0u64;
    while tick < total {
        let pick = |rng: &mut Rng, n: usize| (rng.next_u64() % n as u64) as usize;
        let stage = Stage::ALL[pick(&mut rng, 3)];
        let mut play = Play::new(Mode::Cpu).on_stage(stage);
        play.set_cpu(rng.next_u64(), Level::ALL[pick(&mut rng, 3)]);
        let mut p1 = Cpu::at(rng.next_u64(), Level::ALL[pick(&mut rng, 3)]);
        while tick < total {
            let buttons = p1.buttons(play.arena(), 0, play.ticks());
            play.tick([buttons, 0]);
            if rng.next_f32() < 1.0 / (PUSH_EVERY * HZ as f32) {
                let angle = rng.range(0.0, std::f32::consts::TAU);
                let impulse = rng.range(PUSH_IMPULSE.0, PUSH_IMPULSE.1) * Vec2::new(cos(angle), sin(angle));
                play.push(pick(&mut rng, 2), link::TORSO, impulse);
                report.pushes += 1;
            }
            report.watch(&play);
            tick += 1;
            if tick.is_multiple_of(ticks(60.0)) {
                report.minutes = tick as f32 / (60.0 * HZ as f32);
                each_minute((tick / ticks(60.0)) as u32, &report);
            }
            if matches!(play.referee().map(|r| r.phase()), Some(Phase::MatchOver { .. })) {
                report.matches += 1;
                break;
            }
        }
    }
    report.minutes = tick as f32 / (60.0 * HZ as f32);
    report
}
