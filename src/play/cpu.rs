//! The vs-CPU opponent: a small policy that holds the same buttons a player
//! would. It closes to striking range, jabs, uppercuts or kicks there, steps
//! back now and then, guards or ducks when the other fighter starts a
//! strike (not always, and after a human-like delay; hard guards until the
//! strike draws back and kicks then), and gives a fighter that is down room
//! to get up. Its only inputs are the arena and a seeded random stream — no
//! clock — so a match against it replays bit for bit.

use crate::arena::Arena;
use crate::input::button;
use crate::rng::Rng;
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::tick::ticks;

/// Centre-of-mass gaps (m): beyond `STRIKE_RANGE` it walks in, inside
/// `TOO_CLOSE` it backs off; a strike is answered inside `GUARD_RANGE`.
const STRIKE_RANGE: f32 = 1.1;
const TOO_CLOSE: f32 = 0.8;
const GUARD_RANGE: f32 = 1.4;
/// While the other fighter is down and getting up, the CPU backs off to
/// this gap (m) and waits in guard: pressing in, it would strike at the
/// fighter on the ground and fall over it.
const ROOM: f32 = 1.6;
/// How long (ticks of 0.01 s) each choice is held: a strike button for the
/// whole move, so it is not asked again.
const STEP_TICKS: u64 = 25;
const STRIKE_TICKS: u64 = 40;
const GUARD_TICKS: u64 = 45;
const WAIT_TICKS: u64 = 30;
/// A kick held for its whole move (0.49 s) and a moment to settle after.
const KICK_BACK_TICKS: u64 = 60;
/// How well the CPU plays: how soon and how often it answers a strike,
/// how often it hangs back, and its mix of strikes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Level {
    /// easy, normal or hard.
    pub name: &'static str,
    /// Ticks from seeing a strike start to answering it (hard: still 0.1 s).
    pub reaction_ticks: u64,
    /// The chance it answers a strike at all.
    pub react_chance: f32,
    /// Per choice in range: the chance to back off, and to wait in guard,
    /// instead of striking.
    pub back_off_chance: f32,
    /// See `back_off_chance`.
    pub wait_chance: f32,
    /// Of its strikes, the share of jabs, and of jabs and uppercuts together
    /// (the rest are kicks).
    pub jab: f32,
    /// See `jab`.
    pub jab_or_upper: f32,
    /// Whether it answers a strike by guarding until the strike draws back
    /// and then kicking (instead of guarding through it).
    pub kicks_back: bool,
}

impl Level {
    /// Slow to react, often idle, never kicks.
    pub const EASY: Level = Level {
        name: "easy",
        reaction_ticks: 30,
        react_chance: 0.3,
        back_off_chance: 0.1,
        wait_chance: 0.5,
        jab: 0.8,
        jab_or_upper: 1.0,
        kicks_back: false,
    };
    /// The page's CPU before there were levels; mostly jabs (an uppercut or
    /// kick that misses often leaves the striker falling).
    pub const NORMAL: Level = Level {
        name: "normal",
        reaction_ticks: 12,
        react_chance: 0.7,
        back_off_chance: 0.15,
        wait_chance: 0.15,
        jab: 0.75,
        jab_or_upper: 0.85,
        kicks_back: false,
    };
    /// Answers nearly every strike after 0.1 s (guarding it, then kicking as
    /// it draws back), seldom idle, all three strikes.
    pub const HARD: Level = Level {
        name: "hard",
        reaction_ticks: 10,
        react_chance: 0.95,
        back_off_chance: 0.1,
        wait_chance: 0.05,
        jab: 0.5,
        jab_or_upper: 0.85,
        kicks_back: true,
    };
    /// Every level, easiest first.
    pub const ALL: [Level; 3] = [Level::EASY, Level::NORMAL, Level::HARD];

    /// The level called `name`.
    pub fn from_name(name: &str) -> Option<Level> {
        Level::ALL.into_iter().find(|l| l.name == name)
    }
}

/// The CPU opponent's state: its random stream and the choice it holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Cpu {
    level: Level,
    rng: Rng,
    held: u32,
    /// The tick the current choice ends on.
    until: u64,
    foe_was_striking: bool,
    /// Whether the next choice answers the strike it saw start.
    answer: bool,
    /// Whether the next choice kicks at a strike drawing back.
    kick_back: bool,
}

impl Cpu {
    /// A normal CPU opponent whose choices follow the random stream `seed`.
    pub fn new(seed: u64) -> Cpu {
        Cpu::at(seed, Level::NORMAL)
    }

    /// A CPU opponent of `level` whose choices follow the random stream `seed`.
    pub fn at(seed: u64, level: Level) -> Cpu {
        Cpu { level, rng: Rng::new(seed), held: 0, until: 0, foe_was_striking: false, answer: false, kick_back: false }
    }

    /// Its level.
    pub fn level(&self) -> Level {
        self.level
    }

    /// Its state, for a session's snapshot.
    pub fn write(&self, w: &mut Writer) {
        w.u8(Level::ALL.iter().position(|l| *l == self.level).unwrap_or(1) as u8);
        w.u64(self.rng.state());
        w.u32(self.held);
        w.u64(self.until);
        w.bool(self.foe_was_striking);
        w.bool(self.answer);
        w.bool(self.kick_back);
    }

    /// The state `write` wrote.
    pub fn read(r: &mut Reader) -> Result<Cpu, SnapshotError> {
        let level = *Level::ALL.get(r.u8()? as usize).ok_or_else(|| SnapshotError("bad CPU level".into()))?;
        Ok(Cpu {
            level,
            rng: Rng::from_state(r.u64()?),
            held: r.u32()?,
            until: r.u64()?,
            foe_was_striking: r.bool()?,
            answer: r.bool()?,
            kick_back: r.bool()?,
        })
    }

    /// The buttons fighter `me` holds on tick `now`.
    pub fn buttons(&mut self, arena: &Arena, me: usize, now: u64) -> u32 {
        let foe_striking = arena.fighters()[1 - me].action().is_strike();
        if foe_striking && !self.foe_was_striking && self.rng.next_f32() < self.level.react_chance {
            self.answer = true;
            self.until = now + self.level.reaction_ticks;
        }
        self.foe_was_striking = foe_striking;
        if now >= self.until {
            let (held, ticks) = self.choose(arena, me);
            self.held = held;
            self.until = now + ticks;
        }
        self.held
    }

    fn choose(&mut self, arena: &Arena, me: usize) -> (u32, u64) {
        let (world, fighters) = (arena.world(), arena.fighters());
        let (me, foe) = (&fighters[me], &fighters[1 - me]);
        if me.fallen() {
            return (0, WAIT_TICKS);
        }
        let (forward, back) =
            if me.facing() > 0.0 { (button::RIGHT, button::LEFT) } else { (button::LEFT, button::RIGHT) };
        let gap = me.facing() * (foe.center_of_mass(world).x - me.center_of_mass(world).x);
        let roll = self.rng.next_f32();
        // Fallen counts from the tick it happens; getting up from the next
        // controller tick (so both are checked: a jab chosen in between would
        // begin at a fighter down).
        if foe.fallen() || foe.controller().getting_up() {
            self.answer = false;
            self.kick_back = false;
            return if gap < ROOM { (back, STEP_TICKS) } else { (0, WAIT_TICKS) };
        }
        if std::mem::take(&mut self.kick_back) && gap < GUARD_RANGE {
            return (button::KICK, KICK_BACK_TICKS);
        }
        if std::mem::take(&mut self.answer) && foe.action().is_strike() && gap < GUARD_RANGE {
            if self.level.kicks_back {
                // A jab lands before a 0.1 s reaction can guard it, so hard
                // guards until the strike draws back (its last key but one:
                // the move and its start are in plain view), then kicks.
                let since = arena.steps().saturating_sub(foe.controller().started());
                let back = foe.def().moves.of(foe.action()).keys.iter().rev().nth(1).map_or(0.0, |k| k.0);
                self.kick_back = true;
                return (button::PROTECT, ticks(back).saturating_sub(since).max(1));
            }
            let guard = if roll < 0.4 { button::DOWN | button::PROTECT } else { button::PROTECT };
            return (guard, GUARD_TICKS);
        }
        if gap > STRIKE_RANGE {
            return (forward, STEP_TICKS);
        }
        if gap < TOO_CLOSE {
            // Up close: make room, or jab (an uppercut into a body this close
            // topples the striker).
            return if roll < 0.5 { (back, STEP_TICKS) } else { (button::JAB, STRIKE_TICKS) };
        }
        let level = self.level;
        if roll < level.back_off_chance {
            return (back, STEP_TICKS);
        }
        if roll < level.back_off_chance + level.wait_chance {
            return (0, WAIT_TICKS);
        }
        // Kicks are rare: the fighter often loses its balance after one.
        let strike = match self.rng.next_f32() {
            r if r < level.jab => button::JAB,
            r if r < level.jab_or_upper => button::UPPER,
            _ => button::KICK,
        };
        (strike, STRIKE_TICKS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::Spawn;
    use crate::character::{link_index, Action, LINK_COUNT};
    use crate::input::{action_for, ask};
    use crate::physics::collide::collide_shapes;
    use crate::physics::TerrainKind;
    use crate::play::{Mode, Play};

    /// Whether fighter `a` is striking and the striking limb (a forearm for
    /// punches, a shank or foot for kicks) touches any link of fighter `b`.
    pub(super) fn hits(arena: &Arena, a: usize, b: usize) -> bool {
        let world = arena.world();
        let (fa, fb) = (&arena.fighters()[a], &arena.fighters()[b]);
        let limbs: &[&str] = match fa.action() {
            Action::Jab | Action::Upper => &["forearm_l", "forearm_r"],
            Action::Kick => &["shank_l", "shank_r", "foot_l", "foot_r"],
            _ => return false,
        };
        limbs.iter().any(|name| {
            let striker = world.body(fa.body(link_index(name).unwrap()));
            (0..LINK_COUNT).any(|l| {
                let target = world.body(fb.body(l));
                let m = collide_shapes(striker.shape(), striker.transform(), target.shape(), target.transform(), 0.01);
                m.points().iter().any(|p| p.separation < 0.005)
            })
        })
    }

    /// Player 1 and the CPU, `gap` apart.
    fn arena(gap: f32) -> Arena {
        let spawns = [Spawn::new(-0.5 * gap, 1.0), Spawn::new(0.5 * gap, -1.0)];
        Arena::new(TerrainKind::Flat.build(), &spawns)
    }

    /// One tick with the CPU playing fighter 1, as `Play` does it.
    fn step(arena: &mut Arena, cpu: &mut Cpu, asked: &mut Action, now: u64) {
        let action = action_for(cpu.buttons(arena, 1, now), arena.fighters()[1].facing());
        ask(arena, 1, action, asked);
        arena.step();
    }

    /// A round against an idle player 1, from the match's start until a
    /// fighter falls (a fall ends a round) or 20 s pass: the separate times
    /// a CPU strike touched player 1, the strikes thrown, the final hash.
    fn round(seed: u64) -> (u32, u32, u64) {
        let (mut arena, mut cpu, mut asked) = (arena(1.6), Cpu::new(seed), Action::Stand);
        let (mut touches, mut touching, mut strikes, mut last) = (0, false, 0, Action::Stand);
        for now in 0..2000 {
            step(&mut arena, &mut cpu, &mut asked, now);
            let hit = hits(&arena, 1, 0);
            touches += (hit && !touching) as u32;
            touching = hit;
            let action = arena.fighters()[1].action();
            strikes += (action.is_strike() && action != last) as u32;
            last = action;
            if arena.fighters().iter().any(|f| f.fallen()) {
                break;
            }
        }
        (touches, strikes, arena.hash())
    }

    #[test]
    fn the_cpu_closes_in_and_lands_strikes_deterministically() {
        let rounds: Vec<_> = (1..=8).map(round).collect();
        let landed: u32 = rounds.iter().map(|r| r.0).sum();
        assert!(rounds.iter().all(|r| r.1 > 0), "a round without a strike: {rounds:?}");
        assert!(landed >= 10, "{landed} strikes landed in 8 rounds: {rounds:?}");
        assert_eq!(round(3), rounds[2], "same seed, same round");
        assert_ne!(rounds[2].2, rounds[3].2, "another seed, another round");
    }

    #[test]
    fn the_cpu_strikes_no_fighter_that_is_down() {
        // CPU against CPU for four minutes (seeds of their own, since
        // whether a given minute has a fall is chance): falls happen, and no
        // strike begins at a fighter getting up.
        let (mut downed, mut at_downed) = (0, 0);
        for seed in 0..4 {
            let mut play = Play::new(Mode::Cpu);
            play.set_cpu_seed(seed);
            let mut cpu = Cpu::new(1001 + seed);
            let mut last = [Action::Stand; 2];
            for now in 0..6000 {
                let p1 = cpu.buttons(play.arena(), 0, now);
                play.tick([p1, 0]);
                let f = play.arena().fighters();
                for i in 0..2 {
                    let (action, foe_down) = (f[i].action(), f[1 - i].controller().getting_up());
                    downed += foe_down as u32;
                    at_downed += (action.is_strike() && action != last[i] && foe_down) as u32;
                    last[i] = action;
                }
            }
        }
        assert!(downed > 300, "hardly anyone went down ({downed} ticks)");
        assert_eq!(at_downed, 0, "strikes begun at a fighter that was down");
    }

    #[test]
    fn a_cpu_versus_cpu_match_replays_bit_for_bit() {
        let play = || {
            let mut play = Play::new(Mode::Cpu);
            let mut cpu = Cpu::new(7);
            for now in 0..1000 {
                let p1 = cpu.buttons(play.arena(), 0, now);
                play.tick([p1, 0]);
            }
            play.arena().hash()
        };
        assert_eq!(play(), play());
    }

    /// The tick on which the CPU, standing in range, first guards against
    /// a jab thrown on tick 0 (or against nothing, with `jab` false).
    fn guards_after(seed: u64, jab: bool) -> Option<u64> {
        let (mut arena, mut cpu, mut asked) = (arena(1.0), Cpu::new(seed), Action::Stand);
        if jab {
            arena.act(0, Action::Jab);
        }
        (0..40).find(|&now| {
            step(&mut arena, &mut cpu, &mut asked, now);
            matches!(arena.fighters()[1].action(), Action::Protect | Action::Duck)
        })
    }

    #[test]
    fn the_cpu_guards_against_most_strikes_after_a_delay() {
        let answered: Vec<u64> = (1..=20).filter_map(|seed| guards_after(seed, true)).collect();
        assert!((9..=19).contains(&answered.len()), "answered {} of 20 jabs: {answered:?}", answered.len());
        assert!(answered.iter().all(|&t| t >= Level::NORMAL.reaction_ticks), "too quick: {answered:?}");
        assert!((1..=20).all(|seed| guards_after(seed, false).is_none()), "guards against nothing");
    }
}
