#!/usr/bin/env bash
# Installs what the build needs beyond Rust itself; a no-op when all is present.
#  - the wasm32-unknown-unknown target and the rustfmt and clippy components (through rustup)
#  - wasm-bindgen-cli at exactly the version Cargo.toml pins, into .tools/
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PATH:$HOME/.cargo/bin"

command -v rustup >/dev/null || { echo "tools: rustup not found; install Rust with rustup (https://rustup.rs)" >&2; exit 1; }
version=$(bash scripts/wasm-bindgen-version.sh)

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    echo "tools: adding rust target wasm32-unknown-unknown"
    rustup target add wasm32-unknown-unknown
fi

for component in rustfmt clippy; do
    if ! rustup component list --installed | grep -q "^$component"; then
        echo "tools: adding rust component $component"
        rustup component add "$component"
    fi
done

have=$(.tools/bin/wasm-bindgen --version 2>/dev/null || true)
if [ "$have" != "wasm-bindgen $version" ]; then
    echo "tools: installing wasm-bindgen-cli $version into .tools/ (found: ${have:-none})"
    # Not --locked: the CLI's own lockfile pins a webpki-roots the registry lacks.
    cargo install wasm-bindgen-cli --version "$version" --root .tools --force
    for component in rustfmt clippy; do
    if ! rustup component list --installed | grep -q "^$component"; then
        echo "tools: adding rust component $component"
        rustup component add "$component"
    fi
done

have=$(.tools/bin/wasm-bindgen --version)
    [ "$have" = "wasm-bindgen $version" ] || { echo "tools: expected wasm-bindgen $version, got '$have'" >&2; exit 1; }
fi
echo "tools: ok (rust $(rustc --version | cut -d' ' -f2), $have)"
