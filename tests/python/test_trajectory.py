"""Each arm's whole trajectory (duet.Plan.trajectory, duet plan --ros-trajectory): strictly
increasing times, velocities consistent with the positions, limits, and the plan's own points."""
import json
import os

import numpy as np
import pytest

import duet
from conftest import ROOT, cli

VELOCITY_SCALE = ACCELERATION_SCALE = 0.5  # execution defaults (docs/formats.md)
SCENES = ["experiment1.yaml", "experiment2.yaml", "fig1_planar.yaml"]


@pytest.fixture(scope="module", params=SCENES)
def planned(request):
    scene = duet.load_scene(os.path.join(ROOT, "data", "scenes", request.param))
    plan = duet.plan(scene)
    assert plan.status == "solved"
    return scene, plan


@pytest.mark.parametrize("arm", ["R1", "R2"])
def test_velocities_are_the_positions_rates(planned, arm):
    scene, plan = planned
    t, q, v = plan.trajectory(arm)
    dt = np.diff(t)
    assert (dt > 0).all()  # no repeated time stamps, at step boundaries or anywhere
    assert t[0] == 0.0 and t[-1] <= plan.makespan + 1e-9
    # Over an interval of constant acceleration the mean velocity is the mean of its ends
    # exactly; an interval holding a switch of the trapezoidal profile is off by at most
    # A dt / 4 (A the acceleration limit).
    err = np.abs(np.diff(q, axis=0) / dt[:, None] - (v[1:] + v[:-1]) / 2)
    limits = scene.robot.limits(arm)
    a_max = ACCELERATION_SCALE * np.array(limits["max_acceleration"])
    assert (err <= a_max * dt[:, None] / 4 + 1e-9).all()
    assert (err.max(axis=1) <= 1e-6).mean() >= 0.98


@pytest.mark.parametrize("arm", ["R1", "R2"])
def test_limits_hold(planned, arm):
    scene, plan = planned
    t, q, v = plan.trajectory(arm)
    limits = scene.robot.limits(arm)
    assert (q >= np.array(limits["lower"]) - 1e-9).all()
    assert (q <= np.array(limits["upper"]) + 1e-9).all()
    v_max = VELOCITY_SCALE * np.array(limits["max_velocity"])
    assert (np.abs(v) <= v_max * (1 + 1e-9)).all()
    ros = plan.ros_trajectories(decimals=-1)[arm]
    acc = np.array([p["accelerations"] for p in ros["points"]])
    a_max = ACCELERATION_SCALE * np.array(limits["max_acceleration"])
    assert (np.abs(acc) <= a_max * (1 + 1e-6)).all()
    assert np.abs(acc).max() > 0.5 * a_max.min()  # the arm does accelerate


@pytest.mark.parametrize("arm", ["R1", "R2"])
def test_holds_every_point_of_the_plan_json(planned, arm):
    _, plan = planned
    t, q, _ = plan.trajectory(arm)
    index = {round(x, 6): i for i, x in enumerate(t)}
    data = json.loads(plan.to_json())
    seen = 0
    for step in data["steps"]:
        a = step[arm]
        if not a:
            continue
        for p in a["trajectory"]["points"]:
            i = index[round(p["t"], 6)]
            assert np.allclose(q[i], p["q"], atol=1e-6)
            seen += 1
    # The boundary samples that repeat between consecutive actions are there once.
    assert seen >= len(t) - 1


def test_cli_export_equals_python(tmp_path, planned):
    scene, plan = planned
    f = tmp_path / "trajectory.json"
    cli("plan", scene.source, "--ros-trajectory", str(f), "-q", check=0)
    exported = json.loads(f.read_text())
    assert exported == plan.ros_trajectories()
    for arm in ("R1", "R2"):
        traj = exported[arm]
        assert traj["joint_names"] == scene.robot.joint_names(arm)
        stamps = [p["time_from_start"]["sec"] * 10**9 + p["time_from_start"]["nanosec"]
                  for p in traj["points"]]
        assert all(b > a for a, b in zip(stamps, stamps[1:]))
        assert all(0 <= p["time_from_start"]["nanosec"] < 10**9 for p in traj["points"])
        n = len(scene.robot.joint_names(arm))
        assert all(len(p["positions"]) == len(p["velocities"]) == len(p["accelerations"]) == n
                   for p in traj["points"])
        assert len(traj["points"]) == len(plan.trajectory(arm)[0])


def test_no_solution_writes_no_trajectory(tmp_path):
    f = tmp_path / "t.json"
    code, _, _ = cli("plan", os.path.join(ROOT, "data", "scenes", "test", "walled_in.yaml"),
                     "--ros-trajectory", str(f), "-q")
    assert code == 1 and not f.exists()
