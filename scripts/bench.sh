#!/usr/bin/env bash
# Native vs wasm (Node) benchmark. Usage: scripts/bench.sh FIGHTERS:SECONDS ...
# Raw JSON lines go to out/bench/{native,wasm}.jsonl; a table goes to stdout.
# Needs `make build` first.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -gt 0 ] || { echo "usage: scripts/bench.sh FIGHTERS:SECONDS ..." >&2; exit 2; }
mkdir -p out/bench
: > out/bench/native.jsonl
for run in "$@"; do
    [[ $run =~ ^[0-9]+:[0-9]*\.?[0-9]+$ ]] || { echo "bench: bad run '$run', want FIGHTERS:SECONDS like 100:5" >&2; exit 2; }
    fighters=${run%%:*} seconds=${run#*:}
    echo "bench: native, $fighters fighters, $seconds s" >&2
    target/release/knockabout bench --fighters "$fighters" --seconds "$seconds" >> out/bench/native.jsonl
done
echo "bench: wasm in node $(node --version)" >&2
node tests/wasm/bench.mjs "$@" > out/bench/wasm.jsonl
node scripts/bench-table.mjs out/bench/native.jsonl out/bench/wasm.jsonl
# Snapshot and restore of a two-fighter arena (the budget is 2 us each).
target/release/knockabout bench-snapshot --fighters 2 > out/bench/snapshot-native.json
node tests/wasm/bench.mjs snapshot:2 > out/bench/snapshot-wasm.json
node -e '
const fs = require("fs");
const [n, w] = ["native", "wasm"].map((k) => JSON.parse(fs.readFileSync(`out/bench/snapshot-${k}.json`, "utf8")));
for (const [name, r] of [["native", n], ["wasm", w]])
    console.log(`snapshot, 2 fighters (${r.bytes} bytes), ${name}: ${r.us_per_snapshot.toFixed(2)} us to save, ${r.us_per_restore.toFixed(2)} us to restore`);
'
# How soon V8's optimised code runs the step: ten fresh processes against
# the native step over as many steps (16 000).
node tests/wasm/warmup.mjs 10 target/release/knockabout
# The step's instruction count, stable where wall-clock times are not.
if command -v valgrind >/dev/null; then
    # Two runs, 5 s and 10 s: their difference is 500 steps without the
    # setup (building the fighters from their scripts), which both share.
    for s in 5 10; do
        valgrind --tool=callgrind --callgrind-out-file=out/bench/callgrind.$s.out \
            target/release/knockabout bench --fighters 2 --seconds $s > /dev/null 2> out/bench/callgrind.$s.log
    done
    count() { callgrind_annotate "$1" | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'; }
    five=$(count out/bench/callgrind.5.out)
    ten=$(count out/bench/callgrind.10.out)
    echo "callgrind, bench --fighters 2: $five instructions for 5 s (500 steps and the setup), $(((ten - five) / 500)) per step without the setup (the 10 s run's extra 500 steps)"
    # The page's tick the same way: a session against the CPU, 10 s and 20 s.
    for s in 10 20; do
        valgrind --tool=callgrind --callgrind-out-file=out/bench/callgrind-session.$s.out \
            target/release/knockabout bench --session --seconds $s > /dev/null 2> out/bench/callgrind-session.$s.log
    done
    a=$(count out/bench/callgrind-session.10.out)
    b=$(count out/bench/callgrind-session.20.out)
    echo "callgrind, bench --session (the page's tick against the CPU, player 1 idle): $(((b - a) / 1000)) per tick (the 20 s run's extra 1000 ticks)"
else
    echo "callgrind: valgrind not installed (apt-get install valgrind) - no instruction count"
fi
