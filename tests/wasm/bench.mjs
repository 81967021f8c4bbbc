// Runs the wasm bench in Node and prints its JSON report, one line per run.
// Usage: node tests/wasm/bench.mjs FIGHTERS:SECONDS [FIGHTERS:SECONDS ...]
//   e.g. node tests/wasm/bench.mjs 2:20 100:5 1000:1
// snapshot:N times snapshot and restore; warmup:N steps N fighters 16 000
// times, one wasm call a step as the page does, and gives the median step
// over the first 1000 steps and over steps 12 000-16 000 (tests/wasm/warmup.mjs
// runs it in fresh processes).
// Needs `make build` first. No npm dependencies.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { initSync, bench_snapshots, Crowd } from '../../pkg/knockabout.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
initSync({ module: fs.readFileSync(path.join(root, 'pkg/knockabout_bg.wasm')) });

const runs = process.argv.slice(2);
if (runs.length === 0) {
    console.error('usage: node tests/wasm/bench.mjs FIGHTERS:SECONDS [...]');
    process.exit(2);
}
for (const run of runs) {
    if (run.startsWith('snapshot:')) {
        console.log(bench_snapshots(Number(run.slice('snapshot:'.length))));
        continue;
    }
    if (run.startsWith('warmup:')) {
        console.log(JSON.stringify(warmup(Number(run.slice('warmup:'.length)))));
        continue;
    }
    const [fighters, seconds] = run.split(':').map(Number);
    if (!(Number.isInteger(fighters) && fighters > 0 && seconds > 0)) {
        console.error(`bench: bad run "${run}", want FIGHTERS:SECONDS like 100:5`);
        process.exit(2);
    }
    console.log(JSON.stringify(timeSteps(fighters, Math.max(10, Math.round(seconds * 100)))));
}

// µs per step of each block of ten steps, each step its own call into the
// wasm as the page makes it: V8 swaps in a function's optimised code only
// between calls, so a loop inside one call would time the baseline code.
// With `mark`, a line "@@ step N" every 100 steps, for warmup.mjs to place
// V8's compilation trace.
function blocks(fighters, steps, mark = false) {
    const crowd = new Crowd(fighters);
    const out = [];
    for (let done = 0; done < steps; done += 10) {
        const start = performance.now();
        for (let i = 0; i < 10; i++) crowd.step();
        out.push(((performance.now() - start) * 1000) / 10);
        if (mark && (done + 10) % 100 === 0) console.log(`@@ step ${done + 10}`);
    }
    crowd.free();
    return out;
}

function median(xs) {
    return [...xs].sort((a, b) => a - b)[xs.length >> 1];
}

// The same report as `knockabout bench`: the median and mean block.
function timeSteps(fighters, steps) {
    const times = blocks(fighters, steps);
    const mean = times.reduce((a, b) => a + b, 0) / times.length;
    return { fighters, steps: times.length * 10, us_per_step: median(times), us_per_step_mean: mean };
}

function warmup(fighters) {
    const times = blocks(fighters, 16_000, process.env.KNOCKABOUT_MARK_STEPS === '1');
    return { fighters, us_first_1000: median(times.slice(0, 100)), us_12000_16000: median(times.slice(1200, 1600)) };
}
