"""Plan a shipped scene and print its steps.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_scene.py [scene.yaml]
"""
import argparse
import os

import duet

p = argparse.ArgumentParser()
p.add_argument("scene", nargs="?",
               default=os.path.join(duet.data_directory(), "scenes", "experiment1.yaml"))
p.add_argument("--planner", default="mcr", choices=["mcr", "rrtconnect"])
p.add_argument("--out", help="directory for the plan JSON (optional)")
a = p.parse_args()

scene = duet.load_scene(a.scene)
plan = duet.plan(scene, planner=a.planner)
print("%s: %s, %d removals, %d steps, makespan %s s" % (
    scene.name, plan.status, plan.removals, len(plan.steps), plan.makespan))
if plan.status != "solved":
    print("reason:", plan.reason)
for i, step in enumerate(plan.steps, 1):
    cells = []
    for arm in ("R1", "R2"):
        act = step[arm]
        cells.append("%s: %s" % (arm, "-" if act is None else "%s %s (after %s)" % (
            act["action"], act["object"], ", ".join(act["blocking_set"]) or "nothing")))
    print("step %d  %s" % (i, "   ".join(cells)))
check = duet.validate(scene, plan) if plan.status == "solved" else None
if check is not None:
    print("validation:", "valid" if check.valid else "invalid: " + check.first_violation)
if a.out:
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "plan.json"), "w") as f:
        f.write(plan.to_json())
raise SystemExit(0 if check is None or check.valid else 1)
