#!/usr/bin/env python3
"""Lay out the shipped experiment scenes so that Duet's task graph resembles the paper's.

The paper (section V, Figs. 1-3) gives, per object and arm, the blocking set its planner found.
This script scores a candidate layout by running `duet plan --json` on it and comparing the
resulting task graph (every explored node's per-arm state and blocking set) and the plan's steps
against that narrative, and improves the layout by a seeded random local search (move one or two
objects a little; keep the move when the score does not get worse). Python 3 standard library only.

  scripts/design_scene.py search experiment1 --duet build-exp/bin/duet --iters 150 -o data/scenes/experiment1.yaml
  scripts/design_scene.py score data/scenes/experiment1.yaml experiment1 --duet build-exp/bin/duet
  scripts/design_scene.py probe --duet build-exp/bin/duet      # per-arm reachability grid

Score = 0 means the graph and the plan are exactly the paper's (over the objects the paper names).
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

# ---------------------------------------------------------------------------------------------
# The paper's narratives. Per object: {arm: None (arm cannot reach it) | [blocking objects]}.
# Objects left out are not constrained. `steps`: the paper's plan, (R1 action, R2 action).
NARRATIVES = {
    "experiment1": {
        "graph": {
            "O1": {"R1": ["O2", "O6", "O7"], "R2": ["O4", "O5"]},
            "O4": {"R1": None, "R2": []},
            "O5": {"R1": None, "R2": []},
            "O2": {"R1": ["O3", "O7"], "R2": ["O1"]},
            "O3": {"R1": ["O7"], "R2": ["O2"]},
            "O7": {"R1": [], "R2": []},
        },
        "steps": [("remove O7", "remove O4"), ("remove O3", "remove O5"),
                  ("grasp O2", "grasp O1")],
    },
    "experiment2": {
        "graph": {
            "O1": {"R1": ["O2", "O6"], "R2": ["O4"]},
            "O4": {"R1": None, "R2": []},
            "O2": {"R1": ["O6"], "R2": None},
            "O6": {"R1": [], "R2": ["O2"]},
        },
        "steps": [("remove O6", "remove O4"), ("grasp O2", "grasp O1")],
    },
    "fig1_planar": {
        "graph": {
            "O1": {"R1": ["O4"], "R2": ["O5", "O7"]},
            "O4": {"R1": [], "R2": []},
            "O2": {"R1": ["O6"], "R2": ["O4"]},
        },
        # The paper: one arm removes O4 (either), then R1 grasps O1 and R2 grasps O2.
        "steps": [("remove O4", "-"), ("grasp O1", "grasp O2")],
        "either_arm_first": True,
    },
}

# Also run `duet validate` on every plan (set by --validate); an invalid plan scores as exit 3.
VALIDATE = False

# Region where objects may be placed, per robot: (xmin, xmax, ymax).
REGIONS = {"dual_ur5": (0.35, 0.85, 0.45), "planar_dual": (0.1, 1.0, 0.6)}


# ---------------------------------------------------------------------------------------------
# Scenes as plain data: {"name", "robot", "targets", "objects": [{id, shape, size, x, y}]}
def object_yaml(o):
    if o["shape"] == "cylinder":
        r, h = o["radius"], o["height"]
        return (f"  - {{id: {o['id']}, shape: cylinder, radius: {r}, height: {h}, "
                f"xyz: [{o['x']:.3f}, {o['y']:.3f}, {o.get('z', h / 2):.4g}]}}")
    s, h = o["side"], o["height"]
    return (f"  - {{id: {o['id']}, shape: box, size: [{s}, {s}, {h}], "
            f"xyz: [{o['x']:.3f}, {o['y']:.3f}, {o.get('z', h / 2):.4g}]}}")


def scene_yaml(scene, header=""):
    lines = [header.rstrip()] if header else []
    lines += [f"name: {scene['name']}", f"robot: {scene['robot']}", "seed: 1", "objects:"]
    lines += [object_yaml(o) for o in scene["objects"]]
    lines.append("targets: [" + ", ".join(scene["targets"]) + "]")
    if scene.get("assign"):
        lines.append("assign: {" + ", ".join(f"{k}: {v}" for k, v in scene["assign"].items()) + "}")
    return "\n".join(lines) + "\n"


def footprint(o):
    return o["radius"] if o["shape"] == "cylinder" else o["side"] / math.sqrt(2)


def feasible(scene, gap=0.012):
    xmin, xmax, ymax = REGIONS[scene["robot"]]
    objs = scene["objects"]
    for i, a in enumerate(objs):
        if not (xmin <= a["x"] <= xmax and abs(a["y"]) <= ymax):
            return False
        for b in objs[i + 1:]:
            if math.hypot(a["x"] - b["x"], a["y"] - b["y"]) < footprint(a) + footprint(b) + gap:
                return False
    return True


def load_scene_yaml(path):
    """Reads back a scene this script wrote (one object per line, flow style)."""
    import re
    scene = {"objects": [], "targets": [], "assign": {}}
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        m = re.match(r"^(name|robot): (\S+)", line)
        if m:
            scene[m.group(1)] = m.group(2)
        if line.startswith("targets:"):
            scene["targets"] = [t.strip() for t in line.split("[")[1].split("]")[0].split(",")]
        if line.startswith("assign:"):
            body = line.split("{")[1].split("}")[0]
            scene["assign"] = dict(p.strip().split(": ") for p in body.split(","))
        m = re.search(r"id: (\w+), shape: (\w+)", line)
        if m:
            nums = [float(v) for v in re.findall(r"-?\d+\.?\d*(?:e-?\d+)?", line.split("shape")[1])]
            o = {"id": m.group(1), "shape": m.group(2)}
            if o["shape"] == "cylinder":
                o["radius"], o["height"], o["x"], o["y"], o["z"] = nums[0:5]
            else:
                o["side"], o["height"], o["x"], o["y"], o["z"] = nums[0], nums[2], nums[3], nums[4], nums[5]
            scene["objects"].append(o)
    return scene


# ---------------------------------------------------------------------------------------------
def run_plan(duet, scene, planner="mcr", seed=None):
    """Plans the scene; returns (exit code, {id: node}, [(R1 action, R2 action)])."""
    with tempfile.TemporaryDirectory() as tmp:
        path, out = os.path.join(tmp, "scene.yaml"), os.path.join(tmp, "plan.json")
        with open(path, "w") as f:
            f.write(scene_yaml(scene))
        cmd = [duet, "plan", path, "--planner", planner, "--json", out, "-q"]
        if seed is not None:
            cmd += ["--seed", str(seed)]
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE).returncode
        if rc == 2 or not os.path.exists(out):
            return rc, None, None
        plan = json.load(open(out))
        if rc == 0 and VALIDATE:
            # A plan that `duet validate` rejects counts as no plan (exit 3 here).
            v = subprocess.run([duet, "validate", path, out], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL).returncode
            if v != 0:
                rc = 3
    nodes = {n["id"]: n for n in plan["graph"]["nodes"]}
    steps = []
    for s in plan["steps"]:
        pair = []
        for arm in ("R1", "R2"):
            a = s.get(arm)
            pair.append(f"{a['action']} {a['object']}" if a else "-")
        steps.append(tuple(pair))
    return rc, nodes, steps


def is_loop(node, arm):
    return "loop" in (node.get("null_reasons", {}).get(arm) or "")


def score(narrative, rc, nodes, steps):
    """0 = the paper's graph and plan; larger = further away. Returns (score, list of notes)."""
    if nodes is None:
        return 1000.0, ["bad input"]
    total, notes = 0.0, []
    for obj, arms in narrative["graph"].items():
        node = nodes.get(obj)
        for arm, want in arms.items():
            if node is None or node["states"][arm] == "Empty":
                total += 3
                notes.append(f"{obj}/{arm}: not explored")
                continue
            state, got = node["states"][arm], sorted(node["blocking_sets"][arm])
            unreachable = state == "Null" and not got and not is_loop(node, arm)
            if want is None:
                if not unreachable:
                    total += 3
                    notes.append(f"{obj}/{arm}: want cannot-reach, got {state} {got}")
            elif unreachable:
                total += 2 + len(want)
                notes.append(f"{obj}/{arm}: want {want}, got cannot-reach")
            else:
                diff = set(want) ^ set(got)
                total += len(diff)
                if diff:
                    notes.append(f"{obj}/{arm}: want {sorted(want)}, got {got}")
    extra = [i for i in nodes if i not in narrative["graph"] and any(
        nodes[i]["states"][a] != "Empty" for a in ("R1", "R2"))]
    total += 0.5 * len(extra)
    if extra:
        notes.append(f"extra explored nodes {extra}")
    want_steps = narrative["steps"]
    if rc != 0:
        total += 10
        notes.append(f"exit {rc}")
    else:
        got = list(steps)
        if narrative.get("either_arm_first") and got and got[0] == ("-", want_steps[0][0]):
            got[0] = want_steps[0]
        if got != want_steps:
            total += 2 + sum(1 for a, b in zip(got, want_steps) if a != b) + \
                abs(len(got) - len(want_steps))
            notes.append(f"steps {got}")
    return total, notes


# ---------------------------------------------------------------------------------------------
def perturb(scene, rng, sigma):
    s = json.loads(json.dumps(scene))
    movable = [o for o in s["objects"] if not o.get("pinned")]
    for o in rng.sample(movable, k=min(len(movable), rng.choice([1, 1, 2]))):
        o["x"] = round(o["x"] + rng.gauss(0, sigma), 3)
        o["y"] = round(o["y"] + rng.gauss(0, sigma), 3)
    return s


def search(duet, name, scene, iters, seed, sigma, planner, log, on_improve=None):
    narrative = NARRATIVES[name]
    rng = random.Random(seed)
    rc, nodes, steps = run_plan(duet, scene, planner)
    best, notes = score(narrative, rc, nodes, steps)
    print(f"start: {best} {notes}", file=log, flush=True)
    for it in range(iters):
        cand = perturb(scene, rng, sigma)
        if not feasible(cand):
            continue
        rc, nodes, steps = run_plan(duet, cand, planner)
        sc, cnotes = score(narrative, rc, nodes, steps)
        if sc <= best:
            improved = sc < best
            scene, best, notes = cand, sc, cnotes
            if improved:
                print(f"iter {it}: {sc} {cnotes}", file=log, flush=True)
                if on_improve:
                    on_improve(scene, best, notes)
        if best == 0:
            break
    return scene, best, notes


def probe(duet, robot, log):
    xmin, xmax, ymax = REGIONS[robot]
    xs = [round(xmin + i * (xmax - xmin) / 5, 3) for i in range(6)]
    ys = [round(-ymax + i * ymax / 3, 3) for i in range(7)]
    for x in xs:
        row = []
        for y in ys:
            o = {"id": "O1", "shape": "cylinder", "radius": 0.03, "height": 0.14, "x": x, "y": y}
            if robot == "planar_dual":
                o = {"id": "O1", "shape": "box", "side": 0.05, "height": 0.06, "x": x, "y": y}
            rc, nodes, _ = run_plan(duet, {"name": "probe", "robot": robot, "targets": ["O1"],
                                           "objects": [o]})
            st = nodes["O1"]["states"] if nodes else {"R1": "?", "R2": "?"}
            row.append(f"{st['R1'][0]}{st['R2'][0]}")
        print(f"x={x:5.2f} " + " ".join(row), file=log, flush=True)
    print("columns y = " + " ".join(f"{y:+.2f}" for y in ys) +
          "  (letters: R1 state, R2 state: F free, N null)", file=log)


def topview(scene, path, plan_nodes=None):
    """Top view of the table (x up the page, y to the left, as seen from behind the robot)."""
    robot = scene["robot"]
    xmin, xmax, ymax = (0.2, 1.0, 0.6) if robot == "dual_ur5" else (0.0, 1.05, 0.7)
    bases = {"dual_ur5": 0.3, "planar_dual": 0.35}[robot]
    scale, pad = 420.0, 30.0
    w, h = 2 * ymax * scale + 2 * pad, (xmax - xmin + 0.1) * scale + 2 * pad

    def px(x, y):  # world -> picture: y to the left, x upwards
        return pad + (ymax - y) * scale, pad + (xmax - x) * scale

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0f}" height="{h:.0f}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{w:.0f}" height="{h:.0f}" fill="white"/>']
    rx, ry = REGIONS[robot][:2], REGIONS[robot][2]
    x0, y0 = px(rx[1], ry)
    out.append(f'<rect x="{x0:.1f}" y="{y0:.1f}" width="{2 * ry * scale:.1f}" '
               f'height="{(rx[1] - rx[0]) * scale:.1f}" fill="#f4efe6" stroke="#b9a98a" '
               f'stroke-dasharray="4 3"/>')
    lx, ly = px(rx[1], ry)
    out.append(f'<text x="{lx + 4:.1f}" y="{ly + 14:.1f}" fill="#8a7a5a">reachable region '
               f'x {rx[0]}..{rx[1]}, |y| &lt;= {ry}</text>')
    for name, y in (("R1", bases), ("R2", -bases)):
        cx, cy = px(min(xmin + 0.02, 0.0) if robot == "planar_dual" else xmin - 0.0, y)
        cx, cy = px(0.0 if robot == "planar_dual" else xmin, y)
        out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="14" fill="#555"/>')
        out.append(f'<text x="{cx:.1f}" y="{cy + 4:.1f}" fill="white" text-anchor="middle">'
                   f'{name}</text>')
    targets = set(scene["targets"])
    for o in scene["objects"]:
        cx, cy = px(o["x"], o["y"])
        colour = "#3a9d3a" if o["id"] in targets else "#3b6fc4"
        if o["shape"] == "cylinder":
            out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="{o["radius"] * scale:.1f}" '
                       f'fill="{colour}" stroke="black"/>')
        else:
            s = o["side"] * scale
            out.append(f'<rect x="{cx - s / 2:.1f}" y="{cy - s / 2:.1f}" width="{s:.1f}" '
                       f'height="{s:.1f}" fill="{colour}" stroke="black"/>')
        out.append(f'<text x="{cx:.1f}" y="{cy - (o.get("radius") or o.get("side", 0) / 2) * scale - 4:.1f}" '
                   f'text-anchor="middle">{o["id"]}</text>')
    ax, ay = pad, h - pad / 2
    out.append(f'<text x="{ax:.1f}" y="{ay:.1f}">{scene["name"]} ({robot}), top view: '
               f'x away from the robot (up), y to its left; green = targets</text>')
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("search")
    s.add_argument("name", choices=sorted(NARRATIVES))
    s.add_argument("--start", help="scene YAML to start from (default: the built-in layout)")
    s.add_argument("--iters", type=int, default=100)
    s.add_argument("--seed", type=int, default=1)
    s.add_argument("--sigma", type=float, default=0.03)
    s.add_argument("--planner", default="mcr")
    s.add_argument("-o", "--output", required=True)
    c = sub.add_parser("score")
    c.add_argument("scene")
    c.add_argument("name", choices=sorted(NARRATIVES))
    c.add_argument("--planner", default="mcr")
    t = sub.add_parser("topview")
    t.add_argument("scene")
    t.add_argument("-o", "--output", required=True)
    p = sub.add_parser("probe")
    p.add_argument("--robot", default="dual_ur5")
    for q in (s, c, p, t):
        q.add_argument("--duet", default="build/bin/duet")
    for q in (s, c):
        q.add_argument("--validate", action="store_true",
                       help="count a plan that duet validate rejects as no plan")
    args = ap.parse_args()
    global VALIDATE
    VALIDATE = getattr(args, "validate", False)

    if args.cmd == "topview":
        topview(load_scene_yaml(args.scene), args.output)
        return 0
    if args.cmd == "probe":
        probe(args.duet, args.robot, sys.stdout)
        return 0
    if args.cmd == "score":
        scene = load_scene_yaml(args.scene)
        rc, nodes, steps = run_plan(args.duet, scene, args.planner)
        sc, notes = score(NARRATIVES[args.name], rc, nodes, steps)
        print(f"score {sc}")
        for i, n in (nodes or {}).items():
            show = {a: (n["states"][a], n["blocking_sets"][a], n["null_reasons"][a])
                    for a in ("R1", "R2")}
            print(f"  node {i}: {show}")
        print(f"  steps {steps}")
        for n in notes:
            print("  " + n)
        return 0
    def write(scene, best, notes):  # best so far, so an interrupted search keeps its result
        header = (f"# Laid out by scripts/design_scene.py (search {args.name}, seed {args.seed}); "
                  f"score {best} against the paper's narrative.\n")
        header += "".join(f"# differs: {n}\n" for n in notes)
        with open(args.output, "w") as f:
            f.write(scene_yaml(scene, header))

    scene = load_scene_yaml(args.start)
    scene, best, notes = search(args.duet, args.name, scene, args.iters, args.seed, args.sigma,
                                args.planner, sys.stderr, write)
    write(scene, best, notes)
    print(f"score {best}; wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
