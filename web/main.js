// The page: starts the wasm core, runs the 100 Hz loop inside
// requestAnimationFrame, and owns the screens and input. The game itself
// (buttons → actions → physics → scene → pixels, the health bars and the CPU
// opponent) is all in Rust; the HUD, sound, shake, touch pad, replay bar and
// tutorial each have their module and only read the core's state and events.
import init, { Crowd, Game, button_names, stage_names, tick_hz } from '../pkg/knockabout.js';
import { FixedStep } from './loop.js';
import { Input, KEYS, keyLabel } from './input.js';
import { Fighters } from './fighters.js';
import { updateHud } from './hud.js';
import { Sound } from './sound.js';
import { Shake } from './shake.js';
import { Touch, coarse, touchOnly } from './touch.js';
import { WatchBar } from './watchbar.js';
import { Tutorial, TutorialPanel } from './tutorial.js';
import { Replays } from './replays.js';

const MODES = { cpu: 'vs CPU', versus: 'Two players', training: 'Training' };
const RENDERER_LABELS = { webgpu: 'WebGPU', webgl2: 'WebGL2', cpu: 'CPU (Canvas 2D)' };

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
// localStorage, or null where the page may not have it (a sandboxed frame).
const storage = (() => {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
})();
let stopped = false;

function fail(message) {
  stopped = true;
  $('banner').textContent = `Knockabout stopped: ${message}\nReload the page to try again.`;
  $('banner').hidden = false;
}
window.addEventListener('error', (e) => fail(e.message));
window.addEventListener('unhandledrejection', (e) => fail(e.reason?.message ?? String(e.reason)));

let canvas = $('view');
function fitCanvas() {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.max(1, Math.round(canvas.clientWidth * dpr));
  canvas.height = Math.max(1, Math.round(canvas.clientHeight * dpr));
}

// The tick rate comes from the wasm core once it has loaded (`tick_hz`).
let TICKS_PER_SECOND, step;
let game, input, fighters, replays, sound, shake, touch, watchBar, tutorial, tutorialPanel;
// The referee's last 100 events (hits, knockdowns, round ends), for tests.
let recent = [];
let screen = 'title';
let mode = 'training';
let debug = false;
let kinematic = false;
// A KO is shown again at a quarter of the speed (the core's instant replay).
const KO_REPLAY_SECONDS = 2;
const KO_REPLAY_RATE = 0.25;
let koReplay = false;
// Cumulative since the match started, for the HUD-free figures in stats().
const stats = { frames: 0, ticks: 0, simMs: 0, drawMs: 0, firstFrameMs: null };

function show(name) {
  screen = name;
  for (const id of ['title', 'pause', 'results']) $(id).hidden = id !== name;
  $('hud').hidden = name === 'title';
  if (name === 'title') tutorial.stop();
  tutorialPanel.render();
  const s = state();
  touch.show(name === 'match' && !s.watching, mode);
  watchBar.update(s, name);
  input.release();
  step.pause();
}

function startMatch(m) {
  mode = m;
  if (mode !== 'training') tutorial.stop();
  game.restart(mode);
  watchBar.reset();
  kinematic = false;
  $('kinematic-button').classList.remove('on');
  Object.assign(stats, { frames: 0, ticks: 0, simMs: 0, drawMs: 0 });
  recent = [];
  game.events();
  $('mode').textContent = MODES[mode];
  fighters.update();
  show('match');
}

// Watches a replay (its JSON text; throws why it cannot be played, changing
// nothing): the core re-simulates it tick by tick.
function watch(text) {
  mode = game.watch(text);
  tutorial.stop();
  kinematic = false;
  $('kinematic-button').classList.remove('on');
  recent = [];
  watchBar.reset();
  fighters.update();
  show('match');
}

function togglePause() {
  if (screen === 'match') show('pause');
  else if (screen === 'pause') show('match');
}

// A message that does not stop the game (a bad share link, a failed save).
function notice(text) {
  $('notice-text').textContent = text;
  $('notice').hidden = false;
}

// The fighters' panel; the arena makes room for it (style.css: .editing).
function toggleFighters() {
  $('fighters').hidden = !$('fighters').hidden;
  const open = !$('fighters').hidden;
  $('fighters-button').classList.toggle('on', open);
  document.body.classList.toggle('editing', open);
  if (open) fighters.show();
  else fighters.hide();
}

// The controls over whatever screen is up, which hides under it.
function toggleHelp() {
  $('help').hidden = !$('help').hidden;
  document.body.classList.toggle('help-open', !$('help').hidden);
}

function setMuted(on) {
  sound.setMuted(on);
  for (const b of document.querySelectorAll('.mute-button')) {
    b.textContent = on ? 'Sound off' : 'Sound on';
    b.setAttribute('aria-pressed', String(on));
    b.classList.toggle('on', on);
  }
}

function setShake(on) {
  shake.set(on);
  const reduced = shake.reduced?.matches;
  $('shake-button').textContent = `Screen shake: ${on ? 'on' : 'off'}${reduced ? ' (none: reduced motion)' : ''}`;
  $('shake-button').setAttribute('aria-pressed', String(on));
}

// The tutorial: training against the dummy, one move at a time.
function startTutorial() {
  startMatch('training');
  tutorial.start(state());
  tutorialPanel.render();
}

// A tutorial's key or button, as this device shows it: a touch-only one has
// no keys to name, a touch screen with a keyboard gets both.
function buttonLabel(name) {
  const key = keyLabel(KEYS[0][name][0]);
  if (touchOnly()) return Touch.label(name);
  return coarse() ? `${key} (${Touch.label(name)})` : key;
}

function toggleDebug() {
  debug = !debug;
  game.set_debug(debug);
  $('debug-button').classList.toggle('on', debug);
}

// Physics control, or the seed's comparison: key poses by pure interpolation.
function toggleKinematic() {
  kinematic = !kinematic;
  game.set_kinematic(kinematic);
  $('kinematic-button').classList.toggle('on', kinematic);
}

function state() {
  return JSON.parse(game.state());
}

// The match's rules are the core's (src/game): the page only shows them.
function checkEnd(s) {
  if (s.match?.phase !== 'match_over') return;
  const [a, b] = s.match.rounds;
  const w = s.match.winner;
  $('result-text').textContent = w === null ? `A draw, ${a}–${b}` : `Player ${w + 1} wins, ${Math.max(a, b)}–${Math.min(a, b)}`;
  replays.reset();
  show('results');
}

let padStartWas = false;
function frame(now) {
  if (stopped) return;
  try {
    if (input.padStart() && !padStartWas) togglePause();
    padStartWas = input.padStart();
    if (screen === 'match') {
      const ticks = step.advance(now);
      const [p1, p2] = input.masks();
      const t0 = performance.now();
      // In vs CPU mode the core ignores p2 and plays the CPU's buttons.
      for (let i = 0; i < ticks; i++) game.tick(p1, p2);
      const t1 = performance.now();
      game.draw(step.alpha);
      const t2 = performance.now();
      stats.frames += 1;
      stats.ticks += ticks;
      stats.simMs += t1 - t0;
      stats.drawMs += t2 - t1;
      // Sound and shake hear the events after the ticks that made them.
      const events = JSON.parse(game.events());
      recent = [...recent, ...events].slice(-100);
      sound.play(events);
      shake.events(events, now);
      if (events.some((e) => e.kind === 'round_end' && e.how === 'ko') && game.instant_replay(KO_REPLAY_SECONDS)) {
        koReplay = true;
        step.setRate(KO_REPLAY_RATE);
      }
      const s = state();
      if (koReplay && !s.rewind) {
        koReplay = false;
        step.setRate(1);
      }
      const vs = tutorial.active ? 'Tutorial' : mode === 'cpu' ? `vs CPU (${s.cpu_level})` : MODES[mode];
      updateHud(s, vs, s.tick / TICKS_PER_SECOND);
      watchBar.update(s, screen);
      if (tutorial.update(s)) tutorialPanel.render();
      // The results wait for the KO's replay to end.
      if (!s.rewind) checkEnd(s);
    } else {
      game.draw(1);
    }
    shake.frame(now);
    stats.firstFrameMs ??= performance.now();
  } catch (e) {
    fail(e?.message ?? String(e));
    return;
  }
  requestAnimationFrame(frame);
}

function helpTable() {
  const rows = Object.keys(KEYS[0]).map((name) =>
    `<tr><th>${name}</th>${KEYS.map((k) => `<td>${k[name].map(keyLabel).join(' ')}</td>`).join('')}</tr>`);
  $('keys').innerHTML = `<tr><th></th><th>Player 1</th><th>Player 2</th></tr>${rows.join('')}`;
}

function wire() {
  // The first gesture lets sound start (browsers keep audio off until one).
  for (const ev of ['keydown', 'pointerdown', 'touchend', 'click']) window.addEventListener(ev, () => sound.unlock(), { capture: true });
  window.addEventListener('keydown', (e) => {
    // Typing in the fighters' panel is typing, not playing.
    if (e.target.closest?.('input, textarea, select')) return;
    if (e.key === '?') return toggleHelp();
    if (e.code === 'KeyO') return toggleFighters();
    if (e.code === 'Escape' || e.code === 'KeyP') return togglePause();
    if (e.code === 'Backquote') return toggleDebug();
    if (e.code === 'KeyY' && screen !== 'title') return toggleKinematic();
    if (screen === 'title' && MODES[['cpu', 'versus', 'training'][Number(e.key) - 1]]) {
      return startMatch(['cpu', 'versus', 'training'][Number(e.key) - 1]);
    }
    if (screen === 'title' && e.key === '4') return startTutorial();
    if (screen === 'results' && e.code === 'Enter') return startMatch(mode);
    if (screen === 'match' && mode === 'training' && e.code === 'KeyR') return startMatch('training');
    if (screen === 'match' && input.keyDown(e.code)) e.preventDefault();
  });
  window.addEventListener('keyup', (e) => input.keyUp(e.code));
  // Hidden or unfocused: pause, and let go of every key (their keyup events
  // may never arrive).
  document.addEventListener('visibilitychange', () => document.hidden && screen === 'match' && show('pause'));
  window.addEventListener('blur', () => (screen === 'match' ? show('pause') : input.release()));
  // The canvas follows the arena's size: the window's, or what the panel leaves.
  new ResizeObserver(fitCanvas).observe($('arena'));

  for (const b of document.querySelectorAll('[data-mode]')) b.onclick = () => startMatch(b.dataset.mode);
  $('resume').onclick = togglePause;
  for (const b of document.querySelectorAll('.to-title')) b.onclick = () => show('title');
  $('rematch').onclick = () => startMatch(mode);
  replays.wire(() => mode);
  // The select is the level's one source: easy for a first visit.
  $('cpu-level').onchange = () => game.set_cpu_level($('cpu-level').value);
  game.set_cpu_level($('cpu-level').value);
  // The stage applies from the next restart: at once behind the title.
  $('stage').replaceChildren(...stage_names().map((name) => {
    const o = document.createElement('option');
    o.textContent = name;
    return o;
  }));
  $('stage').onchange = () => {
    game.set_stage($('stage').value);
    if (screen === 'title') game.restart(mode);
  };
  $('help-button').onclick = toggleHelp;
  $('title-help').onclick = toggleHelp;
  $('tutorial-start').onclick = startTutorial;
  for (const b of document.querySelectorAll('.mute-button')) b.onclick = () => setMuted(!sound.muted);
  $('shake-button').onclick = () => setShake(!shake.on);
  setMuted(sound.muted);
  setShake(shake.on);
  $('help-close').onclick = toggleHelp;
  $('debug-button').onclick = toggleDebug;
  $('kinematic-button').onclick = toggleKinematic;
  $('pause-button').onclick = togglePause;
  $('fighters-button').onclick = toggleFighters;
  $('fighters-close').onclick = toggleFighters;
  $('title-fighters').onclick = toggleFighters;
  $('notice-close').onclick = () => { $('notice').hidden = true; };
  fighters.wire();
  touch.wire();
  watchBar.wire();
  tutorialPanel.wire(state);
}

async function start() {
  await init();
  TICKS_PER_SECOND = tick_hz();
  step = new FixedStep(1000 / TICKS_PER_SECOND);
  input = new Input(button_names());
  fitCanvas();
  const want = ['cpu', 'webgl2'].includes(params.get('renderer')) ? params.get('renderer') : 'auto';
  game = await Game.create(canvas, want, 'training');
  canvas = game.canvas();
  $('renderer').textContent = RENDERER_LABELS[game.renderer()];
  // Live editing wherever the session is training's (behind the title too),
  // not a replay: the core refuses it elsewhere.
  const live = () => {
    const s = state();
    return s.mode === 'training' && !s.watching;
  };
  fighters = new Fighters(game, () => (screen === 'title' ? game.restart(mode) : startMatch(mode)), notice, live);
  replays = new Replays(game, watch, notice);
  sound = new Sound(storage);
  shake = new Shake(() => canvas, storage);
  touch = new Touch(input);
  watchBar = new WatchBar(step, TICKS_PER_SECOND);
  tutorial = new Tutorial();
  tutorialPanel = new TutorialPanel(tutorial, buttonLabel, {
    fightCpu: () => startMatch('cpu'),
    end: () => { tutorial.stop(); tutorialPanel.render(); },
  });
  fighters.openLink(location.hash);
  game.restart(mode);
  helpTable();
  wire();
  window.knockabout = {
    state,
    stats: () => ({ ...stats, screen, audio: sound.state, sounds: { ...sound.played }, shakes: shake.count, shakeMaxPx: shake.maxPx }),
    start: startMatch,
    shareLink: () => fighters.shareLink(),
    events: () => recent,
    replay: () => game.replay(),
    replayLink: () => game.replay_link(),
    hash: () => game.hash(),
    watch,
    // Runs n ticks at once with these buttons, for tests that need a round's
    // end without waiting a minute; the next frame reads their events.
    run: (n, p1 = 0, p2 = 0) => { for (let i = 0; i < n; i++) game.tick(p1, p2); return state(); },
    // For the page's figures: µs per tick of this game (advancing it) and per
    // bare step of two fighters (tests/wasm/bench.mjs's crowd), each one call
    // into the wasm as the frame loop makes them; medians of `rounds`
    // interleaved blocks of n.
    tickCost: (n = 1000, rounds = 5) => {
      const crowd = new Crowd(2);
      const per = (f) => { const t0 = performance.now(); for (let i = 0; i < n; i++) f(); return ((performance.now() - t0) * 1000) / n; };
      const ticks = [];
      const steps = [];
      for (let r = 0; r < rounds; r++) {
        ticks.push(per(() => game.tick(0, 0)));
        steps.push(per(() => crowd.step()));
      }
      crowd.free();
      const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
      return { tickUs: median(ticks), stepUs: median(steps) };
    },
  };
  // A replay link plays at once; else ?mode= skips the title.
  const m = params.get('mode');
  if (!replays.openLink(location.hash)) {
    if (MODES[m]) startMatch(m);
    else show('title');
  }
  requestAnimationFrame(frame);
}

start().catch((e) => fail(e?.message ?? String(e)));
