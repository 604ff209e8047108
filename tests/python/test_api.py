"""duet from Python against the CLI: the same plans (JSON bytes), validations and scenes."""
import json
import math
import os

import numpy as np
import pytest

import duet
from conftest import ROOT, SCENES, cli


@pytest.mark.parametrize("planner", ["mcr", "rrtconnect"])
@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_plan_json_equals_cli(path, planner):
    code, out, _ = cli("plan", path, "--planner", planner, "--json", "-", "-q")
    plan = duet.plan(path, planner=planner)
    assert plan.to_json() == out
    assert (code == 0) == (plan.status == "solved")


def test_seed_and_optimal_reach_the_planner(tmp_path):
    path = os.path.join(ROOT, "data", "scenes", "experiment2.yaml")
    _, out, _ = cli("plan", path, "--seed", "7", "--optimal", "--json", "-", "-q")
    assert duet.plan(path, seed=7, optimal=True).to_json() == out


def test_objective_reaches_the_pipeline():
    path = os.path.join(ROOT, "data", "scenes", "fig1_planar.yaml")
    _, out, _ = cli("plan", path, "--objective", "makespan", "--json", "-", "-q")
    plan = duet.plan(path, objective="makespan")
    assert plan.to_json() == out
    assert plan.makespan < duet.plan(path).makespan
    with pytest.raises(duet.Error, match="objective"):
        duet.plan(path, objective="fastest")


def test_dispose_reaches_the_pipeline():
    path = os.path.join(ROOT, "data", "scenes", "experiment2.yaml")
    _, out, _ = cli("plan", path, "--dispose", "relocate", "--json", "-", "-q")
    plan = duet.plan(path, dispose="relocate")
    assert plan.to_json() == out
    placed = json.loads(out)
    assert placed["stats"]["relocations"] == placed["stats"]["removals"] > 0
    for step in placed["steps"]:
        for arm in ("R1", "R2"):
            action = step[arm]
            if action and action["action"] == "remove":
                assert len(action["place_pose"]["xyz"]) == 3
    assert "place_pose" not in duet.plan(path).to_json()
    with pytest.raises(duet.Error, match="dispose"):
        duet.plan(path, dispose="bin")


def test_budget_reaches_the_planner():
    path = os.path.join(ROOT, "data", "scenes", "clutter", "shelf.yaml")
    for budget in (300, 1200):
        _, out, _ = cli("plan", path, "--budget", str(budget), "--json", "-", "-q")
        assert duet.plan(path, budget=budget).to_json() == out


def test_settings_reach_the_planner_as_the_clis_flags():
    path = os.path.join(ROOT, "data", "scenes", "experiment2.yaml")
    for planner, settings in (("mcr", {"k_neighbors": 6, "resolution": 0.03, "shortcut": False}),
                              ("rrtconnect", {"rrt_range": 0.5, "rrt_stop_at_free": False})):
        flags = []
        for name, value in settings.items():
            flags += ["--" + name.replace("_", "-"),
                      str(value).lower() if isinstance(value, bool) else str(value)]
        _, out, _ = cli("plan", path, "--planner", planner, *flags, "--json", "-", "-q")
        _, default, _ = cli("plan", path, "--planner", planner, "--json", "-", "-q")
        assert out != default  # else the test would not show that the settings arrive
        assert duet.plan(path, planner=planner, settings=settings).to_json() == out


def test_planner_settings_are_the_clis():
    code, out, _ = cli("settings")
    assert code == 0
    rows = duet.planner_settings()
    assert [r["flag"] for r in rows] == [line.split(" ")[0] for line in out.splitlines()]
    for r, line in zip(rows, out.splitlines()):
        _, shown, rest = line.split(" ", 2)
        if r["min"] is None:
            assert shown == str(r["default"]).lower() and rest.startswith("true or false: ")
        else:
            assert float(shown) == r["default"]
            low, high = rest[1:rest.index("]")].split(", ")
            assert (float(low), float(high)) == (r["min"], r["max"])
        assert rest.endswith(": " + r["description"])


def test_plan_fields_agree_with_its_json(experiment1):
    plan = duet.plan(experiment1)
    data = json.loads(plan.to_json())
    assert plan.status == data["status"] == "solved"
    assert plan.makespan == pytest.approx(data["makespan"], abs=1e-6)
    assert len(plan.steps) == len(data["steps"]) == data["stats"]["steps"]
    assert plan.removals == data["stats"]["removals"]
    removed = [a["object"] for s in plan.steps for a in s.values()
               if a and a["action"] == "remove"]
    assert len(removed) == plan.removals
    grasped = sorted(a["object"] for s in plan.steps for a in s.values()
                     if a and a["action"] == "grasp")
    assert grasped == sorted(experiment1.targets)
    for step in plan.steps:
        for a in step.values():
            if a and a["action"] == "remove":
                assert a["grasp_t"] < a["release_t"]
    assert {n["id"] for n in plan.graph["nodes"]} >= set(experiment1.targets)


def test_validate_agrees_with_cli(tmp_path, experiment1):
    plan = duet.plan(experiment1)
    v = duet.validate(experiment1, plan)
    f = tmp_path / "plan.json"
    f.write_text(plan.to_json())
    code, out, _ = cli("validate", experiment1.source, str(f))
    assert code == 0 and v.valid and out == "valid: " + v.summary() + "\n"
    assert v.samples_checked > 0
    # A plan whose first removal is dropped must fail, as on the CLI.
    data = json.loads(plan.to_json())
    data["steps"] = data["steps"][1:]
    bad = duet.validate(experiment1, data)
    f.write_text(json.dumps(data))
    code, out, _ = cli("validate", experiment1.source, str(f))
    assert code == 1 and not bad.valid and out == "invalid: " + bad.first_violation + "\n"


@pytest.mark.parametrize("objects,seed,layout", [(8, 3, "dense"), (12, 5, "sparse")])
def test_generate_equals_cli(objects, seed, layout):
    _, out, _ = cli("generate", "--objects", str(objects), "--seed", str(seed),
                    "--layout", layout, "-o", "-", check=0)
    scene = duet.generate(objects, seed, layout)
    assert scene["seed"] == seed and len(scene["objects"]) == objects
    # The dict, written back as YAML and read, is the same scene byte for byte.
    assert duet.load_scene(scene).yaml() == out


def test_scene_dict_round_trip(experiment1):
    d = experiment1.to_dict()
    assert d["name"] == "experiment1" and [o["id"] for o in d["objects"]] == experiment1.objects
    again = duet.load_scene(d)
    assert duet.plan(again).steps == duet.plan(experiment1).steps


def test_robot():
    robot = duet.load_robot("dual_ur5")
    assert robot.arms == ["R1", "R2"] and robot.dof("R1") == 6 == robot.dof(1)
    assert robot.joint_names("R2")[0] == "R2_shoulder_pan_joint"
    limits = robot.limits("R1")
    assert all(lo <= q <= hi for lo, q, hi in zip(limits["lower"], robot.home("R1"),
                                                   limits["upper"]))
    planar = duet.load_robot(os.path.join(ROOT, "data", "robots", "planar_dual.yaml"))
    assert planar.name == "planar_dual"


def test_forward_kinematics_matches_the_plans_grasp_poses(experiment1):
    plan = duet.plan(experiment1)
    data = json.loads(plan.to_json())
    checked = 0
    for step in data["steps"]:
        for arm in ("R1", "R2"):
            a = step[arm]
            if not a:
                continue
            traj = a["trajectory"]
            i = min(range(len(traj["points"])),
                    key=lambda k: abs(traj["points"][k]["t"] - a["grasp_t"]))
            tcp = duet.forward_kinematics(experiment1.robot, arm, traj["points"][i]["q"])["tcp"]
            assert np.allclose(tcp[:3, 3], a["tcp_at_grasp"]["xyz"], atol=2e-6)
            r = tcp[:3, :3]
            assert np.allclose(r @ r.T, np.eye(3), atol=1e-9)
            checked += 1
    assert checked == 6


def test_forward_kinematics_links_are_rigid():
    robot = duet.load_robot("dual_ur5")
    a = duet.forward_kinematics(robot, "R1", robot.home("R1"))
    b = duet.forward_kinematics(robot, "R1", [0.3, -1.0, 1.2, 0.1, -0.5, 2.0])
    assert a["R1_base_link"].tolist() == b["R1_base_link"].tolist()  # moved by no joint
    # The shoulder moves only by joint 1, so its distance from the base stays.
    d = lambda p: np.linalg.norm(p["R1_shoulder_link"][:3, 3] - p["R1_base_link"][:3, 3])
    assert d(a) == pytest.approx(d(b), abs=1e-12)
    assert not np.allclose(a["tcp"], b["tcp"])
    with pytest.raises(duet.Error, match="expected 6 joint values, got 2"):
        duet.forward_kinematics(robot, "R1", [0, 0])


def test_motion_planner_answers_the_task_graphs_queries(experiment1):
    plan = duet.plan(experiment1)
    mp = duet.MotionPlanner(experiment1)
    assert mp.name == "mcr"
    compared = 0
    for node in plan.graph["nodes"]:
        for arm in ("R1", "R2"):
            if node["states"][arm] not in ("Free", "Blocked"):
                continue
            avoid = [t for t in experiment1.targets if t != node["id"]]
            r = mp.query(arm, node["id"], avoid=avoid)
            assert r["status"] == "found"
            assert sorted(r["blocking_set"]) == sorted(node["blocking_sets"][arm]), node["id"]
            assert r["path"].shape[1] == 6 and 0 < r["grasp_index"] < len(r["path"])
            compared += 1
    assert compared >= 4
    # With the whole blocking set gone, the object is free.
    r = mp.query("R1", "O1", avoid=["O2"])
    free = mp.query("R1", "O1", gone=r["blocking_set"])
    assert free["status"] == "found" and free["blocking_set"] == []
    with pytest.raises(duet.Error, match="object 'O99'"):
        mp.query("R1", "O99")


def test_motion_planner_settings_reach_its_planner(experiment1):
    # RRT-Connect with no iterations finds no path to any grasp; with its defaults it does.
    default = duet.MotionPlanner(experiment1, planner="rrtconnect")
    none = duet.MotionPlanner(experiment1, planner="rrtconnect",
                              settings={"rrt_strict_iterations": 0, "rrt_relaxed_iterations": 0})
    assert default.query("R1", "O1", gone=["O2"])["status"] == "found"
    assert none.query("R1", "O1", gone=["O2"])["status"] != "found"
