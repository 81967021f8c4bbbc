#!/usr/bin/env bash
# Rewrites tests/golden/<name>.hash from the native runner for every
# tests/scenarios/<name>.json. Run on purpose only (`make bless`), after a
# deliberate change to the simulation; say why in the commit message.
set -euo pipefail
cd "$(dirname "$0")/.."
runner=target/release/knockabout
shopt -s nullglob
scenarios=(tests/scenarios/*.json)
[ ${#scenarios[@]} -gt 0 ] || { echo "bless: no tests/scenarios/*.json" >&2; exit 1; }
mkdir -p tests/golden
for f in "${scenarios[@]}"; do
    name=$(basename "$f" .json)
    report=$("$runner" run "$f")
    hash=$(printf '%s\n' "$report" | node scripts/report-hash.mjs)
    old=$(cat "tests/golden/$name.hash" 2>/dev/null || echo none)
    echo "$hash" > "tests/golden/$name.hash"
    if [ "$old" = "$hash" ]; then echo "  $name  $hash (unchanged)"; else echo "  $name  $hash (was $old)"; fi
done
for g in tests/golden/*.hash; do
    [ -e "tests/scenarios/$(basename "$g" .hash).json" ] || echo "bless: warning: $g has no scenario (left alone)" >&2
done
# The golden snapshots that pin the snapshot layout (refused if the layout
# changed without a bump of snapshot::FORMAT_VERSION).
KNOCKABOUT_BLESS=1 cargo test --release --quiet --test determinism the_golden_snapshots_read_back_byte_for_byte
echo "  tests/golden/*.snapshot rewritten"
