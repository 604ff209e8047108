#!/usr/bin/env bash
# The makespan objective on generated scenes: per scene, the default objective's plan (removals,
# makespan) against `--objective makespan`'s (removals, makespan, planning wall time), both
# plans checked by `duet validate` and the makespan one re-simulated by scripts/resim.py; then
# the mean makespans and the mean reduction over the scenes both solved.
# usage: scripts/makespan_bench.sh [N=40] [min_objects=8] [max_objects=12] [first_seed=1]
# Scene i (0-based) has min_objects + i % (max_objects - min_objects + 1) objects and seed
# first_seed + i. Env: DUET (binary, default build/bin/duet), PYTHON (default /usr/bin/python3).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-40}
lo=${2:-8}
hi=${3:-12}
first=${4:-1}
duet=${DUET:-$root/build/bin/duet}
python=${PYTHON:-/usr/bin/python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { "$python" -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['$2'] if '$2' in d else d['stats']['$2'])" "$1"; }
printf '%-24s %9s %12s %9s %12s %10s %7s %7s\n' scene removals makespan_s removals makespan_s wall_ms valid resim
printf '%-24s %22s %32s\n' "" "(default objective)" "(--objective makespan)"
solved=0 invalid=0 sum_default=0 sum_makespan=0 sum_reduction=0 shorter=0 sum_wall=0
for ((i = 0; i < n; i++)); do
  objects=$((lo + i % (hi - lo + 1)))
  seed=$((first + i))
  name="n${objects}_s${seed}"
  "$duet" generate --objects "$objects" --seed "$seed" -o "$tmp/scene.yaml" >/dev/null || exit 2
  if ! "$duet" plan "$tmp/scene.yaml" --json "$tmp/default.json" -q 2>/dev/null; then
    printf '%-24s %s\n' "$name" "no solution"
    continue
  fi
  line=$("$duet" plan "$tmp/scene.yaml" --objective makespan --json "$tmp/makespan.json" | grep '^removals')
  wall=$(echo "$line" | sed -n 's/.*wall \([0-9.]*\) ms.*/\1/p')
  valid=yes
  "$duet" validate "$tmp/scene.yaml" "$tmp/default.json" >/dev/null 2>&1 || valid=no
  "$duet" validate "$tmp/scene.yaml" "$tmp/makespan.json" >/dev/null 2>&1 || valid=no
  resim=$("$python" "$root/scripts/resim.py" "$tmp/scene.yaml" "$tmp/makespan.json" 2>&1 | grep -o 'VALID\|INVALID' | head -1)
  [ "$valid" = yes ] && [ "$resim" = VALID ] || invalid=$((invalid + 1))
  d_rem=$(field "$tmp/default.json" removals) d_mk=$(field "$tmp/default.json" makespan)
  m_rem=$(field "$tmp/makespan.json" removals) m_mk=$(field "$tmp/makespan.json" makespan)
  printf '%-24s %9s %12s %9s %12s %10s %7s %7s\n' "$name" "$d_rem" "$d_mk" "$m_rem" "$m_mk" "$wall" "$valid" "$resim"
  solved=$((solved + 1))
  read -r sum_default sum_makespan sum_reduction shorter sum_wall < <("$python" -c "
d, m = $d_mk, $m_mk
print($sum_default + d, $sum_makespan + m, $sum_reduction + (d - m) / d, $shorter + (m < d - 1e-9), $sum_wall + $wall)")
done
"$python" -c "
s = $solved
print(f'$n scenes ($lo-$hi objects, seeds $first-$((first + n - 1))): {s} solved, $invalid invalid, $shorter shorter under --objective makespan')
if s:
    print(f'mean makespan {$sum_default / s:.2f} -> {$sum_makespan / s:.2f} s, mean reduction {100 * $sum_reduction / s:.1f} %, mean planning wall {$sum_wall / s:.0f} ms')
"
[ "$invalid" -eq 0 ]
