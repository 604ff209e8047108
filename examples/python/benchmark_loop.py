"""A benchmark loop over generated scenes writing a CSV (one row per scene and planner).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/benchmark_loop.py --scenes 20 --out out/
"""
import argparse
import csv
import os
import time

import duet

p = argparse.ArgumentParser()
p.add_argument("--scenes", type=int, default=6)
p.add_argument("--objects", type=int, default=8)
p.add_argument("--planners", default="mcr,rrtconnect")
p.add_argument("--out", default=".", help="directory for benchmark.csv")
a = p.parse_args()

os.makedirs(a.out, exist_ok=True)
path = os.path.join(a.out, "benchmark.csv")
with open(path, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["seed", "objects", "planner", "status", "removals", "steps", "makespan_s",
                "planning_s", "valid"])
    for seed in range(1, a.scenes + 1):
        scene = duet.load_scene(duet.generate(a.objects, seed))
        for planner in a.planners.split(","):
            t0 = time.perf_counter()
            plan = duet.plan(scene, planner=planner)
            elapsed = time.perf_counter() - t0
            valid = duet.validate(scene, plan).valid if plan.status == "solved" else ""
            w.writerow([seed, a.objects, planner, plan.status, plan.removals, len(plan.steps),
                        round(plan.makespan, 6) if plan.makespan is not None else "", round(elapsed, 4),
                        valid])
            if valid is False:
                raise SystemExit("seed %d %s: invalid plan" % (seed, planner))
print("wrote", path)
