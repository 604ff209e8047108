"""duet.batch on a LocalCluster of 2 workers: the outcomes of `duet plan` processes, no scene
lost when a worker is killed, failures retried and reported, interrupted runs resumed."""
import json
import os
import signal

import pytest

from conftest import LIGHT, cli

pytest.importorskip("distributed")
from dask.distributed import Client, LocalCluster  # noqa: E402

from duet import batch  # noqa: E402

# Ten in sanitizer trees: s9 is the first no_solution.
N = 10 if LIGHT else 50
SPECS = batch.generated_specs(N, first_seed=1, min_objects=6, max_objects=9)
INTERRUPT_AT = min(12, N // 2)


@pytest.fixture(scope="module")
def client():
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def cli_outcomes(tmp_path_factory):
    """What N `duet generate` + `duet plan` processes answer."""
    d = tmp_path_factory.mktemp("cli")
    out = {}
    for s in SPECS:
        scene, plan = d / "scene.yaml", d / "plan.json"
        cli("generate", "--objects", str(s["objects"]), "--seed", str(s["seed"]),
            "-o", str(scene), check=0)
        code, _, _ = cli("plan", str(scene), "--json", str(plan), "-q")
        assert code in (0, 1)
        p = json.loads(plan.read_text())
        out[s["key"]] = (p["status"], p["stats"]["removals"], p["stats"]["steps"],
                         p.get("makespan"))
    return out


def outcome(row):
    makespan = None if row["makespan"] is None else round(row["makespan"], 6)
    return (row["status"], row["removals"], row["steps"], makespan)


def test_the_batch_equals_one_process_per_scene(client, cli_outcomes, tmp_path):
    out = tmp_path / "results.jsonl"
    r = batch.run_batch(SPECS, str(out), client=client)
    assert r["planned"] == N and r["failed"] == 0
    rows = r["rows"]
    assert [row["key"] for row in rows] == [s["key"] for s in SPECS]
    assert {row["key"]: outcome(row) for row in rows} == cli_outcomes
    assert all(row["validation"] == "valid" for row in rows if row["status"] == "solved")
    assert any(row["status"] == "solved" for row in rows)
    assert any(row["status"] == "no_solution" for row in rows)
    assert len(out.read_text().splitlines()) == N
    csv_path = tmp_path / "results.csv"
    batch.write_csv(rows, str(csv_path))
    assert len(csv_path.read_text().splitlines()) == N + 1


def test_a_killed_worker_loses_no_scene(client, cli_outcomes, tmp_path):
    killed = []

    def kill_one(done, total, row, c):
        if done == 3 and not killed:
            pids = c.run(os.getpid)  # {worker address: pid}
            pid = sorted(pids.values())[0]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    r = batch.run_batch(SPECS, str(tmp_path / "results.jsonl"), client=client,
                        progress=kill_one)
    assert killed
    assert [row["key"] for row in r["rows"]] == [s["key"] for s in SPECS]
    assert r["failed"] == 0
    assert {row["key"]: outcome(row) for row in r["rows"]} == cli_outcomes
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it


def test_interrupted_run_resumes_without_redoing(client, cli_outcomes, tmp_path):
    out = tmp_path / "results.jsonl"

    def interrupt(done, total, row, c):
        if done == INTERRUPT_AT:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        batch.run_batch(SPECS, str(out), client=client, progress=interrupt)
    first = batch.read_rows(str(out))
    assert len(first) == INTERRUPT_AT
    with open(out, "a") as f:
        f.write('{"key": "torn')  # a row cut off by the interruption
    r = batch.run_batch(SPECS, str(out), client=client)
    assert r["skipped"] == INTERRUPT_AT and r["planned"] == N - INTERRUPT_AT
    assert {row["key"]: outcome(row) for row in r["rows"]} == cli_outcomes
    for key, row in first.items():  # the earlier rows were kept, not redone
        assert batch.read_rows(str(out))[key] == row


def test_a_failing_task_is_retried_once_and_reported(client, tmp_path):
    specs = [{"key": "bad", "seed": 1, "objects": "many", "layout": "dense"},
             {"key": "bad-input", "seed": 1, "objects": 1, "layout": "dense"}] + SPECS[:2]
    r = batch.run_batch(specs, str(tmp_path / "results.jsonl"), client=client)
    rows = {row["key"]: row for row in r["rows"]}
    assert len(rows) == 4 and r["failed"] == 1
    assert rows["bad"]["status"] == "failed" and "ValueError" in rows["bad"]["reason"]
    assert rows["bad-input"]["status"] == "error" and "num_objects" in rows["bad-input"]["reason"]
    # A resumed run tries the failed scene again (and only it).
    again = batch.run_batch(specs, str(tmp_path / "results.jsonl"), client=client)
    assert again["planned"] == 1 and again["skipped"] == 3


def test_command_line_on_a_cluster_started_by_hand(cli_outcomes, tmp_path):
    """As docs/scale.md runs it on several machines: dask-scheduler and dask-worker started by
    hand, python3 -m duet.batch given the scheduler's address."""
    import subprocess
    import sys
    import time

    sched_file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen(["dask-scheduler", "--scheduler-file", str(sched_file), "--port", "0",
                               "--dashboard-address", ":0"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(300):
            if sched_file.exists() and sched_file.stat().st_size:
                break
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        procs.append(subprocess.Popen(["dask-worker", "--scheduler-file", str(sched_file),
                                       "--nworkers", "1", "--nthreads", "1",
                                       "--dashboard-address", ":0"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        out, table = tmp_path / "r.jsonl", tmp_path / "r.csv"
        r = subprocess.run([sys.executable, "-m", "duet.batch", "--generated", "8",
                            "--objects", "6-9", "--scheduler", address, "--output", str(out),
                            "--csv", str(table)], capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        rows = batch.read_rows(str(out))
        assert {k: outcome(v) for k, v in rows.items()} == \
            {s["key"]: cli_outcomes[s["key"]] for s in SPECS[:8]}
        assert len(table.read_text().splitlines()) == 9
        assert "8 scenes (8 planned now, 0 from earlier runs)" in r.stderr
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait(timeout=60)
