#!/usr/bin/env python3
"""Measures duet.batch for docs/scale.md: N generated scenes (the soak's rule, seeds 1001..)
planned and validated by duet processes one after another, then on a LocalCluster of 1 and of 2
workers; then the processes against the same work in one process, interleaved scene by scene.

    PYTHONPATH=build/python /usr/bin/python3 scripts/batch_bench.py [N=100] [M=40]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
DUET = os.environ.get("DUET", os.path.join(ROOT, "build", "bin", "duet"))


def processes(spec, d):
    f, p = os.path.join(d, "s.yaml"), os.path.join(d, "p.json")
    subprocess.run([DUET, "generate", "--objects", str(spec["objects"]), "--seed",
                    str(spec["seed"]), "-o", f], check=True)
    if subprocess.run([DUET, "plan", f, "--json", p, "-q"], capture_output=True).returncode == 0:
        subprocess.run([DUET, "validate", f, p], check=True, capture_output=True)


def main():
    from dask.distributed import Client, LocalCluster

    from duet import batch
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    m = int(sys.argv[2]) if len(sys.argv) > 2 else 40
    specs = batch.generated_specs(n, first_seed=1001)
    d = tempfile.mkdtemp()
    t0 = time.perf_counter()
    for s in specs:
        processes(s, d)
    wall = time.perf_counter() - t0
    print("processes: %d scenes in %.1f s = %.2f scenes/s" % (n, wall, n / wall), flush=True)
    for workers in (1, 2):
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
        t1 = time.perf_counter()
        r = batch.run_batch(specs, os.path.join(d, "r%d.jsonl" % workers), client=client,
                            resume=False)
        wall = time.perf_counter() - t1
        client.close()
        cluster.close()
        inside = sum(row["wall_time_s"] for row in r["rows"])
        counts = {}
        for row in r["rows"]:
            counts[row["status"]] = counts.get(row["status"], 0) + 1
        print("dask, %d worker(s): startup %.1f s; %d scenes in %.1f s = %.2f scenes/s; tasks' "
              "own time %.1f s; overhead per task %.1f ms; %s" % (
                  workers, t1 - t0, n, wall, n / wall, inside,
                  (wall * workers - inside) / n * 1e3, counts), flush=True)
    proc, inproc = [], []
    for s in specs[:m]:
        t0 = time.perf_counter()
        processes(s, d)
        t1 = time.perf_counter()
        batch.run_one(s)
        proc.append(t1 - t0)
        inproc.append(time.perf_counter() - t1)
    print("interleaved, %d scenes: processes %.0f ms/scene, in one process %.0f ms/scene, "
          "difference %.0f ms (median %.0f ms)" % (
              m, sum(proc) / m * 1e3, sum(inproc) / m * 1e3, (sum(proc) - sum(inproc)) / m * 1e3,
              statistics.median(a - b for a, b in zip(proc, inproc)) * 1e3))


if __name__ == "__main__":
    main()
