#!/usr/bin/python3
"""Planning time against the number of objects on generated sparse scenes, as CSV and a plot.

  /usr/bin/python3 scripts/object_scaling.py [--duet BIN] [--baseline BIN] [--sizes 20,40,...]
                                             [--seeds 1,2,3] [--out docs/img/object_scaling]
  /usr/bin/python3 scripts/object_scaling.py --plot A.csv [B.csv ...] --out OUT

Generates each scene with `BIN generate --layout sparse --seed S --objects N`, times
`BIN plan SCENE` as a whole process (start-up, loading and planning), and, with --baseline,
the same scene planned by a second binary (sizes it accepts only). Writes OUT.csv (one row per
run: objects, seed, binary, exit code, wall seconds) and OUT.svg (median wall time per size, each
run's point: filled solved, hollow no solution). Needs matplotlib (Debian: python3-matplotlib).
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run(cmd):
    start = time.perf_counter()
    code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    return code, time.perf_counter() - start


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duet", default="build/bin/duet")
    p.add_argument("--baseline", help="a second duet binary to compare with")
    p.add_argument("--baseline-max", type=int, default=120, help="largest size the baseline plans")
    p.add_argument("--sizes", default="20,40,80,120,200,300,400,500")
    p.add_argument("--seeds", default="1,2,3")
    p.add_argument("--out", default="docs/img/object_scaling")
    p.add_argument("--plot", nargs="+", metavar="CSV",
                   help="plot the rows of these CSV files (of earlier runs) into OUT.svg, run nothing")
    a = p.parse_args()
    if a.plot:
        rows = []
        for path in a.plot:
            with open(path) as f:
                rows += [dict(r, objects=int(r["objects"]), exit=int(r["exit"]))
                         for r in csv.DictReader(f)]
        plot(rows, a.out + ".svg")
        return
    sizes = [int(s) for s in a.sizes.split(",")]
    seeds = [int(s) for s in a.seeds.split(",")]
    binaries = [("new", a.duet)] + ([("baseline", a.baseline)] if a.baseline else [])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            for seed in seeds:
                scene = os.path.join(tmp, f"sparse_{n}_{seed}.yaml")
                subprocess.run([a.duet, "generate", "--layout", "sparse", "--seed", str(seed),
                                "--objects", str(n), "-o", scene], check=True)
                for label, binary in binaries:
                    if label == "baseline" and n > a.baseline_max:
                        continue
                    code, wall = run([binary, "plan", scene])
                    rows.append({"objects": n, "seed": seed, "binary": label, "exit": code,
                                 "wall_s": f"{wall:.4f}"})
                    print(f"{n:4d} objects, seed {seed}, {label}: exit {code}, {wall:.3f} s",
                          file=sys.stderr)
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, a.out + ".svg")


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams["svg.hashsalt"] = "duet"  # the same data, the same file
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    colours = {"new": "#1f77b4", "baseline": "#d62728"}
    for label in ("baseline", "new"):
        mine = [r for r in rows if r["binary"] == label]
        if not mine:
            continue
        sizes = sorted({r["objects"] for r in mine})
        med = [statistics.median(float(r["wall_s"]) for r in mine if r["objects"] == n)
               for n in sizes]
        ax.plot(sizes, med, "-", color=colours[label], label=f"{label}: median")
        for solved in (True, False):
            pts = [r for r in mine if (r["exit"] == 0) == solved]
            ax.scatter([r["objects"] for r in pts], [float(r["wall_s"]) for r in pts], s=18,
                       facecolors=colours[label] if solved else "none", edgecolors=colours[label])
    ax.set_yscale("log")
    ax.set_xlabel("objects in the scene (generated, sparse layout)")
    ax.set_ylabel("duet plan, whole process (s)")
    ax.set_title("Planning time against object count (filled: solved, hollow: no solution)",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})
    print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
