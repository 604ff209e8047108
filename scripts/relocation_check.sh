#!/usr/bin/env bash
# Relocation against drop on generated dense scenes: for N scenes (8 to 14 objects), plans each
# with --dispose drop and --dispose relocate (planner $PLANNER, default mcr), validates every
# relocated plan with duet validate and scripts/resim.py, and prints one line per scene and a
# summary: solved by drop, solved by relocate, relocated solved / drop solved (the target is at
# least 95 %), invalid plans by either checker (the target is 0), and each relocate "no" with
# its reason.
# usage: scripts/relocation_check.sh [N=200] [first_seed=1]
#   Env: DUET (binary), PLANNER (mcr | rrtconnect), OBJECTIVE (removals | makespan),
#        RESIM=0 to skip scripts/resim.py (slow: about a second a plan), CHECK=0 to skip both
#        checkers, KEEP=DIR to keep each scene and its two plans there (seed-N.yaml,
#        seed-N.drop.json, seed-N.relocate.json)
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-200}
first=${2:-1}
duet=${DUET:-$root/build/bin/duet}
planner=${PLANNER:-mcr}
objective=${OBJECTIVE:-removals}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
drop=0 relocated=0 both=0 invalid=0 scenes=0 relocations=0
for ((i = 0; i < n; i++)); do
  seed=$((first + i))
  objects=$((8 + seed % 7))
  "$duet" generate --objects "$objects" --seed "$seed" -o "$tmp/s.yaml" 2>/dev/null || continue
  scenes=$((scenes + 1))
  common=(--planner "$planner" --objective "$objective" -q)
  "$duet" plan "$tmp/s.yaml" "${common[@]}" --dispose drop --json "$tmp/d.json" 2>/dev/null
  d=$?
  "$duet" plan "$tmp/s.yaml" "${common[@]}" --dispose relocate --json "$tmp/r.json" 2>/dev/null
  r=$?
  if [[ -n ${KEEP:-} ]]; then
    mkdir -p "$KEEP"
    cp "$tmp/s.yaml" "$KEEP/seed-$seed.yaml"
    cp "$tmp/d.json" "$KEEP/seed-$seed.drop.json"
    cp "$tmp/r.json" "$KEEP/seed-$seed.relocate.json"
  fi
  ((d == 0)) && drop=$((drop + 1))
  line="seed $seed ($objects objects): drop $([[ $d == 0 ]] && echo solved || echo no)"
  if ((r == 0)); then
    relocated=$((relocated + 1))
    ((d == 0)) && both=$((both + 1))
    k=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["stats"].get("relocations", 0))' "$tmp/r.json")
    relocations=$((relocations + k))
    verdict=valid
    [[ ${CHECK:-1} == 0 ]] && verdict=unchecked
    if [[ $verdict == valid ]] && ! "$duet" validate "$tmp/s.yaml" "$tmp/r.json" >"$tmp/v" 2>&1; then
      verdict="INVALID by duet validate: $(tail -1 "$tmp/v")"
    fi
    if [[ ${RESIM:-1} != 0 && $verdict == valid ]]; then
      /usr/bin/python3 "$root/scripts/resim.py" "$tmp/s.yaml" "$tmp/r.json" >"$tmp/v" 2>&1 ||
        verdict="INVALID by resim.py: $(tail -1 "$tmp/v")"
    fi
    [[ $verdict == valid || $verdict == unchecked ]] || invalid=$((invalid + 1))
    line+=", relocate solved ($k set down), $verdict"
  elif ((r == 1)); then
    reason=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reason"])' "$tmp/r.json")
    line+=", relocate no: $reason"
  else
    line+=", relocate exit $r"
  fi
  echo "$line"
done
echo "scenes $scenes, planner $planner, objective $objective"
echo "solved: drop $drop, relocate $relocated, both $both; objects set down $relocations"
if ((drop > 0)); then
  echo "relocate solves $((100 * both / drop)) % of what drop solves"
fi
echo "invalid relocated plans: $invalid"
((invalid == 0))
