#!/usr/bin/env bash
# Knockabout's step against Box2D v3 and rapier2d on the same ragdoll crowd
# (issue 31, target 2). Usage: scripts/bench-peers.sh ROUNDS FIGHTERS:STEPS ...
# Builds bench/peers (its own crate and workspace, never a dependency of the
# game; target dir bench/peers/target; the first build takes minutes and
# needs a C compiler for Box2D), runs ROUNDS rounds, each engine in its own
# process and interleaved, prints the markdown table and writes docs/peers.md.
# CARGO_BUILD_JOBS=1 keeps the build to one core.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/bench-peers.sh ROUNDS FIGHTERS:STEPS ..." >&2; exit 2; }
rounds=$1
shift
command -v cc >/dev/null || { echo "bench-peers: Box2D needs a C compiler (apt-get install -y gcc)" >&2; exit 1; }
# From inside bench/peers, so that its .cargo/config.toml (Box2D's C flags) applies.
(cd bench/peers && "${CARGO:-cargo}" build --release --locked)
mkdir -p out
PEERS_COMMAND="make bench-peers PEER_ROUNDS=$rounds PEERS=\"$*\"" \
    bench/peers/target/release/peers table --rounds "$rounds" "$@" > out/peers.md
cp out/peers.md docs/peers.md
cat docs/peers.md
