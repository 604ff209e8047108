"""docs/plan.schema.json against real plans: every shipped scene and abstract problem with both
planners, --optimal and --wall-times; and plans broken on purpose must fail it."""
import copy
import glob
import json
import os

import jsonschema
import pytest

from conftest import LIGHT, ROOT, cli

SCHEMA = json.load(open(os.path.join(ROOT, "docs", "plan.schema.json")))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)
# Sanitizer trees (LIGHT) leave out the clutter scenes, whose plans take minutes there.
CLUTTER = [] if LIGHT else glob.glob(os.path.join(ROOT, "data", "scenes", "clutter", "*.yaml"))
INPUTS = sorted(glob.glob(os.path.join(ROOT, "data", "scenes", "*.yaml")) +
                glob.glob(os.path.join(ROOT, "data", "scenes", "test", "*.yaml")) + CLUTTER +
                glob.glob(os.path.join(ROOT, "data", "problems", "*.yaml")))


def test_the_schema_is_a_valid_schema():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


def plans(path, *extra):
    code, out, _ = cli("plan", path, "--json", "-", "-q", *extra)
    return code, (json.loads(out) if code in (0, 1) else None)


@pytest.mark.parametrize("extra", [(), ("--planner", "rrtconnect"), ("--optimal",),
                                   ("--wall-times",), ("--dispose", "relocate")],
                         ids=lambda e: " ".join(e) or "default")
@pytest.mark.parametrize("path", INPUTS, ids=lambda p: os.path.relpath(p, ROOT))
def test_real_plans_follow_the_schema(path, extra):
    code, plan = plans(path, *extra)
    if plan is None:
        pytest.skip("bad input (exit 2): no plan")
    errors = [e.message for e in VALIDATOR.iter_errors(plan)]
    assert not errors, errors[:3]


def experiment1():
    return plans(os.path.join(ROOT, "data", "scenes", "experiment1.yaml"))[1]


def mutate(plan, what):
    p = copy.deepcopy(plan)
    step = p["steps"][0]
    if what == "unknown key":
        p["colour"] = "red"
    elif what == "no status":
        del p["status"]
    elif what == "bad action":
        step["R1"]["action"] = "push"
    elif what == "negative time":
        step["R1"]["trajectory"]["points"][0]["t"] = -1.0
    elif what == "bad state":
        p["graph"]["nodes"][0]["states"]["R1"] = "Maybe"
    elif what == "reason when solved":
        p["reason"] = "because"
    elif what == "grasp released":
        grasp = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                     if a and a["action"] == "grasp")
        grasp["release_t"] = 1.0
        grasp["open_t"] = 1.0
    elif what == "target's hand opens":
        grasp = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                     if a and a["action"] == "grasp")
        grasp["open_t"] = grasp["trajectory"]["points"][-1]["t"]
    elif what == "removal opens without release":
        removal = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                       if a and a["action"] == "remove")
        del removal["release_t"]
    elif what == "empty step":
        step["R1"] = step["R2"] = None
    elif what == "no blocking set":
        del step["R1"]["blocking_set"]
    elif what == "short xyz":
        step["R1"]["object_pose"]["xyz"] = [0.1, 0.2]
    elif what == "target placed":
        grasp = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                     if a and a["action"] == "grasp")
        grasp["place_pose"] = {"xyz": [0.5, 0.0, 0.075], "rpy": [0, 0, 0]}
    elif what == "place without release":
        removal = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                       if a and a["action"] == "remove")
        del removal["release_t"]
        del removal["open_t"]
    elif what == "place without rpy":
        removal = next(a for s in p["steps"] for a in (s["R1"], s["R2"])
                       if a and a["action"] == "remove")
        del removal["place_pose"]["rpy"]
    elif what == "zero relocations":
        p["stats"]["relocations"] = 0
    return p


@pytest.mark.parametrize("what", ["unknown key", "no status", "bad action", "negative time",
                                  "bad state", "reason when solved", "grasp released",
                                  "target's hand opens", "removal opens without release",
                                  "empty step", "no blocking set", "short xyz"])
def test_broken_plans_fail_the_schema(what):
    plan = experiment1()
    assert VALIDATOR.is_valid(plan)
    assert not VALIDATOR.is_valid(mutate(plan, what))


@pytest.mark.parametrize("what", ["target placed", "place without release", "place without rpy",
                                  "zero relocations", "unknown key"])
def test_broken_relocated_plans_fail_the_schema(what):
    plan = plans(os.path.join(ROOT, "data", "scenes", "experiment1.yaml"), "--dispose", "relocate")[1]
    assert VALIDATOR.is_valid(plan) and plan["stats"]["relocations"] >= 1
    assert not VALIDATOR.is_valid(mutate(plan, what))
