#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default test suite (everything not labelled slow).
# Usage: tools/test.sh [extra ctest options], e.g. tools/test.sh -L slow for the long validation runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install_deps.sh"
"$root/tools/build.sh"
cd "${BLOCKSPH_BUILD_DIR:-$root/build}"
if [ $# -eq 0 ]; then
    ctest --output-on-failure -j "$(nproc)" -LE slow
else
    ctest --output-on-failure -j "$(nproc)" "$@"
fi
