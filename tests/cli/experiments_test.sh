#!/bin/sh
# The paper's experiments, end to end through the CLI.
#  1. Each shipped scene plans (exit 0) with both planners, the plan validates (exit 0) and
#     re-simulates clean under scripts/resim.py; mcr gives the paper's steps.
#  2. The abstract problems of Fig. 1 and Experiments 1 and 2 print the paper's step tables.
#  3. Issue 12's scenes (data/scenes/clutter: a shelf, a ringed target, cubbies), where mcr on
#     its first roadmap said "no" though a plan exists, plan and validate as in 1 (rrtconnect is
#     the independent witness that a plan exists); with no budget to grow into, mcr's "no" says
#     it is not proven and names the budget.
# Usage: experiments_test.sh DUET_BINARY SOURCE_DIR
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

for scene in fig1_planar experiment1 experiment2 clutter/shelf clutter/ring clutter/cubbies; do
  file=$src/data/scenes/$scene.yaml
  for planner in mcr rrtconnect; do
    plan=$tmp/$(basename "$scene")-$planner.json
    "$duet" plan "$file" --planner "$planner" --json "$plan" -q 2>"$tmp/err"
    rc=$?
    if [ "$rc" -ne 0 ]; then
      fail "$scene/$planner: duet plan exited $rc: $(cat "$tmp/err")"
      continue
    fi
    "$duet" validate "$file" "$plan" >"$tmp/out" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
      echo "ok: $scene/$planner plans and validates"
    else
      fail "$scene/$planner: duet validate exited $rc: $(cat "$tmp/out")"
    fi
    # The independent re-simulation (its own URDF reading, kinematics and geometry).
    /usr/bin/python3 "$src/scripts/resim.py" "$file" "$plan" --robot-dir "$src/data/robots" \
      >"$tmp/resim" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
      echo "ok: $scene/$planner re-simulates clean: $(grep SUMMARY "$tmp/resim" | cut -c1-120)"
    else
      fail "$scene/$planner: resim.py exited $rc: $(tail -5 "$tmp/resim")"
    fi
  done
  # The paper's step sequence from mcr (the default planner).
  got=$("$duet" plan "$file" | awk '/^[0-9]+ /{print $1, $2, $3, $4, $5}' | sed 's/ [0-9.]*$//')
  case $scene in
    experiment1) want="1 remove O7 remove O4
2 remove O3 remove O5
3 grasp O2 grasp O1" ;;
    experiment2) want="1 remove O6 remove O4
2 grasp O2 grasp O1" ;;
    fig1_planar) want="1 remove O4 -
2 grasp O1 grasp O2" ;;
    *) continue ;;
  esac
  if [ "$got" = "$want" ]; then
    echo "ok: $scene gives the paper's steps"
  else
    fail "$scene: steps"
    printf 'expected:\n%s\ngot:\n%s\n' "$want" "$got"
  fi
done

# 4. The same scenes on dual_ur5_official (data/scenes/official: the official UR5 meshes as
#    convex hulls, the cell composed from parts): each plans with mcr (rrtconnect too for
#    experiment1 and experiment2, for time), validates, and re-simulates clean under resim.py
#    (its own STL reading, hulls and self-pair sampling).
for scene in official/experiment1 official/experiment2 official/shelf official/ring official/cubbies; do
  file=$src/data/scenes/$scene.yaml
  case $scene in
    official/experiment1 | official/experiment2) planners="mcr rrtconnect" ;;
    *) planners=mcr ;;
  esac
  for planner in $planners; do
    plan=$tmp/official-$(basename "$scene")-$planner.json
    "$duet" plan "$file" --planner "$planner" --json "$plan" -q 2>"$tmp/err"
    rc=$?
    if [ "$rc" -ne 0 ]; then
      fail "$scene/$planner: duet plan exited $rc: $(cat "$tmp/err")"
      continue
    fi
    "$duet" validate "$file" "$plan" >"$tmp/out" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
      echo "ok: $scene/$planner plans and validates"
    else
      fail "$scene/$planner: duet validate exited $rc: $(cat "$tmp/out")"
    fi
    /usr/bin/python3 "$src/scripts/resim.py" "$file" "$plan" --robot-dir "$src/data/robots" \
      >"$tmp/resim" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
      echo "ok: $scene/$planner re-simulates clean: $(grep SUMMARY "$tmp/resim" | cut -c1-120)"
    else
      fail "$scene/$planner: resim.py exited $rc: $(tail -5 "$tmp/resim")"
    fi
  done
done

# 5. Mutation on the official cell: a fixed 4 cm box put (in a copy of the scene) where R1's
#    forearm hull is halfway through its first trajectory must be found by resim (exit 1, an
#    arm-object penetration of R1_forearm_link_0).
plan=$tmp/official-experiment1-mcr.json
if [ -f "$plan" ]; then
  /usr/bin/python3 - "$src" "$src/data/scenes/official/experiment1.yaml" "$plan" "$tmp/tampered.yaml" <<'PY'
import json, sys
import numpy as np
import yaml
src, scene_path, plan_path, out = sys.argv[1:]
sys.path.insert(0, src + "/scripts")
import resim_model as model
scene = model.Scene(scene_path, src + "/data/robots")
robot = scene.robot
plan = json.load(open(plan_path))
act = next(s["R1"] for s in plan["steps"] if s.get("R1"))
traj = act["trajectory"]
mid = traj["points"][len(traj["points"]) // 2]
q = dict(zip(traj["joint_names"], mid["q"]))
poses = robot.forward({k: np.array([v]) for k, v in q.items()}, 1)
body = next(b for b in robot.bodies if b.name == "R1_forearm_link_0")
centre = (poses[body.link][0] @ body.local)[:3, 3]
spec = yaml.safe_load(open(scene_path))
spec["robot"] = src + "/data/robots/" + str(spec["robot"]) + ".yaml"
spec.setdefault("fixed", [])
spec["fixed"] = (spec["fixed"] or []) + [{"id": "INTRUDER", "shape": "box", "size": [0.04, 0.04, 0.04],
                                           "xyz": [float(v) for v in centre]}]
yaml.safe_dump(spec, open(out, "w"))
PY
  /usr/bin/python3 "$src/scripts/resim.py" "$tmp/tampered.yaml" "$plan" --robot-dir "$src/data/robots" \
    >"$tmp/resim" 2>&1
  rc=$?
  if [ "$rc" -eq 1 ] && grep -q 'PENETRATION arm-object: R1_forearm_link_0 / INTRUDER' "$tmp/resim"; then
    echo "ok: resim flags a box in R1's forearm hull: $(grep 'R1_forearm_link_0 / INTRUDER' "$tmp/resim")"
  else
    fail "tampered official/experiment1: resim exited $rc: $(tail -5 "$tmp/resim")"
  fi
  # and R1's shoulder lift raised by up to 0.5 rad (0.5 sin^2, zero at both ends) on its first
  # approach: the wrist_3 hull goes into the table top
  /usr/bin/python3 - "$plan" "$tmp/shifted.json" <<'PY'
import json, math, sys
plan = json.load(open(sys.argv[1]))
act = next(s["R1"] for s in plan["steps"] if s.get("R1"))
traj = act["trajectory"]
j = traj["joint_names"].index("R1_shoulder_lift_joint")
t0, t1 = traj["points"][0]["t"], act["grasp_t"]
for p in traj["points"]:
    if t0 <= p["t"] <= t1:
        p["q"][j] += 0.5 * math.sin(math.pi * (p["t"] - t0) / (t1 - t0)) ** 2
json.dump(plan, open(sys.argv[2], "w"))
PY
  /usr/bin/python3 "$src/scripts/resim.py" "$src/data/scenes/official/experiment1.yaml" "$tmp/shifted.json" \
    --robot-dir "$src/data/robots" >"$tmp/resim" 2>&1
  rc=$?
  if [ "$rc" -eq 1 ] && grep -q 'PENETRATION arm-cell: R1_wrist_3_link_0 / table_top' "$tmp/resim"; then
    echo "ok: resim flags R1's wrist_3 hull in the table: $(grep 'R1_wrist_3_link_0 / table_top' "$tmp/resim")"
  else
    fail "shifted official/experiment1: resim exited $rc: $(tail -5 "$tmp/resim")"
  fi
fi

"$duet" plan "$src/data/scenes/clutter/shelf.yaml" --budget 300 --json "$tmp/small.json" -q 2>/dev/null
rc=$?
if [ "$rc" -eq 1 ] && grep -q 'not proven.*budget 302 (--budget)' "$tmp/small.json"; then
  echo "ok: shelf with --budget 300 says no, not proven, naming the budget"
elif [ "$rc" -ne 0 ]; then
  fail "shelf --budget 300: exit $rc, $(grep -o '"reason":[^}]*' "$tmp/small.json")"
fi

# Step tables: "step R1 R2" rows, whitespace-normalised.
steps() {
  "$duet" plan "$src/data/problems/$1.yaml" | awk '/^[0-9]+ /{$1=$1; print}'
}
check_steps() {
  got=$(steps "$1")
  if [ "$got" != "$2" ]; then
    fail "$1: step table"
    printf 'expected:\n%s\ngot:\n%s\n' "$2" "$got"
  else
    echo "ok: $1 prints the paper's steps"
  fi
}
# Fig. 1: one arm removes O4, then R1 grasps O1 and R2 grasps O2.
fig1=$(steps fig1)
case "$fig1" in
  "1 remove O4 -
2 grasp O1 grasp O2" | "1 - remove O4
2 grasp O1 grasp O2") echo "ok: fig1 prints the paper's steps" ;;
  *) fail "fig1: step table"; printf 'got:\n%s\n' "$fig1" ;;
esac
check_steps experiment1 "1 remove O7 remove O4
2 remove O3 remove O5
3 grasp O2 grasp O1"
check_steps experiment2 "1 remove O6 remove O4
2 grasp O2 grasp O1"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all passed"
