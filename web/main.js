// The page: starts the wasm core, runs the 100 Hz loop inside
// requestAnimationFrame, and owns the screens, the HUD's text and input. The
// game itself (buttons → actions → physics → scene → pixels, the health bars
// and the CPU opponent) is all in Rust.
import init, { Game, button_names, tick_hz } from '../pkg/knockabout.js';
import { FixedStep } from './loop.js';
import { Input, KEYS, keyLabel } from './input.js';
import { Fighters } from './fighters.js';

const MODES = { cpu: 'vs CPU', versus: 'Two players', training: 'Training' };
const RENDERER_LABELS = { webgpu: 'WebGPU', webgl2: 'WebGL2', cpu: 'CPU (Canvas 2D)' };

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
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
let game, input, fighters;
// The referee's last 100 events (hits, knockdowns, round ends), for tests.
let recent = [];
let screen = 'title';
let mode = 'training';
let debug = false;
let kinematic = false;
// Cumulative since the match started, for the HUD-free figures in stats().
const stats = { frames: 0, ticks: 0, simMs: 0, drawMs: 0, firstFrameMs: null };

function show(name) {
  screen = name;
  for (const id of ['title', 'pause', 'results']) $(id).hidden = id !== name;
  $('hud').hidden = name === 'title';
  input.release();
  step.pause();
}

function startMatch(m) {
  mode = m;
  game.restart(mode);
  kinematic = false;
  $('kinematic-button').classList.remove('on');
  Object.assign(stats, { frames: 0, ticks: 0, simMs: 0, drawMs: 0 });
  recent = [];
  game.events();
  $('mode').textContent = MODES[mode];
  show('match');
}

// Watches a replay file: the core re-simulates it tick by tick.
async function watchReplay(file) {
  if (!file) return;
  if (file.size > 4 * 1024 * 1024) return notice('That file is over 4 MiB: not a replay.');
  try {
    mode = game.watch(await file.text());
  } catch (e) {
    return notice(`That replay cannot be played: ${e?.message ?? e}`);
  }
  kinematic = false;
  $('kinematic-button').classList.remove('on');
  recent = [];
  show('match');
}

function saveReplay() {
  let text;
  try {
    text = game.replay();
  } catch (e) {
    return notice(e?.message ?? String(e));
  }
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  a.download = `knockabout-${mode}-replay.json`;
  a.click();
  URL.revokeObjectURL(a.href);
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

function toggleFighters() {
  $('fighters').hidden = !$('fighters').hidden;
  $('fighters-button').classList.toggle('on', !$('fighters').hidden);
  if (!$('fighters').hidden) fighters.show();
}

function toggleHelp() {
  $('help').hidden = !$('help').hidden;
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
  show('results');
}

const CALLS = { ko: 'KO', time: 'Time', ring_out: 'Ring out' };

function updateHud(s) {
  s.fighters.forEach((f, i) => {
    const label = `Player ${i + 1} · ${f.name}`;
    const el = document.querySelector(`.label.p${i + 1}`);
    if (el.textContent !== label) el.textContent = label;
  });
  const m = s.match;
  $('clock').textContent = m ? String(Math.ceil(m.seconds_left)) : `${(s.tick / TICKS_PER_SECOND).toFixed(1)} s`;
  const vs = mode === 'cpu' ? `vs CPU (${s.cpu_level})` : MODES[mode];
  const modeText = m ? `${vs} · round ${m.round} · ${m.rounds[0]}–${m.rounds[1]}` : MODES[mode];
  if ($('mode').textContent !== modeText) $('mode').textContent = modeText;
  let call = '';
  if (m?.phase === 'intro') call = `Round ${m.round}`;
  else if (m?.phase === 'round_over') call = `${CALLS[m.how]}${m.winner === null ? ' — a draw' : ` — player ${m.winner + 1}`}`;
  if ($('call').textContent !== call) $('call').textContent = call;
  $('call').hidden = !call;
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
      recent = [...recent, ...JSON.parse(game.events())].slice(-100);
      const s = state();
      updateHud(s);
      checkEnd(s);
    } else {
      game.draw(1);
    }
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
    if (screen === 'results' && e.code === 'Enter') return startMatch(mode);
    if (screen === 'match' && mode === 'training' && e.code === 'KeyR') return startMatch('training');
    if (screen === 'match' && input.keyDown(e.code)) e.preventDefault();
  });
  window.addEventListener('keyup', (e) => input.keyUp(e.code));
  // Hidden or unfocused: pause, and let go of every key (their keyup events
  // may never arrive).
  document.addEventListener('visibilitychange', () => document.hidden && screen === 'match' && show('pause'));
  window.addEventListener('blur', () => (screen === 'match' ? show('pause') : input.release()));
  window.addEventListener('resize', fitCanvas);

  for (const b of document.querySelectorAll('[data-mode]')) b.onclick = () => startMatch(b.dataset.mode);
  $('resume').onclick = togglePause;
  for (const b of document.querySelectorAll('.to-title')) b.onclick = () => show('title');
  $('rematch').onclick = () => startMatch(mode);
  $('replay-save').onclick = saveReplay;
  $('cpu-level').onchange = () => game.set_cpu_level($('cpu-level').value);
  $('replay-open').onchange = (e) => watchReplay(e.target.files?.[0]);
  $('help-button').onclick = toggleHelp;
  $('help-close').onclick = toggleHelp;
  $('debug-button').onclick = toggleDebug;
  $('kinematic-button').onclick = toggleKinematic;
  $('pause-button').onclick = togglePause;
  $('fighters-button').onclick = toggleFighters;
  $('fighters-close').onclick = toggleFighters;
  $('title-fighters').onclick = toggleFighters;
  $('notice-close').onclick = () => { $('notice').hidden = true; };
  fighters.wire();

  if (window.matchMedia('(pointer: coarse)').matches) $('touch').hidden = false;
  for (const b of document.querySelectorAll('#touch [data-button]')) {
    const set = (down) => (e) => {
      e.preventDefault();
      input.setTouch(b.dataset.button, down);
    };
    b.addEventListener('pointerdown', set(true));
    for (const ev of ['pointerup', 'pointercancel', 'pointerleave']) b.addEventListener(ev, set(false));
  }
}

async function start() {
  await init();
  TICKS_PER_SECOND = tick_hz();
  step = new FixedStep(1000 / TICKS_PER_SECOND);
  input = new Input(button_names());
  fitCanvas();
  const want = params.get('renderer') === 'cpu' ? 'cpu' : 'auto';
  game = await Game.create(canvas, want, 'training');
  canvas = game.canvas();
  $('renderer').textContent = RENDERER_LABELS[game.renderer()];
  fighters = new Fighters(game, () => (screen === 'title' ? game.restart(mode) : startMatch(mode)), notice);
  fighters.openLink(location.hash);
  game.restart(mode);
  helpTable();
  wire();
  window.knockabout = {
    state,
    stats: () => ({ ...stats, screen }),
    start: startMatch,
    shareLink: () => fighters.shareLink(),
    events: () => recent,
    replay: () => game.replay(),
    hash: () => game.hash(),
    watch: (text) => { mode = game.watch(text); recent = []; show('match'); },
  };
  const m = params.get('mode');
  if (MODES[m]) startMatch(m);
  else show('title');
  requestAnimationFrame(frame);
}

start().catch((e) => fail(e?.message ?? String(e)));
