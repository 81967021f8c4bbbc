// Runs the wasm bench in Node and prints its JSON report, one line per run.
// Usage: node tests/wasm/bench.mjs FIGHTERS:SECONDS [FIGHTERS:SECONDS ...]
//   e.g. node tests/wasm/bench.mjs 2:20 100:5 1000:1
// Needs `make build` first. No npm dependencies.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { initSync, bench, bench_snapshots } from '../../pkg/knockabout.js';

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
    const [fighters, seconds] = run.split(':').map(Number);
    if (!(Number.isInteger(fighters) && fighters > 0 && seconds > 0)) {
        console.error(`bench: bad run "${run}", want FIGHTERS:SECONDS like 100:5`);
        process.exit(2);
    }
    console.log(bench(fighters, seconds));
}
