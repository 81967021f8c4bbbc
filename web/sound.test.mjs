import test from 'node:test';
import assert from 'node:assert/strict';
import { MUTE_KEY, Sound, soundsFor } from './sound.js';

// A stand-in for AudioContext that records the nodes made and started.
function fakeContext(state = 'running') {
  const log = { made: [], started: [], resumed: 0, peaks: [] };
  const param = () => ({
    value: 0,
    setValueAtTime() {},
    exponentialRampToValueAtTime(v) { log.peaks.push(v); },
  });
  const node = (kind) => {
    log.made.push(kind);
    return {
      kind, gain: param(), frequency: param(), Q: param(),
      connect: (to) => to, start: () => log.started.push(kind), stop() {},
    };
  };
  const ctx = {
    state, currentTime: 1, sampleRate: 8000, destination: {},
    createGain: () => node('gain'),
    createOscillator: () => node('oscillator'),
    createBufferSource: () => node('noise'),
    createBiquadFilter: () => node('filter'),
    createBuffer: (ch, length) => ({ getChannelData: () => new Float32Array(length) }),
    resume() { log.resumed += 1; ctx.state = 'running'; return Promise.resolve(); },
  };
  return { ctx, log };
}

function memoryStorage(values = {}) {
  return { getItem: (k) => values[k] ?? null, setItem: (k, v) => { values[k] = String(v); }, values };
}

const HIT = { kind: 'hit', attacker: 0, defender: 1, damage: 10, blocked: false, region: 'head' };

test('each event kind calls for its sound; a hit louder with its damage', () => {
  const sounds = soundsFor([HIT, { ...HIT, blocked: true }, { kind: 'knockdown', fighter: 1 },
    { kind: 'round_end', round: 1, winner: 0, how: 'ko' }, { kind: 'match_end', winner: 0 }]);
  assert.deepEqual(sounds.map((s) => s.kind), ['hit', 'block', 'knockdown']);
  const [soft, hard, max] = [2, 20, 40].map((damage) => soundsFor([{ ...HIT, damage }])[0].strength);
  assert.ok(soft < hard && hard < max && max === 1, `${soft} ${hard} ${max}`);
});

test('no context before the first gesture; the gesture makes and resumes it', () => {
  const { ctx, log } = fakeContext('suspended');
  let made = 0;
  const sound = new Sound(memoryStorage(), () => { made += 1; return ctx; });
  assert.equal(sound.state, 'none');
  assert.equal(sound.play([HIT]), 0);
  sound.unlock();
  sound.unlock();
  assert.equal(made, 1);
  assert.ok(log.resumed >= 1);
  assert.equal(sound.state, 'running');
  assert.equal(sound.play([HIT, { kind: 'knockdown', fighter: 0 }]), 2);
  assert.deepEqual(sound.played, { hit: 1, block: 0, knockdown: 1 });
  assert.ok(log.started.includes('noise') && log.started.includes('oscillator'));
});

test('muted plays nothing, and the setting is remembered', () => {
  const storage = memoryStorage();
  const sound = new Sound(storage, () => fakeContext().ctx);
  sound.unlock();
  sound.setMuted(true);
  assert.equal(storage.values[MUTE_KEY], '1');
  assert.equal(sound.play([HIT]), 0);
  assert.deepEqual(sound.played, { hit: 0, block: 0, knockdown: 0 });
  const again = new Sound(storage, () => fakeContext().ctx);
  assert.equal(again.muted, true);
  again.setMuted(false);
  assert.equal(new Sound(storage).muted, false);
});

test('no Web Audio, or storage that throws: silent, no error', () => {
  const broken = { getItem() { throw new Error('denied'); }, setItem() { throw new Error('denied'); } };
  const sound = new Sound(broken, () => { throw new Error('no AudioContext'); });
  assert.equal(sound.muted, false);
  sound.unlock();
  sound.setMuted(true);
  assert.equal(sound.play([HIT]), 0);
});
