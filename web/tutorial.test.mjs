import test from 'node:test';
import assert from 'node:assert/strict';
import { LESSONS, Tutorial, WALK_M } from './tutorial.js';

// A state() with player 1 at x doing `action`, the dummy at 1.1 m.
const at = (x, action = 'stand') => ({ fighters: [{ com: [x, 1], action }, { com: [1.1, 1], action: 'stand' }] });

test('the lessons in order, each done once before the next', () => {
  const t = new Tutorial();
  assert.equal(t.active, false);
  t.start(at(-0.5));
  assert.deepEqual(t.buttons(), ['right']);
  // Backwards, or not far enough, is not walking toward the dummy.
  assert.equal(t.update(at(-0.9, 'step_back')), false);
  assert.equal(t.update(at(-0.5 + WALK_M - 0.01, 'step_forward')), false);
  assert.equal(t.update(at(-0.5 + WALK_M, 'step_forward')), true);
  assert.equal(t.lesson.id, 'jab');
  // Another strike does not count for this one.
  assert.equal(t.update(at(0, 'upper')), false);
  for (const id of ['jab', 'upper', 'kick', 'protect']) {
    assert.equal(t.lesson.id, id);
    assert.equal(t.update(at(0, id)), true);
  }
  assert.deepEqual(t.buttons(), ['down', 'protect']);
  assert.equal(t.update(at(0, 'protect')), false);
  assert.equal(t.update(at(0, 'duck')), true);
  assert.equal(t.finished, true);
  assert.equal(t.update(at(0, 'duck')), false);
  assert.equal(LESSONS.length, 6);
});

test('skipping moves on; facing the other way walks left', () => {
  const t = new Tutorial();
  t.start({ fighters: [{ com: [2, 1], action: 'stand' }, { com: [0, 1], action: 'stand' }] });
  assert.deepEqual(t.buttons(), ['left']);
  t.next(at(0));
  assert.equal(t.lesson.id, 'jab');
  t.stop();
  assert.equal(t.active, false);
});
