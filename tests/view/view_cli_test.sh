#!/usr/bin/env bash
# `duet view` and `duet render` end to end: one-line errors with exit 2, self-contained pages
# for both shipped robots and for a scene without a plan, SVG output.
# usage: view_cli_test.sh DUET_BINARY SOURCE_DIR WORK_DIR
set -u
duet=$1
src=$2
work=$3
mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {
  local code=$1
  shift
  timeout 120 "$@" >"$work/out" 2>"$work/err"
  local got=$?
  [[ $got -eq $code ]] || fail "exit $got (expected $code): $* -- $(head -c 300 "$work/err")"
}
one_line_error() {
  local n
  n=$(wc -l <"$work/err")
  [[ $n -eq 1 ]] || fail "expected one line on stderr, got $n: $(head -c 300 "$work/err")"
  grep -q "$1" "$work/err" || fail "stderr lacks '$1': $(cat "$work/err")"
}
# no_remote FILE: no http(s) reference but XML namespaces and one comment inside three.js.
no_remote() {
  local refs
  refs=$(grep -o 'https\?://[^"'"'"' <>)\]*' "$1" | grep -v -x -e 'http://www.w3.org/2000/svg' \
    -e 'http://www.w3.org/1999/xlink' -e 'http://www.w3.org/1999/xhtml' \
    -e 'https://graphics.stanford.edu/papers/envmap/envmap.pdf' | head -3)
  [[ -z $refs ]] || fail "$1 refers to $refs"
}

e1=$src/data/scenes/experiment1.yaml
expect 0 "$duet" plan "$e1" --json "$work/e1.json" -q
expect 0 "$duet" view "$e1" "$work/e1.json" -o "$work/e1.html"
grep -q 'id="duet-data"' "$work/e1.html" || fail "e1.html has no player data"
grep -q 'The MIT License' "$work/e1.html" || fail "e1.html lacks three.js's licence"
grep -q '<svg' "$work/e1.html" || fail "e1.html lacks the task graph"
no_remote "$work/e1.html"

# A scene without a plan, and the planar robot.
expect 0 "$duet" view "$e1" -o "$work/scene.html"
no_remote "$work/scene.html"
fig1=$src/data/scenes/fig1_planar.yaml
expect 0 "$duet" plan "$fig1" --json "$work/fig1.json" --html "$work/fig1.html" -q
grep -q '"robot":"planar_dual"' "$work/fig1.html" || fail "fig1.html is not for planar_dual"

# Errors: one line, exit 2.
sed 's/"O1"/"Q1"/g' "$work/e1.json" >"$work/other.json"
expect 2 "$duet" view "$e1" "$work/other.json" -o "$work/x.html"
one_line_error "object Q1 is not in scene experiment1"
head -c 2000 "$work/e1.json" >"$work/truncated.json"
expect 2 "$duet" view "$e1" "$work/truncated.json" -o "$work/x.html"
one_line_error "truncated"
sed 's/^robot: .*/robot: no_such_robot/' "$e1" >"$work/unknown_robot.yaml"
expect 2 "$duet" view "$work/unknown_robot.yaml" -o "$work/x.html"
one_line_error "expected a robot description file (robot 'no_such_robot'), got no such file"
expect 2 "$duet" view "$fig1" "$work/e1.json" -o "$work/x.html"
one_line_error "a plan for another scene"
expect 2 "$duet" view "$src/data/scenes/experiment2.yaml" "$work/e1.json" -o "$work/x.html"
one_line_error "a plan for another scene"
expect 2 "$duet" render "$e1" --view side -o "$work/x.svg"
expect 2 "$duet" plan "$src/data/problems/fig1.yaml" --html "$work/x.html"
one_line_error "expected a geometric scene"

# render: a picture per view, objects removed in step 1 gone at the end.
expect 0 "$duet" render "$e1" "$work/e1.json" --t 0 --view top -o "$work/e1_top.svg"
expect 0 "$duet" render "$e1" "$work/e1.json" --t 1000 --view front -o "$work/e1_front.svg"
first=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['steps'][0]; print(next(a['object'] for a in (s['R1'], s['R2']) if a and a['action']=='remove'))" "$work/e1.json")
grep -q "id=\"object-$first\"" "$work/e1_top.svg" || fail "$first not drawn at t=0"
grep -q "id=\"object-$first\"" "$work/e1_front.svg" && fail "$first still drawn at the end"

# render a relocated plan: at the end every relocated object is drawn at its place_pose, and each
# has its place outlined and a line from where it stood.
expect 0 "$duet" plan "$e1" --dispose relocate --json "$work/e1_relocated.json" -q
expect 0 "$duet" render "$e1" "$work/e1_relocated.json" --t 1000 --view top -o "$work/e1_relocated.svg"
python3 - "$work/e1_relocated.json" "$work/e1_relocated.svg" <<'PY' || fail "relocated objects not drawn at their place"
import json, re, sys
plan = json.load(open(sys.argv[1]))
svg = open(sys.argv[2]).read()
placed = [a for s in plan["steps"] for a in (s["R1"], s["R2"]) if a and "place_pose" in a]
assert placed and len(placed) == plan["stats"]["relocations"]
for a in placed:
    o, (x, y, _) = a["object"], a["place_pose"]["xyz"]
    for kind in ("object", "place"):
        m = re.search(r'<circle id="%s-%s" cx="([-0-9.]+)" cy="([-0-9.]+)"' % (kind, o), svg)
        assert m, (kind, o)
        assert abs(float(m.group(1)) + y) < 1e-3 and abs(float(m.group(2)) + x) < 1e-3, (kind, o, m.groups())
    assert 'id="move-%s"' % o in svg, o
PY

# plan JSON part 3: poses at grasp and release, joint velocities.
python3 - "$work/e1.json" <<'PY' || fail "plan JSON lacks the poses or qd"
import json, sys
plan = json.load(open(sys.argv[1]))
for step in plan["steps"]:
    for arm in ("R1", "R2"):
        a = step[arm]
        if not a:
            continue
        for key in ("object_pose", "grasp", "tcp_at_grasp"):
            assert len(a[key]["xyz"]) == 3 and len(a[key]["rpy"]) == 3, key
        assert ("tcp_at_release" in a) == (a["action"] == "remove")
        pts = a["trajectory"]["points"]
        assert all(len(p["qd"]) == len(p["q"]) for p in pts)
        assert max(abs(v) for p in pts for v in p["qd"]) > 0.1
        assert all(v == 0 for v in pts[0]["qd"] + pts[-1]["qd"])
PY

echo "view_cli_test: $failures failure(s)"
[[ $failures -eq 0 ]]
