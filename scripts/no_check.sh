#!/usr/bin/env bash
# Is default mcr's "no solution" true? For N generated dense scenes (6 to 15 objects, as
# scripts/soak.sh), plans each with default mcr; where it answers no, tries the other modes
# (mcr --optimal, rrtconnect, rrtconnect --optimal) and validates what they find. Prints one line
# per scene and a summary: "contradicted" counts scenes where mcr said no and another mode found
# a valid plan (the target is 0), and mcr's remaining no-solution reasons by kind.
# usage: scripts/no_check.sh [N=100] [first_seed=1]   Env: DUET (binary), BUDGET (--budget)
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-100}
first=${2:-1}
duet=${DUET:-$root/build/bin/duet}
extra=()
[[ -n ${BUDGET:-} ]] && extra=(--budget "$BUDGET")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
solved=0 nosol=0 contradicted=0 errors=0
declare -A kinds
for ((i = 0; i < n; i++)); do
  seed=$((first + i))
  objects=$((6 + seed % 10))
  "$duet" generate --objects "$objects" --seed "$seed" -o "$tmp/s.yaml" 2>/dev/null || {
    echo "seed $seed: generate failed"; errors=$((errors + 1)); continue; }
  timeout 600 "$duet" plan "$tmp/s.yaml" --json "$tmp/p.json" -q "${extra[@]}" 2>"$tmp/err"
  code=$?
  if ((code == 0)); then
    solved=$((solved + 1))
    "$duet" validate "$tmp/s.yaml" "$tmp/p.json" >/dev/null 2>&1 || echo "seed $seed: mcr plan INVALID"
    echo "seed $seed: mcr solved"
    continue
  fi
  if ((code != 1)); then
    echo "seed $seed: mcr exit $code: $(head -c 200 "$tmp/err")"; errors=$((errors + 1)); continue
  fi
  nosol=$((nosol + 1))
  reason=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reason"])' "$tmp/p.json")
  case $reason in
    *"(proven)"*) kind=proven ;;
    *"only loops"*) kind="loops (not proven)" ;;
    *unreachable*) kind="unreachable (not proven)" ;;
    *) kind="other (not proven)" ;;
  esac
  kinds[$kind]=$((${kinds[$kind]:-0} + 1))
  other=""
  for mode in "mcr --optimal" "rrtconnect" "rrtconnect --optimal"; do
    read -r -a args <<<"$mode"
    [[ ${args[0]} == mcr ]] && planner=(--planner mcr "${args[@]:1}" "${extra[@]}") ||
      planner=(--planner rrtconnect "${args[@]:1}")
    if timeout 600 "$duet" plan "$tmp/s.yaml" "${planner[@]}" --json "$tmp/o.json" -q 2>/dev/null &&
      "$duet" validate "$tmp/s.yaml" "$tmp/o.json" >/dev/null 2>&1; then
      other=$mode
      break
    fi
  done
  if [[ -n $other ]]; then
    contradicted=$((contradicted + 1))
    cp "$tmp/s.yaml" "${NO_CHECK_DIR:-$tmp}/contradicted_seed$seed.yaml" 2>/dev/null
    echo "seed $seed: mcr no ($kind) but $other solves: $reason"
  else
    echo "seed $seed: mcr no ($kind), no other mode solves: $reason"
  fi
done
echo "scenes $n: mcr solved $solved, no solution $nosol, contradicted $contradicted, errors $errors"
for k in "${!kinds[@]}"; do echo "  no solution, $k: ${kinds[$k]}"; done | sort
