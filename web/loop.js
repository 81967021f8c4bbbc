// The fixed timestep (Fiedler, "Fix Your Timestep"): frame time accumulates
// and is spent in whole 10 ms ticks, so the game runs 100 ticks per second of
// real time at any display rate; what is left over gives the interpolation
// alpha. The backlog is clamped so that a stall drops time instead of
// spiralling, and a pause forgets the time spent paused.
// The tick's length is the core's (`tick_hz` in the wasm module): the page
// passes it in.
// For watching replays, a rate (¼: slow motion) scales the time fed in, and
// a hold runs no ticks but those asked for one at a time (`stepOnce`).
export const MAX_BACKLOG_MS = 250;

export class FixedStep {
  constructor(tickMs, maxBacklogMs = MAX_BACKLOG_MS) {
    if (!(tickMs > 0)) throw new RangeError(`FixedStep: tick length ${tickMs} ms`);
    this.tickMs = tickMs;
    this.maxBacklogMs = maxBacklogMs;
    this.backlog = 0;
    this.last = null;
    this.rate = 1;
    this.held = false;
    // Single ticks asked for (`stepOnce`) and not yet run.
    this.steps = 0;
  }

  // Feeds the frame's timestamp (ms); returns how many ticks to run now.
  advance(now) {
    if (this.last !== null && !this.held) {
      this.backlog = Math.min(this.backlog + Math.max(0, now - this.last) * this.rate, this.maxBacklogMs);
    }
    this.last = now;
    const ticks = Math.floor(this.backlog / this.tickMs);
    this.backlog -= ticks * this.tickMs;
    const steps = this.steps;
    this.steps = 0;
    return ticks + steps;
  }

  // How far (0 ≤ alpha < 1) the present lies past the last tick; while held,
  // 1: the last tick itself, so a step shows exactly the tick it ran.
  get alpha() {
    return this.held ? 1 : this.backlog / this.tickMs;
  }

  // The next `advance` starts counting afresh.
  pause() {
    this.last = null;
  }

  // Game time per real time: 1, or 0.25 for slow motion.
  setRate(rate) {
    if (!(rate > 0)) throw new RangeError(`FixedStep: rate ${rate}`);
    this.rate = rate;
  }

  // Holds (no time passes, only `stepOnce` ticks run) or lets go; time spent
  // held is forgotten.
  hold(on) {
    this.held = on;
    this.last = null;
  }

  // One more tick at the next `advance`, held or not.
  stepOnce() {
    this.steps += 1;
  }
}
