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
// Each child runs with V8's compilation trace, bench.mjs marking every
// 100th step: the step by which the module's largest function (the one
// TurboFan takes longest over) runs optimised code is what the fast state
// waits for. The trace's format is V8's; lines it cannot read are ignored.
const env = { ...process.env, KNOCKABOUT_MARK_STEPS: '1' };
const args = ['--trace-wasm-compilation-times', path.join(here, 'bench.mjs'), 'warmup:2'];
for (let i = 0; i < processes; i++) {
    const out = execFileSync(process.execPath, args, { encoding: 'utf8', env, maxBuffer: 64 << 20 });
    let step = 0;
    let largest = null;
    let result = null;
    for (const line of out.split('\n')) {
        const mark = /^@@ step (\d+)/.exec(line);
        const turbo = /using TurboFan, took (\d+) ms.*bodysize (\d+)/.exec(line);
        if (mark) step = Number(mark[1]);
        else if (turbo && (!largest || Number(turbo[2]) > largest.bytes))
            largest = { bytes: Number(turbo[2]), ms: Number(turbo[1]), by_step: step + 100 };
        else if (line.startsWith('{')) result = JSON.parse(line);
    }
    runs.push({ ...result, largest_optimised: largest });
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
const traced = runs.map((r) => r.largest_optimised).filter(Boolean);
if (traced.length === runs.length) {
    const steps = traced.map((t) => t.by_step).sort((a, b) => a - b);
    const ms = traced.map((t) => t.ms).sort((a, b) => a - b);
    console.log(
        `  largest function (${traced[0].bytes} bytes) optimised by step ${steps[0]} / ${steps[steps.length >> 1]} / ${steps[steps.length - 1]}` +
            `, TurboFan taking ${ms[0]} / ${ms[ms.length >> 1]} / ${ms[ms.length - 1]} ms`,
    );
}
if (Number.isFinite(native)) {
    const within = runs.filter((r) => r.us_12000_16000 <= 1.2 * native).length;
    console.log(`  within 1.2x of native (${native.toFixed(1)} µs) by step 12 000: ${within} of ${processes}`);
}
