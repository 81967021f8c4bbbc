#!/usr/bin/env bash
# Prints the wasm-bindgen version pinned in Cargo.toml (`wasm-bindgen = "=X"`),
# the one place that version lives.
set -euo pipefail
cd "$(dirname "$0")/.."
v=$(sed -n 's/^wasm-bindgen *= *"=\([0-9][0-9.]*\)".*/\1/p' Cargo.toml)
if [ -z "$v" ] || [ "$(printf '%s\n' "$v" | wc -l)" -ne 1 ]; then
    echo 'Cargo.toml must pin wasm-bindgen exactly, on one line: wasm-bindgen = "=X.Y.Z"' >&2
    exit 1
fi
echo "$v"
