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
