#!/usr/bin/env bash
# Quick start 2: install, build everything, and run every test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DUET_BUILD_DIR:-$root/build}
"$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
