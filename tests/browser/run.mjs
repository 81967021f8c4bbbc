// The page in headless Chromium (Debian's /usr/bin/chromium through
// playwright-core), once per renderer: WebGPU and WebGL2 on SwiftShader, and
// the Canvas 2D fallback forced by ?renderer=cpu. For each: the page loads
// with no console error, reports the expected renderer, draws both fighters'
// colours and their health bars, P1's jab key changes P1's action, about 100
// ticks pass per second, the debug overlay and the kinematic toggle work.
// Then, once (renderer-independent): losing focus or the tab pauses, stops
// the ticks and lets go of held keys; touch buttons on a touch screen; a
// gamepad; the CPU opponent moves. Screenshots and figures (page weight,
// time to first frame, per-frame costs) go to out/browser/, figures also to
// stdout. With --figures the per-frame costs are averaged over a longer run.
// Prints "N passed, M failed"; exits 1 on any failure. Needs `make build`.
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { initSync, script_link } from '../../pkg/knockabout.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const figuresOnly = process.argv.includes('--figures');
const MEASURE_MS = figuresOnly ? 10_000 : 3_000;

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
  initSync({ module: fs.readFileSync(path.join(dist, 'pkg/knockabout_bg.wasm')) });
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

    // Sliders and number fields: set a gain, see it in the script and the
    // fighter, undo and redo it.
    const edit = await open(context, `${url}?mode=training&renderer=cpu`);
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
  const figures = { date: new Date().toISOString().slice(0, 10), chromium: '', pageWeight: pageWeight(), renderers: {} };
  const { server, url } = await serve();
  try {
    for (const mode of MODES) {
      try {
        await runMode(mode, url, figures);
      } catch (e) {
        check(`[${mode.name}] ran`, false, e.message.split('\n')[0]);
      }
    }
    if (!figuresOnly) {
      await runInput(url).catch((e) => check('[input] ran', false, e.message.split('\n')[0]));
      await runLinks(url).catch((e) => check('[links] ran', false, e.message.split('\n')[0]));
      await runFight(url).catch((e) => check('[fight] ran', false, e.message.split('\n')[0]));
    }
  } finally {
    server.kill();
  }
  fs.writeFileSync(path.join(root, 'out/browser/figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  const w = figures.pageWeight;
  console.log(`\npage weight: ${(w.bytes / 1024).toFixed(0)} KiB, ${(w.gzipped / 1024).toFixed(0)} KiB gzipped (wasm + JS + HTML + CSS)`);
  console.log('renderer  first frame  frames/s  sim ms/frame  draw ms/frame');
  for (const [name, r] of Object.entries(figures.renderers)) {
    console.log(`${name.padEnd(9)} ${`${r.firstFrameMs} ms`.padStart(11)} ${String(r.framesPerSecond).padStart(9)} ${String(r.simMsPerFrame).padStart(13)} ${String(r.drawMsPerFrame).padStart(14)}`);
  }
  console.log(`screenshots: out/browser/*.png\n${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main();
