#!/usr/bin/env bash
# Soak: generate N random scenes (6 to 15 objects), plan each with the given planners, validate
# every solved plan independently, and count solved / no solution / invalid / errors.
# usage: scripts/soak.sh [N=1000] [planners="mcr rrtconnect"] [first_seed=1]
# Env: DUET (binary, default build/bin/duet), SOAK_DIR (kept scenes of failures, default out/soak).
# Every outcome is also appended to $SOAK_DIR/results.txt ("seed planner outcome"), so a run
# cut short can still be counted.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-1000}
planners=${2:-"mcr rrtconnect"}
first=${3:-1}
duet=${DUET:-$root/build/bin/duet}
dir=${SOAK_DIR:-$root/out/soak}
mkdir -p "$dir"
results="$dir/results.txt"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$(date +%s%N)
declare -A solved nosol invalid errors
for p in $planners; do solved[$p]=0; nosol[$p]=0; invalid[$p]=0; errors[$p]=0; done
for ((i = 0; i < n; i++)); do
  seed=$((first + i))
  objects=$((6 + seed % 10))
  scene="$tmp/scene.yaml"
  if ! "$duet" generate --objects "$objects" --seed "$seed" -o "$scene" 2>"$tmp/err"; then
    echo "seed $seed: generate failed: $(cat "$tmp/err")"
    for p in $planners; do errors[$p]=$((errors[$p] + 1)); done
    continue
  fi
  for p in $planners; do
    timeout 300 "$duet" plan "$scene" --planner "$p" --json "$tmp/plan.json" -q 2>"$tmp/err"
    code=$?
    outcome=error
    case $code in
      0)
        if "$duet" validate "$scene" "$tmp/plan.json" >"$tmp/val" 2>&1; then
          solved[$p]=$((solved[$p] + 1))
          outcome=solved
        else
          invalid[$p]=$((invalid[$p] + 1))
          outcome=invalid
          cp "$scene" "$dir/invalid_${p}_seed${seed}.yaml"
          cp "$tmp/plan.json" "$dir/invalid_${p}_seed${seed}.json"
          echo "seed $seed $p: INVALID: $(head -c 300 "$tmp/val")"
        fi ;;
      1) nosol[$p]=$((nosol[$p] + 1)); outcome=no_solution ;;
      *)
        errors[$p]=$((errors[$p] + 1))
        cp "$scene" "$dir/error_${p}_seed${seed}.yaml"
        echo "seed $seed $p: exit $code: $(head -c 300 "$tmp/err")" ;;
    esac
    echo "$seed $p $outcome" >>"$results"
  done
  if [[ -t 2 ]]; then printf '\r%d/%d scenes' $((i + 1)) "$n" >&2; fi
done
[[ -t 2 ]] && echo >&2
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
bad=0
for p in $planners; do
  echo "$p: $n scenes: solved ${solved[$p]}, no solution ${nosol[$p]}, invalid ${invalid[$p]}, errors ${errors[$p]}"
  bad=$((bad + invalid[$p] + errors[$p]))
done
echo "elapsed $((elapsed_ms / 1000)).$(printf %03d $((elapsed_ms % 1000))) s"
exit $((bad > 0))
