// How soon V8 runs the wasm step at full speed: `bench.mjs warmup:2` in
// PROCESSES fresh Node processes (default 10), each process's median step
// over its first 1000 steps and over steps 12 000-16 000. With NATIVE, the
// native runner, each process is paired with a native run of the same
// 16 000 steps just before it: this machine's speed drifts by half within
// minutes, so only neighbours compare. One line of JSON per process goes
// to out/bench/warmup.jsonl; the spread goes to stdout.
// Usage: node tests/wasm/warmup.mjs [PROCESSES] [NATIVE]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const processes = Number(process.argv[2] ?? 10);
const native = process.argv[3];
const runs = [];
// Each child runs with V8's compilation trace, bench.mjs marking every
// 100th step: the step by which the module's largest function (the one
// TurboFan takes longest over) runs optimised code is what the fast state
// waits for. The trace's format is V8's; lines it cannot read are ignored.
const env = { ...process.env, KNOCKABOUT_MARK_STEPS: '1' };
const args = ['--trace-wasm-compilation-times', path.join(here, 'bench.mjs'), 'warmup:2'];
for (let i = 0; i < processes; i++) {
    const native_us = native
        ? JSON.parse(execFileSync(native, ['bench', '--fighters', '2', '--seconds', '160'], { encoding: 'utf8' })).us_per_step
        : NaN;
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
    runs.push({ ...result, native_us, largest_optimised: largest });
}
fs.mkdirSync(path.join(here, '../../out/bench'), { recursive: true });
fs.writeFileSync(path.join(here, '../../out/bench/warmup.jsonl'), runs.map((r) => JSON.stringify(r)).join('\n') + '\n');
// "min / median / max" of `values`, each with `digits` decimals.
const spread = (values, digits) => {
    const xs = [...values].sort((a, b) => a - b);
    return [xs[0], xs[xs.length >> 1], xs[xs.length - 1]].map((x) => x.toFixed(digits)).join(' / ');
};
console.log(`wasm warm-up, 2 fighters, ${processes} fresh processes, one call a step:`);
console.log(`  first 1000 steps:      ${spread(runs.map((r) => r.us_first_1000), 1)} µs (min / median / max)`);
console.log(`  steps 12 000-16 000:   ${spread(runs.map((r) => r.us_12000_16000), 1)} µs (min / median / max)`);
const traced = runs.map((r) => r.largest_optimised).filter(Boolean);
if (traced.length === runs.length) {
    console.log(
        `  largest function (${traced[0].bytes} bytes) optimised by step ${spread(traced.map((t) => t.by_step), 0)}` +
            `, TurboFan taking ${spread(traced.map((t) => t.ms), 0)} ms`,
    );
}
if (native) {
    const ratios = runs.map((r) => r.us_12000_16000 / r.native_us);
    const within = ratios.filter((x) => x <= 1.2).length;
    console.log(
        `  steps 12 000-16 000 over the native run beside it: ${spread(ratios, 2)}×, within 1.2× in ${within} of ${processes}`,
    );
}
