#!/usr/bin/env bash
# Installs Duet's build and runtime dependencies from Debian's packages (idempotent, quiet when present).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libfcl-dev libccd-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev liburdfdom-dev libtinyxml-dev
  libgtest-dev libgmock-dev libbenchmark-dev graphviz
  libassimp-dev libqhull-dev   # robot meshes and their convex hulls
  python3-numpy python3-yaml python3-pytest python3-scipy
  python3-dev pybind11-dev python3-jsonschema python3-matplotlib python3-dask python3-distributed
  libjs-three chromium
  clang-14 libfuzzer-14-dev   # sanitizer and fuzzing builds (docs/hardening.md)
  clang-format                # tests/style/format_check.sh (ctest style.clang_format)
)
# Node.js runs the player's browser tests; a machine with its own Node.js (and npm) keeps it.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# playwright-core (pinned in package.json / package-lock.json) drives Debian's Chromium.
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ ! -f $root/node_modules/playwright-core/package.json ]]; then
  echo "installing: npm packages of package-lock.json"
  (cd "$root" && npm ci --no-audit --no-fund --silent)
fi
