//! A live session for the page, in plain Rust: each tick turns two players'
//! held buttons (or the CPU's) into actions, steps the arena once, and keeps
//! the last two scenes so that drawing can interpolate between steps.

mod cpu;
pub mod history;
pub mod replay;

use crate::arena::{Arena, Spawn};
use crate::character::{link, Action, Drive, FighterDef, Moves, PoseName};
use crate::game::{Event, Referee, Rules, Stage};
use crate::input::ask;
pub use crate::input::{action_for, button, BUTTON_NAMES};
use crate::math::Vec2;
use crate::render::Scene;
use crate::snapshot::{fnv1a64, Reader, SnapshotError, Writer};
pub use cpu::{Cpu, Level};
use std::sync::Arc;

/// The training shove (N·s on the torso): 1 m/s to a 60 kg fighter.
const PUSH_IMPULSE: f32 = 60.0;
/// Where a session starts: two fighters face to face.
const START: [(f32, f32); 2] = [(-0.8, 1.0), (0.8, -1.0)];
/// How long a hit's spark shows (shrinking) and its health bar flashes, ticks.
const SPARK_TICKS: u64 = 25;
const FLASH_TICKS: u64 = 12;
/// A spark's width: this much, and this much more per point of damage, m.
const SPARK_SIZE: f32 = 0.08;
const SPARK_PER_DAMAGE: f32 = 0.02;
/// The CPU opponent's seed unless told otherwise (the page's).
pub const CPU_SEED: u64 = 1;

/// Who plays player 2, and whether the training buttons work.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Player 2 is the CPU.
    Cpu,
    /// Player 2 is a person too.
    Versus,
    /// Player 2 is a person too, and push shoves the other fighter.
    Training,
}

impl Mode {
    /// Its name: `cpu`, `versus` or `training`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Cpu => "cpu",
            Mode::Versus => "versus",
            Mode::Training => "training",
        }
    }

    /// The mode named `cpu`, `versus` or `training`; `None` for any other name.
    pub fn from_name(name: &str) -> Option<Mode> {
        [Mode::Cpu, Mode::Versus, Mode::Training].into_iter().find(|m| m.name() == name)
    }
}

/// A live session: the arena, who plays it, and the last two scenes.
pub struct Play {
    arena: Arena,
    mode: Mode,
    stage: Stage,
    cpu: Cpu,
    /// Ticks since the session started (the arena is rebuilt when the drive
    /// changes, so its own step count restarts).
    ticks: u64,
    /// The seed's comparison: every fighter set from its key poses by
    /// forward kinematics, with no physics feedback.
    kinematic: bool,
    debug: bool,
    /// The fighter whose target pose is drawn as a ghost over its body
    /// (the script editor's), if any.
    ghost: Option<usize>,
    /// What each player's buttons last asked for, so that `Arena::act` is
    /// told only about changes, or what `act` asked since.
    asked: [Action; 2],
    last_buttons: [u32; 2],
    /// The match's rules and state (vs CPU and two players; training has none).
    referee: Option<Referee>,
    /// What the referee saw since the page last took them.
    events: Vec<Event>,
    /// The last hits, to draw (presentation, never in a snapshot): where,
    /// how hard, blocked or not, on whom, and the tick they landed.
    sparks: Vec<Spark>,
    prev: Scene,
    current: Scene,
}

impl Play {
    /// A session in `mode` between two default fighters.
    pub fn new(mode: Mode) -> Play {
        Play::with_defs(mode, [FighterDef::shared_default(), FighterDef::shared_default()])
    }

    /// A session in `mode` between fighters `defs` (player 1's, player 2's):
    /// a match under the default rules, except in training.
    pub fn with_defs(mode: Mode, defs: [Arc<FighterDef>; 2]) -> Play {
        let arena = at_marks(Stage::Flat, defs, Drive::Servos);
        let current = Scene::of(&arena);
        Play {
            arena,
            mode,
            stage: Stage::Flat,
            cpu: Cpu::new(CPU_SEED),
            ticks: 0,
            kinematic: false,
            debug: false,
            ghost: None,
            asked: [Action::Stand; 2],
            last_buttons: [0; 2],
            referee: (mode != Mode::Training).then(|| Referee::new(Rules::default())),
            events: Vec::new(),
            sparks: Vec::new(),
            prev: current.clone(),
            current,
        }
    }

    /// The same session on `stage`, from the start.
    pub fn on_stage(mut self, stage: Stage) -> Play {
        self.stage = stage;
        self.back_to_marks();
        self.prev = self.current.clone();
        self
    }

    /// Who plays player 2, and whether the training buttons work.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The stage the session is played on.
    pub fn stage(&self) -> Stage {
        self.stage
    }

    /// The same session with no match rules: play goes on whatever happens
    /// (the controller's measurements play CPU against CPU this way).
    pub fn without_rules(mut self) -> Play {
        self.referee = None;
        self
    }

    /// The same session under `rules` (training too).
    pub fn with_rules(mut self, rules: Rules) -> Play {
        self.referee = Some(Referee::new(rules));
        self
    }

    /// The match's referee, if the session has rules.
    pub fn referee(&self) -> Option<&Referee> {
        self.referee.as_ref()
    }

    /// The whole session's state as bytes: everything that decides its
    /// future (the arena, the CPU's stream and choice, the referee, the
    /// buttons last held, the tick), none of its presentation.
    pub fn snapshot(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.header(b"KNKP");
        w.u8(self.mode as u8);
        w.u8(self.stage.index());
        w.u64(self.ticks);
        w.bool(self.kinematic);
        for i in 0..2 {
            w.u8(self.asked[i].index());
            w.u32(self.last_buttons[i]);
        }
        self.cpu.write(&mut w);
        w.bool(self.referee.is_some());
        if let Some(r) = &self.referee {
            r.write(&mut w);
        }
        w.bytes(&self.arena.snapshot());
        w.into_bytes()
    }

    /// The 64-bit FNV-1a hash of `snapshot()`.
    pub fn hash(&self) -> u64 {
        fnv1a64(&self.snapshot())
    }

    /// Restores a snapshot of a session of the same mode, stage, fighters
    /// and rules; on error nothing changes.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        let mut r = Reader::new(bytes);
        r.header(b"KNKP", "session")?;
        if r.u8()? != self.mode as u8 {
            return Err(SnapshotError("the snapshot is of a session in another mode".into()));
        }
        if r.u8()? != self.stage.index() {
            return Err(SnapshotError("the snapshot is of a session on another stage".into()));
        }
        let ticks = r.u64()?;
        let kinematic = r.bool()?;
        if kinematic != self.kinematic {
            return Err(SnapshotError("the snapshot's fighters are driven otherwise (kinematic)".into()));
        }
        let mut asked = self.asked;
        let mut last_buttons = self.last_buttons;
        for i in 0..2 {
            asked[i] = Action::from_index(r.u8()?).ok_or_else(|| SnapshotError("bad action".into()))?;
            last_buttons[i] = r.u32()?;
        }
        let cpu = Cpu::read(&mut r)?;
        let mut referee = self.referee.clone();
        match (r.bool()?, referee.as_mut()) {
            (true, Some(referee)) => referee.read(&mut r)?,
            (false, None) => {}
            _ => return Err(SnapshotError("the snapshot is of a session with other rules".into())),
        }
        let mut arena = self.arena.clone();
        arena.restore(r.bytes()?)?;
        r.finish()?;
        (self.ticks, self.asked, self.last_buttons, self.cpu, self.referee, self.arena) =
            (ticks, asked, last_buttons, cpu, referee, arena);
        self.sparks.clear();
        self.current = self.scene_now();
        self.prev = self.current.clone();
        Ok(())
    }

    /// What the referee saw since the last call.
    pub fn take_events(&mut self) -> Vec<Event> {
        std::mem::take(&mut self.events)
    }

    /// The arena being played.
    pub fn arena(&self) -> &Arena {
        &self.arena
    }

    /// Ticks since the session started.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// Whether the fighters are under kinematic control.
    pub fn kinematic(&self) -> bool {
        self.kinematic
    }

    /// Restarts the CPU opponent's random stream (for tests and replays),
    /// at its level.
    pub fn set_cpu_seed(&mut self, seed: u64) {
        self.cpu = Cpu::at(seed, self.cpu.level());
    }

    /// The CPU opponent's level.
    pub fn cpu_level(&self) -> Level {
        self.cpu.level()
    }

    /// A CPU opponent of `level` on the random stream `seed`.
    pub fn set_cpu(&mut self, seed: u64, level: Level) {
        self.cpu = Cpu::at(seed, level);
    }

    /// Switches every fighter between physics control (its joint servos)
    /// and kinematic control. The body cannot change its nature in place,
    /// so each fighter is built anew where it stands (its centre of mass
    /// above the same x), upright in its key pose, and goes on with the
    /// action it was asked for; velocities and a fall are not carried over.
    pub fn set_kinematic(&mut self, on: bool) {
        if on == self.kinematic {
            return;
        }
        self.kinematic = on;
        let defs = [0, 1].map(|i| self.arena.fighters()[i].def().clone());
        self.rebuild(defs);
    }

    /// Fighter `i` from now on is `def` (the script editor's live change,
    /// in training): built anew where it stands as `set_kinematic` builds
    /// it, on the same drive, going on with the action asked of it. The
    /// arena cannot swap one fighter's bodies, so the other fighter is
    /// rebuilt where it stands too, with its own def. The session's tick
    /// count goes on.
    pub fn set_def(&mut self, i: usize, def: Arc<FighterDef>) {
        let mut defs = [0, 1].map(|k| self.arena.fighters()[k].def().clone());
        defs[i] = def;
        self.rebuild(defs);
    }

    /// Fighter `i` does `action` now, as though its buttons had asked for
    /// it (the script editor's "Do it", in training): buttons held
    /// meanwhile do not cancel it, the next change of them does, and a
    /// rebuild (`set_kinematic`, `set_def`) carries it on. Replays do not
    /// carry it.
    pub fn act(&mut self, i: usize, action: Action) {
        self.arena.act(i, action);
        self.asked[i] = action;
    }

    /// Both fighters built anew from `defs` where they stand (each centre
    /// of mass above the same x, facing the same way), upright in the key
    /// pose, on the current drive; each goes on with the action asked of
    /// it, except a strike already over. Velocities and a fall are not
    /// carried over.
    fn rebuild(&mut self, defs: [Arc<FighterDef>; 2]) {
        let drive = self.drive();
        let world = self.arena.world();
        let at = [0, 1].map(|i| {
            let f = &self.arena.fighters()[i];
            (f.center_of_mass(world).x, f.facing())
        });
        let build = |xs: [f32; 2]| {
            arena(self.stage, [0, 1].map(|i| Spawn { def: defs[i].clone(), drive, ..Spawn::new(xs[i], at[i].1) }))
        };
        // A spawn's x is its hips', and the centre of mass lies off them by
        // the pose: built once to see by how much, then shifted back.
        let first = build(at.map(|(x, _)| x));
        let off = [0, 1].map(|i| first.fighters()[i].center_of_mass(first.world()).x - at[i].0);
        let fresh = build([0, 1].map(|i| at[i].0 - off[i]));
        let over = [0, 1].map(|i| self.asked[i].is_strike() && self.arena.fighters()[i].action() != self.asked[i]);
        self.arena = fresh;
        for i in (0..2).filter(|&i| !over[i]) {
            self.arena.act(i, self.asked[i]);
        }
        self.current = self.scene_now();
        self.prev = self.current.clone();
    }

    /// Whether the debug overlay is shown.
    pub fn debug(&self) -> bool {
        self.debug
    }

    /// Shows or hides the debug overlay from the next scene on.
    pub fn set_debug(&mut self, on: bool) {
        self.debug = on;
        self.current = self.scene_now();
    }

    /// The fighter whose target pose is drawn as a ghost, if any.
    pub fn ghost(&self) -> Option<usize> {
        self.ghost
    }

    /// Draws fighter `i`'s target pose as a ghost over its body (the
    /// script editor's key-pose view; `None`: no ghost) from the next scene
    /// on, without the rest of the debug overlay (which has every ghost).
    pub fn set_ghost(&mut self, i: Option<usize>) {
        self.ghost = i;
        self.current = self.scene_now();
    }

    /// Exactly one 0.01 s step with these held buttons (player 1, player 2).
    /// In vs-CPU mode player 2's buttons are ignored: the CPU holds its own.
    /// Under match rules, buttons count only while fighting, and a tick of
    /// hit-stop leaves everything where it is.
    pub fn tick(&mut self, mut buttons: [u32; 2]) {
        self.ticks += 1;
        if self.referee.as_mut().is_some_and(|r| r.freeze()) {
            self.prev = self.current.clone();
            return;
        }
        if !self.referee.as_ref().is_none_or(|r| r.accepts_inputs()) {
            buttons = [0; 2];
        } else if self.mode == Mode::Cpu {
            buttons[1] = self.cpu.buttons(&self.arena, 1, self.ticks - 1);
        }
        for (i, &b) in buttons.iter().enumerate() {
            let facing = self.arena.fighters()[i].facing();
            let (action, held) = (action_for(b, facing), action_for(self.last_buttons[i], facing));
            // What `act` asked for goes on until the buttons change their
            // request (otherwise `asked` is always what they held).
            if action != held || self.asked[i] == held {
                ask(&mut self.arena, i, action, &mut self.asked[i]);
            }
            let pressed = b & !self.last_buttons[i];
            if self.mode == Mode::Training && pressed & button::PUSH != 0 {
                self.shove(i);
            }
        }
        self.last_buttons = buttons;
        self.arena.step();
        if let Some(r) = self.referee.as_mut() {
            let seen = r.observe(&self.arena);
            let begun = r.new_round_begun();
            for e in &seen {
                if let Event::Hit { defender, point, damage, blocked, .. } = *e {
                    self.sparks.push(Spark { point, damage, blocked, defender, tick: self.ticks });
                }
            }
            self.events.extend(seen);
            if begun {
                self.back_to_marks();
            }
        }
        let now = self.ticks;
        self.sparks.retain(|s| now - s.tick < SPARK_TICKS);
        let now = self.scene_now();
        self.prev = std::mem::replace(&mut self.current, now);
    }

    /// How the fighters' bodies are moved now.
    fn drive(&self) -> Drive {
        if self.kinematic {
            Drive::Kinematic
        } else {
            Drive::Servos
        }
    }

    /// Both fighters built anew at their starting marks (a new round).
    fn back_to_marks(&mut self) {
        let defs = [0, 1].map(|i| self.arena.fighters()[i].def().clone());
        self.arena = at_marks(self.stage, defs, self.drive());
        self.asked = [Action::Stand; 2];
        self.last_buttons = [0; 2];
        self.sparks.clear();
        self.current = self.scene_now();
    }

    /// The scene `alpha` of the way from the previous step to the last one.
    pub fn scene(&self, alpha: f32) -> Scene {
        self.current.lerp_from(&self.prev, alpha.clamp(0.0, 1.0))
    }

    fn scene_now(&self) -> Scene {
        let health = self.referee.as_ref().map_or([1.0; 2], |r| r.health().map(|h| h / r.rules().health));
        let flash = [0, 1].map(|i| self.sparks.iter().any(|s| s.defender == i && self.ticks - s.tick < FLASH_TICKS));
        let scene = Scene::of(&self.arena).with_health_bars(health, flash);
        let scene = match (self.debug, self.ghost) {
            (true, _) => scene.with_debug(&self.arena),
            (false, Some(i)) => scene.with_ghost(&self.arena, i),
            (false, None) => scene,
        };
        scene.with_sparks(self.sparks.iter().map(|s| {
            let left = 1.0 - (self.ticks - s.tick) as f32 / SPARK_TICKS as f32;
            (s.point, (SPARK_SIZE + SPARK_PER_DAMAGE * s.damage) * left, s.blocked)
        }))
    }

    /// An outside shove (N·s) on fighter `fighter`'s link `link`, for
    /// tests and the soak: replays do not carry it.
    pub fn push(&mut self, fighter: usize, link: usize, impulse: Vec2) {
        self.arena.push(fighter, link, impulse);
    }

    /// Player `i` shoves the other fighter away from them.
    fn shove(&mut self, i: usize) {
        let other = 1 - i;
        let world = self.arena.world();
        let fighters = self.arena.fighters();
        let away = fighters[other].center_of_mass(world).x - fighters[i].center_of_mass(world).x;
        let dir = if away < 0.0 { -1.0 } else { 1.0 };
        self.arena.push(other, link::TORSO, Vec2::new(dir * PUSH_IMPULSE, 0.0));
    }
}

/// The action a key pose is for: the one whose move is about it (its
/// peak; the guard, `stand`, is the stand's), else the first whose keys
/// pass through it (`jump_push`: the jump). `None` for the get-up's poses,
/// which no action plays.
pub fn action_for_pose(moves: &Moves, pose: PoseName) -> Option<Action> {
    let peak = Action::ALL.into_iter().find(|&a| moves.of(a).peak == pose);
    peak.or_else(|| Action::ALL.into_iter().find(|&a| moves.of(a).keys.iter().any(|&(_, p)| p == pose)))
}

/// A hit as drawn: a spark at `point` sized by `damage`, and a flash of
/// the `defender`'s health bar.
struct Spark {
    point: Vec2,
    damage: f32,
    blocked: bool,
    defender: usize,
    tick: u64,
}

/// Two fighters on `stage`.
fn arena<S: AsRef<[Spawn]>>(stage: Stage, spawns: S) -> Arena {
    Arena::new(stage.terrain().build(), spawns.as_ref())
}

/// Fighters `defs` (player 1's, player 2's) at their starting marks on `stage`.
fn at_marks(stage: Stage, defs: [Arc<FighterDef>; 2], drive: Drive) -> Arena {
    let mut defs = defs.into_iter();
    arena(stage, START.map(|(x, facing)| Spawn { def: defs.next().expect("two defs"), drive, ..Spawn::new(x, facing) }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{Item, Primitive};

    #[test]
    fn a_hit_shows_a_spark_where_it_landed_and_flashes_the_bar_then_both_go() {
        // Player 1 walks in and jabs until a clean hit lands.
        let mut play = Play::new(Mode::Versus);
        let hit = (0..3000).find_map(|t| {
            let w = play.arena().world();
            let gap = play.arena().fighters()[1].center_of_mass(w).x - play.arena().fighters()[0].center_of_mass(w).x;
            let b = if gap > 0.95 {
                button::RIGHT
            } else if t % 50 < 5 {
                button::JAB
            } else {
                0
            };
            play.tick([b, 0]);
            play.take_events().into_iter().find_map(|e| match e {
                Event::Hit { point, blocked: false, defender: 1, .. } => Some(point),
                _ => None,
            })
        });
        let point = hit.expect("a jab lands within 30 s");
        let is_spark = |it: &Item| matches!(&it.primitive, Primitive::Polygon { points } if points.len() == 12);
        let spark = |play: &Play| play.scene(1.0).items.into_iter().find(|it| is_spark(it));
        let Some(Item { primitive: Primitive::Polygon { points }, .. }) = spark(&play) else { panic!("no spark") };
        let center = points.iter().sum::<Vec2>() / 12.0;
        assert!(center.distance(point) < 1e-3 && point.y > 0.5, "at the hit, above the floor: {point:?}");
        let bar = |play: &Play| play.scene(1.0).hud[3].fill;
        let flashed = bar(&play);
        for _ in 0..SPARK_TICKS {
            play.tick([0, 0]);
        }
        assert!(spark(&play).is_none(), "the spark goes");
        assert_ne!(bar(&play), flashed, "the bar stops flashing");
    }

    #[test]
    fn under_match_rules_buttons_wait_for_the_intro_to_end() {
        let mut play = Play::new(Mode::Versus);
        play.tick([button::JAB, 0]);
        assert_eq!(play.arena().fighters()[0].action(), Action::Stand);
        let intro = play.referee().unwrap().rules().intro_ticks;
        for _ in 0..intro {
            play.tick([0, 0]);
        }
        play.tick([button::JAB, 0]);
        assert_eq!(play.arena().fighters()[0].action(), Action::Jab);
    }

    #[test]
    fn a_tick_is_one_step_and_buttons_become_actions() {
        let mut play = Play::new(Mode::Versus).without_rules();
        play.tick([button::JAB, 0]);
        assert_eq!(play.arena().steps(), 1);
        assert_eq!(play.arena().fighters()[0].action(), Action::Jab);
        assert_eq!(play.arena().fighters()[1].action(), Action::Stand);
    }

    #[test]
    fn a_tapped_strike_plays_its_whole_move() {
        // Letting go of the button (a `stand`) does not cut a strike short:
        // each strike tapped for 0.03 s reaches as far as one held throughout.
        let reach = |b: u32, held: u64| {
            let mut play = Play::new(Mode::Versus).without_rules();
            let mut far = f32::MIN;
            for t in 0..100 {
                play.tick([if t < held { b } else { 0 }, 0]);
                let (world, f) = (play.arena().world(), &play.arena().fighters()[0]);
                let fore = world.body(f.body(crate::character::link_index("forearm_l").expect("a forearm")));
                let foot = world.body(f.body(link::FOOT_L));
                far = far.max(fore.position().x.max(foot.position().x));
            }
            far
        };
        for b in [button::JAB, button::UPPER, button::KICK] {
            let (tapped, held) = (reach(b, 3), reach(b, 100));
            assert!((held - tapped).abs() < 0.02, "{b:#b}: tapped {tapped:.3} m, held {held:.3} m");
        }
        assert!(reach(button::JAB, 100) > reach(0, 0) + 0.2, "a jab reaches out");
    }

    #[test]
    fn the_kinematic_toggle_rebuilds_the_fighters_where_they_stand() {
        let mut play = Play::new(Mode::Versus).without_rules();
        for _ in 0..100 {
            play.tick([button::RIGHT, 0]);
        }
        let xs = |play: &Play| {
            play.arena().fighters().iter().map(|f| f.center_of_mass(play.arena().world()).x).collect::<Vec<_>>()
        };
        let kinematic =
            |play: &Play| play.arena().fighters().iter().all(|f| play.arena().world().body(f.body(0)).is_kinematic());
        let before = xs(&play);
        assert!(before[0] > START[0].0 + 0.1, "player 1 walked forward: {before:?}");
        play.set_kinematic(true);
        assert!(play.kinematic() && kinematic(&play));
        for (a, b) in before.iter().zip(xs(&play)) {
            assert!((a - b).abs() < 0.05, "{before:?} → {:?}", xs(&play));
        }
        assert_eq!(play.arena().fighters()[0].action(), Action::StepForward, "the action asked for goes on");
        play.tick([button::JAB, 0]);
        assert_eq!((play.ticks(), play.arena().fighters()[0].action()), (101, Action::Jab));
        play.set_kinematic(false);
        assert!(!play.kinematic() && !kinematic(&play));
        for _ in 0..200 {
            play.tick([0, 0]);
        }
        assert!(play.arena().fighters().iter().all(|f| !f.fallen()), "back under physics, both stand");
    }

    #[test]
    fn each_pose_plays_in_the_action_that_uses_it_and_its_ghost_is_drawn_alone() {
        let moves = Moves::default();
        let of = |name: &str| action_for_pose(&moves, PoseName::from_name(name).unwrap()).map(Action::name);
        assert_eq!(
            [of("stand"), of("jab"), of("crouch"), of("jump_push")],
            [Some("stand"), Some("jab"), Some("crouch"), Some("jump")]
        );
        assert_eq!(of("kneel").or(of("brace")), None, "get-up poses belong to no action");
        // The editor's ghost: player 2's target pose only, and it follows
        // the pose edited live.
        let mut play = Play::new(Mode::Training);
        let ghosts = |play: &Play| {
            let scene = play.scene(1.0);
            let plain = Scene::of(play.arena()).with_health_bars([1.0; 2], [false; 2]);
            scene.items[plain.items.len()..].to_vec()
        };
        assert!(ghosts(&play).is_empty());
        play.set_ghost(Some(1));
        assert_eq!(
            ghosts(&play),
            Scene::of(play.arena()).with_ghost(play.arena(), 1).items[Scene::of(play.arena()).items.len()..]
        );
        play.act(1, Action::Protect);
        for _ in 0..30 {
            play.tick([0, 0]);
        }
        let held = ghosts(&play);
        let mut def = (**play.arena().fighters()[1].def()).clone();
        def.moves.poses.protect[2] += 40.0;
        play.set_def(1, Arc::new(def));
        for _ in 0..30 {
            play.tick([0, 0]);
        }
        assert_eq!(play.arena().fighters()[1].action(), Action::Protect, "the rebuilt fighter holds the pose still");
        assert_eq!(ghosts(&play).len(), held.len());
        assert_ne!(ghosts(&play), held, "the ghost shows the edited shoulder");
        play.set_ghost(None);
        assert!(ghosts(&play).is_empty());
    }

    #[test]
    fn a_held_step_button_walks_on_either_way() {
        // A step action is one foot length and stops: held, it is asked
        // again, so holding walks on, backward as well as forward.
        for (key, ticks, steps, least) in [(button::RIGHT, 500, 6, 0.45f32), (button::LEFT, 800, 8, -0.3)] {
            let mut play = Play::new(Mode::Versus).without_rules();
            let x = |play: &Play| play.arena().fighters()[0].center_of_mass(play.arena().world()).x;
            let start = x(&play);
            for _ in 0..ticks {
                play.tick([key, 0]);
            }
            let (f, walked) = (&play.arena().fighters()[0], x(&play) - start);
            assert!(
                f.steps_taken() >= steps && walked * least.signum() > least.abs(),
                "{} steps, {walked} m",
                f.steps_taken()
            );
            assert!(!f.fallen());
        }
    }

    #[test]
    fn in_cpu_mode_player_2s_buttons_are_ignored() {
        let mut play = Play::new(Mode::Cpu).without_rules();
        play.tick([0, button::JAB]);
        assert_ne!(play.arena().fighters()[1].action(), Action::Jab);
        assert_eq!(Mode::from_name("cpu"), Some(Mode::Cpu));
        assert_eq!(Mode::from_name("CPU"), None);
    }

    #[test]
    fn push_shoves_the_opponent_in_training_only_on_the_press() {
        let speed = |training: bool, hold: bool| {
            let mut play = Play::new(if training { Mode::Training } else { Mode::Versus }).without_rules();
            play.tick([button::PUSH, 0]);
            play.tick([if hold { button::PUSH } else { 0 }, 0]);
            play.tick([button::PUSH, 0]);
            let a = play.arena();
            a.fighters()[1].center_of_mass_velocity(a.world()).x
        };
        assert!(speed(false, false).abs() < 0.05, "{}", speed(false, false));
        let twice = speed(true, false);
        let once = speed(true, true);
        assert!(once > 0.5 && twice > once + 0.5, "once {once}, twice {twice}");
    }
}
