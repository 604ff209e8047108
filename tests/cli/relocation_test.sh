#!/usr/bin/env bash
# Relocated plans (duet plan --dispose relocate) under both checkers: experiment1 and
# fig1_planar (its boxes stand 5 mm above the table) with mcr and rrtconnect must pass
# `duet validate` and scripts/resim.py; then mutations of experiment1's relocated plan, one per
# placement rule (docs/validation.md, rule P; tests/cli/relocation_mutations.py writes them),
# must fail both, each with its rule's message:
#  P6 place_pose 5 mm from where the arm lets go; P2 tilted 0.2 rad about x; P3 set down 1 cm
#  above the table; P5 set down 2 cm from the centre of an object standing then; P4 a place
#  region away from every place; C1/C4 the other arm driven through the placed object after
#  the plan's end; P6 released 0.3 s early, still above the table.
# Usage: relocation_test.sh DUET_BINARY SOURCE_DIR
set -u
duet=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
. "$src/tests/cli/plan_check.sh"
for scene in experiment1 fig1_planar; do
  for planner in mcr rrtconnect; do
    plan_validate_resim "$scene" "$planner" "$tmp/$scene-$planner.json" --dispose relocate &&
      grep -q '"relocations"' "$tmp/$scene-$planner.json" ||
      fail "$scene/$planner: no relocation in the plan"
  done
done

scene=$src/data/scenes/experiment1.yaml
plan=$tmp/experiment1-mcr.json
[ -s "$plan" ] || { echo "FAIL: no relocated plan of experiment1"; exit 1; }
mkdir "$tmp/m"
/usr/bin/python3 "$src/tests/cli/relocation_mutations.py" "$scene" "$plan" "$tmp/m" >"$tmp/list" ||
  { echo "FAIL: the mutations were not written"; exit 1; }
while IFS="$(printf '\t')" read -r name mscene duet_text resim_text; do
  "$duet" validate "$mscene" "$tmp/m/$name.json" >"$tmp/out" 2>&1
  rc=$?
  if [ "$rc" -ne 1 ]; then
    fail "$name: duet validate exited $rc, expected 1: $(cat "$tmp/out")"
  elif ! grep -qF -- "$duet_text" "$tmp/out"; then
    fail "$name: expected '$duet_text' in: $(cat "$tmp/out")"
  else
    echo "ok: $name: $(head -c 200 "$tmp/out")"
  fi
  /usr/bin/python3 "$src/scripts/resim.py" "$mscene" "$tmp/m/$name.json" --robot-dir "$src/data/robots" \
    >"$tmp/resim" 2>&1
  rc=$?
  if [ "$rc" -ne 1 ]; then
    fail "$name: resim.py exited $rc, expected 1: $(tail -3 "$tmp/resim")"
  elif ! grep -qE -- "$resim_text" "$tmp/resim"; then
    fail "$name: expected /$resim_text/ from resim.py in: $(grep -E 'PLACE|PENETRATION|SUMMARY' "$tmp/resim" | head -5)"
  else
    echo "ok: $name (resim.py): $(grep -E -- "$resim_text" "$tmp/resim" | head -1 | cut -c1-200)"
  fi
done <"$tmp/list"
[ "$(wc -l <"$tmp/list")" -eq 7 ] || fail "expected 7 mutations, got $(wc -l <"$tmp/list")"

[ "$failures" -eq 0 ] && echo "relocated plans pass, all relocation mutations rejected" && exit 0
echo "$failures failure(s)"
exit 1
