// Joins native and wasm bench reports (JSON lines, same runs in the same
// order) into a table with the wasm/native time ratio.
// Usage: node scripts/bench-table.mjs NATIVE.jsonl WASM.jsonl
import fs from 'node:fs';

const read = (file) => fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
const [native, wasm] = process.argv.slice(2, 4).map(read);
if (native.length !== wasm.length) throw new Error(`${native.length} native runs but ${wasm.length} wasm runs`);

const us = (x) => (x >= 100 ? x.toFixed(0) : x.toPrecision(3));
const rows = [['fighters', 'steps', 'native us/step', 'wasm us/step', 'wasm/native']];
native.forEach((n, i) => {
    const w = wasm[i];
    if (n.fighters !== w.fighters || n.steps !== w.steps) {
        throw new Error(`run ${i + 1}: native did ${n.fighters} fighters x ${n.steps} steps, wasm ${w.fighters} x ${w.steps}`);
    }
    const ratio = n.us_per_step > 0 ? (w.us_per_step / n.us_per_step).toFixed(2) + 'x' : 'n/a';
    rows.push([n.fighters, n.steps, us(n.us_per_step), us(w.us_per_step), ratio].map(String));
});
const widths = rows[0].map((_, c) => Math.max(...rows.map((r) => r[c].length)));
for (const r of rows) console.log(r.map((cell, c) => cell.padStart(widths[c])).join('  '));
