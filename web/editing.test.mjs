import test, { mock } from 'node:test';
import assert from 'node:assert/strict';
import { Debounce, poseOf } from './editing.js';

test('a pose angle names its pose; other numbers none', () => {
  assert.equal(poseOf('poses.jab.elbow_l'), 'jab');
  assert.equal(poseOf('poses.jump_push.root'), 'jump_push');
  assert.equal(poseOf('joints.knee_l.kp'), null);
  assert.equal(poseOf('body.torso.mass'), null);
  assert.equal(poseOf('poses.jab'), null);
});

test('a run of changes applies once, the last, 150 ms after it ends', () => {
  mock.timers.enable({ apis: ['setTimeout'] });
  try {
    const d = new Debounce(150);
    const applied = [];
    for (let i = 0; i < 10; i++) {
      d.later(() => applied.push(i));
      mock.timers.tick(100);
    }
    assert.deepEqual(applied, []);
    assert.equal(d.pending, true);
    mock.timers.tick(49);
    assert.deepEqual(applied, []);
    mock.timers.tick(1);
    assert.deepEqual(applied, [9]);
    assert.equal(d.pending, false);
    mock.timers.tick(1000);
    assert.deepEqual(applied, [9], 'once');
  } finally {
    mock.timers.reset();
  }
});

test('flush applies at once, cancel drops it', () => {
  mock.timers.enable({ apis: ['setTimeout'] });
  try {
    const d = new Debounce(150);
    const applied = [];
    d.later(() => applied.push('a'));
    d.flush();
    assert.deepEqual(applied, ['a']);
    d.later(() => applied.push('b'));
    d.cancel();
    mock.timers.tick(500);
    assert.deepEqual(applied, ['a']);
    d.flush();
    assert.deepEqual(applied, ['a'], 'nothing left to flush');
  } finally {
    mock.timers.reset();
  }
});
