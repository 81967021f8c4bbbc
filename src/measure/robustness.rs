//! `knockabout robustness`: the eval's single trials spread over families
//! of pushes, start times, slopes and gaps. The controller sits on narrow
//! optima, so one trial can pass or fail by luck; a change to it should
//! leave these counts no worse. Nothing here is asserted: the tests pin
//! the parts that hold (tests/regression_balance.rs, tests/play.rs).

use crate::character::{link, Action};
use crate::measure::eval::Lab;
use crate::physics::TerrainKind;
use crate::play::{button, Cpu, Mode, Play};
use crate::tick::DT;

fn terrain(degrees: f32) -> TerrainKind {
    if degrees == 0.0 {
        TerrainKind::Flat
    } else {
        TerrainKind::Slope { degrees }
    }
}

/// Forward and backward torso pushes of 150–320 N every 2 N: how many are
/// not back in guard within 3 s (the eval's rule), and how many fell.
fn pushes(lab: &Lab) -> String {
    let mut out = String::new();
    for (name, sign) in [("forward", 1.0), ("backward", -1.0)] {
        let outcomes: Vec<_> = (150..=320).step_by(2).map(|n| lab.push(sign * n as f32, TerrainKind::Flat)).collect();
        let short = outcomes.iter().filter(|p| !p.survived()).count();
        let fell = outcomes.iter().filter(|p| p.fell).count();
        out += &format!(
            "pushes 150-320 N {name:<8}  {short} of {} not in guard within 3 s, {fell} fell\n",
            outcomes.len()
        );
    }
    out
}

/// Blows backward to the head and to the torso, 38–66 N·s every 2 N·s at
/// six start times 0.07 s apart: how many fell, and how many of the rest
/// ran on more than 1 m before they stopped; and blows backward in a step
/// forward and forward in a step back while a foot swings (`blows_in_step`):
/// how many fell.
fn blows(lab: &Lab) -> String {
    let mut out = String::new();
    for (name, link) in [("head", link::HEAD), ("torso", link::TORSO)] {
        let outcomes: Vec<_> =
            (38..=66).step_by(2).flat_map(|n| (0..6).map(move |k| lab.blow(link, -n as f32, 100 + 7 * k))).collect();
        let fell = outcomes.iter().filter(|(fell, _)| *fell).count();
        let ran = outcomes.iter().filter(|&&(fell, far)| !fell && far > 1.0).count();
        out += &format!("blows 38-66 N s back, {name:<5}  {fell} of {} fell, {ran} ran on over 1 m\n", outcomes.len());
    }
    out += "blows 30-60 N s in mid-step, falls of 32:";
    for (step, name, sign) in
        [(Action::StepForward, "back in step_forward", -1.0), (Action::StepBack, "forward in step_back", 1.0)]
    {
        out += &format!("  {name} {}", lab.blows_in_step(step, sign));
    }
    out.push('\n');
    out
}

/// Step actions at 41 start times (1–3 s) on seven slopes: falls, how many
/// move a foot length (0.1–0.3 m the right way) and stop, and how many go
/// astray: still moving after 4 s, or ending the wrong way or past 0.3 m
/// (a step that runs on into more steps). The rest fall short.
fn steps(lab: &Lab) -> String {
    let mut out = String::new();
    for (action, sign) in [(Action::StepForward, 1.0), (Action::StepBack, -1.0)] {
        let mut row = format!("{:<12} falls/right/astray of 41:", action.name());
        for degrees in [-15.0, -8.0, -4.0, 0.0, 4.0, 8.0, 15.0] {
            let (mut falls, mut right, mut astray) = (0, 0, 0);
            for k in 0..41 {
                let (travel, still, fell) = lab.step_travel_on(terrain(degrees), 1.0 + 0.05 * k as f32, action);
                let travel = sign * travel;
                falls += fell as u32;
                right += (!fell && still && (0.1..=0.3).contains(&travel)) as u32;
                astray += (!fell && (!still || !(0.0..=0.3).contains(&travel))) as u32;
            }
            row += &format!("  {degrees:+}° {falls}/{right}/{astray}");
        }
        out += &row;
        out.push('\n');
    }
    out
}

/// Chains of a step forward and a strike 0.2, 0.4 or 0.6 s after it, 16
/// pairs 0.8, 1.05 or 1.3 s apart; and of a 0.3 s walk through the buttons
/// and a strike's button 0.2, 0.4 or 0.6 s after the release, pairs 1.0,
/// 1.15 or 1.3 s apart: falls in each of the nine timings, per strike (and
/// the three in turn), the total, and how many of the 144 strikes were
/// thrown (one still waiting for the feet when the next step is asked for
/// is not).
pub fn chains(lab: &Lab) -> String {
    let strikes =
        [("jab", Some(Action::Jab)), ("upper", Some(Action::Upper)), ("kick", Some(Action::Kick)), ("in turn", None)];
    let mut out = String::new();
    type Chain = fn(&Lab, Option<Action>, f32, f32) -> (u32, u32);
    let families: [(&str, [f32; 3], Chain); 2] =
        [("step", Lab::STEP_CHAIN_GAPS, Lab::strike_chain), ("walk", Lab::WALK_CHAIN_GAPS, Lab::walk_strike_chain)];
    for (what, gaps, chain) in families {
        for (name, strike) in strikes {
            let mut row = format!("{what} + {name:<8} falls in 16 pairs, by delay/every:");
            let (mut total, mut thrown) = (0, 0);
            for delay in Lab::CHAIN_DELAYS {
                for every in gaps {
                    let (falls, strikes) = chain(lab, strike, delay, every);
                    total += falls;
                    thrown += strikes;
                    row += &format!(" {falls}");
                }
            }
            out += &format!("{row}  (total {total}; {thrown} of 144 thrown)\n");
        }
    }
    out
}

/// Kicks at 30 start times per terrain (how many fell, and how many more
/// are not standing tall and still 6 s after), how high the lead foot
/// rises in a kick at 1 s on each of seven slopes, and into a standing
/// opponent at 37 gaps (0.9–1.62 m between the centres of mass): how many
/// kickers fell within 4 s; and kicks and jumps asked for 0.05–0.85 s
/// into a step forward or back (41 times each): how many fell, and how
/// many of the rest rose under 0.6 m (kicks) or never left the ground
/// (jumps); and steps forward and back asked for 0.05–0.8 s into a kick
/// (16 times each): how many fell.
fn kicks(lab: &Lab) -> String {
    let mut row = String::from("kicks, falls/not standing of 30:");
    for degrees in [0.0, 5.0, -5.0, 10.0, -10.0, 15.0, -15.0] {
        let outcomes: Vec<_> = (0..30).map(|k| lab.kick_outcome(terrain(degrees), 100 + 2 * k)).collect();
        let falls = outcomes.iter().filter(|o| o.0).count();
        let unsettled = outcomes.iter().filter(|o| !o.0 && !o.1).count();
        row += &format!("  {degrees:+}° {falls}/{unsettled}");
    }
    let mut heights = String::from("kick height, lead foot over the ground:");
    for degrees in [-15.0, -5.0, 0.0, 3.0, 5.0, 8.0, 15.0] {
        heights += &format!("  {degrees:+}° {:.2} m", lab.kick_height_on(terrain(degrees)).0);
    }
    let into = (0..37).filter(|k| lab.kick_floors_kicker(0.9 + 0.02 * *k as f32, 4.0)).count();
    let mut mid_step = String::new();
    for (then, name, short) in [(Action::Kick, "kicks", "low"), (Action::Jump, "jumps", "grounded")] {
        mid_step += &format!("{name} in mid-step, falls/{short} of 41:");
        for step in [Action::StepForward, Action::StepBack] {
            let outcomes: Vec<_> = (0..41).map(|k| lab.asked_during(step, then, 5 + 2 * k)).collect();
            let falls = outcomes.iter().filter(|o| o.fell).count();
            let failed = outcomes
                .iter()
                .filter(|o| !o.fell && if then == Action::Kick { o.rise < 0.6 } else { !o.airborne })
                .count();
            mid_step += &format!("  {} {falls}/{failed}", step.name());
        }
        mid_step += "\n";
    }
    mid_step += "steps in mid-kick, falls of 16:";
    for step in [Action::StepForward, Action::StepBack] {
        let falls = (1..=16).filter(|k| lab.asked_during(Action::Kick, step, 5 * k).fell).count();
        mid_step += &format!("  {} {falls}", step.name());
    }
    mid_step += "\n";
    format!(
        "{row}\n{heights}\nkicks into a standing opponent  {into} of 37 kickers fell (pose {:.1}°)\n{mid_step}",
        lab.perform(Action::Kick).best_error_deg
    )
}

/// What `press` measures of a held step button.
#[derive(Clone, Copy, Debug)]
pub struct Pressed {
    /// Metres the centre of mass moved in all.
    pub moved: f32,
    /// Metres it moved after the release.
    pub after: f32,
    /// Standing at the end, under 0.15 m/s.
    pub still: bool,
    /// When, after the release, the centre of mass went under 0.1 m/s for
    /// the rest of the run (s), and how far it had moved since the
    /// release by then (m); none if it still moved at the end.
    pub settled: Option<(f32, f32)>,
}

impl Pressed {
    /// The movement issue's stop: still within 0.6 s and 0.3 m of the release.
    pub fn stopped_promptly(&self) -> bool {
        self.still && self.settled.is_some_and(|(t, d)| t <= 0.6 && d.abs() <= 0.3)
    }
}

/// The game's step buttons, player 1 after `settle` ticks: held `hold`
/// ticks, then 4 s let go.
pub fn press(lab: &Lab, key: u32, settle: u32, hold: u32) -> Pressed {
    let mut game = Play::with_defs(Mode::Versus, [lab.def.clone(), lab.def.clone()]).without_rules();
    let x = |game: &Play| game.arena().fighters()[0].center_of_mass(game.arena().world()).x;
    for _ in 0..settle {
        game.tick([0, 0]);
    }
    let start = x(&game);
    let mut released = start;
    let mut settled = None;
    for t in 0..hold + 400 {
        if t == hold {
            released = x(&game);
        }
        game.tick([if t < hold { key } else { 0 }, 0]);
        if t >= hold {
            let (world, f) = (game.arena().world(), &game.arena().fighters()[0]);
            let moving = f.center_of_mass_velocity(world).length() >= 0.1;
            settled = match (moving, settled) {
                (true, _) => None,
                (false, None) => Some(((t + 1 - hold) as f32 * DT, x(&game) - released)),
                (false, kept) => kept,
            };
        }
    }
    let (world, f) = (game.arena().world(), &game.arena().fighters()[0]);
    Pressed {
        moved: x(&game) - start,
        after: x(&game) - released,
        still: f.falls() == 0 && f.center_of_mass_velocity(world).length() < 0.15,
        settled,
    }
}

/// Taps of 0.05–1.2 s (one step each), walks held 0.5–4 s either way,
/// started 0, 0.5 and 1 s after the spawn, which should stop within 0.4 m
/// of where they are let go, and how far a 4 s walk goes each way.
fn buttons(lab: &Lab) -> String {
    let taps = [5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 120];
    let ways = [("forward", button::RIGHT, 1.0), ("back", button::LEFT, -1.0)];
    let mut out = String::new();
    for (name, key, sign) in ways {
        let good = taps
            .iter()
            .filter(|&&hold| {
                let p = press(lab, key, 100, hold);
                p.still && (0.1..=0.3).contains(&(sign * p.moved))
            })
            .count();
        out += &format!("taps {name:<8} {good} of {} one step, then still\n", taps.len());
    }
    for (name, key, sign) in ways {
        for settle in [0, 50, 100] {
            let holds: Vec<u32> = (50..=400).step_by(10).collect();
            let pressed: Vec<Pressed> = holds.iter().map(|&hold| press(lab, key, settle, hold)).collect();
            let good = pressed.iter().filter(|p| p.still && sign * p.after < 0.4).count();
            let prompt = pressed.iter().filter(|p| p.stopped_promptly()).count();
            out += &format!(
                "walks {name:<7} held 0.5-4 s from {:.1} s  {good} of {} stop when let go, {prompt} still within 0.6 s and 0.3 m\n",
                settle as f32 * DT,
                holds.len()
            );
        }
    }
    // How fast it walks, which no count above shows, on the flat, on ±8°
    // and on 4 cm bumps (the movement issue's: 0.8 m/s forward, 0.5 back,
    // 90 % of it within 0.6 s; off the flat 60 % of it, no fall).
    for (name, key, _) in ways {
        let moved = press(lab, key, 100, 400).moved;
        // The speed while held, and when it first reaches 90 % of that.
        let (held, t90, _) = lab.walk(TerrainKind::Flat, key, 4.0);
        let t90 = t90.map_or("never".into(), |t| format!("{t:.2} s"));
        out +=
            &format!("walk {name:<7} held 4 s  {moved:+.2} m ({:.2} m/s; 90 % of it after {t90})\n", held.abs() / 4.0);
    }
    let grounds =
        [("-8°", terrain(-8.0)), ("+8°", terrain(8.0)), ("bumps 4 cm", TerrainKind::Bumps { height: 0.04, seed: 3 })];
    for (name, key, _) in ways {
        let mut row = format!("walk {name:<7} held 4 s on");
        for (ground, kind) in grounds {
            let (moved, _, fell) = lab.walk(kind, key, 4.0);
            row += &format!("  {ground} {moved:+.2} m{}", if fell { " (fell)" } else { "" });
        }
        out += &row;
        out.push('\n');
    }
    let into = (0..20).filter(|&k| lab.walk_into(1.0 + 0.1 * k as f32)).count();
    out += &format!("walks 4 s into a standing opponent 1.0-2.9 m away  {into} of 20 with a fall\n");
    out
}

/// CPU against CPU (player 1 played by a second CPU), one 60 s match on
/// flat ground per seed: falls, how many came after the faller had run
/// 1.5 m in the last 2 s (a stumble that ran on), how many while the other
/// fighter was down or getting up (tripping over it, or shoved over by its
/// rise), fighter-seconds down, the share of the time the two were over
/// 2 m apart, out of each other's reach, the median time of a match's
/// first fall, where the game ends it (60 s for a match without one), and
/// how many first falls came with no blow in the 1.5 s before: the faller
/// fell over by itself (a blow is a touch between the fighters' bodies,
/// fists, feet or any other part, that pushed with 8 N·s or more), and how
/// many of those had one 1.5–3 s before (a stumble that took that long to
/// fall); and how often a fighter on its feet stood with them crossed (the
/// front foot 10 cm or more behind the rear) for over 1.5 s. The falls after
/// running are split by the way the faller ran (backward: away from the way
/// it faces).
/// The report plays seeds 0–39; `knockabout matches` more.
pub fn matches(lab: &Lab, seeds: std::ops::Range<u64>) -> String {
    const RUN: usize = 200;
    const TICKS: usize = 6000;
    const BLOW: f32 = 8.0;
    const BLOW_WINDOW: usize = 150;
    const LATE_BLOW: usize = 300;
    const CROSSED: f32 = 0.1;
    const CROSSED_TICKS: usize = 150;
    let (mut falls, mut ran, mut ran_back, mut beside, mut down, mut apart, mut ticks) = (0, 0, 0, 0, 0u64, 0u64, 0u64);
    let mut first_falls = Vec::new();
    let (mut unprovoked, mut late, mut crossed) = (0, 0, 0);
    let count = seeds.end.saturating_sub(seeds.start);
    for seed in seeds {
        let mut game = Play::with_defs(Mode::Cpu, [lab.def.clone(), lab.def.clone()]).without_rules();
        game.set_cpu_seed(seed);
        let mut player = Cpu::new(seed + 1000);
        let mut seen = [0; 2];
        let mut xs: [Vec<f32>; 2] = [Vec::new(), Vec::new()];
        let mut first = TICKS;
        let mut crossed_for = [0; 2];
        // The impulse of the touch under way, and the tick of the last blow.
        let (mut touch, mut blow) = (0.0, None);
        for tick in 0..TICKS {
            let buttons = player.buttons(game.arena(), 0, game.ticks());
            game.tick([buttons, 0]);
            let (world, fighters) = (game.arena().world(), game.arena().fighters());
            let force = game.arena().contact_force(0, 1);
            touch = if force > 0.0 { touch + force * world.config().dt } else { 0.0 };
            if touch >= BLOW {
                blow = Some(tick);
            }
            for (i, f) in fighters.iter().enumerate() {
                xs[i].push(f.center_of_mass(world).x);
                down += f.fallen() as u64;
                let foot = |l: usize| f.facing() * world.body(f.body(l)).position().x;
                let standing = !f.fallen() && !f.controller().getting_up();
                let order = standing && foot(link::FOOT_L) < foot(link::FOOT_R) - CROSSED;
                crossed_for[i] = if order { crossed_for[i] + 1 } else { 0 };
                crossed += (crossed_for[i] == CROSSED_TICKS) as u32;
                if f.falls() > seen[i] {
                    seen[i] = f.falls();
                    falls += 1;
                    if first == TICKS {
                        first = tick + 1;
                        let since = blow.map(|b| tick - b);
                        unprovoked += since.is_none_or(|t| t > BLOW_WINDOW) as u32;
                        late += since.is_some_and(|t| t > BLOW_WINDOW && t <= LATE_BLOW) as u32;
                    }
                    let x = &xs[i];
                    let run = x[x.len() - 1] - x[x.len().saturating_sub(RUN)];
                    if run.abs() > 1.5 {
                        ran += 1;
                        ran_back += (run * f.facing() < 0.0) as u32;
                    }
                    let other = &fighters[1 - i];
                    beside += (other.fallen() || other.controller().getting_up()) as u32;
                }
            }
            apart += ((xs[0][xs[0].len() - 1] - xs[1][xs[1].len() - 1]).abs() > 2.0) as u64;
            ticks += 1;
        }
        first_falls.push(first);
    }
    first_falls.sort_unstable();
    let median = first_falls.get(first_falls.len() / 2).map_or(0.0, |&t| t as f32 * DT);
    format!(
        "CPU against CPU, {count} x 60 s  {falls} falls, {ran} after running 1.5 m in 2 s ({ran_back} of them backward), {beside} with the other down, {:.0} fighter-s down, {:.0}% of the time over 2 m apart, first fall at a median {median:.1} s, {unprovoked} of them with no blow in the 1.5 s before ({late} with one 1.5-3 s before), {crossed} spells of crossed feet over 1.5 s\n",
        down as f32 * DT,
        100.0 * apart as f32 / ticks.max(1) as f32
    )
}

/// The whole report, as printed by `knockabout robustness`.
pub fn report(lab: &Lab) -> String {
    [pushes(lab), blows(lab), steps(lab), kicks(lab), chains(lab), buttons(lab), matches(lab, 0..40)].concat()
}
