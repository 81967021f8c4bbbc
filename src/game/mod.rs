//! The fight's rules: the referee that watches an arena tick by tick and
//! keeps health, rounds, the clock and hit-stop. Hits come from the
//! physics: a striking link of one fighter touching the other hard enough
//! while it strikes. Every number of the rules is `Rules`.

mod rules;
mod stage;

pub use rules::Rules;
pub use stage::Stage;

use crate::arena::Arena;
use crate::character::{link, Action, LINK_COUNT};
use crate::math::Vec2;
use crate::snapshot::{fnv1a64, Reader, SnapshotError, Writer};
use crate::tick::DT;

/// Where a hit lands, for its damage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    /// The head.
    Head,
    /// The torso.
    Torso,
    /// An arm or a leg.
    Limb,
}

impl Region {
    /// The region of link `l`.
    pub fn of(l: usize) -> Region {
        match l {
            link::HEAD => Region::Head,
            link::TORSO => Region::Torso,
            _ => Region::Limb,
        }
    }

    /// Its name in events.
    pub fn name(self) -> &'static str {
        match self {
            Region::Head => "head",
            Region::Torso => "torso",
            Region::Limb => "limb",
        }
    }
}

/// How a round ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    /// Health ran out, or the fighter stayed down too long.
    Ko,
    /// The clock ran out.
    Time,
    /// The loser left the stage.
    RingOut,
}

impl Ending {
    /// Its name in events and the page.
    pub fn name(self) -> &'static str {
        match self {
            Ending::Ko => "ko",
            Ending::Time => "time",
            Ending::RingOut => "ring_out",
        }
    }
}

/// Where a match is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// The round's first moments: inputs are ignored.
    Intro,
    /// Fighting.
    Fight,
    /// The round is over (`winner`, None for a draw); the next starts when
    /// the pause is up.
    RoundOver {
        /// Who won it.
        winner: Option<usize>,
        /// How.
        how: Ending,
    },
    /// The match is over.
    MatchOver {
        /// Who won it (None: a draw).
        winner: Option<usize>,
    },
}

impl Phase {
    /// Its name for the page: intro, fight, round_over, match_over.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Intro => "intro",
            Phase::Fight => "fight",
            Phase::RoundOver { .. } => "round_over",
            Phase::MatchOver { .. } => "match_over",
        }
    }
}

/// Something the referee saw this tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// `attacker`'s `with` link hit `defender` on `at`.
    Hit {
        /// Who struck.
        attacker: usize,
        /// Who was struck.
        defender: usize,
        /// The striking link.
        with: usize,
        /// The link struck.
        at: usize,
        /// Where the links touched, world space, m.
        point: Vec2,
        /// Health taken.
        damage: f32,
        /// The normal impulse of the touch, N·s.
        impulse: f32,
        /// Caught on a guard: only the chip was taken.
        blocked: bool,
    },
    /// `fighter` went down.
    Knockdown {
        /// Who.
        fighter: usize,
    },
    /// Round `round` (from 1) ended.
    RoundEnd {
        /// Which round.
        round: u32,
        /// Who won it.
        winner: Option<usize>,
        /// How.
        how: Ending,
    },
    /// The match ended.
    MatchEnd {
        /// Who won it.
        winner: Option<usize>,
    },
}

/// What a fighter did in the match so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tally {
    /// Clean hits landed.
    pub hits: u32,
    /// Hits of the other's it blocked.
    pub blocks: u32,
    /// Times it went down.
    pub knockdowns: u32,
    /// Rounds won.
    pub rounds: u32,
}

/// The links a strike strikes with: the jab's lead forearm, the uppercut's
/// rear forearm, the kick's lead shank and foot.
fn strikes_with(action: Action, l: usize) -> bool {
    match action {
        Action::Jab => l == link::FOREARM_L,
        Action::Upper => l == link::FOREARM_R,
        Action::Kick => matches!(l, link::SHANK_L | link::FOOT_L),
        _ => false,
    }
}

/// A shank or a foot.
fn lower_leg(l: usize) -> bool {
    matches!(l, link::SHANK_L | link::FOOT_L | link::SHANK_R | link::FOOT_R)
}

/// The links that can hit outside a strike, moving fast: the forearms and the lower legs.
fn striking(l: usize) -> bool {
    matches!(l, link::FOREARM_L | link::FOREARM_R) || lower_leg(l)
}

/// A leg: leg against leg is a tangle, not a hit, unless it is a kick.
fn leg(l: usize) -> bool {
    (link::THIGH_L..=link::FOOT_R).contains(&l)
}

/// The links a guard blocks with: upper arms and forearms.
fn guarding(l: usize) -> bool {
    (link::UPPER_ARM_L..=link::FOREARM_R).contains(&l)
}

/// Which of two scores is ahead: 0, 1, or None when level.
fn ahead<T: PartialOrd>(a: T, b: T) -> Option<usize> {
    if a > b {
        Some(0)
    } else if b > a {
        Some(1)
    } else {
        None
    }
}

/// A fighter must be up this long (ticks) before going down again is
/// another knockdown.
const UP_AGAIN: u64 = 50;

/// The referee of a match: health, rounds, clock, hit-stop.
#[derive(Clone, Debug, PartialEq)]
pub struct Referee {
    rules: Rules,
    phase: Phase,
    /// The round under way, from 1.
    round: u32,
    /// Ticks since the round began (intro included).
    clock: u64,
    /// Ticks left in this phase's pause (intro, round over).
    pause: u64,
    /// Ticks of hit-stop left: the simulation is frozen.
    hitstop: u32,
    health: [f32; 2],
    tally: [Tally; 2],
    /// Each fighter's striking links' impulse over their current touch
    /// with the other, N·s, and ticks before each may hit again.
    touch: [[f32; LINK_COUNT]; 2],
    cooldown: [[u32; LINK_COUNT]; 2],
    down: [bool; 2],
    down_ticks: [u64; 2],
    /// Ticks each has been up (not down, not rising) since it was last down.
    up_ticks: [u64; 2],
}

impl Referee {
    /// A match under `rules`, at the start of round 1's intro.
    pub fn new(rules: Rules) -> Referee {
        let health = [rules.health; 2];
        let pause = rules.intro_ticks;
        Referee {
            rules,
            phase: Phase::Intro,
            round: 1,
            clock: 0,
            pause,
            hitstop: 0,
            health,
            tally: [Tally::default(); 2],
            touch: [[0.0; LINK_COUNT]; 2],
            cooldown: [[0; LINK_COUNT]; 2],
            down: [false; 2],
            down_ticks: [0; 2],
            up_ticks: [UP_AGAIN; 2],
        }
    }

    /// The rules in force.
    pub fn rules(&self) -> &Rules {
        &self.rules
    }

    /// Where the match is.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The round under way, from 1.
    pub fn round(&self) -> u32 {
        self.round
    }

    /// Seconds left on the round's clock.
    pub fn seconds_left(&self) -> f32 {
        let fight = self.clock.saturating_sub(self.rules.intro_ticks);
        (self.rules.round_ticks.saturating_sub(fight)) as f32 * DT
    }

    /// Each fighter's health.
    pub fn health(&self) -> [f32; 2] {
        self.health
    }

    /// Each fighter's tally.
    pub fn tally(&self) -> [Tally; 2] {
        self.tally
    }

    /// Its state, for a session's snapshot; the rules are the match's
    /// setup, recorded by their hash so that a restore under other rules
    /// is refused.
    pub fn write(&self, w: &mut Writer) {
        w.u64(fnv1a64(format!("{:?}", self.rules).as_bytes()));
        let (phase, winner, how) = match self.phase {
            Phase::Intro => (0, None, None),
            Phase::Fight => (1, None, None),
            Phase::RoundOver { winner, how } => (2, winner, Some(how)),
            Phase::MatchOver { winner } => (3, winner, None),
        };
        w.u8(phase);
        w.u8(winner.map_or(2, |i| i as u8));
        w.u8(how.map_or(0, |h| h as u8));
        w.u32(self.round);
        w.u64(self.clock);
        w.u64(self.pause);
        w.u32(self.hitstop);
        for i in 0..2 {
            w.f32(self.health[i]);
            let t = self.tally[i];
            for n in [t.hits, t.blocks, t.knockdowns, t.rounds] {
                w.u32(n);
            }
            for l in 0..LINK_COUNT {
                w.f32(self.touch[i][l]);
                w.u32(self.cooldown[i][l]);
            }
            w.bool(self.down[i]);
            w.u64(self.down_ticks[i]);
            w.u64(self.up_ticks[i]);
        }
    }

    /// Reads the state `write` wrote into this referee (same rules, or an
    /// error); on error it is unchanged.
    pub fn read(&mut self, r: &mut Reader) -> Result<(), SnapshotError> {
        if r.u64()? != fnv1a64(format!("{:?}", self.rules).as_bytes()) {
            return Err(SnapshotError("the snapshot is of a match under other rules".into()));
        }
        let mut next = self.clone();
        let (phase, winner, how) = (r.u8()?, r.u8()?, r.u8()?);
        let winner = match winner {
            0 | 1 => Some(winner as usize),
            2 => None,
            w => return Err(SnapshotError(format!("bad winner {w}"))),
        };
        let how = match how {
            0 => Ending::Ko,
            1 => Ending::Time,
            2 => Ending::RingOut,
            h => return Err(SnapshotError(format!("bad ending {h}"))),
        };
        next.phase = match phase {
            0 => Phase::Intro,
            1 => Phase::Fight,
            2 => Phase::RoundOver { winner, how },
            3 => Phase::MatchOver { winner },
            p => return Err(SnapshotError(format!("bad phase {p}"))),
        };
        next.round = r.u32()?;
        next.clock = r.u64()?;
        next.pause = r.u64()?;
        next.hitstop = r.u32()?;
        for i in 0..2 {
            next.health[i] = r.f32()?;
            let t = &mut next.tally[i];
            for n in [&mut t.hits, &mut t.blocks, &mut t.knockdowns, &mut t.rounds] {
                *n = r.u32()?;
            }
            for l in 0..LINK_COUNT {
                next.touch[i][l] = r.f32()?;
                next.cooldown[i][l] = r.u32()?;
            }
            next.down[i] = r.bool()?;
            next.down_ticks[i] = r.u64()?;
            next.up_ticks[i] = r.u64()?;
        }
        *self = next;
        Ok(())
    }

    /// Whether the players' buttons count this tick.
    pub fn accepts_inputs(&self) -> bool {
        self.phase == Phase::Fight && self.hitstop == 0
    }

    /// Whether this tick is frozen by hit-stop (the arena must not step).
    /// Counts the frozen tick down.
    pub fn freeze(&mut self) -> bool {
        if self.hitstop > 0 {
            self.hitstop -= 1;
            true
        } else {
            false
        }
    }

    /// Whether the arena should be rebuilt at the fighters' marks: a new
    /// round has begun (once per round, after `observe` says so).
    pub fn new_round_begun(&self) -> bool {
        self.phase == Phase::Intro && self.clock == 0 && self.round > 1
    }

    /// One tick after the arena stepped: hits, knockdowns, the clock and the
    /// phase. Returns what happened.
    pub fn observe(&mut self, arena: &Arena) -> Vec<Event> {
        let mut events = Vec::new();
        self.clock += 1;
        match self.phase {
            Phase::Intro => {
                self.pause = self.pause.saturating_sub(1);
                if self.pause == 0 {
                    self.phase = Phase::Fight;
                }
            }
            Phase::Fight => {
                self.hits(arena, &mut events);
                self.falls(arena, &mut events);
                if let Some((winner, how)) = self.decided(arena) {
                    self.end_round(winner, how, &mut events);
                }
            }
            Phase::RoundOver { .. } => {
                self.pause = self.pause.saturating_sub(1);
                if self.pause == 0 {
                    self.next_round();
                }
            }
            Phase::MatchOver { .. } => {}
        }
        events
    }

    fn hits(&mut self, arena: &Arena, events: &mut Vec<Event>) {
        let fighters = arena.fighters();
        if fighters.len() != 2 {
            return;
        }
        let world = arena.world();
        let owner = |body| (0..2).find_map(|f| fighters[f].bodies().iter().position(|&b| b == body).map(|l| (f, l)));
        let mut touching = [[false; LINK_COUNT]; 2];
        let mut landed: Vec<(usize, usize, usize, f32, Vec2)> = Vec::new();
        for (a, b, force) in world.contact_forces() {
            let (Some((fa, la)), Some((fb, lb))) = (owner(a), owner(b)) else { continue };
            if fa == fb {
                continue;
            }
            for (att, al, dl) in [(fa, la, lb), (fb, lb, la)] {
                let f = &fighters[att];
                let struck = strikes_with(f.action(), al);
                let speed = world.body(f.body(al)).velocity().length();
                let fast = striking(al) && speed > self.rules.strike_speed && !(leg(al) && leg(dl));
                if !(struck || fast) {
                    continue;
                }
                touching[att][al] = true;
                self.touch[att][al] += force * DT;
                if self.cooldown[att][al] == 0 && self.touch[att][al] >= self.rules.hit_impulse {
                    let point = world.touch_point(a, b).unwrap_or(Vec2::ZERO);
                    landed.push((att, al, dl, self.touch[att][al], point));
                    self.cooldown[att][al] = self.rules.hit_cooldown_ticks;
                }
            }
        }
        let slots = self.touch.iter_mut().flatten().zip(self.cooldown.iter_mut().flatten());
        for ((touch, cooldown), &on) in slots.zip(touching.iter().flatten()) {
            if !on {
                *touch = 0.0;
            }
            *cooldown = cooldown.saturating_sub(1);
        }
        for (att, with, at, impulse, point) in landed {
            let def = 1 - att;
            let guard = fighters[def].action();
            let high = !lower_leg(with);
            let blocked =
                (guard == Action::Protect && guarding(at)) || (guard == Action::Duck && high && at != link::HEAD);
            let r = &self.rules;
            let mut damage = (impulse * r.damage_per_impulse * r.region_factor(Region::of(at))).min(r.max_damage);
            if blocked {
                // Chip damage never knocks out.
                damage = (damage * r.chip).min((self.health[def] - 1.0).max(0.0));
                self.tally[def].blocks += 1;
            } else {
                self.tally[att].hits += 1;
                self.hitstop = if damage >= r.heavy_damage { r.hitstop_heavy } else { r.hitstop_light };
            }
            self.health[def] = (self.health[def] - damage).max(0.0);
            events.push(Event::Hit { attacker: att, defender: def, with, at, point, damage, impulse, blocked });
        }
    }

    fn falls(&mut self, arena: &Arena, events: &mut Vec<Event>) {
        for (i, f) in arena.fighters().iter().enumerate().take(2) {
            let down = f.fallen() || f.controller().getting_up();
            // A fall counts once: the body bouncing as it lands is the same fall.
            if down && !self.down[i] && self.up_ticks[i] >= UP_AGAIN {
                self.tally[i].knockdowns += 1;
                self.health[i] = (self.health[i] - self.rules.knockdown_cost).max(0.0);
                events.push(Event::Knockdown { fighter: i });
            }
            // The count runs while it lies there, not while it rises.
            self.down_ticks[i] = if f.fallen() { self.down_ticks[i] + 1 } else { 0 };
            self.down[i] = down;
            self.up_ticks[i] = if down { 0 } else { self.up_ticks[i] + 1 };
        }
    }

    /// The round's result, if it has one now.
    fn decided(&self, arena: &Arena) -> Option<(Option<usize>, Ending)> {
        let ring_out =
            [0, 1].map(|i| arena.fighters()[i].center_of_mass(arena.world()).x.abs() > self.rules.stage_half_width);
        let out = [0, 1].map(|i| self.health[i] <= 0.0 || self.down_ticks[i] >= self.rules.down_ticks || ring_out[i]);
        let how = |loser: usize| if ring_out[loser] { Ending::RingOut } else { Ending::Ko };
        match out {
            [true, true] => return Some((None, Ending::Ko)),
            [true, false] => return Some((Some(1), how(0))),
            [false, true] => return Some((Some(0), how(1))),
            _ => {}
        }
        if self.clock >= self.rules.intro_ticks + self.rules.round_ticks {
            return Some((ahead(self.health[0], self.health[1]), Ending::Time));
        }
        None
    }

    fn end_round(&mut self, winner: Option<usize>, how: Ending, events: &mut Vec<Event>) {
        if let Some(w) = winner {
            self.tally[w].rounds += 1;
        }
        events.push(Event::RoundEnd { round: self.round, winner, how });
        let [a, b] = [self.tally[0].rounds, self.tally[1].rounds];
        let need = self.rules.rounds_to_win;
        if a >= need || b >= need || self.round >= self.rules.max_rounds {
            let winner = ahead(a, b);
            self.phase = Phase::MatchOver { winner };
            events.push(Event::MatchEnd { winner });
        } else {
            self.phase = Phase::RoundOver { winner, how };
            self.pause = self.rules.round_over_ticks;
        }
    }

    fn next_round(&mut self) {
        self.round += 1;
        self.phase = Phase::Intro;
        self.clock = 0;
        self.pause = self.rules.intro_ticks;
        self.hitstop = 0;
        self.health = [self.rules.health; 2];
        self.touch = [[0.0; LINK_COUNT]; 2];
        self.cooldown = [[0; LINK_COUNT]; 2];
        self.down = [false; 2];
        self.down_ticks = [0; 2];
        self.up_ticks = [UP_AGAIN; 2];
    }
}
