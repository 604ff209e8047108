"""Duet from Python: load scenes, plan, validate, generate, and query the motion planner.

    import duet
    scene = duet.load_scene("data/scenes/experiment1.yaml")   # or a dict with the YAML's keys
    plan = duet.plan(scene, planner="mcr")
    print(plan.status, plan.removals, plan.makespan)
    t, q, qd = plan.trajectory("R1")                           # numpy arrays
    assert duet.validate(scene, plan).valid

Every error is a duet.Error whose text is the CLI's (`duet plan` prints "duet: " + that text).
The file formats are in docs/formats.md. Planning, loading and validation release the GIL: Python
threads planning different scenes run in parallel.
"""

import json as _json
import os as _os

try:
    from . import _core
except ImportError as _e:
    from ._requires import missing as _missing

    raise ImportError(_missing("duet._core", _e)) from None
from ._core import Error, MotionPlanner, Plan, Robot, Scene, Validation
from ._requires import require as _require
from ._yaml import to_yaml as _to_yaml

__all__ = [
    "Error", "Scene", "Robot", "Plan", "Validation", "MotionPlanner",
    "load_scene", "load_robot", "plan", "validate", "generate", "scene_yaml",
    "forward_kinematics", "data_directory", "planner_settings",
]

SCENE_DICT_SOURCE = "<scene dict>"


def scene_yaml(scene):
    """The YAML text a scene dict stands for (one key per line, so messages name its lines)."""
    if not isinstance(scene, dict):
        raise Error("scene: expected a dict, got %s" % type(scene).__name__)
    return _to_yaml(scene)


def load_scene(path_or_dict):
    """A scene ready to plan from a YAML file (path) or a dict with the YAML's keys.

    Loads its robot, checks the geometry and the targets' reachable grasps, as `duet plan` does.
    Raises duet.Error with the CLI's one-line text (a dict is named "<scene dict>" in it).
    """
    if isinstance(path_or_dict, Scene):
        return path_or_dict
    if isinstance(path_or_dict, dict):
        return _core.load_scene_text(scene_yaml(path_or_dict), SCENE_DICT_SOURCE)
    if isinstance(path_or_dict, (str, _os.PathLike)):
        return _core.load_scene_file(_os.fspath(path_or_dict))
    raise Error("scene: expected a path or a dict, got %s" % type(path_or_dict).__name__)


def load_robot(name_or_path):
    """A shipped robot by name ("dual_ur5", "planar_dual") or a robot description file."""
    return _core.load_robot(_os.fspath(name_or_path))


def plan(scene, planner="mcr", seed=None, optimal=False, budget=None, settings=None,
         objective="removals", dispose=None):
    """Plans `scene` (a Scene, path or dict) as `duet plan` does; returns a duet.Plan.

    seed: None takes the scene's seed (as the CLI without --seed). budget: mcr's roadmap
    budget, vertices per arm it may grow to before answering "no solution" (`duet plan
    --budget`); None takes the robot file's roadmap_budget or the default. settings: a dict of
    planner settings by name, as `duet plan`'s flags set them ({"k_neighbors": 12} is
    `--k-neighbors 12`; planner_settings() lists them), applied last. objective: "removals"
    (the paper's plan, step by step) or "makespan" (the plan whose schedule without the steps'
    lockstep ends first), as `duet plan --objective`. dispose: None takes the scene's
    `dispose` (default "drop": removed objects leave the table at the arm's drop); "relocate"
    sets each one down on the table (the scene's place_regions), "relocate,drop" drops those
    without a place, as `duet plan --dispose`.
    """
    if budget is not None and (isinstance(budget, bool) or not isinstance(budget, int)):
        raise Error("budget: expected a whole number in [1, 1000000], got %r" % (budget,))
    return _core.plan(load_scene(scene), planner, seed, bool(optimal), budget, settings,
                      str(objective), None if dispose is None else str(dispose))


def planner_settings():
    """The planner settings plan(settings=...) and MotionPlanner(settings=...) take, as
    `duet settings` lists them: a list of dicts with name, flag, default, min and max (None for
    True/False settings), robot_key (a robot file may set it) and description."""
    return _core.planner_settings()


def validate(scene, plan):
    """Re-simulates a plan (a duet.Plan, its JSON text or dict, or a plan JSON file) on `scene`
    with the independent validator (docs/validation.md). Returns a duet.Validation."""
    scene = load_scene(scene)
    if isinstance(plan, Plan):
        text = plan.to_json()
    elif isinstance(plan, dict):
        text = _json.dumps(plan)
    elif isinstance(plan, str) and plan.lstrip().startswith("{"):
        text = plan
    elif isinstance(plan, (str, _os.PathLike)):
        try:
            with open(plan, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise Error("%s: cannot read: %s" % (_os.fspath(plan), e.strerror)) from None
    else:
        raise Error("plan: expected a duet.Plan, JSON text, a dict or a path")
    return _core.validate_text(scene, text)


def generate(objects, seed, layout="dense", robot="dual_ur5"):
    """A random clutter scene as a dict, the same as `duet generate --objects N --seed S`."""
    return _core.yaml_to_python(_core.generate_yaml(int(objects), int(seed), layout, robot))


def forward_kinematics(robot, arm, q):
    """World poses (4x4 numpy arrays) of every link `arm` moves, plus "tcp", at joint values q."""
    if isinstance(robot, Scene):
        robot = robot.robot
    elif not isinstance(robot, Robot):
        robot = load_robot(robot)
    _require("numpy")
    return _core.forward_kinematics(robot, arm, [float(x) for x in q])


def data_directory():
    """Where Duet's shipped data lives (robots/, scenes/)."""
    return _core.data_directory()


def _scene_to_dict(self):
    """The scene as a dict (through its YAML: lengths to 15 digits)."""
    return _core.yaml_to_python(self.yaml())


def _plan_data(self):
    cached = getattr(self, "_data", None)
    if cached is None:
        cached = _json.loads(self.to_json())
        self._data = cached
    return cached


def _steps(self):
    """Per step, per arm ("R1", "R2"): None or {object, action, blocking_set, grasp_t,
    release_t} (release_t None for a target)."""
    out = []
    for step in _plan_data(self)["steps"]:
        row = {}
        for arm in ("R1", "R2"):
            a = step.get(arm)
            row[arm] = None if a is None else {
                "object": a["object"], "action": a["action"],
                "blocking_set": list(a["blocking_set"]),
                "grasp_t": a.get("grasp_t"), "release_t": a.get("release_t"),
            }
        out.append(row)
    return out


def _ros_trajectories(self, decimals=6):
    """{"R1": ..., "R2": ...}: each arm's whole trajectory as a ROS JointTrajectory dict (as
    `duet plan --ros-trajectory`); decimals < 0: full precision."""
    return _json.loads(self._ros_trajectories(decimals))


_core_trajectory = Plan.trajectory


def _trajectory(self, arm):
    """(t, q, qd) of `arm` ("R1" or "R2"): numpy arrays of the plan's samples."""
    _require("numpy")
    return _core_trajectory(self, arm)


Scene.to_dict = _scene_to_dict
Plan.trajectory = _trajectory
Plan.steps = property(_steps)
Plan.stats = property(lambda self: _plan_data(self)["stats"], doc="The plan JSON's stats.")
Plan.graph = property(lambda self: _plan_data(self)["graph"], doc="The plan JSON's task graph.")
Plan.ros_trajectories = _ros_trajectories
Plan.__repr__ = lambda self: "<duet.Plan %s: %d steps, %d removals>" % (
    self.status, len(_plan_data(self)["steps"]), self.removals)
