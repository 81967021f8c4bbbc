// The fixed timestep (Fiedler, "Fix Your Timestep"): frame time accumulates
// and is spent in whole 10 ms ticks, so the game runs 100 ticks per second of
// real time at any display rate; what is left over gives the interpolation
// alpha. The backlog is clamped so that a stall drops time instead of
// spiralling, and a pause forgets the time spent paused.
// The tick's length is the core's (`tick_hz` in the wasm module): the page
// passes it in.
export const MAX_BACKLOG_MS = 250;

export class FixedStep {
  constructor(tickMs, maxBacklogMs = MAX_BACKLOG_MS) {
    if (!(tickMs > 0)) throw new RangeError(`FixedStep: tick length ${tickMs} ms`);
    this.tickMs = tickMs;
    this.maxBacklogMs = maxBacklogMs;
    this.backlog = 0;
    this.last = null;
  }

  // Feeds the frame's timestamp (ms); returns how many ticks to run now.
  advance(now) {
    if (this.last !== null) {
      this.backlog = Math.min(this.backlog + Math.max(0, now - this.last), this.maxBacklogMs);
    }
    this.last = now;
    const ticks = Math.floor(this.backlog / this.tickMs);
    this.backlog -= ticks * this.tickMs;
    return ticks;
  }

  // How far (0 ≤ alpha < 1) the present lies past the last tick.
  get alpha() {
    return this.backlog / this.tickMs;
  }

  // The next `advance` starts counting afresh.
  pause() {
    this.last = null;
  }
}
