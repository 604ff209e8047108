#!/usr/bin/python3
"""Mutations of a relocated plan, one per placement rule (docs/validation.md, rules P and C1).

usage: relocation_mutations.py SCENE PLAN OUT_DIR
Writes OUT_DIR/NAME.json (and OUT_DIR/NAME.yaml for a mutated scene) and prints one line per
mutation: NAME SCENE_FILE DUET_MESSAGE RESIM_MESSAGE (tab-separated): the text `duet validate` and
`scripts/resim.py` must print for it (a fixed string, an extended regular expression). The object mutated is the first one set down by R1; the
one the other arm is driven through as well."""
import copy
import json
import math
import os
import sys

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import resim_model as model  # noqa: E402


def actions(plan):
    for i, step in enumerate(plan["steps"]):
        for arm in ("R1", "R2"):
            if step.get(arm):
                yield i, arm, step[arm]


def xyz(pose):
    return np.array(pose["xyz"], float)


def other_arm_into(plan, scene, placed, other):
    """The other arm, after the plan's last point, moved from where it rests to a configuration
    whose TCP is 15 cm above the placed object's centre, down to its centre and back (IK found
    from its grasp of the object nearest to it): points appended to its last trajectory, each
    leg a cosine blend of 3 s (within the velocity and acceleration limits)."""
    arm = scene.robot.arms[other]
    names = [j.name for j in arm.joints]
    centre = xyz(placed["place_pose"])

    def tcp(q):
        poses = scene.robot.forward({n: np.array([v]) for n, v in zip(names, q)}, 1)
        return poses[arm.tcp_link][0, :3, 3]

    def ik(q, target):
        for _ in range(200):                 # damped least squares, position only
            e = target - tcp(q)
            if np.linalg.norm(e) < 1e-4:
                break
            J = np.zeros((3, len(q)))
            for j in range(len(q)):
                dq = np.zeros(len(q))
                dq[j] = 1e-6
                J[:, j] = (tcp(q + dq) - tcp(q)) / 1e-6
            q = q + J.T @ np.linalg.solve(J @ J.T + 1e-3 * np.eye(3), e)
        assert np.linalg.norm(target - tcp(q)) < 1e-3, "no configuration puts the TCP there"
        return q

    last = [a for _, o, a in actions(plan) if o == other][-1]
    pts = last["trajectory"]["points"]
    end = max(a["trajectory"]["points"][-1]["t"] for _, _, a in actions(plan))
    q0 = np.array(pts[-1]["q"], float)
    nearest = min((a for _, o, a in actions(plan) if o == other),
                  key=lambda a: np.linalg.norm(xyz(a["object_pose"]) - centre))
    tr = nearest["trajectory"]
    k = min(range(len(tr["points"])), key=lambda i: abs(tr["points"][i]["t"] - nearest["grasp_t"]))
    above = ik(np.array(tr["points"][k]["q"], float), centre + [0, 0, 0.15])
    inside = ik(above, centre)
    t, dt, leg = end, 0.01, 3.0
    for a, b in ((q0, above), (above, inside), (inside, above), (above, q0)):
        for k in range(1, int(round(leg / dt)) + 1):
            w = 0.5 - 0.5 * math.cos(math.pi * k * dt / leg)
            pts.append({"t": round(t + k * dt, 6), "q": list(a + w * (b - a))})
        t += leg


def main():
    scene_path, plan_path, out = sys.argv[1:4]
    plan = json.load(open(plan_path))
    scene = model.Scene(scene_path, os.path.join(ROOT, "data", "robots"))
    placed = [(i, arm, a) for i, arm, a in actions(plan) if "place_pose" in a]
    assert placed, "the plan sets nothing down"
    step, arm, first = next(x for x in placed if x[1] == "R1")
    name = first["object"]
    lines = []

    def write(mutation, fn, duet_text, resim_text, scene_text=None):
        p = copy.deepcopy(plan)
        fn(p, p["steps"][step][arm])
        json.dump(p, open(os.path.join(out, mutation + ".json"), "w"))
        scene_file = scene_path
        if scene_text is not None:
            scene_file = os.path.join(out, mutation + ".yaml")
            open(scene_file, "w").write(scene_text)
        lines.append("\t".join([mutation, scene_file, duet_text, resim_text]))

    # P6: the place_pose 5 mm from where the arm lets go (along +-x or +-y, the side farthest
    # from every other object)
    others = [xyz(a["object_pose"]) for _, _, a in actions(plan) if a["object"] != name]
    at = xyz(first["place_pose"])
    moves = [np.array(v) * 0.005 for v in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0))]
    move = max(moves, key=lambda m: min([np.linalg.norm((at + m - o)[:2]) for o in others] + [9]))

    def moved(p, a):
        a["place_pose"]["xyz"] = list(at + move)
    write("place_moved_5mm", moved, f"lets '{name}' go 5.0 mm", "PLACE: .*let go: 5.0 mm")

    def tilted(p, a):
        a["place_pose"]["rpy"][0] += 0.2
    write("place_tilted", tilted, f"sets '{name}' down tilted 0.200 rad", "PLACE: .*upright:")

    def raised(p, a):
        a["place_pose"]["xyz"][2] += 0.01
    write("place_raised_1cm", raised, f"sets '{name}' down with its lowest point at z=", "PLACE: .*resting:")

    # P5: set down 2 cm from the centre of an object still standing at the release (grasped later)
    release = first["release_t"]
    standing = [a for _, _, a in actions(plan) if a["object"] != name and a["grasp_t"] > release]
    assert standing, "no object stands at the release"
    inside = standing[0]

    def into(p, a):  # 2 cm from its centre, towards the place (coincident shapes have no depth)
        there = xyz(inside["object_pose"])
        towards = (at - there)[:2] / np.linalg.norm((at - there)[:2])
        a["place_pose"]["xyz"][:2] = list(there[:2] + 0.02 * towards)
    write("place_inside_object", into, f"sets '{name}' down touching object '{inside['object']}'",
          f"PLACE: .*clear: .* inside {inside['object']}")

    # P4: a place region away from every place (a corner of the table)
    text = open(scene_path).read()
    regions = "\nplace_regions:\n  - {x: [%.3f, %.3f], y: [%.3f, %.3f]}\n"
    tx0, tx1, ty0, ty1 = table_of(scene)
    region = regions % (tx1 - 0.1, tx1, ty1 - 0.1, ty1)
    first_placed = min(placed, key=lambda x: x[2]["release_t"])[2]
    write("place_outside_regions", lambda p, a: None,
          f"sets '{first_placed['object']}' down outside every place region", "PLACE: .*place region:",
          scene_text=text.rstrip("\n") + "\n" + region)

    # C1: the other arm driven through the placed object after the release
    other = "R2" if arm == "R1" else "R1"
    write("other_arm_through_placed", lambda p, a: other_arm_into(p, scene, first, other),
          f"hits object '{name}'", f"PENETRATION .*{name}")

    # P6: released 0.3 s early, the object still above its place
    def early(p, a):
        a["release_t"] -= 0.3
        a["open_t"] -= 0.3
    write("release_early", early, f"lets '{name}' go", "PLACE: .*let go:")
    print("\n".join(lines))


def table_of(scene):
    boxes = []
    for b in scene.robot.bodies:
        if b.link != scene.robot.table_link or b.kind != model.BOX:
            continue
        pose = scene.robot.forward({}, 1)[b.link][0] @ b.local
        h = np.abs(pose[:3, :3]) @ np.array(b.dims)
        c = pose[:3, 3]
        boxes.append((c[0] - h[0], c[0] + h[0], c[1] - h[1], c[1] + h[1]))
    if not boxes:
        return (0.0, 1.0, -1.0, 1.0)
    return (min(b[0] for b in boxes), max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes))


if __name__ == "__main__":
    main()
