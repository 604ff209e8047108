#!/bin/sh
# Every C++ source follows .clang-format (clang-format --dry-run -Werror): one line per file that
# does not, and exit 1. Usage: format_check.sh SOURCE_DIR
set -u
cd "$1" || exit 2
command -v clang-format >/dev/null || { echo "clang-format not installed"; exit 1; }
files=$(find src include apps bench tests fuzz python -name '*.cpp' -o -name '*.hpp' 2>/dev/null | sort)
bad=0
for f in $files; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || { echo "not clang-formatted: $f"; bad=$((bad + 1)); }
done
[ "$bad" -eq 0 ] || { echo "$bad file(s): run clang-format -i on them"; exit 1; }
echo "$(echo "$files" | wc -l) files clang-formatted"
