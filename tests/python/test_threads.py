"""The GIL is released while planning: two Python threads plan two scenes at once and get the
sequential answers."""
import os
import threading
import time

import duet
from conftest import ROOT

PATHS = [os.path.join(ROOT, "data", "scenes", f) for f in ("experiment1.yaml", "experiment2.yaml")]


def test_two_threads_give_the_sequential_answers():
    scenes = [duet.load_scene(p) for p in PATHS]
    sequential = [duet.plan(s).to_json() for s in scenes]
    results, spans = [None, None], [None, None]

    def work(i):
        t0 = time.perf_counter()
        results[i] = duet.plan(scenes[i]).to_json()
        spans[i] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == sequential
    # Both calls were inside the planner at the same time (with the GIL held they could not be).
    overlap = min(spans[0][1], spans[1][1]) - max(spans[0][0], spans[1][0])
    shorter = min(b - a for a, b in spans)
    assert overlap > 0.5 * shorter, (spans, overlap)


def test_python_runs_while_a_plan_runs():
    scene = duet.load_scene(PATHS[0])
    t = threading.Thread(target=lambda: [duet.plan(scene) for _ in range(3)])
    ticks = 0
    t0 = time.perf_counter()
    t.start()
    while t.is_alive():
        ticks += 1
    elapsed = time.perf_counter() - t0
    assert elapsed > 0.1
    assert ticks > 10000, ticks  # the main thread kept running Python meanwhile


def test_one_scene_shared_by_threads_plans_one_run_at_a_time():
    scene = duet.load_scene(PATHS[1])
    expected = duet.plan(scene, seed=3).to_json()
    out = []
    threads = [threading.Thread(target=lambda: out.append(duet.plan(scene, seed=3).to_json()))
               for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == [expected] * 3
