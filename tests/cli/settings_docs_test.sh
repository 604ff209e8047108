#!/bin/sh
# The planner settings are declared once (planning::plannerSettingFields): docs/formats.md's
# settings table must be what `duet settings --markdown` prints from that list, and every field
# must be a `duet plan` flag whose --help gives its default. Usage: settings_docs_test.sh DUET SRC
set -eu
duet=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
"$duet" settings --markdown >"$tmp/generated.md"
# The table sits between these two lines of docs/formats.md.
begin='<!-- begin: the output of duet settings markdown -->'
end='<!-- end: the output of duet settings markdown -->'
grep -qxF "$begin" "$src/docs/formats.md" || fail "docs/formats.md has no line '$begin'"
awk -v b="$begin" -v e="$end" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' \
  "$src/docs/formats.md" >"$tmp/docs.md"
diff -u "$tmp/docs.md" "$tmp/generated.md" ||
  fail "docs/formats.md's settings table is not what 'duet settings --markdown' prints: paste its output between the markers"
echo "ok: docs/formats.md's settings table is generated from the field list"
"$duet" plan --help >"$tmp/help.txt"
"$duet" settings >"$tmp/list.txt"
[ -s "$tmp/list.txt" ] || fail "duet settings printed nothing"
# One line per option of --help: its flag, then its text (CLI11 may break it after the flag).
awk '$1 ~ /^-/ { flag = $1; sub(/,.*/, "", flag); printf "\n%s", flag } { printf " %s", $0 }' \
  "$tmp/help.txt" >"$tmp/options.txt"
while read -r flag default rest; do
  grep -qe "^$flag " "$tmp/options.txt" || fail "duet plan --help has no $flag"
  grep -e "^$flag " "$tmp/options.txt" | grep -qF "(default $default" ||
    fail "duet plan --help: $flag without (default $default"
done <"$tmp/list.txt"
echo "ok: every declared setting is a duet plan flag with its default in --help"
# A value outside a field's range is refused (exit 2) with the flag named.
set +e
"$duet" plan "$src/data/scenes/experiment1.yaml" --roadmap-size 0 -q >/dev/null 2>"$tmp/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q -- "--roadmap-size" "$tmp/err.txt" ||
  fail "--roadmap-size 0: exit $rc, $(cat "$tmp/err.txt")"
echo "ok: a value outside its range is refused"
# The merge order: defaults, then the robot file, then the flags. planar_dual's file asks for
# roadmap_size 800, so --roadmap-size 800 gives the same plan bytes as no flag; --roadmap-size
# 300 (the planner's default) a different plan.
scene="$src/data/scenes/fig1_planar.yaml"
"$duet" plan "$scene" --json "$tmp/robot.json" -q >/dev/null 2>&1 || true
"$duet" plan "$scene" --roadmap-size 800 --json "$tmp/flag800.json" -q >/dev/null 2>&1 || true
"$duet" plan "$scene" --roadmap-size 300 --json "$tmp/flag300.json" -q >/dev/null 2>&1 || true
[ -s "$tmp/robot.json" ] && cmp -s "$tmp/robot.json" "$tmp/flag800.json" ||
  fail "fig1_planar: --roadmap-size 800 is not the robot file's 800"
cmp -s "$tmp/robot.json" "$tmp/flag300.json" &&
  fail "fig1_planar: --roadmap-size 300 did not override the robot file's 800"
echo "ok: a flag overrides the robot file's value, which overrides the default"
