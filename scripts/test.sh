#!/usr/bin/env bash
# Quick start 2: install, build everything, and run every test; CI runs this (.ci/run).
#   scripts/test.sh [CTEST_ARGS...]             the Release suite (build/); what CI runs
#   scripts/test.sh --all [CTEST_ARGS...]       the Release suite, then the ASan + UBSan suite
#                                               with 30 s of each fuzz target (build-asan/)
#   scripts/test.sh --sanitize [CTEST_ARGS...]  the ASan + UBSan suite only
#   scripts/test.sh --tsan                      the threaded tests under TSan (build-tsan/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# The sanitizer stage is not in CI's default yet: its first full run on this 2-core machine has
# not been measured within CI's time (docs/hardening.md).
mode=release
case ${1:-} in
  --all) mode=all; shift ;;
  --release) mode=release; shift ;;
  --sanitize) mode=sanitize; shift ;;
  --tsan) mode=tsan; shift ;;
esac
jobs=$(nproc)

release() {
  local build=${DUET_BUILD_DIR:-$root/build}
  "$root/scripts/build.sh"
  ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
}

sanitize() {
  local build=${DUET_ASAN_BUILD_DIR:-$root/build-asan}
  "$root/scripts/build.sh" --sanitize
  # Leaks are checked (LeakSanitizer is part of ASan); the first report of either sanitizer
  # fails the test that made it.
  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
}

tsan() {
  local build=${DUET_TSAN_BUILD_DIR:-$root/build-tsan}
  "$root/scripts/build.sh" --tsan
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  export DUET_DATA_DIR=$root/data
  "$build/tests/duet_planning_tests"
  "$build/tests/duet_task_tests"
  local out
  out=$(mktemp -d)
  trap 'rm -rf "$out"' RETURN
  for scene in experiment1 experiment2 fig1_planar; do
    for planner in mcr rrtconnect; do
      echo "tsan: duet plan $scene --planner $planner"
      "$build/bin/duet" plan "$root/data/scenes/$scene.yaml" --planner "$planner" \
        --json "$out/$scene.$planner.json" >/dev/null || [[ $? -eq 1 ]]  # 1: no solution
    done
  done
}

case $mode in
  all) release "$@"; sanitize "$@" ;;
  release) release "$@" ;;
  sanitize) sanitize "$@" ;;
  tsan) tsan ;;
esac
