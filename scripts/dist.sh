#!/usr/bin/env bash
# Writes dist/: the static site, exactly the files the page loads (the HTML,
# its CSS and JS, and the wasm package), with the relative paths they have
# in the repository, so it works from any directory of any static host.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf dist
mkdir -p dist/web dist/pkg
cp index.html dist/
cp web/*.js web/style.css dist/web/
cp pkg/knockabout.js pkg/knockabout_bg.wasm dist/pkg/
echo "dist/: $(find dist -type f | wc -l) files, $(du -sk dist | cut -f1) KiB"
