// A small screen shake on clean hits: the canvas moves a few pixels for
// 150 ms, more for more damage. None under prefers-reduced-motion, or when
// the player turns it off (remembered in localStorage). Page-side only: it
// moves the canvas element, never the simulation or the scene.

export const SHAKE_KEY = 'knockabout.shake';
export const SHAKE_MS = 150;
// The most damage one hit does (Rules::max_damage).
const MAX_DAMAGE = 25;

// Peak offset (px) for a clean hit of `damage`: 2 px up to 6 px at the most damage.
export function amplitude(damage) {
  return 2 + 4 * Math.min(1, Math.max(0, damage) / MAX_DAMAGE);
}

// The offset [x, y] (px) `t` ms into a shake of peak `a`: a wobble of about
// 40 Hz that dies away linearly, [0, 0] once over.
export function offset(a, t) {
  if (!(t >= 0 && t < SHAKE_MS)) return [0, 0];
  const fade = a * (1 - t / SHAKE_MS);
  return [fade * Math.sin(t * 0.26), fade * 0.6 * Math.cos(t * 0.21)];
}

export class Shake {
  // `target()` is the element to move (the canvas, which the core may have
  // replaced); `reduced` a MediaQueryList for reduced motion.
  constructor(target, storage = globalThis.localStorage, reduced = globalThis.matchMedia?.('(prefers-reduced-motion: reduce)')) {
    this.target = target;
    this.storage = storage;
    this.reduced = reduced;
    this.on = this.read() !== 'off';
    this.start = null;
    this.peak = 0;
    // Shakes started, and the largest offset (px) applied, for tests.
    this.count = 0;
    this.maxPx = 0;
  }

  read() {
    try {
      return this.storage?.getItem(SHAKE_KEY) ?? null;
    } catch {
      return null;
    }
  }

  // Whether a hit shakes: the setting is on and reduced motion is not asked for.
  get active() {
    return this.on && !this.reduced?.matches;
  }

  set(on) {
    this.on = on;
    try {
      this.storage?.setItem(SHAKE_KEY, on ? 'on' : 'off');
    } catch {
      // Storage refused: the setting lasts this visit only.
    }
    if (!on) this.stop();
  }

  // The referee's events of a frame: a clean hit starts a shake (the
  // strongest hit of the frame sets its size).
  events(events, now) {
    if (!this.active) return;
    const clean = events.filter((e) => e.kind === 'hit' && !e.blocked);
    if (!clean.length) return;
    this.peak = amplitude(Math.max(...clean.map((e) => e.damage)));
    this.start = now;
    this.count += 1;
  }

  // Moves the target for the frame at `now` (ms).
  frame(now) {
    if (this.start === null) return;
    const [x, y] = this.active ? offset(this.peak, now - this.start) : [0, 0];
    if (x === 0 && y === 0) return this.stop();
    this.maxPx = Math.max(this.maxPx, Math.hypot(x, y));
    this.target().style.transform = `translate(${x.toFixed(2)}px, ${y.toFixed(2)}px)`;
  }

  stop() {
    this.start = null;
    const el = this.target();
    if (el) el.style.transform = '';
  }
}
