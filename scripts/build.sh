#!/usr/bin/env bash
# Configures and builds Duet (Release) into build/ (or $DUET_BUILD_DIR).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DUET_BUILD_DIR:-$root/build}
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=${DUET_BUILD_TYPE:-Release} >/dev/null
cmake --build "$build" -j"$(nproc)" "$@"
