//! Scenario JSON → report JSON: the headless runner shared by the CLI and
//! wasm. Scenarios arrive from files and URLs, so parsing is strict: unknown
//! fields, wrong types and out-of-range numbers are errors naming the field.

use crate::arena::{Arena, Spawn};
use crate::character::{link, link_index, Action, Drive, FighterDef, LINK_NAMES};
use crate::game::{Referee, Rules};
use crate::input::{action_for, ask, BUTTON_NAMES};
use crate::math::Vec2;
use crate::physics::{MotorModel, TerrainKind, GROUND_HALF_WIDTH};
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::tick::DT_F64;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

/// Scenarios larger than this are refused before parsing.
pub const MAX_SCENARIO_BYTES: usize = 1 << 20;
/// The longest scenario, s.
pub const MAX_SECONDS: f64 = 600.0;
/// The most events a scenario may list.
pub const MAX_EVENTS: usize = 1000;
/// Fighters stand within this distance of the origin, m: half the ground's extent.
pub const ARENA_HALF_WIDTH: f64 = 0.5 * GROUND_HALF_WIDTH as f64;

/// The scenario's `controller` names, as listed in errors.
pub const CONTROLLERS: &str = "stable_pd, explicit_pd, joint_spring, kinematic";

/// A fighter's drive by its `controller` name (`CONTROLLERS`): servos on
/// a servo law, or kinematic (on the default law).
pub fn controller(name: &str) -> Option<(Drive, MotorModel)> {
    match name {
        "kinematic" => Some((Drive::Kinematic, MotorModel::default())),
        _ => MotorModel::from_name(name).map(|law| (Drive::Servos, law)),
    }
}

/// Why a scenario was refused: a message naming the field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError(pub String);

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ScenarioError {}

fn err<T>(field: impl fmt::Display, message: impl fmt::Display) -> Result<T, ScenarioError> {
    Err(ScenarioError(format!("{field}: {message}")))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioJson {
    seconds: f64,
    #[serde(default)]
    terrain: Option<TerrainJson>,
    fighters: Vec<FighterJson>,
    #[serde(default)]
    events: Vec<EventJson>,
}

#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum TerrainJson {
    Flat,
    Slope { degrees: f64 },
    Bumps { height: f64, seed: u64 },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FighterJson {
    x: f64,
    facing: i32,
    #[serde(default)]
    controller: Option<String>,
    #[serde(default = "yes")]
    idle: bool,
    /// The fighter as a pose script's text (`script`).
    #[serde(default)]
    script: Option<String>,
    /// The fighter as a share link's fragment, `#s=…`.
    #[serde(default)]
    script_url: Option<String>,
}

fn yes() -> bool {
    true
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EventJson {
    t: f64,
    fighter: usize,
    #[serde(default)]
    push: Option<PushJson>,
    #[serde(default)]
    force: Option<ForceJson>,
    #[serde(default)]
    action: Option<String>,
    #[serde(default)]
    buttons: Option<Vec<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PushJson {
    link: String,
    impulse: [f64; 2],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ForceJson {
    link: String,
    force: [f64; 2],
    duration: f64,
}

/// A validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// How long it runs, steps.
    pub steps: u64,
    /// The ground it is played on.
    pub terrain: TerrainKind,
    /// The fighters, one or two.
    pub spawns: Vec<Spawn>,
    /// Sorted by start step; equal steps keep file order.
    pub events: Vec<Event>,
}

/// One input: something done to or asked of a fighter at a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// The step it happens on (it starts there, for a force).
    pub step: u64,
    /// Which fighter, by index.
    pub fighter: usize,
    /// The link pushed or forced, by index (the torso for an action).
    pub link: usize,
    /// What happens.
    pub kind: EventKind,
}

/// What an event does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventKind {
    /// An instantaneous push on the link's centre of mass.
    Push {
        /// N·s.
        impulse: Vec2,
    },
    /// Applied for `steps` consecutive steps.
    Force {
        /// N, on the link's centre of mass.
        force: Vec2,
        /// How many steps it lasts.
        steps: u64,
    },
    /// The fighter is told to do this (`Arena::act`).
    Action(Action),
    /// From this step the fighter's player holds these buttons (a mask of
    /// `input::button` bits), until the fighter's next buttons event.
    Buttons(u32),
}

fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<f32, ScenarioError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v as f32)
    } else {
        err(field, format!("must be between {lo} and {hi}, got {v}"))
    }
}

fn vector(field: &str, v: [f64; 2], max: f64) -> Result<Vec2, ScenarioError> {
    Ok(Vec2::new(
        in_range(&format!("{field}[0]"), v[0], -max, max)?,
        in_range(&format!("{field}[1]"), v[1], -max, max)?,
    ))
}

fn link_named(field: &str, name: &str) -> Result<usize, ScenarioError> {
    link_index(name)
        .ok_or_else(|| ScenarioError(format!("{field}: unknown link {name:?}; links are {}", LINK_NAMES.join(", "))))
}

/// The step at which something at time `t` happens.
fn step_at(t: f64) -> u64 {
    (t / DT_F64).round() as u64
}

impl Scenario {
    /// Parses and validates scenario JSON.
    pub fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        if text.len() > MAX_SCENARIO_BYTES {
            return err("scenario", format!("larger than {MAX_SCENARIO_BYTES} bytes"));
        }
        let json: ScenarioJson = serde_json::from_str(text).map_err(|e| ScenarioError(format!("scenario: {e}")))?;
        let seconds = in_range("seconds", json.seconds, 0.0, MAX_SECONDS)?;
        let terrain = match json.terrain.unwrap_or(TerrainJson::Flat) {
            TerrainJson::Flat => TerrainKind::Flat,
            TerrainJson::Slope { degrees } => {
                TerrainKind::Slope { degrees: in_range("terrain.degrees", degrees, -30.0, 30.0)? }
            }
            TerrainJson::Bumps { height, seed } => {
                TerrainKind::Bumps { height: in_range("terrain.height", height, 0.0, 0.3)?, seed }
            }
        };
        if json.fighters.is_empty() || json.fighters.len() > 2 {
            return err("fighters", format!("one or two fighters, got {}", json.fighters.len()));
        }
        let mut spawns = Vec::new();
        for (i, f) in json.fighters.iter().enumerate() {
            let x = in_range(&format!("fighters[{i}].x"), f.x, -ARENA_HALF_WIDTH, ARENA_HALF_WIDTH)?;
            if f.facing != 1 && f.facing != -1 {
                return err(format!("fighters[{i}].facing"), format!("must be 1 or -1, got {}", f.facing));
            }
            let (drive, law) = match f.controller.as_deref() {
                None => (Drive::Servos, MotorModel::default()),
                Some(name) => match controller(name) {
                    Some(drive) => drive,
                    None => {
                        return err(
                            format!("fighters[{i}].controller"),
                            format!("unknown controller {name:?}; controllers are {CONTROLLERS}"),
                        )
                    }
                },
            };
            let mut def = match (&f.script, &f.script_url) {
                (None, None) => FighterDef::shared_default(),
                (Some(text), None) => Arc::new(
                    crate::script::parse(text).map_err(|e| ScenarioError(format!("fighters[{i}].script: {e}")))?,
                ),
                (None, Some(link)) => {
                    let at = format!("fighters[{i}].script_url");
                    let [p1, _] = crate::script::url::split_fragment(link);
                    let value = p1.ok_or_else(|| ScenarioError(format!("{at}: no #s= in the link")))?;
                    let text = crate::script::url::decode(value).map_err(|e| ScenarioError(format!("{at}: {e}")))?;
                    Arc::new(crate::script::parse(&text).map_err(|e| ScenarioError(format!("{at}: {e}")))?)
                }
                (Some(_), Some(_)) => return err(format!("fighters[{i}]"), "script or script_url, not both"),
            };
            if f.controller.is_some() && law != def.servo {
                def = Arc::new(def.with_servo(law));
            }
            spawns.push(Spawn { def, x, facing: f.facing as f32, drive, idle: f.idle });
        }
        if json.events.len() > MAX_EVENTS {
            return err("events", format!("at most {MAX_EVENTS}, got {}", json.events.len()));
        }
        let mut events = Vec::new();
        for (i, e) in json.events.iter().enumerate() {
            let at = format!("events[{i}]");
            let t = in_range(&format!("{at}.t"), e.t, 0.0, json.seconds)?;
            if e.fighter >= spawns.len() {
                return err(format!("{at}.fighter"), format!("no fighter {} (there are {})", e.fighter, spawns.len()));
            }
            let (link, kind) = match (&e.push, &e.force, &e.action, &e.buttons) {
                (None, None, None, Some(names)) => {
                    let mut mask = 0;
                    for name in names {
                        let bit = BUTTON_NAMES.iter().position(|b| b == name).ok_or_else(|| {
                            ScenarioError(format!(
                                "{at}.buttons: unknown button {name:?}; buttons are {}",
                                BUTTON_NAMES.join(", ")
                            ))
                        })?;
                        mask |= 1 << bit;
                    }
                    (link::TORSO, EventKind::Buttons(mask))
                }
                (Some(p), None, None, None) => (
                    link_named(&format!("{at}.push.link"), &p.link)?,
                    EventKind::Push { impulse: vector(&format!("{at}.push.impulse"), p.impulse, 1000.0)? },
                ),
                (None, Some(f), None, None) => {
                    let duration = in_range(&format!("{at}.force.duration"), f.duration, DT_F64, 10.0)?;
                    (
                        link_named(&format!("{at}.force.link"), &f.link)?,
                        EventKind::Force {
                            force: vector(&format!("{at}.force.force"), f.force, 20_000.0)?,
                            steps: step_at(duration as f64).max(1),
                        },
                    )
                }
                (None, None, Some(a), None) => {
                    let names: Vec<&str> = Action::ALL.iter().map(|a| a.name()).collect();
                    let action = Action::from_name(a).ok_or_else(|| {
                        ScenarioError(format!("{at}.action: unknown action {a:?}; actions are {}", names.join(", ")))
                    })?;
                    (link::TORSO, EventKind::Action(action))
                }
                _ => return err(&at, "needs exactly one of push, force, action, buttons"),
            };
            events.push(Event { step: step_at(t as f64), fighter: e.fighter, link, kind });
        }
        events.sort_by_key(|e| e.step);
        Ok(Scenario { steps: step_at(seconds as f64), terrain, spawns, events })
    }

    /// The arena at the scenario's start.
    pub fn arena(&self) -> Arena {
        Arena::new(self.terrain.build(), &self.spawns)
    }
}

/// Plays a scenario: the arena plus the scenario's inputs, step by step,
/// with two fighters watched by a referee who counts hits, blocks and
/// knockdowns under the match's rules for one round, with no intro and no
/// hit-stop (a scenario's physics is never paused).
pub struct Run {
    /// What is played.
    pub scenario: Scenario,
    /// Where it is played, at its current step.
    pub arena: Arena,
    referee: Option<Referee>,
}

impl Run {
    /// The scenario at its start.
    pub fn new(scenario: Scenario) -> Run {
        let arena = scenario.arena();
        let referee = (scenario.spawns.len() == 2).then(|| Referee::new(scenario_rules()));
        Run { scenario, arena, referee }
    }

    /// The buttons `fighter` holds on `step`: those of its last buttons
    /// event at or before it, if it has one.
    fn held(&self, fighter: usize, step: Option<u64>) -> Option<u32> {
        let step = step?;
        self.scenario.events.iter().rev().find_map(|e| match e.kind {
            EventKind::Buttons(mask) if e.fighter == fighter && e.step <= step => Some(mask),
            _ => None,
        })
    }

    /// The run's state as bytes: the arena and the referee's count.
    pub fn snapshot(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.header(b"KNKR");
        if let Some(r) = &self.referee {
            r.write(&mut w);
        }
        w.bytes(&self.arena.snapshot());
        w.into_bytes()
    }

    /// Restores a snapshot of a run of the same scenario; on error nothing
    /// changes.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        let mut r = Reader::new(bytes);
        r.header(b"KNKR", "scenario run")?;
        let mut referee = self.referee.clone();
        if let Some(referee) = referee.as_mut() {
            referee.read(&mut r)?;
        }
        let mut arena = self.arena.clone();
        arena.restore(r.bytes()?)?;
        r.finish()?;
        (self.referee, self.arena) = (referee, arena);
        Ok(())
    }

    /// Whether the arena has taken the scenario's steps.
    pub fn done(&self) -> bool {
        self.arena.steps() >= self.scenario.steps
    }

    /// Applies the inputs due this step, then steps the arena. Inputs are a
    /// pure function of the step number, so a restored arena continues alike.
    pub fn step(&mut self) {
        let now = self.arena.steps();
        for e in &self.scenario.events {
            match e.kind {
                EventKind::Push { impulse } if e.step == now => self.arena.push(e.fighter, e.link, impulse),
                EventKind::Force { force, steps } if (e.step..e.step + steps).contains(&now) => {
                    self.arena.force(e.fighter, e.link, force)
                }
                EventKind::Action(action) if e.step == now => self.arena.act(e.fighter, action),
                _ => {}
            }
        }
        // Held buttons go through the same path as a player's (`input::ask`);
        // what they asked for last follows from the events, so a restored
        // arena goes on alike.
        for i in 0..self.arena.fighters().len() {
            let Some(mask) = self.held(i, Some(now)) else { continue };
            let facing = self.arena.fighters()[i].facing();
            let mut asked = self.held(i, now.checked_sub(1)).map_or(Action::Stand, |b| action_for(b, facing));
            ask(&mut self.arena, i, action_for(mask, facing), &mut asked);
        }
        self.arena.step();
        if let Some(r) = self.referee.as_mut() {
            r.observe(&self.arena);
        }
    }

    /// Plays the remaining steps and reports the end state.
    pub fn finish(&mut self) -> Report {
        while !self.done() {
            self.step();
        }
        Report::of(&self.arena, self.referee.as_ref())
    }
}

/// The rules a scenario's referee counts by: one round that starts at once,
/// with no hit-stop.
fn scenario_rules() -> Rules {
    Rules { intro_ticks: 0, hitstop_light: 0, hitstop_heavy: 0, rounds_to_win: 1, max_rounds: 1, ..Rules::default() }
}

/// A scenario's outcome, as the runner prints it.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct Report {
    /// Steps played.
    pub steps: u64,
    /// The arena's hash (`Arena::hash`) at the end, 16 hex digits.
    pub hash: String,
    /// Each fighter's end state, in spawn order.
    pub fighters: Vec<FighterReport>,
}

/// One fighter's end state in a report.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct FighterReport {
    /// Down at the end.
    pub fallen: bool,
    /// Separate falls during the run.
    pub falls: u32,
    /// The whole-body centre of mass at the end, m.
    pub com: [f32; 2],
    /// The head's centre at the end, m.
    pub head: [f32; 2],
    /// Health left under the match's rules (100 with no referee).
    pub health: f32,
    /// Clean hits it landed.
    pub hits: u32,
    /// Hits it blocked.
    pub blocks: u32,
    /// Times it was knocked down.
    pub knockdowns: u32,
    /// Corrective and deliberate steps completed.
    pub steps_taken: u32,
    /// RMS distance of the joints from their servo targets at the end, degrees.
    pub pose_error_deg: f32,
    /// The furthest a planted foot slid during the run, m.
    pub max_foot_slip_m: f32,
}

impl Report {
    /// The report on `arena` as it stands, with `referee`'s tallies.
    pub fn of(arena: &Arena, referee: Option<&Referee>) -> Report {
        let world = arena.world();
        let fighters = arena
            .fighters()
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let tally = referee.map(|r| r.tally()[i.min(1)]).unwrap_or_default();
                let com = f.center_of_mass(world);
                let head = world.body(f.body(link::HEAD)).position();
                FighterReport {
                    fallen: f.fallen(),
                    falls: f.falls(),
                    com: com.into(),
                    head: head.into(),
                    health: referee.map_or(100.0, |r| r.health()[i.min(1)]),
                    hits: tally.hits,
                    blocks: tally.blocks,
                    knockdowns: tally.knockdowns,
                    steps_taken: f.steps_taken(),
                    pose_error_deg: f.pose_error_deg(world),
                    max_foot_slip_m: f.max_foot_slip(),
                }
            })
            .collect();
        Report { steps: arena.steps(), hash: format!("{:016x}", arena.hash()), fighters }
    }

    /// The report as one line of JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a report always serialises")
    }
}

/// Parses and plays a scenario, returning the report as one line of JSON.
pub fn run_json(text: &str) -> Result<String, ScenarioError> {
    Ok(Run::new(Scenario::parse(text)?).finish().to_json())
}
