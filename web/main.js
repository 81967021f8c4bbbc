// The page: loads the wasm core, steps it at a fixed 100 Hz inside
// requestAnimationFrame, and draws the fighters' capsules on a 2D canvas.
import init, { Sandbox } from '../pkg/knockabout.js';

const DT_MS = 10;            // one simulation tick
const MAX_BACKLOG_MS = 250;  // a long stall drops time instead of spiralling
const COLORS = ['#d6453d', '#3d7bd6'];

const canvas = document.getElementById('view');
const ctx = canvas.getContext('2d');
const banner = document.getElementById('banner');

function fail(message) {
  banner.textContent = `Knockabout could not start: ${message}`;
  banner.hidden = false;
}

const scenario = JSON.stringify({
  seconds: 600,
  terrain: { kind: 'flat' },
  fighters: [{ x: -0.8, facing: 1 }, { x: 0.8, facing: -1 }],
});

function resize() {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(canvas.clientWidth * dpr);
  canvas.height = Math.round(canvas.clientHeight * dpr);
}

function draw(sandbox, ground) {
  const { width, height } = canvas;
  const scale = height / 2.6; // pixels per metre: 2.6 m of height in view
  const toScreen = (x, y) => [width / 2 + x * scale, height * 0.85 - y * scale];
  ctx.fillStyle = '#cfe3f1';
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = '#6b8f4e';
  ctx.beginPath();
  ctx.moveTo(...toScreen(ground[0], -10));
  for (let i = 0; i < ground.length; i += 2) ctx.lineTo(...toScreen(ground[i], ground[i + 1]));
  ctx.lineTo(...toScreen(ground[ground.length - 2], -10));
  ctx.fill();

  const bodies = sandbox.bodies();
  ctx.lineCap = 'round';
  for (let i = 0; i < bodies.length; i += 7) {
    const [fighter, kind, x, y, angle, a, b] = bodies.subarray(i, i + 7);
    ctx.fillStyle = ctx.strokeStyle = COLORS[fighter] ?? '#888';
    if (kind === 0) {
      const [cx, cy] = toScreen(x, y);
      ctx.beginPath();
      ctx.arc(cx, cy, a * scale, 0, 2 * Math.PI);
      ctx.fill();
    } else if (kind === 1) {
      const dx = Math.cos(angle) * a, dy = Math.sin(angle) * a;
      ctx.lineWidth = 2 * b * scale;
      ctx.beginPath();
      ctx.moveTo(...toScreen(x - dx, y - dy));
      ctx.lineTo(...toScreen(x + dx, y + dy));
      ctx.stroke();
    }
  }
}

async function start() {
  await init();
  const sandbox = new Sandbox(scenario);
  const ground = sandbox.terrain();
  resize();
  window.addEventListener('resize', resize);
  let last = performance.now();
  let backlog = 0;
  function frame(now) {
    backlog = Math.min(backlog + (now - last), MAX_BACKLOG_MS);
    last = now;
    while (backlog >= DT_MS) {
      sandbox.tick();
      backlog -= DT_MS;
    }
    draw(sandbox, ground);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
  window.knockabout = { state: () => ({ tick: sandbox.steps() }) };
}

start().catch((e) => fail(e?.message ?? String(e)));
