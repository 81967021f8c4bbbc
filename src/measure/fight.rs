//! Whole matches under the rules, CPU against CPU: what `knockabout match`
//! prints, and the figures of many (`knockabout fights`).

use serde::Serialize;

use crate::character::Action;
use crate::game::{Event, Phase, Stage};
use crate::play::replay::{Recorder, Replay};
use crate::play::{button, Cpu, Level, Mode, Play};
use crate::tick::{ticks, DT};

/// The longest a match may run before it is called off, s (three rounds
/// with their intros and pauses take about 190 s).
const MAX_SECONDS: f32 = 240.0;
/// A fall with no hit this long before it came from nothing, s.
const UNPROVOKED: f32 = 1.5;

/// One round of a match.
#[derive(Clone, Debug, Serialize)]
pub struct RoundReport {
    /// 0, 1, or None for a draw.
    pub winner: Option<usize>,
    /// ko, time or ring_out.
    pub how: &'static str,
    /// Ticks it lasted, intro included.
    pub ticks: u64,
}

/// A whole match.
#[derive(Clone, Debug, Serialize)]
pub struct MatchReport {
    /// The CPU seeds are `seed` (player 2) and `seed + 1000` (player 1).
    pub seed: u64,
    /// Who played: `cpu:LEVEL`, or `jabber` (walks in and jabs).
    pub players: [String; 2],
    /// The stage's name.
    pub stage: &'static str,
    /// 0, 1, or None for a draw (or a match called off).
    pub winner: Option<usize>,
    /// Each round.
    pub rounds: Vec<RoundReport>,
    /// Health left at the end, per fighter.
    pub health: [f32; 2],
    /// Clean hits landed, per fighter.
    pub hits: [u32; 2],
    /// Hits blocked, per fighter.
    pub blocks: [u32; 2],
    /// Knockdowns suffered, per fighter.
    pub knockdowns: [u32; 2],
    /// Knockdowns with no clean hit on the fighter in the 1.5 s before.
    pub unprovoked: u32,
    /// What those fallers were doing in the 1.5 s before.
    pub unprovoked_after: Unprovoked,
    /// Ticks played.
    pub ticks: u64,
    /// The session's final hash, hex.
    pub hash: String,
}

/// What a fighter was doing in the 1.5 s before a knockdown that no clean
/// hit brought, the first that applies: a strike of its own (the latest),
/// a blocked hit on it, a step (or walk) of its own, or none of these.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Unprovoked {
    /// After its own kick.
    pub own_kick: u32,
    /// After its own uppercut.
    pub own_upper: u32,
    /// After its own jab.
    pub own_jab: u32,
    /// After a hit on it that it blocked.
    pub blocked: u32,
    /// While or after stepping.
    pub stepping: u32,
    /// Anything else: standing, guarding, leaning, getting up.
    pub other: u32,
}

/// Per fighter, the last tick of each kind of thing `Unprovoked` sorts by.
#[derive(Clone, Copy, Default)]
struct Recent {
    strike: Option<(u64, Action)>,
    blocked: Option<u64>,
    step: Option<u64>,
}

impl Unprovoked {
    fn count(&mut self, recent: &Recent, tick: u64, window: u64) {
        let within = |t: Option<u64>| t.is_some_and(|t| tick - t <= window);
        match recent.strike.filter(|&(t, _)| tick - t <= window) {
            Some((_, Action::Kick)) => self.own_kick += 1,
            Some((_, Action::Upper)) => self.own_upper += 1,
            Some(_) => self.own_jab += 1,
            None if within(recent.blocked) => self.blocked += 1,
            None if within(recent.step) => self.stepping += 1,
            None => self.other += 1,
        }
    }
}

/// Plays one normal-against-normal CPU match under the default rules; its
/// report, and its replay.
pub fn play_match(seed: u64) -> (MatchReport, Replay) {
    play_levels(seed, Some(Level::NORMAL), Level::NORMAL, Stage::Flat)
}

/// Plays one match under the default rules on `stage`: player 1 a CPU of
/// level `p1` (None: a player who only walks in and jabs), player 2 a CPU
/// of `p2`.
pub fn play_levels(seed: u64, p1: Option<Level>, p2: Level, stage: Stage) -> (MatchReport, Replay) {
    let mut game = Play::new(Mode::Cpu).on_stage(stage);
    game.set_cpu(seed, p2);
    let mut player = p1.map(|l| Cpu::at(seed + 1000, l));
    let scripts = [0, 1].map(|i| crate::script::write(game.arena().fighters()[i].def()));
    let mut recorder = Recorder::new(&game, seed, scripts);
    let (mut rounds, mut round_start, mut unprovoked) = (Vec::new(), 0u64, 0);
    let mut last_hit = [None::<u64>; 2];
    let (mut recent, mut after) = ([Recent::default(); 2], Unprovoked::default());
    let mut winner = None;
    for tick in 0..ticks(MAX_SECONDS) {
        let buttons = match player.as_mut() {
            Some(cpu) => cpu.buttons(game.arena(), 0, game.ticks()),
            None => walk_in_and_jab(&game, tick),
        };
        game.tick([buttons, 0]);
        recorder.push([buttons, 0]);
        for (r, f) in recent.iter_mut().zip(game.arena().fighters()) {
            match f.action() {
                a if a.is_strike() => r.strike = Some((tick, a)),
                Action::StepForward | Action::StepBack => r.step = Some(tick),
                _ => {}
            }
        }
        for e in game.take_events() {
            match e {
                Event::Hit { defender, blocked: false, .. } => last_hit[defender] = Some(tick),
                Event::Hit { defender, blocked: true, .. } => recent[defender].blocked = Some(tick),
                Event::Knockdown { fighter } => {
                    let window = ticks(UNPROVOKED);
                    if last_hit[fighter].is_none_or(|t| tick - t > window) {
                        unprovoked += 1;
                        after.count(&recent[fighter], tick, window);
                    }
                }
                Event::RoundEnd { winner, how, .. } => {
                    rounds.push(RoundReport { winner, how: how.name(), ticks: tick + 1 - round_start });
                    round_start = tick + 1;
                }
                _ => {}
            }
        }
        if let Some(Phase::MatchOver { winner: w }) = game.referee().map(|r| r.phase()) {
            winner = w;
            break;
        }
    }
    let r = game.referee().expect("a CPU match has rules");
    let t = r.tally();
    let report = MatchReport {
        seed,
        players: [p1.map_or("jabber".into(), |l| format!("cpu:{}", l.name)), format!("cpu:{}", p2.name)],
        stage: stage.name(),
        winner,
        rounds,
        health: r.health(),
        hits: [t[0].hits, t[1].hits],
        blocks: [t[0].blocks, t[1].blocks],
        knockdowns: [t[0].knockdowns, t[1].knockdowns],
        unprovoked,
        unprovoked_after: after,
        ticks: game.ticks(),
        hash: format!("{:016x}", game.hash()),
    };
    (report, recorder.finish(&game))
}

/// A new player's whole plan: walk in to 1 m, then jab every half second.
fn walk_in_and_jab(game: &Play, tick: u64) -> u32 {
    let w = game.arena().world();
    let [a, b] = [0, 1].map(|i| game.arena().fighters()[i].center_of_mass(w).x);
    if b - a > 1.0 {
        button::RIGHT
    } else if tick % 50 < 5 {
        button::JAB
    } else {
        0
    }
}

/// How often player 1 (level `p1`, None: walk in and jab) beats player 2
/// (`p2`) in matches `seeds`: (wins, losses, draws).
pub fn record(p1: Option<Level>, p2: Level, seeds: std::ops::Range<u64>) -> (u32, u32, u32) {
    let mut out = (0, 0, 0);
    for seed in seeds {
        match play_levels(seed, p1, p2, Stage::Flat).0.winner {
            Some(0) => out.0 += 1,
            Some(_) => out.1 += 1,
            None => out.2 += 1,
        }
    }
    out
}

/// The figures of matches `seeds`: per round, clean hits, blocks and
/// knockdowns; how rounds end; knockdowns that no hit brought.
pub fn fights(seeds: std::ops::Range<u64>) -> String {
    let reports: Vec<MatchReport> = seeds.map(|s| play_match(s).0).collect();
    let rounds: usize = reports.iter().map(|m| m.rounds.len()).sum();
    let per_round = |f: &dyn Fn(&MatchReport) -> u32| reports.iter().map(f).sum::<u32>() as f32 / rounds.max(1) as f32;
    let ended = |how: &str| reports.iter().flat_map(|m| &m.rounds).filter(|r| r.how == how).count();
    let knockdowns: u32 = reports.iter().map(|m| m.knockdowns[0] + m.knockdowns[1]).sum();
    let unprovoked: u32 = reports.iter().map(|m| m.unprovoked).sum();
    let after = |f: &dyn Fn(&Unprovoked) -> u32| reports.iter().map(|m| f(&m.unprovoked_after)).sum::<u32>();
    let seconds = reports.iter().map(|m| m.ticks).sum::<u64>() as f32 * DT;
    format!(
        "{} CPU-against-CPU matches, {rounds} rounds, {seconds:.0} s: per round {:.1} clean hits, {:.1} blocks, {:.2} knockdowns; rounds ended by KO {}, time {}, ring-out {}; {unprovoked} of {knockdowns} knockdowns with no clean hit in the 1.5 s before (the faller's own kick {}, uppercut {}, jab {}; a blocked hit {}; stepping {}; other {})",
        reports.len(),
        per_round(&|m| m.hits[0] + m.hits[1]),
        per_round(&|m| m.blocks[0] + m.blocks[1]),
        per_round(&|m| m.knockdowns[0] + m.knockdowns[1]),
        ended("ko"),
        ended("time"),
        ended("ring_out"),
        after(&|u| u.own_kick),
        after(&|u| u.own_upper),
        after(&|u| u.own_jab),
        after(&|u| u.blocked),
        after(&|u| u.stepping),
        after(&|u| u.other),
    )
}

/// The CPU levels against each other and against a player who only walks
/// in and jabs, over matches `seeds`: one line each, wins-losses-draws.
pub fn levels(seeds: std::ops::Range<u64>) -> String {
    let n = seeds.end - seeds.start;
    let pairs = [
        (Some(Level::HARD), Level::EASY),
        (Some(Level::NORMAL), Level::EASY),
        (Some(Level::HARD), Level::NORMAL),
        (None, Level::EASY),
        (None, Level::HARD),
    ];
    let mut out = String::new();
    for (p1, p2) in pairs {
        let (w, l, d) = record(p1, p2, seeds.clone());
        let who = p1.map_or("walk in and jab", |l| l.name);
        out += &format!("{who} against {}: {w} won, {l} lost, {d} drawn of {n}\n", p2.name);
    }
    out
}
