// Native vs wasm determinism over the scenario corpus.
//
// For every tests/scenarios/NAME.json (or the files given as arguments):
//   - run it natively (target/release/knockabout run FILE) and through wasm
//     run_scenario (twice, in the same instance, to catch leaked state);
//   - require all reports to be byte-identical;
//   - require the report's hash to equal tests/golden/NAME.hash.
// Then whole matches under the rules (the CPU, the referee, hit-stop, rounds,
// stages): each recorded natively (knockabout match --record) must end on
// its recorded hash when wasm replays it (replay_hash).
// Prints one line per scenario and match, then "N passed, M failed"; exits 1 on any failure.
// Needs `make build` first. No npm dependencies.
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import os from 'node:os';
import { initSync, replay_hash, run_scenario } from '../../pkg/knockabout.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const native = path.join(root, 'target/release/knockabout');
initSync({ module: fs.readFileSync(path.join(root, 'pkg/knockabout_bg.wasm')) });

const files = process.argv.length > 2
    ? process.argv.slice(2).map((f) => path.resolve(f))
    : fs.readdirSync(path.join(root, 'tests/scenarios'))
        .filter((f) => f.endsWith('.json')).sort()
        .map((f) => path.join(root, 'tests/scenarios', f));
if (files.length === 0) {
    console.error('determinism: no scenarios in tests/scenarios/');
    process.exit(1);
}

const hashOf = (report) => {
    try { return String(JSON.parse(report).hash); } catch { return '(not JSON)'; }
};

function runNative(file) {
    const r = spawnSync(native, ['run', file], { encoding: 'utf8', maxBuffer: 1 << 28 });
    if (r.error) throw new Error(`native runner: ${r.error.message}`);
    if (r.status !== 0) throw new Error(`native runner exited ${r.status}: ${r.stderr.trim()}`);
    if (!r.stdout.endsWith('\n') || r.stdout.indexOf('\n') !== r.stdout.length - 1) {
        throw new Error('native runner must print exactly one line');
    }
    return r.stdout.slice(0, -1);
}

function runWasm(text) {
    try { return run_scenario(text); } catch (e) { throw new Error(`wasm run_scenario threw: ${e?.message ?? e}`); }
}

// Returns the hash when the scenario passes; throws saying what went wrong otherwise.
function check(name, file) {
    const fail = (msg) => { throw new Error(msg); };
    const text = fs.readFileSync(file, 'utf8');
    const nat = runNative(file);
    const wasm = runWasm(text);
    const nh = hashOf(nat), wh = hashOf(wasm);
    if (nat !== wasm) {
        let i = 0;
        while (nat[i] === wasm[i]) i++;
        fail(`native and wasm reports differ (native hash ${nh}, wasm hash ${wh}; first difference at byte ${i}:` +
            ` native ${JSON.stringify(nat.slice(i, i + 40))}, wasm ${JSON.stringify(wasm.slice(i, i + 40))})`);
    }
    const again = runWasm(text);
    if (again !== wasm) fail(`a second wasm run in the same instance gave hash ${hashOf(again)}, the first ${wh}`);
    if (!/^[0-9a-f]{16}$/.test(nh)) fail(`report has no 16-hex "hash" (got ${nh})`);
    const goldenFile = path.join(root, 'tests/golden', `${name}.hash`);
    if (!fs.existsSync(goldenFile)) fail(`no golden hash tests/golden/${name}.hash (hash is ${nh}); run \`make bless\` to record it`);
    const golden = fs.readFileSync(goldenFile, 'utf8').trim();
    if (golden !== nh) fail(`hash ${nh} (native and wasm agree) but tests/golden/${name}.hash is ${golden}; if the change is intended, run \`make bless\``);
    return nh;
}

let passed = 0, failed = 0;
for (const file of files) {
    const name = path.basename(file, '.json');
    try {
        const hash = check(name, file);
        passed++;
        console.log(`ok    ${name}  ${hash}`);
    } catch (e) {
        failed++;
        console.log(`FAIL  ${name}: ${e.message}`);
    }
}
// Whole matches: the runner records them, wasm plays them again.
const MATCHES = [
    ['--seed', '3'],
    ['--seed', '5', '--p1', 'cpu:hard', '--p2', 'cpu:easy', '--stage', 'bumps'],
    ['--seed', '8', '--p1', 'jabber', '--p2', 'cpu:hard', '--stage', 'slope'],
];
if (process.argv.length <= 2) {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'knockabout-replays-'));
    for (const args of MATCHES) {
        const name = `match ${args.join(' ')}`;
        try {
            const file = path.join(dir, 'replay.json');
            const r = spawnSync(native, ['match', ...args, '--record', file], { encoding: 'utf8' });
            if (r.status !== 0) throw new Error(`native match exited ${r.status}: ${r.stderr.trim()}`);
            const recorded = JSON.parse(r.stdout).hash;
            const text = fs.readFileSync(file, 'utf8');
            const wasm = replay_hash(text);
            if (wasm !== recorded) throw new Error(`wasm replays it to ${wasm}, native recorded ${recorded}`);
            if (JSON.parse(text).hash !== recorded) throw new Error('the replay file holds another hash than the report');
            passed++;
            console.log(`ok    ${name}  ${wasm} (${JSON.parse(text).ticks} ticks)`);
        } catch (e) {
            failed++;
            console.log(`FAIL  ${name}: ${e.message}`);
        }
    }
    fs.rmSync(dir, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
