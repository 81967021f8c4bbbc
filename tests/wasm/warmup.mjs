// How soon V8 runs the wasm step at full speed: `bench.mjs warmup:2` in
// PROCESSES fresh Node processes (default 10), each process's median step
// over its first 1000 steps and over steps 12 000-16 000, against the
// native median NATIVE_US (µs) when given. One line of JSON per process
// goes to out/bench/warmup.jsonl; the spread goes to stdout.
// Usage: node tests/wasm/warmup.mjs [PROCESSES] [NATIVE_US]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const processes = Number(process.argv[2] ?? 10);
const native = Number(process.argv[3] ?? NaN);
const runs = [];
for (let i = 0; i < processes; i++) {
    const out = execFileSync(process.execPath, [path.join(here, 'bench.mjs'), 'warmup:2'], { encoding: 'utf8' });
    runs.push(JSON.parse(out));
}
fs.mkdirSync(path.join(here, '../../out/bench'), { recursive: true });
fs.writeFileSync(path.join(here, '../../out/bench/warmup.jsonl'), runs.map((r) => JSON.stringify(r)).join('\n') + '\n');
const spread = (key) => {
    const xs = runs.map((r) => r[key]).sort((a, b) => a - b);
    return `${xs[0].toFixed(1)} / ${xs[xs.length >> 1].toFixed(1)} / ${xs[xs.length - 1].toFixed(1)} µs (min / median / max)`;
};
console.log(`wasm warm-up, 2 fighters, ${processes} fresh processes, one call a step:`);
console.log(`  first 1000 steps:      ${spread('us_first_1000')}`);
console.log(`  steps 12 000-16 000:   ${spread('us_12000_16000')}`);
if (Number.isFinite(native)) {
    const within = runs.filter((r) => r.us_12000_16000 <= 1.2 * native).length;
    console.log(`  within 1.2x of native (${native.toFixed(1)} µs) by step 12 000: ${within} of ${processes}`);
}
