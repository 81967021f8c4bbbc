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
