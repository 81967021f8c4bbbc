//! The wasm-bindgen surface, kept thin: scenarios and the benchmark as JSON
//! in and out, fighter scripts and share links, and `Game` — a `Play`
//! session plus the canvas it draws on.

use std::sync::Arc;

use crate::character::{Action, FighterDef, PoseName};
use crate::game::{Event, Phase, Stage};
use crate::play::history::{History, Rewind};
use crate::play::replay::{Recorder, Replay};
use crate::play::{action_for_pose, Level, Mode, Play, BUTTON_NAMES, CPU_SEED};
use crate::render::{draw_2d, Gpu, WebGl};
use crate::scenario::run_json;
use crate::script;
use wasm_bindgen::prelude::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

/// A wasm panic reaches the console with its message; the page turns the
/// exception that follows into its banner.
#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

/// Plays a scenario headless; the same report, byte for byte, as
/// `knockabout run`. Throws with the error message on a bad scenario.
#[wasm_bindgen]
pub fn run_scenario(json: &str) -> Result<String, JsError> {
    run_json(json).map_err(|e| JsError::new(&e.0))
}

/// The crowd benchmark's arena (`measure::bench::crowd`) stepped one call
/// at a time, as the page steps its game: JS times it, so the bare step's
/// cost can be set beside the page's tick, and V8's optimised code, which
/// only replaces a wasm function between calls, is in use once ready.
#[wasm_bindgen]
pub struct Crowd(crate::arena::Arena);

#[wasm_bindgen]
impl Crowd {
    /// `fighters` fighters standing 1.5 m apart.
    #[wasm_bindgen(constructor)]
    pub fn new(fighters: usize) -> Crowd {
        Crowd(crate::measure::bench::crowd(fighters))
    }

    /// One step of every fighter.
    pub fn step(&mut self) {
        self.0.step();
    }
}

/// The snapshot benchmark (`measure::bench::snapshots`), timed with `performance.now()`.
#[wasm_bindgen]
pub fn bench_snapshots(fighters: usize) -> String {
    let report = crate::measure::bench::snapshots(fighters, &mut performance_now);
    serde_json::to_string(&report).expect("a report always serialises")
}

/// Ticks per second: the page runs `Game::tick` this often (`tick::HZ`).
#[wasm_bindgen]
pub fn tick_hz() -> u32 {
    crate::tick::HZ
}

/// The button names in bit order: bit `i` of a `tick` mask is `names[i]`.
#[wasm_bindgen]
pub fn button_names() -> Vec<String> {
    BUTTON_NAMES.iter().map(|s| s.to_string()).collect()
}

/// The twelve actions' names, in the core's order (`Game::act` takes them).
#[wasm_bindgen]
pub fn action_names() -> Vec<String> {
    Action::ALL.iter().map(|a| a.name().to_string()).collect()
}

/// Checks a fighter script: "" when it is good, else "line:col: message".
#[wasm_bindgen]
pub fn check_script(text: &str) -> String {
    script::parse(text).err().map(|e| e.to_string()).unwrap_or_default()
}

/// The default fighter's full script.
#[wasm_bindgen]
pub fn default_script() -> String {
    script::write(&FighterDef::default())
}

/// A script as a share link's value (`#s=` takes it).
#[wasm_bindgen]
pub fn script_link(text: &str) -> String {
    script::url::encode(text)
}

/// The script a share link's value carries; throws why it cannot be read.
#[wasm_bindgen]
pub fn script_from_link(value: &str) -> Result<String, JsError> {
    script::url::decode(value).map_err(|e| JsError::new(&e))
}

/// The stages a match can be played on, in the order to offer them.
#[wasm_bindgen]
pub fn stage_names() -> Vec<String> {
    Stage::ALL.iter().map(|s| s.name().to_string()).collect()
}

/// The replay a `#r=` link's value carries, as its JSON text (for
/// `Game::watch`); throws why it cannot be played.
#[wasm_bindgen]
pub fn replay_from_link(value: &str) -> Result<String, JsError> {
    Replay::from_link(value).map(|r| r.to_json()).map_err(|e| JsError::new(&e))
}

/// Plays a replay (its JSON text) headless and gives the hash it ends on,
/// hex: a match recorded natively ends on the same bits here. Throws why a
/// replay cannot be played.
#[wasm_bindgen]
pub fn replay_hash(text: &str) -> Result<String, JsError> {
    let play = Replay::parse(text).and_then(|r| r.play()).map_err(|e| JsError::new(&e))?;
    Ok(format!("{:016x}", play.hash()))
}

/// Every number of a script's fighter, as JSON `[{key, value, lo, hi}]`;
/// throws the parser's message for a bad script.
#[wasm_bindgen]
pub fn script_fields(text: &str) -> Result<String, JsError> {
    let def = script::parse(text).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(serde_json::to_string(&script::fields::fields(&def)).expect("fields serialise"))
}

/// The script's fighter with the number at `key` set to `value`, written
/// out in full; throws why it cannot be.
#[wasm_bindgen]
pub fn script_set(text: &str, key: &str, value: f32) -> Result<String, JsError> {
    let def = script::parse(text).map_err(|e| JsError::new(&e.to_string()))?;
    let def = script::fields::set_field(&def, key, value).map_err(|e| JsError::new(&e))?;
    Ok(script::write(&def))
}

/// What draws the page: wgpu on a WebGPU surface, WebGL2, or the canvas's
/// 2D context.
enum Renderer {
    WebGpu(Box<GpuTarget>),
    WebGl(Box<WebGl>),
    Cpu(CanvasRenderingContext2d),
}

/// The wgpu renderer and the surface it presents to.
struct GpuTarget {
    gpu: Gpu,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
}

/// The page's game: a `Play` session and the renderer that draws it on a canvas.
#[wasm_bindgen]
pub struct Game {
    play: Play,
    /// Player 1's and player 2's fighters, from their scripts.
    defs: [Arc<FighterDef>; 2],
    /// The session being recorded (none once kinematic control, a live
    /// script change or an action on demand was used: a replay carries
    /// only buttons, and fighters fixed at its start).
    recorder: Option<Recorder>,
    /// A replay being watched: its runs of buttons, and the next tick's place.
    watching: Option<(Replay, usize, u64)>,
    /// The CPU opponent's level.
    level: Level,
    /// The stage of the next `restart`.
    stage: Stage,
    /// The live session's last seconds, and a stretch of them being shown
    /// again (the live session waits meanwhile).
    history: History,
    rewind: Option<Rewind>,
    canvas: HtmlCanvasElement,
    renderer: Renderer,
}

#[wasm_bindgen]
impl Game {
    /// A new session drawing on `canvas`: through WebGPU, else WebGL2, else
    /// the canvas's 2D context; `renderer` "webgl2" skips WebGPU, "cpu" both.
    /// A failed start leaves the canvas bound to its context, so the next
    /// renderer draws on a fresh copy that takes its place (see `canvas`).
    /// `mode` is "cpu", "versus" or "training".
    pub async fn create(canvas: HtmlCanvasElement, renderer: String, mode: String) -> Result<Game, JsError> {
        let mode = parse_mode(&mode)?;
        let mut canvas = canvas;
        let mut chosen = None;
        if renderer != "webgl2" && renderer != "cpu" {
            match start_webgpu(&canvas).await {
                Ok(r) => chosen = Some(r),
                Err(why) => canvas = fall_back(canvas, &format!("no WebGPU ({why}); trying WebGL2"))?,
            }
        }
        if chosen.is_none() && renderer != "cpu" {
            match WebGl::new(&canvas) {
                Ok(r) => chosen = Some(Renderer::WebGl(Box::new(r))),
                Err(why) => canvas = fall_back(canvas, &format!("no WebGL2 ({why}); drawing on the CPU"))?,
            }
        }
        let renderer = match chosen {
            Some(r) => r,
            None => Renderer::Cpu(
                canvas
                    .get_context("2d")
                    .map_err(js_error)?
                    .ok_or_else(|| JsError::new("the canvas has no 2d context"))?
                    .unchecked_into(),
            ),
        };
        let defs = [FighterDef::shared_default(), FighterDef::shared_default()];
        let play = Play::with_defs(mode, defs.clone());
        let mut game = Game {
            play,
            defs,
            recorder: None,
            watching: None,
            level: Level::NORMAL,
            stage: Stage::Flat,
            history: History::new(),
            rewind: None,
            canvas,
            renderer,
        };
        game.record();
        Ok(game)
    }

    /// The canvas being drawn on (a fresh one after a failed GPU start).
    pub fn canvas(&self) -> HtmlCanvasElement {
        self.canvas.clone()
    }

    /// "webgpu", "webgl2" or "cpu".
    pub fn renderer(&self) -> String {
        match &self.renderer {
            Renderer::WebGpu(_) => "webgpu",
            Renderer::WebGl(_) => "webgl2",
            Renderer::Cpu(_) => "cpu",
        }
        .into()
    }

    /// Player `player`'s (0 or 1) fighter from now on: the one `text`
    /// describes, from the next `restart`. Throws the parser's
    /// "line:col: message" and changes nothing on a bad script.
    pub fn set_script(&mut self, player: usize, text: &str) -> Result<(), JsError> {
        let slot = self.defs.get_mut(player).ok_or_else(|| JsError::new("player is 0 or 1"))?;
        *slot = Arc::new(script::parse(text).map_err(|e| JsError::new(&e.to_string()))?);
        Ok(())
    }

    /// Player `player`'s fighter becomes the one `text` describes at once,
    /// rebuilt where it stands (`Play::set_def`; the next `restart` keeps
    /// it too): the script editor's live change, in training only. Throws
    /// the parser's message on a bad script, and outside training (or
    /// while a replay is watched), changing nothing. The session is no
    /// longer recorded: a replay's fighters are fixed at its start.
    pub fn set_script_live(&mut self, player: usize, text: &str) -> Result<(), JsError> {
        self.training_player(player, "live changes are for training; apply and restart")?;
        let def = Arc::new(script::parse(text).map_err(|e| JsError::new(&e.to_string()))?);
        self.play.set_def(player, def.clone());
        self.defs[player] = def;
        self.unrecorded();
        Ok(())
    }

    /// Player `player`'s fighter does the action `name` (one of
    /// `action_names()`) now, until its buttons ask for something else
    /// (`Play::act`): training only. Throws outside training, or for an
    /// unknown name, changing nothing. The session is no longer recorded.
    pub fn act(&mut self, player: usize, name: &str) -> Result<(), JsError> {
        self.training_player(player, "actions on demand are for training")?;
        let action = Action::from_name(name).ok_or_else(|| JsError::new(&format!("no action is called {name:?}")))?;
        self.play.act(player, action);
        self.unrecorded();
        Ok(())
    }

    /// The action that plays key pose `pose` of player `player`'s fighter
    /// (`play::action_for_pose`: `stand` for the guard); `undefined` for a
    /// get-up pose, which no action plays. Throws for an unknown pose.
    pub fn pose_action(&self, player: usize, pose: &str) -> Result<Option<String>, JsError> {
        let fighter = self.play.arena().fighters().get(player).ok_or_else(|| JsError::new("player is 0 or 1"))?;
        let pose = PoseName::from_name(pose).ok_or_else(|| JsError::new(&format!("no key pose is called {pose:?}")))?;
        Ok(action_for_pose(&fighter.def().moves, pose).map(|a| a.name().to_string()))
    }

    /// Draws player `player`'s target pose as a ghost over its body
    /// (nothing when `undefined`): drawing only, kept across restarts like
    /// the debug overlay.
    pub fn set_ghost(&mut self, player: Option<usize>) {
        self.play.set_ghost(player);
    }

    /// Ok for player 0 or 1 in a live training session; else `why` (or
    /// the player's range) as the error.
    fn training_player(&self, player: usize, why: &str) -> Result<(), JsError> {
        if player > 1 {
            return Err(JsError::new("player is 0 or 1"));
        }
        if self.play.mode() != Mode::Training || self.watching.is_some() || self.rewind.is_some() {
            return Err(JsError::new(why));
        }
        Ok(())
    }

    /// The session stops being recorded, and its history with it: a
    /// replay could not carry what was just done.
    fn unrecorded(&mut self) {
        self.recorder = None;
        (self.history, self.rewind) = (History::new(), None);
    }

    /// Starts over in `mode` with both fighters (the scripts' last set)
    /// back at their marks, under physics control, recording.
    pub fn restart(&mut self, mode: String) -> Result<(), JsError> {
        let mode = parse_mode(&mode)?;
        let (debug, ghost) = (self.play.debug(), self.play.ghost());
        self.play = Play::with_defs(mode, self.defs.clone()).on_stage(self.stage);
        self.play.set_cpu(CPU_SEED, self.level);
        self.play.set_debug(debug);
        self.play.set_ghost(ghost);
        self.watching = None;
        (self.history, self.rewind) = (History::new(), None);
        self.record();
        Ok(())
    }

    /// The CPU opponent's level from the next `restart`: easy, normal or hard.
    pub fn set_cpu_level(&mut self, name: &str) -> Result<(), JsError> {
        self.level = Level::from_name(name).ok_or_else(|| JsError::new("the levels are easy, normal and hard"))?;
        Ok(())
    }

    /// The stage from the next `restart`: one of `stage_names()`.
    pub fn set_stage(&mut self, name: &str) -> Result<(), JsError> {
        self.stage = Stage::from_name(name).ok_or_else(|| JsError::new("the stages are flat, slope and bumps"))?;
        Ok(())
    }

    fn record(&mut self) {
        let scripts = [0, 1].map(|i| script::write(&self.defs[i]));
        self.recorder = Some(Recorder::new(&self.play, CPU_SEED, scripts));
    }

    /// Exactly one 0.01 s step with the players' held buttons (ignored
    /// while a replay is watched: it holds its own).
    pub fn tick(&mut self, p1: u32, p2: u32) {
        if let Some(r) = self.rewind.as_mut() {
            if !r.tick() {
                self.rewind = None;
            }
            return;
        }
        let mut buttons = [p1, p2];
        if let Some((replay, run, done)) = self.watching.as_mut() {
            let Some(&[n, a, b]) = replay.inputs.get(*run) else { return };
            buttons = [a as u32, b as u32];
            *done += 1;
            if *done == n {
                (*run, *done) = (*run + 1, 0);
            }
        } else if let Some(r) = self.recorder.as_mut() {
            r.push(buttons);
            self.history.record(&self.play, buttons);
        }
        self.play.tick(buttons);
    }

    /// Shows the live session's last `seconds` (at most 3) again: from then
    /// on `tick` plays them (the live session waiting) until they are done.
    /// False, changing nothing, when they cannot be: watching a replay,
    /// under kinematic control, or not that far in.
    pub fn instant_replay(&mut self, seconds: f32) -> bool {
        if self.watching.is_some() || self.recorder.is_none() || self.rewind.is_some() {
            return false;
        }
        let defs = [0, 1].map(|i| self.play.arena().fighters()[i].def().clone());
        let mut fresh = Play::with_defs(self.play.mode(), defs).on_stage(self.play.stage());
        fresh.set_debug(self.play.debug());
        fresh.set_ghost(self.play.ghost());
        self.rewind = self.history.rewind(&self.play, fresh, crate::tick::ticks(seconds.clamp(0.0, 3.0)));
        self.rewind.is_some()
    }

    /// The session so far as a replay (JSON); throws when it cannot be
    /// replayed (kinematic control, a live change or an action on demand
    /// was used).
    pub fn replay(&self) -> Result<String, JsError> {
        Ok(self.session_replay()?.to_json())
    }

    /// The session so far as a link's fragment, `#r=…`; throws why not
    /// (too long for a link: save it as a file; kinematic control used).
    pub fn replay_link(&self) -> Result<String, JsError> {
        let replay = self.session_replay()?;
        Ok(format!("#r={}", replay.to_link().map_err(|e| JsError::new(&e))?))
    }

    /// The replay being watched, or the live session's so far.
    fn session_replay(&self) -> Result<Replay, JsError> {
        match (&self.recorder, &self.watching) {
            (_, Some((replay, ..))) => Ok(replay.clone()),
            (Some(r), None) => Ok(r.snapshot(&self.play)),
            (None, None) => Err(JsError::new(NO_REPLAY)),
        }
    }

    /// Starts watching a replay (its JSON text) from its beginning; throws
    /// why it cannot be played, changing nothing.
    pub fn watch(&mut self, text: &str) -> Result<String, JsError> {
        let replay = Replay::parse(text).map_err(|e| JsError::new(&e))?;
        let mut play = replay.session().map_err(|e| JsError::new(&e))?;
        play.set_debug(self.play.debug());
        play.set_ghost(self.play.ghost());
        self.play = play;
        self.recorder = None;
        (self.history, self.rewind) = (History::new(), None);
        let mode = replay.mode.clone();
        self.watching = Some((replay, 0, 0));
        Ok(mode)
    }

    /// Shows or hides the debug overlay (it stays across restarts).
    pub fn set_debug(&mut self, on: bool) {
        self.play.set_debug(on);
    }

    /// Physics control (false) or the seed's kinematic comparison (true).
    pub fn set_kinematic(&mut self, on: bool) {
        self.play.set_kinematic(on);
        self.unrecorded();
    }

    /// Draws the moment `alpha` (0–1) of the way from the previous step to
    /// the last, at the canvas's current pixel size.
    pub fn draw(&mut self, alpha: f32) -> Result<(), JsError> {
        let (w, h) = (self.canvas.width().max(1), self.canvas.height().max(1));
        let scene = self.rewind.as_ref().map_or(&self.play, |r| &r.play).scene(alpha);
        match &mut self.renderer {
            Renderer::Cpu(ctx) => draw_2d(ctx, &scene, w, h),
            Renderer::WebGl(gl) => gl.draw(&scene, w, h),
            Renderer::WebGpu(target) => {
                let GpuTarget { gpu, surface, config } = &mut **target;
                if (config.width, config.height) != (w, h) {
                    config.width = w;
                    config.height = h;
                    surface.configure(&gpu.device, config);
                }
                let frame = match surface.get_current_texture() {
                    wgpu::CurrentSurfaceTexture::Success(t) | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
                    // Lost, outdated or not ready: set it up again and draw next frame.
                    _ => {
                        surface.configure(&gpu.device, config);
                        return Ok(());
                    }
                };
                gpu.draw(&scene, &frame.texture.create_view(&Default::default()), w, h);
                gpu.queue.present(frame);
            }
        }
        Ok(())
    }

    /// For the page's HUD and tests: `{tick, mode, renderer, kinematic,
    /// ghost (the player whose ghost is drawn, or null), match, fighters:
    /// [{name, def (its hash), action, fallen, health, com}], stage, rewind:
    /// null or {left: ticks} while an instant replay shows}` as JSON; `match` is null in training, else `{phase, round,
    /// seconds_left, winner, how, rounds: [won, won], hits, blocks,
    /// knockdowns}` (winner and how: the round's or the match's, when over).
    pub fn state(&self) -> String {
        let arena = self.play.arena();
        let referee = self.play.referee();
        let health = referee.map_or([100.0; 2], |r| r.health());
        let fighters: Vec<_> = arena
            .fighters()
            .iter()
            .zip(arena.def_hashes())
            .zip(health)
            .map(|((f, def), health)| {
                let com = f.center_of_mass(arena.world());
                serde_json::json!({
                    "name": f.def().name, "def": format!("{def:016x}"), "action": f.action().name(),
                    "fallen": f.fallen(), "health": health, "com": [com.x, com.y]
                })
            })
            .collect();
        let game = referee.map(|r| {
            let (winner, how) = match r.phase() {
                Phase::RoundOver { winner, how } => (winner, Some(how.name())),
                Phase::MatchOver { winner } => (winner, None),
                _ => (None, None),
            };
            let t = r.tally();
            serde_json::json!({
                "phase": r.phase().name(), "round": r.round(), "seconds_left": r.seconds_left(),
                "winner": winner, "how": how, "rounds": [t[0].rounds, t[1].rounds],
                "hits": [t[0].hits, t[1].hits], "blocks": [t[0].blocks, t[1].blocks],
                "knockdowns": [t[0].knockdowns, t[1].knockdowns]
            })
        });
        let kinematic = self.play.kinematic();
        let watching = self
            .watching
            .as_ref()
            .map(|(r, ..)| serde_json::json!({"ticks": r.ticks, "hash": r.hash, "done": self.play.ticks() >= r.ticks}));
        serde_json::json!({
            "tick": self.play.ticks(), "mode": self.play.mode().name(), "renderer": self.renderer(),
            "kinematic": kinematic, "ghost": self.play.ghost(), "match": game,
            "fighters": fighters, "watching": watching, "stage": self.play.stage().name(),
            "rewind": self.rewind.as_ref().map(|r| serde_json::json!({"left": r.left()})),
            "cpu_level": self.play.cpu_level().name
        })
        .to_string()
    }

    /// The session's state hash (`Play::hash`), hex: a replay's end is
    /// checked against it.
    pub fn hash(&self) -> String {
        format!("{:016x}", self.play.hash())
    }

    /// What the referee saw since the last call, as a JSON array: `{kind:
    /// "hit", attacker, defender, damage, blocked, region}`, `{kind:
    /// "knockdown", fighter}`, `{kind: "round_end", round, winner, how}`,
    /// `{kind: "match_end", winner}`.
    pub fn events(&mut self) -> String {
        let events: Vec<_> = self
            .play
            .take_events()
            .into_iter()
            .map(|e| match e {
                Event::Hit { attacker, defender, at, damage, blocked, .. } => serde_json::json!({
                    "kind": "hit", "attacker": attacker, "defender": defender, "damage": damage,
                    "blocked": blocked, "region": crate::game::Region::of(at).name()
                }),
                Event::Knockdown { fighter } => serde_json::json!({"kind": "knockdown", "fighter": fighter}),
                Event::RoundEnd { round, winner, how } => {
                    serde_json::json!({"kind": "round_end", "round": round, "winner": winner, "how": how.name()})
                }
                Event::MatchEnd { winner } => serde_json::json!({"kind": "match_end", "winner": winner}),
            })
            .collect();
        serde_json::Value::Array(events).to_string()
    }
}

/// Why `Game::replay` and `replay_link` have nothing to give.
const NO_REPLAY: &str =
    "kinematic control, a live script change or an action on demand was used: this session has no replay";

fn parse_mode(name: &str) -> Result<Mode, JsError> {
    Mode::from_name(name).ok_or_else(|| JsError::new(&format!("unknown mode {name:?}: want cpu, versus or training")))
}

fn js_error(e: JsValue) -> JsError {
    JsError::new(&format!("{e:?}"))
}

/// Warns why a renderer could not start, and puts a fresh copy of `canvas`
/// in its place (the old one stays bound to the context it was given).
fn fall_back(canvas: HtmlCanvasElement, why: &str) -> Result<HtmlCanvasElement, JsError> {
    web_sys::console::warn_1(&format!("Knockabout: {why}").into());
    let fresh: HtmlCanvasElement = canvas.clone_node().map_err(js_error)?.unchecked_into();
    canvas.replace_with_with_node_1(&fresh).map_err(js_error)?;
    Ok(fresh)
}

/// wgpu on a WebGPU surface for the canvas, where the browser has an
/// adapter for it, with the adapter's own limits.
async fn start_webgpu(canvas: &HtmlCanvasElement) -> Result<Renderer, String> {
    let instance =
        wgpu::util::new_instance_with_webgpu_detection(wgpu::InstanceDescriptor::new_without_display_handle()).await;
    let surface = instance.create_surface(wgpu::SurfaceTarget::Canvas(canvas.clone())).map_err(|e| e.to_string())?;
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions { compatible_surface: Some(&surface), ..Default::default() })
        .await
        .map_err(|e| e.to_string())?;
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            required_limits: adapter.limits(),
            // The WGSL is passed through (see `Gpu::new`).
            required_features: adapter.features() & wgpu::Features::PASSTHROUGH_SHADERS,
            ..Default::default()
        })
        .await
        .map_err(|e| e.to_string())?;
    let (w, h) = (canvas.width().max(1), canvas.height().max(1));
    let mut config = surface.get_default_config(&adapter, w, h).ok_or("the surface does not fit the adapter")?;
    let caps = surface.get_capabilities(&adapter);
    // Colours are sRGB-encoded already; a plain format keeps them as they are.
    if let Some(&plain) = caps.formats.iter().find(|f| !f.is_srgb()) {
        config.format = plain;
    }
    if caps.alpha_modes.contains(&wgpu::CompositeAlphaMode::Opaque) {
        config.alpha_mode = wgpu::CompositeAlphaMode::Opaque;
    }
    surface.configure(&device, &config);
    Ok(Renderer::WebGpu(Box::new(GpuTarget { gpu: Gpu::new(device, queue, config.format), surface, config })))
}
