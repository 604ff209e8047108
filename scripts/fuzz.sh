#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz (built by scripts/build.sh --fuzz) for SECONDS.
#   scripts/fuzz.sh --list                    the target names
#   scripts/fuzz.sh TARGET SECONDS [ARGS...]  fuzz TARGET; ARGS go to libFuzzer
# Seeds: tests/fuzz/corpus/TARGET (read only). New inputs: $build/fuzz/corpus/TARGET.
# A finding (crash, sanitizer report, leak, timeout, out of memory) is written to
# $build/fuzz/findings/TARGET/ and the script exits non-zero; add it to
# tests/fuzz/regressions/TARGET/ once fixed (docs/hardening.md).
# Build dir: $DUET_FUZZ_BUILD_DIR (default build-asan). --binary PATH names the binary (ctest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DUET_FUZZ_BUILD_DIR:-$root/build-asan}
targets=$(sed -n 's/^set(DUET_FUZZ_TARGETS \(.*\))$/\1/p' "$root/tests/fuzz/CMakeLists.txt")
binary=
if [[ ${1:-} == --list ]]; then
  printf '%s\n' $targets
  exit 0
fi
if [[ ${1:-} == --binary ]]; then
  binary=$2
  shift 2
fi
if [[ $# -lt 2 ]]; then
  echo "usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args...] | --list" >&2
  exit 2
fi
target=$1 seconds=$2
shift 2
if ! printf '%s\n' $targets | grep -qx -- "$target"; then
  echo "scripts/fuzz.sh: expected a target ($(echo $targets | tr ' ' ',')), got '$target'" >&2
  exit 2
fi
[[ $seconds =~ ^[0-9]+$ ]] || { echo "scripts/fuzz.sh: expected SECONDS, got '$seconds'" >&2; exit 2; }
binary=${binary:-$build/fuzz/fuzz_$target}
[[ -x $binary ]] || { echo "scripts/fuzz.sh: $binary: not built (scripts/build.sh --fuzz)" >&2; exit 2; }
work=$(dirname "$binary")
mkdir -p "$work/corpus/$target" "$work/findings/$target"
export DUET_DATA_DIR=${DUET_DATA_DIR:-$root/data}
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
exec "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$work/findings/$target/" "$@" \
  "$work/corpus/$target" "$root/tests/fuzz/corpus/$target"
