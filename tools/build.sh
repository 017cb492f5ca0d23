#!/usr/bin/env bash
# Configures and builds BlockSPH (Release by default) into build/.
# Usage: tools/build.sh [extra cmake -D options]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BLOCKSPH_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${BLOCKSPH_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build" -j "$(nproc)" 2>&1 | grep -Ev '^\[ *[0-9]+%\]|^Consolidate|^-- ' || true
# The grep above only hides progress lines; fail if the build failed.
cmake --build "$build" -j "$(nproc)" >/dev/null
