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
import { initSync, bench, bench_snapshots, Crowd } from '../../pkg/knockabout.js';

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
    console.log(bench(fighters, seconds));
}

// Blocks of ten steps, each step its own call into the wasm.
function warmup(fighters) {
    const crowd = new Crowd(fighters);
    const blocks = [];
    for (let done = 0; done < 16_000; done += 10) {
        const start = performance.now();
        for (let i = 0; i < 10; i++) crowd.step();
        blocks.push(((performance.now() - start) * 1000) / 10);
    }
    crowd.free();
    const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
    return { fighters, us_first_1000: median(blocks.slice(0, 100)), us_12000_16000: median(blocks.slice(1200, 1600)) };
}
