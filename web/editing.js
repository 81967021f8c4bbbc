// The script editor's parts that need neither the page nor the wasm core
// (so node can test them): which key pose a number is an angle of, and the
// debounce that turns a run of slider moves into one live change.

// The key pose that a number's dotted key is an angle of
// (`poses.jab.elbow_l` → `jab`), or null for any other number.
export function poseOf(key) {
  const m = /^poses\.([a-z_]+)\.[a-z_]+$/.exec(key);
  return m ? m[1] : null;
}

// Runs the last function handed to `later` once `ms` pass without another;
// `flush` runs it at once, `cancel` drops it. `timers` is for tests.
export class Debounce {
  constructor(ms, timers = globalThis) {
    this.ms = ms;
    this.timers = timers;
    this.timer = null;
    this.fn = null;
  }

  later(fn) {
    this.cancel();
    this.fn = fn;
    this.timer = this.timers.setTimeout(() => this.flush(), this.ms);
  }

  flush() {
    const fn = this.fn;
    this.cancel();
    fn?.();
  }

  cancel() {
    if (this.timer !== null) this.timers.clearTimeout(this.timer);
    this.timer = null;
    this.fn = null;
  }

  get pending() {
    return this.fn !== null;
  }
}
