import test from 'node:test';
import assert from 'node:assert/strict';
import { SHAKE_KEY, SHAKE_MS, Shake, amplitude, offset } from './shake.js';

const HIT = { kind: 'hit', attacker: 0, defender: 1, damage: 10, blocked: false, region: 'head' };

function setup({ stored = {}, reduced = false } = {}) {
  const el = { style: { transform: '' } };
  const storage = { getItem: (k) => stored[k] ?? null, setItem: (k, v) => { stored[k] = v; } };
  return { el, stored, shake: new Shake(() => el, storage, { matches: reduced }) };
}

test('a few px, more for more damage, over 150 ms, then still', () => {
  assert.ok(amplitude(0) === 2 && amplitude(25) === 6 && amplitude(100) === 6);
  assert.ok(amplitude(5) < amplitude(15));
  let most = 0;
  for (let t = 0; t < SHAKE_MS; t += 4) most = Math.max(most, Math.hypot(...offset(6, t)));
  assert.ok(most > 2 && most <= 6, `${most}`);
  assert.deepEqual(offset(6, SHAKE_MS), [0, 0]);
  assert.deepEqual(offset(6, -1), [0, 0]);
});

test('a clean hit moves the target, a blocked one does not; it settles back', () => {
  const { el, shake } = setup();
  shake.events([{ ...HIT, blocked: true }, { kind: 'knockdown', fighter: 1 }], 0);
  shake.frame(10);
  assert.equal(el.style.transform, '');
  shake.events([HIT], 100);
  shake.frame(120);
  assert.match(el.style.transform, /^translate\(/);
  assert.equal(shake.count, 1);
  shake.frame(100 + SHAKE_MS + 1);
  assert.equal(el.style.transform, '');
});

test('none under reduced motion, none when turned off, and off is remembered', () => {
  const reduced = setup({ reduced: true });
  reduced.shake.events([HIT], 0);
  reduced.shake.frame(20);
  assert.equal(reduced.el.style.transform, '');
  assert.equal(reduced.shake.count, 0);

  const { el, stored, shake } = setup();
  shake.set(false);
  assert.equal(stored[SHAKE_KEY], 'off');
  shake.events([HIT], 0);
  shake.frame(20);
  assert.equal(el.style.transform, '');
  assert.equal(setup({ stored }).shake.on, false);
});
