#!/usr/bin/env bash
# Installs what the tests need beyond the build, each only when missing:
#  - Debian's chromium (the browser tests drive /usr/bin/chromium)
#  - mesa-vulkan-drivers (lavapipe: the native wgpu test's Vulkan adapter)
#  - playwright-core, pinned by package-lock.json, into node_modules/
set -euo pipefail
cd "$(dirname "$0")/.."

missing=()
[ -x /usr/bin/chromium ] || missing+=(chromium)
compgen -G "/usr/share/vulkan/icd.d/lvp_icd*.json" >/dev/null || missing+=(mesa-vulkan-drivers)
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "test-deps: missing ${missing[*]}; install them with: sudo apt-get install -y ${missing[*]}" >&2
        exit 1
    fi
    echo "test-deps: apt-get install ${missing[*]}"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi

want=$(node -p "require('./package-lock.json').packages['node_modules/playwright-core'].version")
have=$(node -p "require('./node_modules/playwright-core/package.json').version" 2>/dev/null || true)
if [ "$have" != "$want" ]; then
    echo "test-deps: npm ci (playwright-core $want)"
    npm ci --no-audit --no-fund
fi
echo "test-deps: ok ($(/usr/bin/chromium --version 2>/dev/null | head -n1), playwright-core $want, lavapipe)"
