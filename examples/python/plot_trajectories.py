"""Build a scene as a dict, plan it and plot both arms' joint trajectories to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_trajectories.py --out out/
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import duet

p = argparse.ArgumentParser()
p.add_argument("--out", default=".", help="directory for trajectories.png")
a = p.parse_args()


def cylinder(name, x, y, radius=0.03, height=0.12):
    return {"id": name, "shape": "cylinder", "radius": radius, "height": height,
            "xyz": [x, y, height / 2]}


# Two targets, each behind a can on the robot's side (world frame: table top z = 0, x away
# from the robot, lengths in m).
scene = {
    "name": "two_blocked_targets",
    "robot": "dual_ur5",
    "seed": 1,
    "objects": [cylinder("O1", 0.70, -0.15), cylinder("O2", 0.70, 0.15),
                cylinder("O3", 0.60, -0.15), cylinder("O4", 0.60, 0.15),
                {"id": "O5", "shape": "box", "size": [0.05, 0.05, 0.10],
                 "xyz": [0.50, 0.0, 0.05], "rpy": [0.0, 0.0, 0.3]}],
    "targets": ["O1", "O2"],
}
plan = duet.plan(scene)
print(plan.status, plan.removals, "removals, makespan", plan.makespan, "s")
assert plan.status == "solved", plan.reason

robot = duet.load_scene(scene).robot
fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
for col, arm in enumerate(("R1", "R2")):
    t, q, qd = plan.trajectory(arm)
    for k, name in enumerate(robot.joint_names(arm)):
        axes[0][col].plot(t, q[:, k], label=name.replace(arm + "_", ""))
        axes[1][col].plot(t, qd[:, k])
    axes[0][col].set_title(arm)
    axes[0][col].set_ylabel("position (rad)")
    axes[1][col].set_ylabel("velocity (rad/s)")
    axes[1][col].set_xlabel("time (s)")
    for step in plan.steps:  # shade each action of this arm from its grasp to its release
        act = step[arm]
        if act:
            end = act["release_t"] if act["release_t"] is not None else t[-1]
            axes[0][col].axvspan(act["grasp_t"], end, alpha=0.1, color="grey")
axes[0][0].legend(fontsize=7, loc="upper right")
fig.tight_layout()
os.makedirs(a.out, exist_ok=True)
path = os.path.join(a.out, "trajectories.png")
fig.savefig(path, dpi=80)
print("wrote", path)
