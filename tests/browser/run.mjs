// The page in headless Chromium (Debian's /usr/bin/chromium through
// playwright-core), once per renderer: WebGPU and WebGL2 on SwiftShader, and
// the Canvas 2D fallback forced by ?renderer=cpu. For each: the page loads
// with no console error, reports the expected renderer, draws both fighters'
// colours and their health bars, P1's jab key changes P1's action, about 100
// ticks pass per second, the debug overlay and the kinematic toggle work.
// Then, once (renderer-independent): losing focus or the tab pauses, stops
// the ticks and lets go of held keys; touch buttons on a touch screen; a
// gamepad; the CPU opponent moves; the touch layout on phones (upright and
// on its side), keyboard hints only where there is a keyboard, opaque
// overlays; sound and screen shake from the referee's events, their
// settings kept across a reload; the HUD's round pips and calls, and that
// it fits a phone; the replay bar (pause, step, slow motion); the tutorial
// driven to its end; stages, and replay links (good, too long and hostile);
// the fighters' editor (live edits in training, actions on demand, the pose
// ghost, its layout beside or under the arena, keyboard and names). Screenshots and figures (page weight,
// time to first frame, per-frame costs) go to out/browser/, figures also to
// stdout. With --figures the per-frame costs are averaged over a longer run;
// --only a,b runs just those parts (webgpu, webgl2, cpu, input, links,
// fight, touch, feel, hud, watch, tutorial, replays, editor), for working on one.
// Prints "N passed, M failed"; exits 1 on any failure. Needs `make build`.
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { initSync, action_names, button_names, script_link, stage_names } from '../../pkg/knockabout.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const figuresOnly = process.argv.includes('--figures');
const MEASURE_MS = figuresOnly ? 10_000 : 3_000;
const onlyArg = process.argv.indexOf('--only');
const only = onlyArg > 0 ? new Set(process.argv[onlyArg + 1].split(',')) : null;
const want = (part) => !only || only.has(part);

// Exactly the issue's launch line; Playwright's own defaults are left out.
const BASE_FLAGS = ['--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run'];
const MODES = [
  // Without the Vulkan flags, or with --disable-gpu, WebGPU draws but the
  // headless screenshots come out black.
  { name: 'webgpu', query: '', flags: ['--enable-unsafe-webgpu', '--use-webgpu-adapter=swiftshader',
    '--enable-unsafe-swiftshader', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'] },
  { name: 'webgl2', query: '', flags: ['--disable-gpu'] },
  { name: 'cpu', query: '&renderer=cpu', flags: [] },
];
const FIGHTER_COLORS = [[0xd6, 0x45, 0x3d], [0x3d, 0x7b, 0xd6]];
// The debug overlay's contact points and joint-limit wedges (translucent
// yellow over a fighter, about this colour).
const CONTACT_COLOR = [0xff, 0x2b, 0xd6];
const LIMIT_COLOR = [0xf0, 0xb0, 0x60];

const SUB_PATH = '/knockabout/';
const dist = path.join(root, 'dist');

let passed = 0;
let failed = 0;
function check(label, ok, detail = '') {
  if (ok) passed += 1;
  else failed += 1;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${label}${detail ? ` (${detail})` : ''}`);
}

async function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer().listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on('error', reject);
  });
}

async function serve() {
  const port = await freePort();
  // Its request log goes to a file, to read when something fails.
  const log = fs.openSync(path.join(root, 'out/browser/serve.log'), 'w');
  // dist/ under a sub-path, as a static host would serve it.
  const server = spawn('python3', [path.join(root, 'scripts/serve.py'), String(port), path.join(root, 'dist'),
    '--prefix', SUB_PATH], { stdio: ['ignore', log, log] });
  const url = `http://127.0.0.1:${port}${SUB_PATH}`;
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(url)).ok) return { server, url };
    } catch { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  server.kill();
  throw new Error(`scripts/serve.py did not answer on ${url}`);
}

// Counts screenshot pixels near each fighter's colour (lit or shaded), and
// the share of the most common colour, in the page itself; the top 15 % (the
// HUD, whose health bars wear the same colours) is left out, or with `hud`
// only the top 15 % is looked at.
async function analyse(page, png, colors = FIGHTER_COLORS, hud = false) {
  return page.evaluate(async ({ b64, colors, hud }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const top = Math.round(img.height * 0.15);
    const { data } = hud ? ctx.getImageData(0, 0, img.width, top) : ctx.getImageData(0, top, img.width, img.height - top);
    const counts = colors.map(() => 0);
    const histogram = new Map();
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      const key = (r << 16) | (g << 8) | b;
      histogram.set(key, (histogram.get(key) ?? 0) + 1);
      colors.forEach(([cr, cg, cb], k) => {
        for (const f of [1, 0.78]) {
          if (Math.abs(r - cr * f) + Math.abs(g - cg * f) + Math.abs(b - cb * f) < 40) counts[k] += 1;
        }
      });
    }
    return { counts, topShare: Math.max(...histogram.values()) / (data.length / 4) };
  }, { b64: png.toString('base64'), colors, hud });
}

const shotPath = (name) => path.join(root, 'out/browser', `${name}.png`);
const state = (page) => page.evaluate(() => window.knockabout.state());
// Resolves true once `fn` (run in the page) returns true, false after `ms`.
const becomes = (page, fn, arg, ms = 2_000) => page.waitForFunction(fn, arg, { timeout: ms }).then(() => true, () => false);

// Collects console errors and uncaught exceptions.
function watchErrors(page) {
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(String(e)));
  return errors;
}

async function launch(mode) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'knockabout-chromium-'));
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    ignoreDefaultArgs: true,
    args: [...BASE_FLAGS, ...mode.flags, `--user-data-dir=${userDataDir}`, '--remote-debugging-pipe', '--no-startup-window'],
  });
  return { browser, close: async () => { await browser.close(); fs.rmSync(userDataDir, { recursive: true, force: true }); } };
}

async function open(context, url) {
  const page = await context.newPage();
  const errors = watchErrors(page);
  await page.goto(url);
  await page.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null, null, { timeout: 30_000 });
  return { page, errors };
}

async function runMode(mode, url, figures) {
  const { browser, close } = await launch(mode);
  try {
    figures.chromium ||= browser.version();
    const context = await browser.newContext({ viewport: { width: 960, height: 540 } });
    const { page, errors } = await open(context, `${url}?mode=training${mode.query}`);
    const tag = `[${mode.name}]`;
    const s0 = await page.evaluate(() => window.knockabout.state());
    check(`${tag} loads; renderer ${s0.renderer}`, s0.renderer === mode.name, `expected ${mode.name}`);
    check(`${tag} no failure banner`, await page.locator('#banner').isHidden());
    const label = await page.locator('#renderer').textContent();
    check(`${tag} renderer label shown`, label.length > 0, label);

    // Rate over page time, measured inside the page.
    const t0 = await page.evaluate(() => [performance.now(), window.knockabout.state().tick, window.knockabout.stats()]);
    await page.waitForTimeout(MEASURE_MS);
    const t1 = await page.evaluate(() => [performance.now(), window.knockabout.state().tick, window.knockabout.stats()]);
    const rate = ((t1[1] - t0[1]) * 1000) / (t1[0] - t0[0]);
    check(`${tag} ticks per second`, Math.abs(rate - 100) <= 10, rate.toFixed(1));
    const frames = t1[2].frames - t0[2].frames;
    figures.renderers[mode.name] = {
      firstFrameMs: Math.round(t1[2].firstFrameMs),
      framesPerSecond: +((frames * 1000) / (t1[0] - t0[0])).toFixed(1),
      simMsPerFrame: +((t1[2].simMs - t0[2].simMs) / frames).toFixed(3),
      drawMsPerFrame: +((t1[2].drawMs - t0[2].drawMs) / frames).toFixed(3),
    };

    // Warm (after the rate above), the page's tick against the bare step.
    Object.assign(figures.renderers[mode.name], await page.evaluate(() => window.knockabout.tickCost()));

    const before = (await page.evaluate(() => window.knockabout.state())).fighters[0].action;
    await page.keyboard.down('KeyF');
    const jabbed = await page.waitForFunction(() => window.knockabout.state().fighters[0].action === 'jab', null, { timeout: 2_000 })
      .then(() => true, () => false);
    check(`${tag} P1's jab key (F) changes P1's action`, before !== 'jab' && jabbed, `${before} → ${jabbed ? 'jab' : 'unchanged'}`);
    await page.waitForTimeout(300);
    const shot = await page.screenshot({ path: shotPath(mode.name) });
    await page.keyboard.up('KeyF');

    const { counts, topShare } = await analyse(page, shot);
    check(`${tag} canvas not blank`, topShare < 0.95, `most common colour covers ${(topShare * 100).toFixed(1)} %`);
    check(`${tag} both fighters' colours show`, counts.every((n) => n > 500), `pixels: ${counts.join(', ')}`);
    // Two bars about 335 × 13 px at 960 × 540, drawn by the renderer.
    const bars = (await analyse(page, shot, FIGHTER_COLORS, true)).counts;
    check(`${tag} health bars drawn`, bars.every((n) => n > 3000), `pixels: ${bars.join(', ')}`);

    await page.keyboard.press('Backquote');
    await page.waitForTimeout(300);
    const debugShot = await page.screenshot({ path: shotPath(`${mode.name}-debug`) });
    const [contacts, limits] = (await analyse(page, debugShot, [CONTACT_COLOR, LIMIT_COLOR])).counts;
    const [, limitsBefore] = (await analyse(page, shot, [CONTACT_COLOR, LIMIT_COLOR])).counts;
    check(`${tag} debug overlay shows contact points and joint limits`, contacts > 20 && limits > 200 && limitsBefore < 50,
      `${contacts} contact, ${limits} joint-limit pixels (${limitsBefore} without the overlay)`);
    await page.keyboard.press('Backquote');

    await page.keyboard.press('KeyY');
    const kinematic = await becomes(page, () => window.knockabout.state().kinematic);
    await page.keyboard.down('KeyF');
    const jabs = await becomes(page, () => window.knockabout.state().fighters[0].action === 'jab');
    await page.waitForTimeout(300);
    const kShot = await page.screenshot({ path: shotPath(`${mode.name}-kinematic`) });
    await page.keyboard.up('KeyF');
    const kCounts = (await analyse(page, kShot)).counts;
    const on = await page.locator('#kinematic-button').evaluate((b) => b.classList.contains('on'));
    check(`${tag} Y switches to kinematic control, which still jabs and draws`, kinematic && on && jabs && kCounts.every((n) => n > 500),
      `kinematic ${kinematic}, button ${on}, jab ${jabs}, pixels ${kCounts.join(', ')}`);
    await page.locator('#kinematic-button').click();
    check(`${tag} the Kinematic button switches back to physics`, await becomes(page, () => !window.knockabout.state().kinematic));
    if (mode.name === 'webgl2') {
      // A phone's browser drops the context in the background: once it is
      // given back, the fighters are drawn again.
      // (A lost context has no extensions: the one that lost it restores it.)
      const lose = (restore) => page.evaluate((restore) => {
        if (restore) window.loseContext.restoreContext();
        else (window.loseContext = document.getElementById('view').getContext('webgl2').getExtension('WEBGL_lose_context')).loseContext();
      }, restore);
      await lose(false);
      await page.waitForTimeout(300);
      await lose(true);
      await page.waitForTimeout(500);
      const back = (await analyse(page, await page.screenshot({ path: shotPath('webgl2-restored') }))).counts;
      check(`${tag} a lost context, given back, draws the fighters again`, back.every((n) => n > 500), `pixels: ${back.join(', ')}`);
    }
    check(`${tag} no console error`, errors.length === 0, errors.join(' | '));
  } finally {
    await close();
  }
}

// What does not depend on the renderer, on the CPU one (quickest to start).
async function runInput(url) {
  const { browser, close } = await launch(MODES[2]);
  try {
    const desk = await browser.newContext({ viewport: { width: 960, height: 540 } });
    const { page, errors } = await open(desk, `${url}?mode=versus&renderer=cpu`);
    const ticking = async () => {
      const t0 = (await state(page)).tick;
      await page.waitForTimeout(300);
      return (await state(page)).tick - t0;
    };
    for (const [how, lose] of [
      ['window blur', () => window.dispatchEvent(new Event('blur'))],
      ['hidden tab', () => {
        Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
        document.dispatchEvent(new Event('visibilitychange'));
      }],
    ]) {
      await page.keyboard.down('KeyD');
      const walking = await becomes(page, () => window.knockabout.state().fighters[0].action === 'step_forward');
      await page.evaluate(lose);
      const paused = await becomes(page, () => window.knockabout.stats().screen === 'pause');
      const stopped = (await ticking()) === 0;
      await page.evaluate(() => delete document.hidden);
      await page.locator('#resume').click();
      // D was never let go, yet after the pause nothing is held: the step
      // under way is finished (up to two unloadings and swings), then it stands.
      const released = await becomes(page, () => window.knockabout.state().fighters[0].action === 'stand', null, 4_000);
      const resumed = (await ticking()) > 10;
      await page.keyboard.up('KeyD');
      check(`[input] ${how} pauses, stops the ticks and lets go of held keys`, walking && paused && stopped && released && resumed,
        `walking ${walking}, paused ${paused}, stopped ${stopped}, released ${released}, resumed ${resumed}`);
    }
    await page.screenshot({ path: shotPath('input-versus') });

    // A key tapped, down and up at once, between two frames: the jab still
    // starts, and plays its whole 0.38 s move.
    const t0 = (await state(page)).tick;
    await page.keyboard.press('KeyF');
    const tapStarts = await becomes(page, () => window.knockabout.state().fighters[0].action === 'jab', null, 1_000);
    const tapEnds = await becomes(page, () => window.knockabout.state().fighters[0].action !== 'jab', null, 2_000);
    const lasted = (await state(page)).tick - t0;
    check('[input] a tapped jab key plays the whole jab', tapStarts && tapEnds && lasted >= 35, `jab for ${lasted} ticks`);

    // A standard-mapping gamepad: A (0) jabs, the stick steps, Start (9) pauses.
    await page.evaluate(() => {
      const pad = { buttons: Array.from({ length: 17 }, () => ({ pressed: false })), axes: [0, 0, 0, 0] };
      window.mockPad = pad;
      navigator.getGamepads = () => [pad, null];
    });
    const press = (i, down) => page.evaluate(([i, down]) => { window.mockPad.buttons[i].pressed = down; }, [i, down]);
    await press(0, true);
    const padJab = await becomes(page, () => window.knockabout.state().fighters[0].action === 'jab');
    await press(0, false);
    await page.evaluate(() => { window.mockPad.axes[0] = 1; });
    const padStep = await becomes(page, () => window.knockabout.state().fighters[0].action === 'step_forward');
    await page.evaluate(() => { window.mockPad.axes[0] = 0; });
    await press(9, true);
    const padPause = await becomes(page, () => window.knockabout.stats().screen === 'pause');
    await press(9, false);
    check('[input] gamepad: A jabs, the stick steps, Start pauses', padJab && padStep && padPause,
      `jab ${padJab}, step ${padStep}, pause ${padPause}`);

    // vs CPU: player 2 moves on its own.
    await page.evaluate(() => window.knockabout.start('cpu'));
    const cpuMoves = await becomes(page, () => window.knockabout.state().fighters[1].action !== 'stand', null, 5_000);
    await page.waitForTimeout(1_500);
    await page.screenshot({ path: shotPath('input-cpu') });
    check('[input] the CPU opponent moves by itself', cpuMoves);
    check('[input] no console error', errors.length === 0, errors.join(' | '));

    // A touch screen: the on-screen buttons show and play player 1.
    const phone = await browser.newContext({ viewport: { width: 800, height: 450 }, hasTouch: true, isMobile: true });
    const touch = await open(phone, `${url}?mode=training&renderer=cpu`);
    const shown = await touch.page.locator('#touch').isVisible();
    const jab = touch.page.locator('#touch [data-button=jab]');
    await jab.dispatchEvent('pointerdown');
    const touchJab = await becomes(touch.page, () => window.knockabout.state().fighters[0].action === 'jab');
    await touch.page.screenshot({ path: shotPath('input-touch') });
    await jab.dispatchEvent('pointerup');
    check('[input] touch screen: the buttons show and Jab jabs', shown && touchJab, `shown ${shown}, jab ${touchJab}`);
    await touch.page.waitForTimeout(500);
    await touch.page.keyboard.press('KeyR');
    const reset = await becomes(touch.page, () => window.knockabout.state().tick < 20);
    check('[input] R resets training', reset);
    check('[input] touch screen: no console error', touch.errors.length === 0, touch.errors.join(' | '));
  } finally {
    await close();
  }
}

// Share links, against dist/ under the sub-path: a script edited in the
// panel, its link opened in a fresh page (same text, same fighter), and
// hostile links (garbage, cut short, 5 MB, a deflate bomb, unknown version,
// a script with errors, a name that is HTML), each of which must leave a
// message (or, for the HTML name, plain text), run no script, leave the
// saved scripts as they were and keep the game at 100 ticks/s.
// A new player against the CPU: walk in, jab, again, until a jab lands and
// the CPU's health drops (the referee is the core's, the bar the scene's).
async function runFight(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const context = await browser.newContext({ viewport: { width: 960, height: 540 } });
    const { page, errors } = await open(context, `${url}?mode=cpu&renderer=cpu`);
    let landed = false;
    const t0 = Date.now();
    while (!landed && Date.now() - t0 < 25_000) {
      const s = await page.evaluate(() => window.knockabout.state());
      if (s.fighters[1].com[0] - s.fighters[0].com[0] > 1.0) {
        await page.keyboard.down('KeyD');
        await page.waitForTimeout(200);
        await page.keyboard.up('KeyD');
      } else {
        await page.keyboard.press('KeyF');
        await page.waitForTimeout(400);
      }
      landed = (await page.evaluate(() => window.knockabout.events()))
        .some((e) => e.kind === 'hit' && e.attacker === 0 && !e.blocked);
    }
    const s = await page.evaluate(() => window.knockabout.state());
    await page.screenshot({ path: shotPath('fight-cpu') });
    check('[fight] walking in and jabbing lands a hit on the CPU that lowers its health',
      landed && s.fighters[1].health < 100, `landed ${landed}, CPU health ${s.fighters[1].health.toFixed(1)}, round ${s.match?.round}`);
    check('[fight] the match state is the core\'s: phase, round, clock', s.match && ['fight', 'round_over', 'intro', 'match_over'].includes(s.match.phase)
      && s.match.round >= 1 && s.match.seconds_left <= 60, JSON.stringify(s.match));
    check('[fight] no console error', errors.length === 0, errors.join('; '));

    // The match so far as a replay, watched in a fresh page: the same end.
    const replay = await page.evaluate(() => window.knockabout.replay());
    const recorded = JSON.parse(replay).hash;
    const fresh = await open(context, `${url}?renderer=cpu`);
    await fresh.page.evaluate((text) => window.knockabout.watch(text), replay);
    await fresh.page.waitForFunction(() => window.knockabout.state().watching?.done, null, { timeout: 60_000 });
    const end = await fresh.page.evaluate(() => ({ ...window.knockabout.state(), hash: window.knockabout.hash() }));
    check('[fight] a saved replay watched in a fresh page ends on the same hash', end.hash === recorded,
      `${end.hash} vs ${recorded}, ${end.tick} ticks`);
    await fresh.page.close();

    // The title screen's CPU level reaches the core.
    const title = await open(context, `${url}?renderer=cpu`);
    await title.page.selectOption('#cpu-level', 'easy');
    await title.page.click('[data-mode="cpu"]');
    const easy = await title.page.evaluate(() => window.knockabout.state());
    check('[fight] the title screen picks the CPU level', easy.cpu_level === 'easy' && easy.match !== null, easy.cpu_level);
    await title.page.close();
  } finally {
    await close();
  }
}

async function runLinks(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const context = await browser.newContext({ viewport: { width: 960, height: 540 } });
    const { page, errors } = await open(context, `${url}?mode=training&renderer=cpu`);
    await page.keyboard.press('KeyO');
    check('[links] O opens the fighters panel', await page.locator('#fighters').isVisible());
    const text = 'name = "Edited"\n[joints.knee_l]\nkp = 1800\n';
    await page.fill('#script-text', 'name = "Edited"\n[joints.knee_l]\nkpp = 1800\n');
    const typo = await page.locator('#script-error').textContent();
    check('[links] the editor shows a typo at its line as you type', typo.startsWith('3:1: unknown key `kpp`'), typo);
    await page.fill('#script-text', text);
    await page.click('#script-apply');
    await page.fill('#script-name', 'mine');
    await page.click('#script-save');
    const saved = await page.evaluate(() => localStorage.getItem('knockabout.scripts'));
    await page.click('#script-share');
    await page.waitForFunction(() => document.getElementById('script-link').value !== '');
    const link = await page.inputValue('#script-link');
    const length = await page.locator('#script-link-length').textContent();
    const s1 = await page.evaluate(() => window.knockabout.state());
    check('[links] the applied script plays', s1.fighters[0].name === 'Edited', s1.fighters[0].name);
    check('[links] the link is built on the page\'s own sub-path', link.startsWith(url) && link.includes('#s=1.'), link);
    check('[links] the page shows the link\'s length', length.startsWith(`${link.length} characters`), length);
    check('[links] no console error while editing', errors.length === 0, errors.join('; '));
    await page.close();

    const fresh = await open(context, link);
    const s2 = await fresh.page.evaluate(() => window.knockabout.state());
    check('[links] a fresh page opens the link\'s fighter (same def hash)', s2.fighters[0].def === s1.fighters[0].def,
      `${s2.fighters[0].def} vs ${s1.fighters[0].def}`);
    await fresh.page.keyboard.press('KeyO');
    check('[links] and shows the same script text', (await fresh.page.inputValue('#script-text')) === text);
    await fresh.page.close();

    // Sliders and number fields outside training (Apply and restart's path;
    // training's live path is the editor part's): set a gain, see it in the
    // script and the fighter, undo and redo it.
    const edit = await open(context, `${url}?mode=versus&renderer=cpu`);
    await edit.page.keyboard.press('KeyO');
    await edit.page.click('#numbers summary');
    await edit.page.fill('#number-filter', 'joints.knee_l.kp');
    const field = edit.page.locator('#number-list input[type=number]').first();
    const before = await edit.page.evaluate(() => window.knockabout.state().fighters[0].def);
    await field.fill('1800');
    await field.dispatchEvent('change');
    const edited = await edit.page.inputValue('#script-text');
    const after = await edit.page.evaluate(() => window.knockabout.state().fighters[0].def);
    check('[links] a number field sets the gain in the script and the fighter', edited.includes('knee_l = { min = -150, max = 0, kp = 1800,')
      && after !== before, `def ${before} → ${after}`);
    await edit.page.click('#script-undo');
    const undone = await edit.page.evaluate(() => window.knockabout.state().fighters[0].def);
    await edit.page.click('#script-redo');
    const redone = await edit.page.evaluate(() => window.knockabout.state().fighters[0].def);
    check('[links] undo and redo the change', undone === before && redone === after, `${undone} ${redone}`);
    check('[links] no console error with the sliders', edit.errors.length === 0, edit.errors.join('; '));
    await edit.page.close();

    const bomb = zlib.deflateRawSync(Buffer.alloc(300 * 1024, 32), { level: 9 }).toString('base64url');
    const good = script_link(text).slice(2);
    const hostile = {
      'random bytes': `1.${Buffer.from(Array.from({ length: 300 }, (_, i) => (i * 131 + 7) % 256)).toString('base64url')}`,
      'a truncated link': script_link(text).slice(0, -6),
      'a 5 MB fragment': `1.${'A'.repeat(5 * 1024 * 1024)}`,
      'a deflate bomb': `1.${bomb}`,
      'an unknown version': `9.${good}`,
      'a script with errors': script_link('[body]\nheel = 5\n'),
      'an HTML name': script_link('name = "<img src=x onerror=alert(1)>"\n'),
    };
    for (const [what, value] of Object.entries(hostile)) {
      const tab = await context.newPage();
      let dialogs = 0;
      tab.on('dialog', (d) => { dialogs += 1; d.dismiss(); });
      if (value.length > 1_000_000) {
        // Over the 2 MB Chromium takes in an address bar: given to the page
        // as its fragment before its scripts run.
        await tab.addInitScript((v) => history.replaceState(null, '', `${location.pathname}${location.search}#s=${v}`), value);
        await tab.goto(`${url}?mode=training&renderer=cpu`);
      } else {
        await tab.goto(`${url}?mode=training&renderer=cpu#s=${value}`);
      }
      await tab.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null, null, { timeout: 30_000 });
      const t0 = await tab.evaluate(() => [performance.now(), window.knockabout.state().tick]);
      await tab.waitForTimeout(1500);
      const t1 = await tab.evaluate(() => [performance.now(), window.knockabout.state().tick]);
      const rate = ((t1[1] - t0[1]) * 1000) / (t1[0] - t0[0]);
      const s = await tab.evaluate(() => window.knockabout.state());
      const notice = await tab.locator('#notice').isVisible() ? await tab.locator('#notice-text').textContent() : '';
      const html = what === 'an HTML name';
      const images = await tab.locator('img').count();
      const ok = (html ? s.fighters[0].name === '<img src=x onerror=alert(1)>' && images === 0 : notice.includes('could not be opened')
        && s.fighters[0].name === 'Knockabout') && dialogs === 0 && !(await tab.locator('#banner').isVisible())
        && (await tab.evaluate(() => localStorage.getItem('knockabout.scripts'))) === saved && rate > 80;
      check(`[links] ${what}: ${html ? 'the name stays text' : 'a message, the default fighter'}, no script run, saved scripts intact, ${rate.toFixed(0)} ticks/s`,
        ok, html ? `name ${s.fighters[0].name}, ${images} img` : notice.split('\n')[0].slice(0, 160));
      await tab.close();
    }
  } finally {
    await close();
  }
}

// Button bits by name, as the page builds its masks (button_names()).
const BIT = () => Object.fromEntries(button_names().map((n, i) => [n, 1 << i]));
const PHONE = { hasTouch: true, isMobile: true };
const SIZES = { portrait: { width: 390, height: 844 }, landscape: { width: 844, height: 390 }, desktop: { width: 1280, height: 720 } };

// Versus, ticked at once through the test hook (window.knockabout.run):
// player 1 walks in on player 2 and jabs until a clean hit lands (the
// core's tally), or with `guard` (player 2 holding protect) until one is
// blocked; the next frame hands the events to the page.
async function landHit(page, guard = false) {
  return page.evaluate(({ bit, guard }) => {
    const k = window.knockabout;
    k.start('versus');
    const p2 = guard ? bit.protect : 0;
    const landed = (s) => (guard ? s.match.blocks[1] : s.match.hits[0]) > 0;
    let s = k.run(110);
    for (let i = 0; i < 300 && !landed(s); i++) {
      if (s.fighters[1].com[0] - s.fighters[0].com[0] > 1.0) s = k.run(20, bit.right, p2);
      else {
        k.run(1, bit.jab, p2);
        s = k.run(40, 0, p2);
      }
    }
    return s;
  }, { bit: BIT(), guard });
}

// Fighter-coloured pixels (lit, shaded or outlined) of a screenshot below
// its top 15 % (the HUD's bars): how many fall inside `rects`, and the
// lowest row any is on (the feet).
async function fighterPixels(page, png, rects) {
  return page.evaluate(async ({ b64, colors, rects }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const { data } = ctx.getImageData(0, 0, img.width, img.height);
    const scale = img.width / window.innerWidth;
    let inside = 0;
    let lowest = -1;
    let total = 0;
    for (let y = Math.round(img.height * 0.15); y < img.height; y++) {
      for (let x = 0; x < img.width; x++) {
        const i = (y * img.width + x) * 4;
        const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
        const hit = colors.some(([cr, cg, cb]) => [1, 0.78, 0.55].some((f) =>
          Math.abs(r - cr * f) + Math.abs(g - cg * f) + Math.abs(b - cb * f) < 40));
        if (!hit) continue;
        total += 1;
        lowest = Math.max(lowest, y / scale);
        if (rects.some((q) => x / scale >= q.x && x / scale <= q.x + q.width && y / scale >= q.y && y / scale <= q.y + q.height)) inside += 1;
      }
    }
    return { inside, lowest, total };
  }, { b64: png.toString('base64'), colors: FIGHTER_COLORS, rects });
}

// How many pixels differ (by more than 16 in a channel) between two screenshots.
async function pixelDiff(page, a, b) {
  return page.evaluate(async ([a, b]) => {
    const read = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      c.getContext('2d').drawImage(img, 0, 0);
      return c.getContext('2d').getImageData(0, 0, img.width, img.height).data;
    };
    const [x, y] = [await read(a), await read(b)];
    let differ = 0;
    for (let i = 0; i < x.length; i += 4) {
      if (Math.abs(x[i] - y[i]) > 16 || Math.abs(x[i + 1] - y[i + 1]) > 16 || Math.abs(x[i + 2] - y[i + 2]) > 16) differ += 1;
    }
    return { differ, share: differ / (x.length / 4) };
  }, [a.toString('base64'), b.toString('base64')]);
}

const rectsOf = (page, selector) => page.$$eval(selector, (els) => els.filter((e) => e.checkVisibility())
  .map((e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, width: r.width, height: r.height }; }));

// The touch layout on phones, upright and on its side: a d-pad on the left,
// the strikes on the right, none of it over the fighters' feet; Push only
// in training; no keyboard hints on a touch-only device (but on a desktop);
// the controls overlay hides what it was opened over.
async function runTouch(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    for (const size of ['portrait', 'landscape']) {
      const ctx = await browser.newContext({ viewport: SIZES[size], ...PHONE });
      const { page, errors } = await open(ctx, `${url}?mode=training&renderer=cpu`);
      const box = async (name) => (await rectsOf(page, `#touch [data-button=${name}]`))[0];
      const [l, u, d, r] = [await box('left'), await box('up'), await box('down'), await box('right')];
      const strikes = await Promise.all(['jab', 'upper', 'kick', 'protect'].map(box));
      const { width, height } = SIZES[size];
      const dpad = l && u && d && r && l.x + l.width <= u.x && u.x + u.width <= r.x && Math.abs(u.x - d.x) < 1
        && u.y + u.height <= d.y && l.y <= u.y + 1 && l.y + l.height >= d.y + d.height - 1
        && r.y <= u.y + 1 && r.x + r.width < width / 2;
      const right = strikes.every((q) => q && q.x > width / 2 && q.x + q.width <= width && q.y + q.height <= height);
      check(`[touch] ${size}: a d-pad on the left (◀ ▶ either side of ▲ over ▼), Jab Upper Kick Guard on the right`, dpad && right,
        JSON.stringify({ l, u, d, r }));
      const pushShown = (await rectsOf(page, '#touch .push')).length === 1;

      // The fighters' pixels with the pad hidden, against the pad's buttons.
      const walk = async (button, ms) => {
        const b = page.locator(`#touch [data-button=${button}]`);
        await b.dispatchEvent('pointerdown');
        await page.waitForTimeout(ms);
        await b.dispatchEvent('pointerup');
        await page.waitForTimeout(400);
      };
      const feet = async (label) => {
        const rects = await rectsOf(page, '#touch button');
        await page.evaluate(() => { document.getElementById('touch').style.visibility = 'hidden'; });
        const bare = await page.screenshot();
        await page.evaluate(() => { document.getElementById('touch').style.visibility = ''; });
        const px = await fighterPixels(page, bare, rects);
        check(`[touch] ${size}${label}: the fighters' feet in view, clear of the pad`, px.inside === 0 && px.total > 2000
          && px.lowest > height * 0.15 && px.lowest < height - 2 && rects.length === 9,
          `${px.inside} fighter pixels under ${rects.length} buttons, feet at ${px.lowest.toFixed(0)} of ${height} px`);
      };
      await feet('');
      await page.screenshot({ path: shotPath(`touch-${size}`) });
      await walk('left', 1500);
      await feet(', after walking back');
      // The other stages' ground (a slope, bumps), picked as the title's select would.
      for (const stage of stage_names().filter((n) => n !== 'flat')) {
        await page.evaluate((name) => {
          const select = document.getElementById('stage');
          select.value = name;
          select.dispatchEvent(new Event('change'));
          window.knockabout.start('training');
        }, stage);
        await page.waitForTimeout(500);
        await feet(` on the ${stage}`);
      }
      await page.evaluate(() => window.knockabout.start('cpu'));
      await page.waitForTimeout(200);
      const pushInCpu = (await rectsOf(page, '#touch .push')).length;
      check(`[touch] ${size}: Push only in training`, pushShown && pushInCpu === 0, `training ${pushShown}, vs CPU ${pushInCpu}`);
      check(`[touch] ${size}: no console error`, errors.length === 0, errors.join(' | '));
      await ctx.close();
    }

    // Keyboard hints: none on a phone, there on a desktop; the controls hide
    // the title they were opened over.
    const HINTS = /\((Esc|O|\?|Enter)\)|\d · |Press \?/;
    for (const [size, device] of [['portrait', PHONE], ['desktop', {}]]) {
      const ctx = await browser.newContext({ viewport: SIZES[size], ...device });
      const { page, errors } = await open(ctx, `${url}?renderer=cpu`);
      const phone = size === 'portrait';
      await page.screenshot({ path: shotPath(`title-${size}`) });
      const titleText = await page.locator('#title').innerText();
      const padOnTitle = await page.locator('#touch').isVisible();
      await page.evaluate(() => window.knockabout.start('cpu'));
      await page.locator('#pause-button').click();
      const pauseText = await page.locator('#pause').innerText();
      const hints = HINTS.test(titleText) || HINTS.test(pauseText);
      check(`[touch] ${size}: keyboard hints ${phone ? 'hidden on a touch-only device' : 'shown with a keyboard'}`,
        hints === !phone && !padOnTitle, `${titleText.replace(/\s+/g, ' ').slice(0, 120)} | ${pauseText.replace(/\s+/g, ' ')}`);
      await page.locator('#pause .to-title').click();

      await page.locator('#title-help').click();
      const covered = await page.screenshot({ path: shotPath(`help-${size}`) });
      await page.evaluate(() => { document.getElementById('title').hidden = true; });
      const alone = await page.screenshot();
      const diff = await pixelDiff(page, covered, alone);
      const titleHidden = !(await page.evaluate(() => { const t = document.getElementById('title'); t.hidden = false; return t.checkVisibility({ visibilityProperty: true }); }));
      check(`[touch] ${size}: the controls overlay hides the title under it`, diff.differ === 0 && titleHidden,
        `${diff.differ} pixels differ with the title gone, title hidden ${titleHidden}`);
      await page.locator('#help-close').click();
      check(`[touch] ${size}: closing the controls shows the title again`, await page.locator('#title').isVisible());
      check(`[touch] ${size} title: no console error`, errors.length === 0, errors.join(' | '));
      await ctx.close();
    }
  } finally {
    await close();
  }
}

// Sound and shake: the AudioContext only after a gesture, the referee's
// events played as sounds (counted by the sound module), a clean hit shakes
// the canvas a few px and it settles; mute and shake-off are kept across a
// reload and silence or still them, and reduced motion never shakes.
async function runFeel(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const { page, errors } = await open(ctx, `${url}?renderer=cpu`);
    const stats = () => page.evaluate(() => window.knockabout.stats());
    const before = (await stats()).audio;
    await page.keyboard.press('Shift');
    const after = (await stats()).audio;
    check('[feel] the AudioContext starts on the first gesture, not before', before === 'none' && after === 'running', `${before} → ${after}`);

    // Every transform the canvas is given, as it is given.
    await page.evaluate(() => {
      const canvas = document.querySelector('canvas');
      window.transforms = [];
      new MutationObserver(() => window.transforms.push(canvas.style.transform)).observe(canvas, { attributeFilter: ['style'] });
    });
    // A match with a clean hit, then one with a blocked one: every event of
    // the two (hits, blocks, any knockdown) has its sound.
    const kinds = async () => {
      const events = await page.evaluate(() => window.knockabout.events());
      return {
        hit: events.filter((e) => e.kind === 'hit' && !e.blocked).length,
        block: events.filter((e) => e.kind === 'hit' && e.blocked).length,
        knockdown: events.filter((e) => e.kind === 'knockdown').length,
      };
    };
    const s = await landHit(page);
    await becomes(page, () => window.knockabout.stats().sounds.hit > 0, null, 2_000);
    await page.waitForTimeout(400);
    const transforms = await page.evaluate(() => window.transforms);
    const transform = transforms.find((t) => t) ?? '';
    const st = await stats();
    const first = await kinds();
    const guarded = await landHit(page, true);
    await becomes(page, () => window.knockabout.stats().sounds.block > 0, null, 2_000);
    await page.waitForTimeout(200);
    const second = await kinds();
    const want = Object.fromEntries(Object.keys(first).map((k) => [k, first[k] + second[k]]));
    const played = (await stats()).sounds;
    check('[feel] each hit, block and knockdown event plays its sound', s.match.hits[0] > 0 && guarded.match.blocks[1] > 0
      && want.hit > 0 && want.block > 0 && JSON.stringify(played) === JSON.stringify(want),
      `played ${JSON.stringify(played)}, events ${JSON.stringify(want)}`);
    const settled = await page.evaluate(() => document.querySelector('canvas').style.transform);
    check('[feel] a clean hit shakes the canvas a few px, then it settles', st.shakes >= 1 && st.shakeMaxPx > 1 && st.shakeMaxPx <= 6.01
      && transform.startsWith('translate(') && settled === '',
    `${st.shakes} shakes, at most ${st.shakeMaxPx.toFixed(2)} px, ${transforms.length} transforms ("${transform}" first), then "${settled}"`);

    // Mute, from the HUD: remembered, and no sound while the events go on.
    await page.locator('#hud .mute-button').click();
    const stored = await page.evaluate(() => localStorage.getItem('knockabout.muted'));
    const heard = (await stats()).sounds.hit;
    await landHit(page);
    await becomes(page, () => window.knockabout.events().some((e) => e.kind === 'hit'));
    await page.waitForTimeout(300);
    const mutedPlayed = (await stats()).sounds.hit - heard;
    await page.reload();
    await page.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null);
    const label = await page.locator('#title .mute-button').textContent();
    const pressed = await page.locator('#title .mute-button').getAttribute('aria-pressed');
    await page.keyboard.press('Shift');
    await landHit(page);
    await becomes(page, () => window.knockabout.stats().shakes > 0);
    const reloaded = await stats();
    check('[feel] mute is kept across a reload and plays nothing', stored === '1' && mutedPlayed === 0 && label === 'Sound off'
      && pressed === 'true' && reloaded.sounds.hit === 0 && reloaded.shakes > 0,
      `stored ${stored}, ${mutedPlayed} played muted, after reload "${label}", ${reloaded.sounds.hit} sounds, ${reloaded.shakes} shakes`);

    // Shake off, from the pause screen: remembered, the canvas stays put.
    await page.locator('#hud .mute-button').click();
    await page.keyboard.press('Escape');
    await page.locator('#shake-button').click();
    const shakeStored = await page.evaluate(() => localStorage.getItem('knockabout.shake'));
    await page.reload();
    await page.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null);
    await page.keyboard.press('Shift');
    const shakeLabel = await page.locator('#shake-button').textContent();
    await landHit(page);
    await becomes(page, () => window.knockabout.stats().sounds.hit > 0);
    await page.waitForTimeout(200);
    const still = await stats();
    check('[feel] shake off is kept across a reload and stops the shake', shakeStored === 'off' && shakeLabel.includes('off')
      && still.shakes === 0 && still.sounds.hit > 0 && (await page.evaluate(() => localStorage.getItem('knockabout.muted'))) === '0',
      `stored ${shakeStored}, "${shakeLabel}", ${still.shakes} shakes, ${still.sounds.hit} sounds`);
    check('[feel] no console error', errors.length === 0, errors.join(' | '));
    await ctx.close();

    const calm = await browser.newContext({ viewport: SIZES.desktop, reducedMotion: 'reduce' });
    const r = await open(calm, `${url}?renderer=cpu`);
    await r.page.keyboard.press('Shift');
    await landHit(r.page);
    await becomes(r.page, () => window.knockabout.stats().sounds.hit > 0);
    await r.page.waitForTimeout(200);
    const rs = await r.page.evaluate(() => window.knockabout.stats());
    check('[feel] prefers-reduced-motion: hits, but no shake', rs.sounds.hit > 0 && rs.shakes === 0 && rs.shakeMaxPx === 0,
      `${rs.sounds.hit} sounds, ${rs.shakes} shakes`);
    await calm.close();
  } finally {
    await close();
  }
}

// A KO shows its last 2 s again at a quarter of the speed, then the match
// goes on. Versus through the test hook: player 1 walks in and jabs until
// a round ends by KO, then the page's own frames take over.
async function runKoReplay(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const { page, errors } = await open(ctx, `${url}?renderer=cpu`);
    const ko = await page.evaluate(({ bit }) => {
      const k = window.knockabout;
      k.start('versus');
      let s = k.run(110);
      for (let t = 0; t < 18000 && !(s.match.phase === 'round_over' && s.match.how === 'ko'); t++) {
        const gap = s.fighters[1].com[0] - s.fighters[0].com[0];
        s = k.run(1, gap > 1.0 ? bit.right : t % 50 < 5 ? bit.jab : 0, 0);
      }
      return s;
    }, { bit: BIT() });
    check('[ko] a jabbing player 1 knocks out an idle player 2', ko.match.how === 'ko', `${ko.match.phase} ${ko.match.how}`);
    const during = await becomes(page, () => window.knockabout.state().rewind !== null, null, 2000);
    const t0 = await page.evaluate(() => [performance.now(), window.knockabout.state().rewind.left]);
    await page.waitForTimeout(1000);
    const t1 = await page.evaluate(() => [performance.now(), window.knockabout.state().rewind?.left ?? 0]);
    const rate = ((t0[1] - t1[1]) * 1000) / (t1[0] - t0[0]);
    const callText = await page.locator('#call').textContent();
    await page.screenshot({ path: shotPath('ko-replay') });
    check('[ko] the KO plays again at a quarter of the speed, called a replay',
      during && t0[1] > 150 && rate > 15 && rate < 35 && callText === 'KO — replay',
      `rewind ${during}, ${t0[1]} ticks to show, ${rate.toFixed(1)} ticks/s, call "${callText}"`);
    // The rest of it at once; then the live match goes on where it was.
    const after = await page.evaluate(() => { window.knockabout.run(400); return window.knockabout.state(); });
    const resumed = await becomes(page, () => {
      const s = window.knockabout.state();
      return s.rewind === null && s.match.round === 2;
    }, null, 6000);
    check('[ko] then the match goes on to round 2', after.rewind === null && resumed, `round ${after.match.round}`);
    check('[ko] no console error', errors.length === 0, errors.join(' | '));
  } finally {
    await close();
  }
}

// The HUD: round pips filled from the core's rounds, the call at a round's
// end and the next round's intro; the text fits, clear of the health bars
// and of itself, on a desktop and on phones.
async function runHud(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const { page, errors } = await open(ctx, `${url}?renderer=cpu`);
    await landHit(page);
    // Run out round 1's clock at once, then read the HUD.
    const over = await page.evaluate(() => {
      let s = window.knockabout.state();
      for (let i = 0; i < 200 && s.match.phase === 'fight'; i++) s = window.knockabout.run(50);
      return s;
    });
    await page.waitForTimeout(200);
    const pips = async () => page.evaluate(() => [1, 2].map((p) => document.querySelectorAll(`.side.p${p} .pips i.won`).length));
    const won = await pips();
    const callText = await page.locator('#call').textContent();
    const CALLS = { ko: 'KO', time: 'Time', ring_out: 'Ring out' };
    await page.screenshot({ path: shotPath('hud-round-over') });
    check('[hud] round pips show the rounds won, the call how the round ended', over.match.phase === 'round_over'
      && over.match.rounds[0] + over.match.rounds[1] === 1 && JSON.stringify(won) === JSON.stringify(over.match.rounds)
      && callText === `${CALLS[over.match.how]} — player ${over.match.winner + 1}`,
      `rounds ${over.match.rounds}, pips ${won}, call "${callText}"`);
    await page.evaluate(() => {
      for (let i = 0; i < 50 && window.knockabout.state().match.phase !== 'intro'; i++) window.knockabout.run(20);
    });
    await page.waitForTimeout(200);
    const intro = await page.locator('#call').textContent();
    check('[hud] the next round opens with its call', intro === 'Round 2' && JSON.stringify(await pips()) === JSON.stringify(over.match.rounds), intro);
    check('[hud] no console error', errors.length === 0, errors.join(' | '));
    await ctx.close();

    for (const size of ['desktop', 'portrait', 'landscape']) {
      const phone = await browser.newContext({ viewport: SIZES[size], ...(size === 'desktop' ? {} : PHONE) });
      const p = await open(phone, `${url}?mode=cpu&renderer=cpu`);
      await p.page.waitForTimeout(300);
      await p.page.screenshot({ path: shotPath(`hud-${size}`) });
      const layout = await p.page.evaluate(() => {
        const rect = (el) => { const r = el.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; };
        const W = innerWidth;
        const H = innerHeight;
        // The canvas's health bars (scene.rs: BAR_X, BAR_Y).
        const bars = [{ name: 'bar 1', x: 0.0125 * W, y: 0.05 * H, w: 0.3475 * W, h: 0.025 * H },
          { name: 'bar 2', x: 0.64 * W, y: 0.05 * H, w: 0.3475 * W, h: 0.025 * H }];
        const parts = [['label 1', '.p1 .label'], ['pips 1', '.p1 .pips'], ['label 2', '.p2 .label'], ['pips 2', '.p2 .pips'],
          ['clock', '#clock-box'], ['nav', '#hud nav'], ['call', '#call']]
          .map(([name, sel]) => ({ name, el: document.querySelector(sel) })).filter((p) => p.el.checkVisibility())
          .map((p) => ({ name: p.name, ...rect(p.el), clipped: p.el.scrollWidth > p.el.clientWidth + 1 }));
        const all = [...parts, ...bars];
        const overlaps = [];
        for (let i = 0; i < all.length; i++) {
          for (let j = i + 1; j < all.length; j++) {
            const [a, b] = [all[i], all[j]];
            if (a.name === 'call' || b.name === 'call') continue;
            if (a.x < b.x + b.w - 0.5 && b.x < a.x + a.w - 0.5 && a.y < b.y + b.h - 0.5 && b.y < a.y + a.h - 0.5) overlaps.push(`${a.name}/${b.name}`);
          }
        }
        const outside = parts.filter((p) => p.x < 0 || p.y < 0 || p.x + p.w > W + 0.5 || p.y + p.h > H + 0.5).map((p) => p.name);
        const clipped = parts.filter((p) => p.clipped).map((p) => p.name);
        return { overlaps, outside, clipped, shown: parts.map((p) => p.name), label: document.querySelector('.p1 .label').textContent };
      });
      check(`[hud] ${size}: the HUD's text fits, clear of the bars and itself`, !layout.overlaps.length && !layout.outside.length
        && !layout.clipped.length && layout.shown.length === 7,
        `shown ${layout.shown.join(', ')}; overlaps ${layout.overlaps.join(' ') || 'none'}; outside ${layout.outside.join(' ') || 'none'}; clipped ${layout.clipped.join(' ') || 'none'}; "${layout.label}"`);
      await phone.close();
    }
  } finally {
    await close();
  }
}

// The replay bar: a replay file opened from the title screen, paused (the
// tick stays), stepped (one tick a click), slowed to a quarter (about 25
// ticks/s), back to full speed, and back to the title.
async function runWatch(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const rec = await open(ctx, `${url}?renderer=cpu`);
    // 20 s of versus, ticked at once: walking and jabbing.
    const replay = await rec.page.evaluate((bit) => {
      const k = window.knockabout;
      k.start('versus');
      for (let i = 0; i < 40; i++) { k.run(25, bit.right); k.run(1, bit.jab); k.run(24); }
      return k.replay();
    }, BIT());
    const barInMatch = await rec.page.locator('#watch').isVisible();
    await rec.page.close();

    for (const size of ['desktop', 'portrait']) {
      const view = await ctx.newPage();
      await view.setViewportSize(SIZES[size]);
      const errors = watchErrors(view);
      await view.goto(`${url}?renderer=cpu`);
      await view.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null);
      await view.setInputFiles('#replay-open', { name: 'fight.json', mimeType: 'application/json', buffer: Buffer.from(replay) });
      const shown = await becomes(view, () => !document.getElementById('watch').hidden && window.knockabout.state().watching);
      const tick = async () => (await state(view)).tick;
      const rate = async (ms) => {
        const [t0, a] = await view.evaluate(() => [performance.now(), window.knockabout.state().tick]);
        await view.waitForTimeout(ms);
        const [t1, b] = await view.evaluate(() => [performance.now(), window.knockabout.state().tick]);
        return ((b - a) * 1000) / (t1 - t0);
      };
      await view.waitForTimeout(300);
      await view.click('#watch-play');
      const t1 = await tick();
      await view.waitForTimeout(600);
      const t2 = await tick();
      await view.screenshot({ path: shotPath(`watch-${size}`) });
      check(`[watch] ${size}: the bar shows for a replay (not in a match); pause holds the tick`, shown && !barInMatch && t1 > 0 && t2 === t1,
        `shown ${shown}, in a match ${barInMatch}, tick ${t1} → ${t2}`);
      await view.click('#watch-step');
      const one = await becomes(view, (t) => window.knockabout.state().tick === t + 1, t2);
      await view.waitForTimeout(300);
      const t3 = await tick();
      await view.click('#watch-step');
      await view.click('#watch-step');
      const two = await becomes(view, (t) => window.knockabout.state().tick === t + 2, t3);
      await view.waitForTimeout(200);
      check(`[watch] ${size}: each step is one tick`, one && two && t3 === t2 + 1 && (await tick()) === t3 + 2, `${t2} → ${t3} → ${await tick()}`);
      await view.click('#watch-slow');
      await view.click('#watch-play');
      const stepOff = await view.locator('#watch-step').isDisabled();
      const slow = await rate(2_000);
      await view.click('#watch-slow');
      const full = await rate(1_500);
      check(`[watch] ${size}: ¼ speed runs about 25 ticks/s, then back to 100`, Math.abs(slow - 25) <= 5 && Math.abs(full - 100) <= 12 && stepOff,
        `${slow.toFixed(1)} then ${full.toFixed(1)} ticks/s, step disabled while playing ${stepOff}`);
      await view.click('#watch .to-title');
      check(`[watch] ${size}: Title leaves the replay`, (await view.evaluate(() => window.knockabout.stats().screen)) === 'title'
        && !(await view.locator('#watch').isVisible()));
      check(`[watch] ${size}: no console error`, errors.length === 0, errors.join(' | '));
      await view.close();
    }
  } finally {
    await close();
  }
}

// The tutorial, from the title screen, driven by keys to its end: each
// lesson names its key and moves on only once done (another strike does not
// count); on a phone it names the on-screen buttons, and Skip skips.
async function runTutorial(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const { page, errors } = await open(ctx, `${url}?renderer=cpu`);
    await page.click('#tutorial-start');
    const lesson = async () => ({
      count: await page.locator('#tutorial-count').textContent(),
      keys: await page.$$eval('#tutorial-text kbd', (ks) => ks.map((k) => k.textContent)),
    });
    const standing = () => becomes(page, () => window.knockabout.state().fighters[0].action === 'stand', null, 4_000);
    const first = await lesson();
    const s0 = await state(page);
    await page.keyboard.down('KeyD');
    const walked = await becomes(page, () => document.getElementById('tutorial-count').textContent === '2 of 6', null, 8_000);
    await page.keyboard.up('KeyD');
    const s1 = await state(page);
    // The lesson passes at 0.3 m; read a few frames later the body may have swayed back a little.
    await page.screenshot({ path: shotPath('tutorial-desktop') });
    check('[tutorial] walking toward the dummy (D) passes the first lesson', s0.match === null && first.count === '1 of 6'
      && first.keys.join() === 'D' && walked && s1.fighters[0].com[0] - s0.fighters[0].com[0] >= 0.25,
      `${JSON.stringify(first)}, moved ${(s1.fighters[0].com[0] - s0.fighters[0].com[0]).toFixed(2)} m`);
    await standing();
    await page.keyboard.press('KeyG');
    await becomes(page, () => window.knockabout.state().fighters[0].action === 'upper');
    await standing();
    const still = await lesson();
    check('[tutorial] an uppercut does not pass the jab lesson', still.count === '2 of 6' && still.keys.join() === 'F', JSON.stringify(still));
    const seen = [];
    for (const [keys, next] of [[['KeyF'], '3 of 6'], [['KeyG'], '4 of 6'], [['KeyV'], '5 of 6'], [['KeyC'], '6 of 6'], [['KeyS', 'KeyC'], 'Done']]) {
      await standing();
      seen.push((await lesson()).keys.join('+'));
      for (const k of keys) await page.keyboard.down(k);
      const passed = await becomes(page, (n) => document.getElementById('tutorial-count').textContent === n, next, 4_000);
      for (const k of keys) await page.keyboard.up(k);
      if (!passed) seen.push(`stuck before ${next}`);
    }
    const done = await page.locator('#tutorial-text').textContent();
    await page.screenshot({ path: shotPath('tutorial-done') });
    check('[tutorial] jab, upper, kick, guard and duck, each with its key, to the finish', seen.join(' ') === 'F G V C S+C'
      && done.startsWith('You can walk') && (await page.locator('#tutorial-cpu').isVisible()) && !(await page.locator('#tutorial-skip').isVisible()),
      `${seen.join(' ')}; "${done}"`);
    await page.click('#tutorial-end');
    check('[tutorial] its box closes', !(await page.locator('#tutorial').isVisible()));
    check('[tutorial] no console error', errors.length === 0, errors.join(' | '));
    await ctx.close();

    const phone = await browser.newContext({ viewport: SIZES.portrait, ...PHONE });
    const p = await open(phone, `${url}?renderer=cpu`);
    await p.page.click('#tutorial-start');
    const keys = async () => p.page.$$eval('#tutorial-text kbd', (ks) => ks.map((k) => k.textContent).join('+'));
    const walk = await keys();
    await p.page.screenshot({ path: shotPath('tutorial-portrait') });
    await p.page.click('#tutorial-skip');
    const jab = await keys();
    const b = p.page.locator('#touch [data-button=jab]');
    await b.dispatchEvent('pointerdown');
    const passed = await becomes(p.page, () => document.getElementById('tutorial-count').textContent === '3 of 6');
    await b.dispatchEvent('pointerup');
    check('[tutorial] on a phone it names the on-screen buttons; Skip skips; the Jab button passes', walk === '▶' && jab === 'Jab' && passed,
      `${walk}, ${jab}, passed ${passed}`);
    check('[tutorial] phone: no console error', p.errors.length === 0, p.errors.join(' | '));
    await phone.close();
  } finally {
    await close();
  }
}

// Plays the current versus match to its end at once (the referee's clock
// run out), so that the results screen shows.
const finishMatch = (page) => page.evaluate(() => {
  const k = window.knockabout;
  let s = k.state();
  for (let i = 0; i < 400 && s.match.phase !== 'match_over'; i++) s = k.run(50);
  return s;
});

// Stages and replay links: the title's stage select reaches the core and
// the replay; the results screen copies a link on the page's own address
// that a fresh page watches to the same hash; a replay too long for a link
// says so and offers Save replay (which downloads); a bad link leaves a
// message, the title screen and the saved scripts as they were, and a
// fighter's HTML name in a link stays text.
async function runReplays(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const context = await browser.newContext({ viewport: SIZES.desktop, acceptDownloads: true });
    const { page, errors } = await open(context, `${url}?renderer=cpu`);
    const offered = await page.$$eval('#stage option', (os) => os.map((o) => o.textContent));
    await page.selectOption('#stage', 'slope');
    await page.click('[data-mode="versus"]');
    const onSlope = (await state(page)).stage;
    check('[replays] the title offers the core\'s stages and the one picked is played', JSON.stringify(offered) === JSON.stringify(stage_names())
      && onSlope === 'slope', `${offered.join(', ')}; playing ${onSlope}`);

    await landHit(page);
    const end = await finishMatch(page);
    const results = await becomes(page, () => window.knockabout.stats().screen === 'results');
    await page.screenshot({ path: shotPath('results-desktop') });
    await page.click('#replay-share');
    await becomes(page, () => !document.getElementById('replay-link').hidden);
    const link = await page.inputValue('#replay-link');
    const note = await page.locator('#replay-link-note').textContent();
    const recorded = JSON.parse(await page.evaluate(() => window.knockabout.replay()));
    await page.screenshot({ path: shotPath('results-link') });
    check('[replays] the results screen copies a replay link on the page\'s own address', results && end.match.phase === 'match_over'
      && link.startsWith(`${url}#r=1.`) && note.startsWith(`${link.length} characters`) && recorded.stage === 'slope',
      `${link.slice(0, 90)}… (${note}), stage ${recorded.stage}`);

    const fresh = await open(context, link);
    const watching = await fresh.page.evaluate(() => window.knockabout.state());
    const last = await fresh.page.evaluate((ticks) => {
      const k = window.knockabout;
      k.run(ticks - k.state().tick);
      return { tick: k.state().tick, hash: k.hash() };
    }, recorded.ticks);
    check('[replays] a fresh page opened on the link watches it, on its stage, to the same hash', watching.watching !== null
      && watching.stage === 'slope' && last.hash === recorded.hash && last.tick === recorded.ticks,
      `${last.hash} vs ${recorded.hash} at ${last.tick} of ${recorded.ticks} ticks, stage ${watching.stage}`);
    check('[replays] no console error watching the link', fresh.errors.length === 0, fresh.errors.join(' | '));
    await fresh.page.close();

    // Buttons mashed at random for 90 s: a replay far over 8000 characters.
    await page.evaluate(() => {
      const k = window.knockabout;
      k.start('versus');
      let x = 12345;
      const next = () => { x = (x * 1103515245 + 12345) >>> 0; return (x >>> 8) & 0x1ff; };
      for (let i = 0; i < 9000; i++) k.run(1, next(), next());
    });
    await finishMatch(page);
    await becomes(page, () => window.knockabout.stats().screen === 'results');
    await page.click('#replay-share');
    const long = await page.locator('#replay-link-note').textContent();
    const suggested = await page.locator('#replay-save').evaluate((b) => b.classList.contains('suggest') && document.activeElement === b);
    const noBox = await page.locator('#replay-link').isHidden();
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 5_000 }), page.click('#replay-save')]);
    const saved = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
    await page.screenshot({ path: shotPath('results-too-long') });
    check('[replays] a replay too long for a link says so and offers Save replay, which saves it', /over 8000/.test(long)
      && suggested && noBox && saved.ticks >= 9000 && download.suggestedFilename() === 'knockabout-versus-replay.json',
      `"${long}", Save replay suggested ${suggested}, saved ${saved.ticks} ticks as ${download.suggestedFilename()}`);
    check('[replays] no console error', errors.length === 0, errors.join(' | '));

    // A fighter named in HTML, in a replay link.
    await page.evaluate(() => window.knockabout.start('training'));
    await page.keyboard.press('KeyO');
    await page.fill('#script-text', 'name = "<img src=x onerror=alert(1)>"\n');
    await page.click('#script-apply');
    await page.keyboard.press('KeyO');
    await page.evaluate(() => { window.knockabout.start('versus'); window.knockabout.run(150); });
    const htmlLink = await page.evaluate(() => window.knockabout.replayLink());
    await page.evaluate(() => localStorage.setItem('knockabout.scripts', JSON.stringify({ mine: 'name = "Mine"\n' })));
    const before = await page.evaluate(() => localStorage.getItem('knockabout.scripts'));
    await page.close();

    const good = htmlLink.slice(3);
    const hostile = {
      'garbage': 'garbage',
      'an unknown version': `9.${good.slice(2)}`,
      'a truncated link': good.slice(0, -12),
      'an oversized link': `1.${'A'.repeat(9000)}`,
      'not a replay': `1.${zlib.deflateRawSync(Buffer.from('{"format":2,"mode":"cpu"}')).toString('base64url')}`,
      'an HTML name': good,
    };
    for (const [what, value] of Object.entries(hostile)) {
      const tab = await context.newPage();
      const tabErrors = watchErrors(tab);
      let dialogs = 0;
      tab.on('dialog', (d) => { dialogs += 1; d.dismiss(); });
      await tab.goto(`${url}?renderer=cpu#r=${value}`);
      await tab.waitForFunction(() => window.knockabout?.stats().firstFrameMs != null, null, { timeout: 30_000 });
      await tab.waitForTimeout(300);
      const s = await tab.evaluate(() => ({ ...window.knockabout.state(), screen: window.knockabout.stats().screen }));
      const text = await tab.locator('#notice').isVisible() ? await tab.locator('#notice-text').textContent() : '';
      const kept = (await tab.evaluate(() => localStorage.getItem('knockabout.scripts'))) === before;
      const clean = dialogs === 0 && (await tab.locator('img').count()) === 0 && !(await tab.locator('#banner').isVisible());
      if (what === 'an HTML name') {
        const label = await tab.locator('.p1 .label').textContent();
        check('[replays] a link with an HTML fighter name plays, the name as text', s.watching !== null && s.screen === 'match'
          && label.endsWith('<img src=x onerror=alert(1)>') && clean && kept && !text, label);
      } else {
        check(`[replays] ${what}: a message, the title screen, saved scripts intact`, text.startsWith('The replay in this link cannot be played: ')
          && s.screen === 'title' && s.watching === null && kept && clean && tabErrors.length === 0, text.split('\n')[0].slice(0, 150));
      }
      await tab.close();
    }
  } finally {
    await close();
  }
}

// The editor's target-pose ghost (scene.rs: GHOST, white at alpha 110) as
// the Canvas 2D renderer blends it over the sky, player 1's lit and shaded
// links and the ground.
const GHOST_OVER = [[228, 241, 249], [232, 149, 145], [205, 141, 137], [190, 180, 163]];

// Ghost-coloured pixels inside `rect` (CSS px, the canvas) below its top
// 15 % (the HUD) in each screenshot, and between each shot and the first
// how many pixels are ghost in one and not the other, the two laid over
// each other where they match best (shifted up to 12 px either way: the
// body sways, and the ghost with it).
async function ghostPixels(page, shots, rect) {
  return page.evaluate(async ({ shots, colors, rect }) => {
    const masks = [];
    let w = 0;
    for (const b64 of shots) {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = new OffscreenCanvas(img.width, img.height);
      const ctx = c.getContext('2d');
      ctx.drawImage(img, 0, 0);
      const s = img.width / window.innerWidth;
      const [x0, y0] = [Math.round(rect.x * s), Math.round((rect.y + rect.height * 0.15) * s)];
      w = Math.round(rect.width * s);
      const { data } = ctx.getImageData(x0, y0, w, Math.round(rect.height * 0.85 * s));
      const mask = new Uint8Array(data.length / 4);
      for (let i = 0; i < mask.length; i++) {
        const [r, g, b] = [data[4 * i], data[4 * i + 1], data[4 * i + 2]];
        mask[i] = colors.some(([cr, cg, cb]) => Math.abs(r - cr) + Math.abs(g - cg) + Math.abs(b - cb) <= 9) ? 1 : 0;
      }
      masks.push(mask);
    }
    const R = 12;
    const h = masks[0].length / w;
    const changed = (a, b) => {
      // Only the rows and columns either mask has ghost in (and R around).
      let [x0, x1, y0, y1] = [w, 0, h, 0];
      for (let i = 0; i < a.length; i++) {
        if (!a[i] && !b[i]) continue;
        const [x, y] = [i % w, Math.floor(i / w)];
        [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x), Math.min(y0, y), Math.max(y1, y)];
      }
      if (x1 < x0) return 0;
      [x0, x1, y0, y1] = [Math.max(R, x0 - R), Math.min(w - R - 1, x1 + R), Math.max(R, y0 - R), Math.min(h - R - 1, y1 + R)];
      let best = Infinity;
      for (let dy = -R; dy <= R; dy++) {
        for (let dx = -R; dx <= R; dx++) {
          let n = 0;
          for (let y = y0; y <= y1; y++) {
            for (let x = x0; x <= x1; x++) n += a[y * w + x] !== b[(y + dy) * w + x + dx] ? 1 : 0;
          }
          best = Math.min(best, n);
        }
      }
      return best;
    };
    return { counts: masks.map((m) => m.reduce((n, v) => n + v, 0)), changed: masks.map((m) => changed(masks[0], m)) };
  }, { shots: shots.map((b) => b.toString('base64')), colors: GHOST_OVER, rect });
}

// The fighters' editor in training, on the CPU renderer: edits reach the
// live fighter without a restart (a slider moved by arrow keys, a number
// typed), and a later restart keeps them; Do it plays any action; a pose
// field shows that fighter's target pose as a ghost that follows the edited
// angle; the panel sits beside the arena on a desktop and under it on a
// phone, the fighters in view; every control has a name and Tab reaches
// each.
async function runEditor(url) {
  const { browser, close } = await launch({ flags: [] });
  try {
    const ctx = await browser.newContext({ viewport: SIZES.desktop });
    const { page, errors } = await open(ctx, `${url}?mode=training&renderer=cpu`);
    await page.keyboard.press('KeyO');
    await page.click('#numbers summary');
    await page.fill('#number-filter', 'joints.knee_l.kp');
    const live = await page.locator('#script-live').textContent();
    const slider = page.locator('[id="n-joints.knee_l.kp"]');
    const s0 = await state(page);
    await slider.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    const moved = Number(await slider.inputValue());
    const t0 = Date.now();
    const changed = await becomes(page, (def) => window.knockabout.state().fighters[0].def !== def, s0.fighters[0].def, 500);
    const took = Date.now() - t0;
    const s1 = await state(page);
    const text = await page.inputValue('#script-text');
    check('[editor] in training a slider moved by arrow keys reaches the fighter within 0.5 s, no restart', live.startsWith('Live')
      && changed && s1.tick > s0.tick && s1.fighters[1].def === s0.fighters[1].def && moved > 1000 && text.includes(`kp = ${moved},`),
      `"${live}", def ${s0.fighters[0].def} → ${s1.fighters[0].def} in ${took} ms, tick ${s0.tick} → ${s1.tick}, slider ${moved}`);

    await page.fill('#number-filter', 'body.torso.mass');
    const mass = page.locator('#number-list input[type=number]').first();
    await mass.fill('25');
    await mass.dispatchEvent('change');
    const heavier = await becomes(page, (def) => window.knockabout.state().fighters[0].def !== def, s1.fighters[0].def, 500);
    const s2 = await state(page);
    await page.waitForTimeout(2_000);
    const s3 = await state(page);
    check('[editor] a torso mass typed in reaches the fighter, which keeps its place and stands', heavier && s2.tick > s1.tick
      && Math.abs(s2.fighters[0].com[0] - s1.fighters[0].com[0]) < 0.05 && !s3.fighters[0].fallen && s3.tick > s2.tick,
      `def ${s1.fighters[0].def} → ${s2.fighters[0].def}, x ${s1.fighters[0].com[0].toFixed(3)} → ${s2.fighters[0].com[0].toFixed(3)}`);
    const noReplay = await page.evaluate(() => { try { window.knockabout.replay(); return false; } catch { return true; } });
    await page.evaluate(() => window.knockabout.start('training'));
    const restarted = await state(page);
    check('[editor] the session is no longer recorded; a restart keeps the live fighter', noReplay
      && restarted.tick < s3.tick && restarted.fighters[0].def === s3.fighters[0].def, `def after restart ${restarted.fighters[0].def}`);

    // Do it: any of the core's twelve actions, now.
    const offered = await page.$$eval('#script-action option', (os) => os.map((o) => o.textContent));
    await page.waitForTimeout(500);
    await page.selectOption('#script-action', 'kick');
    await page.click('#script-act');
    const kicks = await becomes(page, () => window.knockabout.state().fighters[0].action === 'kick', null, 1_000);
    check('[editor] the action select offers the core\'s twelve and Do it kicks', kicks && offered.length === 12
      && JSON.stringify(offered) === JSON.stringify(action_names()), offered.join(' '));
    await becomes(page, () => window.knockabout.state().fighters[0].action === 'stand', null, 2_000);

    // The pose ghost: none before; a protect field focused holds protect
    // and draws player 1's target pose; a new shoulder angle moves it.
    const arena = (await rectsOf(page, '#view'))[0];
    await page.fill('#number-filter', 'poses.protect.shoulder_l');
    await page.waitForTimeout(300);
    const bare = await page.screenshot();
    await page.locator('[id="n-poses.protect.shoulder_l"]').focus();
    const held = await becomes(page, () => {
      const s = window.knockabout.state();
      return s.ghost === 0 && s.fighters[0].action === 'protect';
    });
    await page.waitForTimeout(600);
    const ghost = await page.screenshot({ path: shotPath('editor-ghost') });
    // Paused (its screen out of sight), each angle is set live, which
    // rebuilds the fighter, then 0.8 s is ticked: a pose set twice gives the
    // same picture, another angle another ghost.
    await page.evaluate(() => document.getElementById('pause-button').click());
    await page.evaluate(() => { document.getElementById('pause').style.visibility = 'hidden'; });
    const angle = page.locator('#number-list input[type=number]').first();
    const base = Number(await angle.inputValue());
    const at = async (deg, name) => {
      const was = (await state(page)).fighters[0].def;
      await angle.fill(String(deg));
      await angle.dispatchEvent('change');
      await becomes(page, (def) => window.knockabout.state().fighters[0].def !== def, was, 1_000);
      const s = await page.evaluate(() => window.knockabout.run(80));
      await page.waitForTimeout(200);
      return { s, shot: await page.screenshot(name ? { path: shotPath(name) } : {}) };
    };
    const first = await at(base + 1);
    const bent = await at(base + 61, 'editor-ghost-bent');
    const again = await at(base + 1);
    await page.evaluate(() => { document.getElementById('pause').style.visibility = ''; document.getElementById('resume').click(); });
    const g = await ghostPixels(page, [first.shot, bare, ghost, bent.shot, again.shot], arena);
    // Player 1's ghost alone: none over player 2 (blue), no contacts or joint wedges.
    const overlay = [CONTACT_COLOR, LIMIT_COLOR, [145, 180, 231]];
    const [contacts, wedges, blueGhost] = (await analyse(page, ghost, overlay)).counts;
    const overBlue = blueGhost - (await analyse(page, bare, overlay)).counts[2];
    const [, , , bentBy, back] = g.changed;
    const defs = [first, bent, again].map((x) => x.s.fighters[0].def);
    check('[editor] a pose field focused holds the pose and shows its ghost, which follows the edited angle', held
      && g.counts[1] < 100 && g.counts[2] > 1500 && g.counts[0] > 1500 && bentBy > 1000 && back < bentBy / 5
      && defs[0] === defs[2] && defs[0] !== defs[1] && bent.s.fighters[0].action === 'protect' && contacts < 20 && wedges < 50 && overBlue < 100,
      `ghost pixels: ${g.counts[1]} before, ${g.counts[2]} focused; from ${base + 1}° to ${base + 61}° ${bentBy} change, back to `
      + `${base + 1}° ${back}; over player 2 ${overBlue}, contact ${contacts}, joint-limit ${wedges}`);
    await page.focus('#number-filter');
    const gone = await becomes(page, () => window.knockabout.state().ghost === null);
    check('[editor] leaving the pose fields hides the ghost', gone);

    // Layout: beside the arena on a desktop.
    const desk = await layout(page);
    await page.screenshot({ path: shotPath('editor-desktop') });
    check('[editor] 1280×720: the panel beside the arena, the fighters in view', desk.canvas.x + desk.canvas.width <= desk.panel.x + 1
      && desk.canvas.width > 600 && desk.px.total > 2000 && desk.px.inside === 0, JSON.stringify(desk));

    // Every control in the panel has an accessible name (Chromium's own),
    // and Tab from the first reaches each of them in turn.
    await page.fill('#number-filter', 'knee_l');
    const names = await controlNames(page);
    const unnamed = names.filter((c) => !c.name.trim());
    check('[editor] every input, select, textarea and button in the panel has an accessible name', names.length > 25 && unnamed.length === 0,
      `${names.length} controls; unnamed: ${unnamed.map((c) => c.what).join(', ')}`);
    const order = await page.evaluate(() => {
      const all = [...document.querySelectorAll('#fighters :is(input, select, textarea, button, summary)')].filter((e) => e.checkVisibility());
      all.forEach((e, i) => { e.dataset.tabCheck = String(i); });
      all[0].focus();
      return all.length;
    });
    const reached = new Set(['0']);
    for (let i = 0; i < order + 5; i++) {
      await page.keyboard.press('Tab');
      const at = await page.evaluate(() => document.activeElement?.dataset?.tabCheck ?? null);
      if (at === null) break;
      reached.add(at);
    }
    check('[editor] Tab reaches every control in the panel', reached.size === order, `${reached.size} of ${order}`);
    check('[editor] no console error', errors.length === 0, errors.join(' | '));
    await ctx.close();

    // A phone held upright: the arena above, the panel under it, both usable.
    const phone = await browser.newContext({ viewport: SIZES.portrait, ...PHONE });
    const p = await open(phone, `${url}?mode=training&renderer=cpu`);
    await p.page.click('#fighters-button');
    await p.page.waitForTimeout(500);
    const fold = await layout(p.page);
    const hud = await rectsOf(p.page, '#hud .side, #hud nav');
    const inArena = hud.every((r) => r.y + r.height <= fold.canvas.y + fold.canvas.height);
    await p.page.screenshot({ path: shotPath('editor-portrait') });
    check('[editor] 390×844: the arena shrinks above the panel, the fighters whole in it, the HUD on it',
      fold.canvas.y + fold.canvas.height <= fold.panel.y + 1
      && fold.canvas.height > 300 && fold.panel.y + fold.panel.height <= 844 + 1 && fold.px.total > 1000 && fold.px.inside === 0
      && fold.px.lowest < fold.panel.y && inArena && !(await p.page.locator('#touch').isVisible()), JSON.stringify(fold));
    await p.page.selectOption('#script-action', 'crouch');
    await p.page.click('#script-act');
    const crouches = await becomes(p.page, () => window.knockabout.state().fighters[0].action === 'crouch');
    await p.page.click('#fighters-close');
    const whole = (await rectsOf(p.page, '#view'))[0];
    check('[editor] 390×844: the panel\'s Do it works; closed, the arena fills the screen again', crouches
      && whole.height === 844 && (await p.page.locator('#touch').isVisible()), JSON.stringify(whole));
    check('[editor] phone: no console error', p.errors.length === 0, p.errors.join(' | '));
    await phone.close();
  } finally {
    await close();
  }
}

// The canvas's and the open panel's rects, and the fighters' pixels with
// the panel hidden: how many, how many where the panel is, how low.
async function layout(page) {
  const canvas = (await rectsOf(page, '#view'))[0];
  const panel = (await rectsOf(page, '#fighters'))[0];
  await page.evaluate(() => { document.getElementById('fighters').style.visibility = 'hidden'; });
  const bare = await page.screenshot();
  await page.evaluate(() => { document.getElementById('fighters').style.visibility = ''; });
  return { canvas, panel, px: await fighterPixels(page, bare, [panel]) };
}

// Each visible control in the fighters' panel with its accessible name as
// Chromium computes it (the DevTools protocol's accessibility tree).
async function controlNames(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Accessibility.enable');
  const { root } = await cdp.send('DOM.getDocument', { depth: 0 });
  const { nodeIds } = await cdp.send('DOM.querySelectorAll', { nodeId: root.nodeId,
    selector: '#fighters input, #fighters select, #fighters textarea, #fighters button' });
  const out = [];
  for (const nodeId of nodeIds) {
    const { node } = await cdp.send('DOM.describeNode', { nodeId });
    const { nodes } = await cdp.send('Accessibility.getPartialAXTree', { nodeId, fetchRelatives: false });
    const ax = nodes[0];
    if (ax.ignored) continue;
    const id = node.attributes[node.attributes.indexOf('id') + 1];
    out.push({ what: `${node.localName}${node.attributes.includes('id') ? `#${id}` : ''} (${ax.role?.value})`, name: ax.name?.value ?? '' });
  }
  await cdp.detach();
  return out;
}

function pageWeight() {
  // Everything dist/ holds: what a host serves.
  const files = fs.readdirSync(dist, { recursive: true }).filter((f) => fs.statSync(path.join(dist, f)).isFile()).sort();
  const sizes = files.map((f) => {
    const bytes = fs.readFileSync(path.join(dist, f));
    return { file: f, bytes: bytes.length, gzipped: zlib.gzipSync(bytes).length };
  });
  const total = (key) => sizes.reduce((sum, s) => sum + s[key], 0);
  return { files: sizes, bytes: total('bytes'), gzipped: total('gzipped') };
}

async function main() {
  fs.mkdirSync(path.join(root, 'out/browser'), { recursive: true });
  initSync({ module: fs.readFileSync(path.join(dist, 'pkg/knockabout_bg.wasm')) });
  const figures = { date: new Date().toISOString().slice(0, 10), chromium: '', pageWeight: pageWeight(), renderers: {} };
  const { server, url } = await serve();
  try {
    for (const mode of MODES.filter((m) => want(m.name))) {
      try {
        await runMode(mode, url, figures);
      } catch (e) {
        check(`[${mode.name}] ran`, false, e.message.split('\n')[0]);
      }
    }
    if (!figuresOnly) {
      const parts = { input: runInput, links: runLinks, fight: runFight, touch: runTouch, feel: runFeel, hud: runHud, ko: runKoReplay,
        watch: runWatch, tutorial: runTutorial, replays: runReplays, editor: runEditor };
      for (const [name, run] of Object.entries(parts).filter(([name]) => want(name))) {
        await run(url).catch((e) => check(`[${name}] ran`, false, e.message.split('\n')[0]));
      }
    }
  } finally {
    server.kill();
  }
  fs.writeFileSync(path.join(root, 'out/browser/figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  const w = figures.pageWeight;
  // The pose-scripts issue's budget for everything a host serves.
  check('page weight under 800 KB gzipped', w.gzipped <= 800_000, `${w.gzipped} bytes`);
  console.log(`\npage weight: ${(w.bytes / 1024).toFixed(0)} KiB, ${(w.gzipped / 1024).toFixed(0)} KiB gzipped (wasm + JS + HTML + CSS)`);
  console.log('renderer  first frame  frames/s  sim ms/frame  draw ms/frame  tick µs  bare step µs');
  for (const [name, r] of Object.entries(figures.renderers)) {
    console.log(`${name.padEnd(9)} ${`${r.firstFrameMs} ms`.padStart(11)} ${String(r.framesPerSecond).padStart(9)} ${String(r.simMsPerFrame).padStart(13)} ${String(r.drawMsPerFrame).padStart(14)}`
      + ` ${r.tickUs.toFixed(1).padStart(8)} ${r.stepUs.toFixed(1).padStart(13)} (${(r.tickUs / r.stepUs).toFixed(2)}x)`);
  }
  console.log(`screenshots: out/browser/*.png\n${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main();
