import test from 'node:test';
import assert from 'node:assert/strict';
import { FixedStep } from './loop.js';

// The core's tick, 100 Hz (`tick_hz()` in the wasm module).
const TICK_MS = 10;

// Runs `seconds` of frames at `hz`; returns the ticks run and the alphas seen.
function play(step, hz, seconds, start = 0) {
  let ticks = 0;
  const alphas = [];
  for (let i = 0; i <= seconds * hz; i++) {
    ticks += step.advance(start + (i * 1000) / hz);
    alphas.push(step.alpha);
  }
  return { ticks, alphas };
}

test('100 ticks per second at any display rate', () => {
  for (const hz of [30, 60, 120, 144, 165]) {
    const { ticks, alphas } = play(new FixedStep(TICK_MS), hz, 10);
    assert.ok(Math.abs(ticks - 1000) <= 1, `${hz} Hz: ${ticks} ticks in 10 s`);
    assert.ok(alphas.every((a) => a >= 0 && a < 1), `${hz} Hz: alpha out of [0, 1)`);
  }
});

test('a 2 s stall drops time instead of spiralling', () => {
  const step = new FixedStep(TICK_MS);
  play(step, 60, 1);
  const burst = step.advance(1000 + 2000);
  assert.equal(burst, 250 / TICK_MS);
  assert.equal(step.advance(3000 + 1000 / 60), 1);
});

test('a pause forgets the time spent paused', () => {
  const step = new FixedStep(TICK_MS);
  play(step, 60, 1);
  step.pause();
  assert.equal(step.advance(60_000), 0);
  assert.equal(step.advance(60_000 + 25), 2);
  assert.ok(Math.abs(step.alpha - 0.5) < 1e-9);
});

test('time never runs backwards', () => {
  const step = new FixedStep(TICK_MS);
  step.advance(100);
  assert.equal(step.advance(50), 0);
  assert.equal(step.advance(60), 1);
});

test('at rate ¼, 25 ticks per second; back at 1, 100', () => {
  const step = new FixedStep(TICK_MS);
  step.setRate(0.25);
  assert.ok(Math.abs(play(step, 60, 10).ticks - 250) <= 1);
  step.setRate(1);
  const { ticks } = play(step, 60, 10, 10_000);
  assert.ok(Math.abs(ticks - 1000) <= 1, `${ticks} ticks`);
  assert.throws(() => step.setRate(0), RangeError);
});

test('held: no ticks however long, one per stepOnce, no burst on letting go', () => {
  const step = new FixedStep(TICK_MS);
  play(step, 60, 1);
  step.hold(true);
  assert.equal(play(step, 60, 5, 1000).ticks, 0);
  assert.equal(step.alpha, 1);
  step.stepOnce();
  assert.equal(step.advance(7000), 1);
  assert.equal(step.advance(7016), 0);
  step.stepOnce();
  step.stepOnce();
  assert.equal(step.advance(7032), 2);
  step.hold(false);
  assert.equal(step.advance(60_000), 0);
  assert.equal(step.advance(60_000 + 10), 1);
  assert.ok(step.alpha < 1);
});

test('stepOnce while running adds one tick to the next advance', () => {
  const step = new FixedStep(TICK_MS);
  step.advance(0);
  step.stepOnce();
  assert.equal(step.advance(10), 2);
});
