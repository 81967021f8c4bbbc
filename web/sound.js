// Hit, block and knockdown sounds, synthesised with Web Audio (no audio
// files). Sound stays outside the simulation: it only hears the referee's
// events after they happened. The AudioContext is made on the first user
// gesture (browsers start it suspended otherwise); mute is remembered in
// localStorage.

export const MUTE_KEY = 'knockabout.muted';
// The most damage one hit does (Rules::max_damage): a hit's loudness is its share of it.
const MAX_DAMAGE = 25;

// The sounds a batch of the referee's events calls for: `{kind, strength}`,
// strength 0–1 (a hit's by its damage).
export function soundsFor(events) {
  const sounds = [];
  for (const e of events) {
    if (e.kind === 'hit' && e.blocked) sounds.push({ kind: 'block', strength: 0.5 });
    else if (e.kind === 'hit') sounds.push({ kind: 'hit', strength: Math.min(1, 0.25 + (0.75 * e.damage) / MAX_DAMAGE) });
    else if (e.kind === 'knockdown') sounds.push({ kind: 'knockdown', strength: 1 });
  }
  return sounds;
}

// A second of white noise from a fixed seed (a linear congruential
// generator), shared by every burst.
function noiseBuffer(ctx) {
  const buffer = ctx.createBuffer(1, ctx.sampleRate, ctx.sampleRate);
  const data = buffer.getChannelData(0);
  let x = 1;
  for (let i = 0; i < data.length; i++) {
    x = (x * 1664525 + 1013904223) >>> 0;
    data[i] = x / 2 ** 31 - 1;
  }
  return buffer;
}

// A gain that rises to `peak` in 3 ms and decays exponentially to silence over `length` s.
function envelope(ctx, t, peak, length) {
  const g = ctx.createGain();
  g.gain.setValueAtTime(0.0001, t);
  g.gain.exponentialRampToValueAtTime(peak, t + 0.003);
  g.gain.exponentialRampToValueAtTime(0.0001, t + length);
  return g;
}

// Noise through a filter of `type` at `freq` Hz, enveloped, into `out`.
function burst(ctx, out, noise, t, { type, freq, q, peak, length }) {
  const src = ctx.createBufferSource();
  src.buffer = noise;
  const filter = ctx.createBiquadFilter();
  filter.type = type;
  filter.frequency.setValueAtTime(freq, t);
  filter.Q.setValueAtTime(q, t);
  const g = envelope(ctx, t, peak, length);
  src.connect(filter).connect(g).connect(out);
  src.start(t);
  src.stop(t + length + 0.02);
}

// A sine sweeping from `from` to `to` Hz over `length` s, enveloped, into `out`.
function thump(ctx, out, t, { from, to, peak, length }) {
  const osc = ctx.createOscillator();
  osc.type = 'sine';
  osc.frequency.setValueAtTime(from, t);
  osc.frequency.exponentialRampToValueAtTime(to, t + length);
  const g = envelope(ctx, t, peak, length);
  osc.connect(g).connect(out);
  osc.start(t);
  osc.stop(t + length + 0.02);
}

// Each sound's recipe, scaled by its strength.
const VOICES = {
  // A slap: a short band-passed crack and a low thump, both louder with damage.
  hit: (ctx, out, noise, t, s) => {
    burst(ctx, out, noise, t, { type: 'bandpass', freq: 1400 + 1000 * s, q: 1.2, peak: 0.5 * s, length: 0.05 + 0.05 * s });
    thump(ctx, out, t, { from: 150, to: 55, peak: 0.8 * s, length: 0.09 + 0.08 * s });
  },
  // A guard taking it: a dull, short, low-passed click.
  block: (ctx, out, noise, t) => {
    burst(ctx, out, noise, t, { type: 'lowpass', freq: 900, q: 0.7, peak: 0.35, length: 0.035 });
    thump(ctx, out, t, { from: 320, to: 200, peak: 0.15, length: 0.03 });
  },
  // A body hitting the ground: a long low boom and a rumble.
  knockdown: (ctx, out, noise, t) => {
    thump(ctx, out, t, { from: 90, to: 32, peak: 0.9, length: 0.5 });
    burst(ctx, out, noise, t, { type: 'lowpass', freq: 220, q: 0.7, peak: 0.5, length: 0.35 });
  },
};

export class Sound {
  // `storage` keeps the mute setting (localStorage); `makeContext` makes the
  // AudioContext (a test passes a fake).
  constructor(storage = globalThis.localStorage, makeContext = () => new AudioContext()) {
    this.storage = storage;
    this.makeContext = makeContext;
    this.ctx = null;
    this.out = null;
    this.noise = null;
    this.muted = this.read() === '1';
    // Sounds played (scheduled on the context), by kind.
    this.played = { hit: 0, block: 0, knockdown: 0 };
  }

  read() {
    try {
      return this.storage?.getItem(MUTE_KEY) ?? null;
    } catch {
      return null;
    }
  }

  // On a user gesture: makes the context, or resumes it once suspended.
  unlock() {
    try {
      if (!this.ctx) {
        this.ctx = this.makeContext();
        this.out = this.ctx.createGain();
        this.out.gain.value = 0.6;
        this.out.connect(this.ctx.destination);
        this.noise = noiseBuffer(this.ctx);
      }
      if (this.ctx.state === 'suspended') this.ctx.resume()?.catch?.(() => {});
    } catch {
      // No Web Audio here: the game plays silently.
      this.ctx = null;
    }
  }

  // "none" before the first gesture, else the context's state.
  get state() {
    return this.ctx ? this.ctx.state : 'none';
  }

  setMuted(on) {
    this.muted = on;
    try {
      this.storage?.setItem(MUTE_KEY, on ? '1' : '0');
    } catch {
      // Storage refused (private mode): the setting lasts this visit only.
    }
  }

  // Plays what the events call for, unless muted or not yet unlocked;
  // returns how many sounds it played.
  play(events) {
    if (this.muted || !this.ctx || this.ctx.state !== 'running') return 0;
    const sounds = soundsFor(events);
    const t = this.ctx.currentTime + 0.005;
    for (const { kind, strength } of sounds) {
      VOICES[kind](this.ctx, this.out, this.noise, t, strength);
      this.played[kind] += 1;
    }
    return sounds.length;
  }
}
