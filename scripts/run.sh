#!/usr/bin/env bash
# Quick start 1: install, build, and plan the shipped experiment 1 scene.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DUET_BUILD_DIR:-$root/build}
"$root/scripts/build.sh" --target duet_cli
mkdir -p "$root/out"
"$build/bin/duet" plan "$root/data/scenes/experiment1.yaml" \
  --json "$root/out/experiment1_plan.json" --svg "$root/out/experiment1_graph.svg" "$@"
echo "plan: out/experiment1_plan.json  task graph: out/experiment1_graph.svg"
