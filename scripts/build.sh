#!/usr/bin/env bash
# Configures and builds Duet into one build tree; further arguments go to cmake --build.
#   scripts/build.sh              Release (GCC) into build/ (or $DUET_BUILD_DIR)
#   scripts/build.sh --sanitize   ASan + UBSan (Clang, -O1, assertions on) with the libFuzzer
#                                 targets into build-asan/ (or $DUET_ASAN_BUILD_DIR)
#   scripts/build.sh --fuzz       the same tree (the fuzz targets run under ASan + UBSan)
#   scripts/build.sh --tsan       TSan (Clang) into build-tsan/ (or $DUET_TSAN_BUILD_DIR): the
#                                 CLI and the test programs that run threads
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=release
case ${1:-} in
  --sanitize | --fuzz) mode=asan; shift ;;
  --tsan) mode=tsan; shift ;;
esac
"$root/scripts/install_deps.sh"
clang=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DDUET_BUILD_BENCH=OFF
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g")
case $mode in
  release)
    build=${DUET_BUILD_DIR:-$root/build}
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=${DUET_BUILD_TYPE:-Release} >/dev/null
    cmake --build "$build" -j"$(nproc)" "$@"
    ;;
  asan)
    build=${DUET_ASAN_BUILD_DIR:-$root/build-asan}
    cmake -S "$root" -B "$build" "${clang[@]}" -DDUET_SANITIZE=address,undefined -DDUET_FUZZ=ON \
      >/dev/null
    cmake --build "$build" -j"$(nproc)" "$@"
    ;;
  tsan)
    build=${DUET_TSAN_BUILD_DIR:-$root/build-tsan}
    cmake -S "$root" -B "$build" "${clang[@]}" -DDUET_SANITIZE=thread >/dev/null
    [[ $# -gt 0 ]] || set -- --target duet_cli duet_planning_tests duet_task_tests
    cmake --build "$build" -j"$(nproc)" "$@"
    ;;
esac
