// Reads one report (JSON) on stdin and prints its "hash", failing unless it is 16 hex digits.
import fs from 'node:fs';
const text = fs.readFileSync(0, 'utf8');
let hash;
try { hash = JSON.parse(text).hash; } catch (e) { console.error(`report is not JSON: ${e.message}`); process.exit(1); }
if (typeof hash !== 'string' || !/^[0-9a-f]{16}$/.test(hash)) {
    console.error(`report has no 16-hex "hash": ${text.slice(0, 200)}`);
    process.exit(1);
}
console.log(hash);
