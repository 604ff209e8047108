"""Kernels, kinematics and rules of scripts/resim.py against hand-computed cases.

Run: /usr/bin/python3 -m pytest tests/resim
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import resim_geometry as geo  # noqa: E402
import resim_model as model  # noqa: E402

EPS = geo.EPS


def pose(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    return model.make_pose(xyz, rpy)


def depth(kind_a, dims_a, pose_a, kind_b, dims_b, pose_b, big_a=False, big_b=False):
    return float(geo.pair_depth(np.array([kind_a]), np.array([dims_a], float), pose_a[None], [big_a],
                                np.array([kind_b]), np.array([dims_b], float), pose_b[None], [big_b])[0])


def within(d, expected):
    """The branch and bound reports an attained value d with exact <= max(d + EPS, d (1 + REL))."""
    return d <= expected + 1e-9 and expected <= max(d + EPS, d * (1 + geo.REL)) + 1e-12


def test_sdf_closed_forms():
    p = np.array([[0.3, 0, 0], [0, 0, 0], [0.2, 0.2, 0.2], [0.05, 0, 0.3]])
    n = len(p)
    box = geo.sdf_local(np.full(n, geo.BOX), np.tile([0.1, 0.1, 0.1], (n, 1)), p)
    assert box == pytest.approx([0.2, -0.1, math.sqrt(3) * 0.1, 0.2])
    cyl = geo.sdf_local(np.full(n, geo.CYL), np.tile([0.1, 0.2, 0], (n, 1)), p)
    assert cyl == pytest.approx([0.2, -0.1, math.hypot(math.hypot(0.2, 0.2) - 0.1, 0.0), 0.1])
    cap = geo.sdf_local(np.full(n, geo.CAP), np.tile([0.05, 0.1, 0], (n, 1)), p)
    assert cap == pytest.approx([0.25, -0.05, math.sqrt(0.04 + 0.04 + 0.01) - 0.05, math.hypot(0.05, 0.2) - 0.05])


def test_two_spheres():
    assert depth(geo.SPH, [0.05, 0, 0], pose(), geo.SPH, [0.05, 0, 0], pose((0.08, 0, 0))) == pytest.approx(0.02)
    assert depth(geo.SPH, [0.05, 0, 0], pose(), geo.SPH, [0.05, 0, 0], pose((0.11, 0, 0))) < 0


def test_capsule_lying_on_box_face():
    # capsule r = 1 cm along x, axis 7 mm above the top face: 3 mm deep, even tilted about z
    box = [0.1, 0.1, 0.1]
    cap = pose((0, 0, 0.107), (0, math.pi / 2, 0.4))
    assert depth(geo.CAP, [0.01, 0.05, 0], cap, geo.BOX, box, pose()) == pytest.approx(0.003, abs=1e-9)
    # its tip over the edge only: the end cap sphere at x = 0.1 + 0.004, z = 0.1 + 0.004
    tip = pose((0.104 + 0.05, 0, 0.104), (0, math.pi / 2, 0))
    expected = 0.01 - math.sqrt(2) * 0.004
    assert within(depth(geo.CAP, [0.01, 0.05, 0], tip, geo.BOX, box, pose()), expected)


def test_sphere_at_cylinder_edge():
    cyl = [0.03, 0.075, 0]
    s = pose((0.035, 0, 0.08))
    assert depth(geo.SPH, [0.01, 0, 0], s, geo.CYL, cyl, pose()) == pytest.approx(0.01 - math.sqrt(2) * 0.005)
    # the same after rotating both by a common pose
    w = pose((0.5, -0.2, 0.1), (0.3, -0.7, 1.1))
    assert depth(geo.SPH, [0.01, 0, 0], w @ s, geo.CYL, cyl, w) == pytest.approx(0.01 - math.sqrt(2) * 0.005)


def test_crossing_capsules():
    a = pose((0, 0, 0), (0, math.pi / 2, 0))              # along x
    b = pose((0, 0, 0.015), (math.pi / 2, 0, 0))          # along y, 15 mm above
    assert within(depth(geo.CAP, [0.01, 0.1, 0], a, geo.CAP, [0.01, 0.1, 0], b), 0.005)


def test_capsule_through_cylinder_side():
    # a fingertip capsule cutting a 3 cm object: axis 2 cm from the object's axis
    cap = pose((0.02, 0, 0.05), (math.pi / 2, 0, 0))
    d = depth(geo.CAP, [0.011, 0.02, 0], cap, geo.CYL, [0.03, 0.075, 0], pose())
    assert within(d, 0.03 - 0.02 + 0.011)


def test_box_box_face_overlap_within_eps():
    d = depth(geo.BOX, [0.05, 0.05, 0.05], pose(), geo.BOX, [0.05, 0.05, 0.05], pose((0.098, 0.01, -0.02)))
    assert within(d, 0.002)


def test_box_box_corner_into_face_rotated():
    # B rotated 45 deg about z: its edge reaches x = 0.1 - 0.05*sqrt(2) + ... into A's face
    b = pose((0.05 + 0.05 * math.sqrt(2) - 0.004, 0, 0), (0, 0, math.pi / 4))
    d = depth(geo.BOX, [0.05, 0.05, 0.05], pose(), geo.BOX, [0.05, 0.05, 0.05], b)
    assert within(d, 0.004)


def test_small_box_inside_large_box_found():
    assert depth(geo.BOX, [0.2, 0.2, 0.2], pose(), geo.BOX, [0.01, 0.01, 0.01], pose((0.05, 0, 0))) > 0.1


def test_cylinder_on_table_and_lifted():
    table = [0.45, 0.8, 0.025]
    tpose = pose((0.65, 0, -0.025))
    cyl = [0.03, 0.075, 0]
    sunk = pose((0.6, 0.1, 0.075 - 0.003), (0.2, 0, 0))   # tilted 0.2 rad, 3 mm lower
    expected = 0.003 + 0.03 * math.sin(0.2) + 0.075 * math.cos(0.2) - 0.075
    d = depth(geo.CYL, cyl, sunk, geo.BOX, table, tpose, big_b=True)
    assert within(d, expected)
    assert depth(geo.CYL, cyl, pose((0.6, 0.1, 0.08)), geo.BOX, table, tpose, big_b=True) < 0


def test_disjoint_pairs_are_not_penetrating():
    cases = [(geo.BOX, [0.02, 0.05, 0.04], geo.CYL, [0.03, 0.075, 0]),
             (geo.CAP, [0.011, 0.02, 0], geo.CYL, [0.03, 0.075, 0]),
             (geo.CYL, [0.03, 0.075, 0], geo.CYL, [0.03, 0.075, 0])]
    for ka, da, kb, db in cases:
        assert depth(ka, da, pose((0.0, 0, 0)), kb, db, pose((0.101, 0.0, 0.0))) < 0


def test_dense_sampling_agrees():
    """Branch and bound vs brute force on dense samples of 10 random box-cylinder pairs."""
    rng = np.random.default_rng(3)
    for _ in range(10):
        pa = pose(rng.uniform(-0.03, 0.03, 3), rng.uniform(-3, 3, 3))
        pb = pose(rng.uniform(-0.03, 0.03, 3), rng.uniform(-3, 3, 3))
        da, db = [0.02, 0.05, 0.04], [0.03, 0.075, 0]
        d = depth(geo.BOX, da, pa, geo.CYL, db, pb)
        # brute force: a dense grid on the box surface into the cylinder, and cylinder surface into the box
        g = np.linspace(-1, 1, 81)
        u, v = np.meshgrid(g, g)
        pts = []
        for k in range(3):
            for s in (-1, 1):
                p = np.zeros((u.size, 3))
                p[:, k] = s * da[k]
                p[:, (k + 1) % 3] = u.ravel() * da[(k + 1) % 3]
                p[:, (k + 2) % 3] = v.ravel() * da[(k + 2) % 3]
                pts.append(p)
        pts = np.concatenate(pts)
        rel = np.linalg.solve(pb, pa)
        q = pts @ rel[:3, :3].T + rel[:3, 3]
        brute_a = -geo.sdf_local(np.full(len(q), geo.CYL), np.tile(db, (len(q), 1)), q).max()
        th, z = np.meshgrid(np.linspace(-math.pi, math.pi, 200), np.linspace(-1, 1, 81))
        side = np.stack([db[0] * np.cos(th.ravel()), db[0] * np.sin(th.ravel()), db[1] * z.ravel()], 1)
        rel = np.linalg.solve(pa, pb)
        q = side @ rel[:3, :3].T + rel[:3, 3]
        brute_b = -geo.sdf_local(np.full(len(q), geo.BOX), np.tile(da, (len(q), 1)), q).max()
        brute = max(brute_a, brute_b)
        if brute > 0:
            assert max(d + EPS, d * (1 + geo.REL)) >= brute - 1e-9
        # the branch and bound reports a value attained at a real surface point
        assert d <= max(brute, 0) + 2e-3 or brute <= 0


def ur5_dh_flange(q):
    d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]
    a = [0, -0.425, -0.39225, 0, 0, 0]
    alpha = [math.pi / 2, 0, 0, math.pi / 2, -math.pi / 2, 0]
    m = np.eye(4)
    for i in range(6):
        ct, st, ca, sa = math.cos(q[i]), math.sin(q[i]), math.cos(alpha[i]), math.sin(alpha[i])
        m = m @ np.array([[ct, -st * ca, st * sa, a[i] * ct], [st, ct * ca, -ct * sa, a[i] * st],
                          [0, sa, ca, d[i]], [0, 0, 0, 1]])
    return m


def test_forward_kinematics_matches_ur5_dh():
    robot = model.Robot(os.path.join(ROOT, "data", "robots", "dual_ur5.yaml"))
    arm = robot.arms["R1"]
    rng = np.random.default_rng(1)
    qs = rng.uniform(-3, 3, (5, 6))
    poses = robot.forward({j.name: qs[:, i] for i, j in enumerate(arm.joints)}, 5)
    for k in range(5):
        rel = np.linalg.solve(poses[arm.base_link][k], poses[arm.tip_link][k])
        assert rel == pytest.approx(ur5_dh_flange(qs[k]), abs=1e-9)


def test_robot_structure():
    robot = model.Robot(os.path.join(ROOT, "data", "robots", "planar_dual.yaml"))
    assert robot.arms["R1"].joint_names == ["R1_joint1", "R1_joint2", "R1_joint3"]
    assert "R1_hand" in robot.arms["R1"].hand_links and "R1_link2" not in robot.arms["R1"].hand_links
    assert robot.adjacent("R1_link2", "R1_link3") and robot.adjacent("R1_link3", "R1_hand")
    assert not robot.adjacent("R1_link2", "R1_hand")
    assert {b.name for b in robot.bodies if b.big} == {"plane"}


# ---- whole plans on the planar robot -------------------------------------------------------
PLANAR = model.Robot(os.path.join(ROOT, "data", "robots", "planar_dual.yaml"))
HOME = list(PLANAR.arms["R1"].home)
GRASP_Q = [0.0, 0.5, 0.5]


def tcp_at(q):
    arm = PLANAR.arms["R1"]
    poses = PLANAR.forward({j.name: np.array([v]) for j, v in zip(arm.joints, q)}, 1)
    return poses[arm.tcp_link][0]


def run_plan(tmp_path, objects, points, grasp_t, extra=(), robot_yaml=None, action=None):
    """Writes a planar scene and a one-action plan for R1 (grasp O1), returns (exit, summary)."""
    scene = {"name": "t", "robot": robot_yaml or "planar_dual", "objects": objects, "targets": ["O1"]}
    plan = {"status": "solved", "steps": [{"R1": {
        **(action or {}), "object": "O1", "action": "grasp", "grasp_t": grasp_t,
        "trajectory": {"joint_names": ["R1_joint1", "R1_joint2", "R1_joint3"],
                       "points": [{"t": t, "q": q} for t, q in points]}}, "R2": None}]}
    import yaml
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(scene))
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    out = tmp_path / "summary.json"
    import resim
    rc = resim.main([str(tmp_path / "scene.yaml"), str(tmp_path / "plan.json"), "--json", str(out),
                     "--robot-dir", os.path.join(ROOT, "data", "robots"), "--dt", "0.01", *extra])
    return rc, (json.loads(out.read_text()) if out.exists() else None)


def box_at(name, pose4, size=0.05):
    x, y = pose4[0, 3], pose4[1, 3]
    return {"id": name, "shape": "box", "size": [size, size, 0.05], "xyz": [float(x), float(y), 0.03],
            "rpy": [0, 0, float(math.atan2(pose4[1, 0], pose4[0, 0]))]}


def planar_ik(target, q):
    """Newton steps on (x, y, heading) of R1's TCP."""
    def f(q):
        m = tcp_at(q)
        return np.array([m[0, 3], m[1, 3], math.atan2(m[1, 0], m[0, 0])])
    want = np.array([target[0, 3], target[1, 3], math.atan2(target[1, 0], target[0, 0])])
    q = np.array(q, float)
    for _ in range(50):
        jac = np.column_stack([(f(q + 1e-6 * e) - f(q)) / 1e-6 for e in np.eye(3)])
        q = q - np.linalg.solve(jac, f(q) - want)
    assert np.allclose(f(q), want, atol=1e-9)
    return list(q)


def straight_approach(t0=0.0):
    """home -> TCP 20 cm back along the hand -> 20 steps straight in -> grasp."""
    grasp = tcp_at(GRASP_Q)
    points, q = [(t0, HOME)], GRASP_Q
    back = []
    for k in range(21):
        target = grasp.copy()
        target[:3, 3] -= grasp[:3, 0] * 0.2 * k / 20
        q = planar_ik(target, q)
        back.append(q)
    start = back[-1]
    points += [(t0 + 1.5, [start[0], HOME[1], HOME[2]]), (t0 + 3.0, [start[0], HOME[1], HOME[2]])]
    for k, q in enumerate(reversed(back)):
        points.append((t0 + 4.5 + k * 0.1, q))
    return points, points[-1][0]


def test_clean_plan_passes(tmp_path):
    points, grasp_t = straight_approach()
    far = np.eye(4)
    far[:3, 3] = [0.9, -0.5, 0.03]
    rc, s = run_plan(tmp_path, [box_at("O1", tcp_at(GRASP_Q), 0.03), box_at("O2", far)], points, grasp_t)
    assert s["own_actions"] == 0 and s["other_samples"] == 0 and s["grasp_flags"] == 0, s
    assert s["limit_findings"] == 0 and rc == 0


def test_hand_through_own_object_before_grasp_fails(tmp_path):
    points, grasp_t = straight_approach()
    # a second object O1' where the TCP passes 2 s before the grasp: the action's object is there
    q_mid = list(np.array(HOME) + (np.array(points[1][1]) - np.array(HOME)) / 3)
    obj = box_at("O1", tcp_at(q_mid))
    rc, s = run_plan(tmp_path, [obj], points, grasp_t)
    assert rc == 1 and s["own_elsewhere_samples"] > 0 and s["own_elsewhere_worst_mm"] > 5
    assert s["grasp_flags"] == 1             # and the TCP is far from it at grasp_t


def test_time_scaled_by_half_breaks_velocity_or_acceleration(tmp_path):
    pts = [(0.0, HOME), (1.0, [1.0, 1.0, 0.5]), (1.5, [0.2, 0.9, 0.9]), (2.5, GRASP_Q)]
    fast = [(t * 0.5, q) for t, q in pts]
    rc, s = run_plan(tmp_path, [box_at("O1", tcp_at(GRASP_Q), 0.03)], fast, 1.25)
    assert rc == 1 and s["limit_findings"] > 0


def test_early_grasp_t_is_flagged(tmp_path):
    points, grasp_t = straight_approach()
    rc, s = run_plan(tmp_path, [box_at("O1", tcp_at(GRASP_Q), 0.03)], points + [(grasp_t + 1.0, GRASP_Q)],
                     grasp_t - 0.3)
    assert rc == 1 and s["grasp_flags"] == 1 and s["grasp_worst_mm"] > 5


def test_bad_input_exit_2(tmp_path):
    rc, s = run_plan(tmp_path, [{"id": "O1", "shape": "cone", "xyz": [0, 0, 0]}], [(0, HOME)], 0.0)
    assert rc == 2 and s is None


def preshape_robot(tmp_path):
    """planar_dual with R1 hand preshapes: open = a ball at the TCP, closed = a ball behind the palm."""
    import yaml
    urdf = open(os.path.join(ROOT, "data", "robots", "planar_dual.urdf")).read()
    extra = ""
    for name, x in (("open", 0.06), ("closed", -0.03)):
        extra += (f'<joint name="R1_hand_{name}_joint" type="fixed"><parent link="R1_hand"/>'
                  f'<child link="R1_hand_{name}"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>'
                  f'<link name="R1_hand_{name}"><collision name="R1_{name}_ball"><origin xyz="{x} 0 0" '
                  f'rpy="0 0 0"/><geometry><sphere radius="0.01"/></geometry></collision></link>\n')
    urdf = urdf.replace('<link name="R1_tcp"/>', '<link name="R1_tcp"/>\n' + extra)
    (tmp_path / "robot.urdf").write_text(urdf)
    spec = yaml.safe_load(open(os.path.join(ROOT, "data", "robots", "planar_dual.yaml")))
    spec["urdf"] = "robot.urdf"
    spec["arms"]["R1"]["hand_preshapes"] = {"open": "R1_hand_open", "closed": "R1_hand_closed"}
    (tmp_path / "robot.yaml").write_text(yaml.safe_dump(spec))
    return str(tmp_path / "robot.yaml")


def test_hand_preshapes_follow_close_t(tmp_path):
    points, grasp_t = straight_approach()
    robot = preshape_robot(tmp_path)
    objects = [box_at("O1", tcp_at(GRASP_Q), 0.03)]
    # open until grasp_t: the open ball at the TCP ends at the object centre
    rc, s = run_plan(tmp_path, objects, points, grasp_t, robot_yaml=robot)
    assert rc == 1 and s["own_approach_samples"] > 0 and s["own_elsewhere_samples"] == 0
    assert 23.5 <= s["own_approach_worst_mm"] <= 25.0 + 0.01   # ball centred: 10 + 15 mm, 10 ms before
    # closed 1 s early (TCP still 10 cm out): the open ball is gone, the closed one is clear
    rc, s = run_plan(tmp_path, objects, points, grasp_t, robot_yaml=robot, action={"close_t": grasp_t - 1.0})
    assert rc == 0 and s["own_actions"] == 0, s


def test_planar_link2_in_its_own_palm_is_a_self_collision(tmp_path):
    """Links two joints apart are checked: fig1_planar's fold (joint2 2.81, joint3 -2.64)."""
    far = np.eye(4)
    far[:3, 3] = [0.9, -0.5, 0.03]
    fold = [HOME[0], 2.81, -2.64]
    points = [(0.0, HOME), (3.0, fold), (4.0, fold)]
    rc, s = run_plan(tmp_path, [box_at("O1", far)], points, 4.0)
    assert rc == 1 and s["self_samples"] > 0 and s["self_worst_mm"] > 5
    assert {f["b"] for f in s["worst_findings"] if f["rule"] == "self"} >= {"R1_palm"}


def test_carried_object_into_a_standing_one(tmp_path):
    points, grasp_t = straight_approach()
    swing = [GRASP_Q[0] - 0.5, GRASP_Q[1], GRASP_Q[2]]
    points = points + [(grasp_t + 1.0, GRASP_Q), (grasp_t + 3.0, swing)]
    o1 = box_at("O1", tcp_at(GRASP_Q), 0.03)
    # where O1 would be carried at the end of the swing, 2 cm short of it along the swing
    end = tcp_at(swing)
    mid = tcp_at([GRASP_Q[0] - 0.45, GRASP_Q[1], GRASP_Q[2]])
    o2 = box_at("O2", end, 0.03)
    o2["xyz"] = [float(mid[0, 3]), float(mid[1, 3]), 0.03]
    rc, s = run_plan(tmp_path, [o1, o2], points, grasp_t)
    assert rc == 1 and s["carried_samples"] > 0 and s["carried_worst_mm"] > 10, s
    assert s["own_actions"] == 0


def test_arm_into_the_other_arm(tmp_path):
    far = np.eye(4)
    far[:3, 3] = [0.9, -0.5, 0.03]
    reach = [-math.pi / 2, 0.0, 0.0]          # R1 stretched over R2's base and folded home
    points = [(0.0, HOME), (3.0, reach), (4.0, reach)]
    rc, s = run_plan(tmp_path, [box_at("O1", far)], points, 4.0)
    assert rc == 1 and s["arm-arm_samples"] > 0 and s["arm-arm_worst_mm"] > 10


def test_target_hand_opening_before_the_end_is_flagged(tmp_path):
    """(e): R1's target grasp ends at grasp_t; an extra second of holding makes the plan end
    1 s later. An open_t at the grasp drops the target while the plan runs; one at the end does not."""
    points, grasp_t = straight_approach()
    points = points + [(grasp_t + 1.0, GRASP_Q)]
    objects = [box_at("O1", tcp_at(GRASP_Q), 0.03)]
    rc, s = run_plan(tmp_path, objects, points, grasp_t, action={"open_t": grasp_t + 0.5})
    assert rc == 1 and s["hand_findings"] == 1, s
    rc, s = run_plan(tmp_path, objects, points, grasp_t, action={"open_t": grasp_t + 1.0})
    assert rc == 0 and s["hand_findings"] == 0, s


def relocation_plan(tmp_path, place_edit=None):
    """R1 removes O2 (grasped as O1 is elsewhere), swings joint 1 by -0.3 rad carrying it and sets
    it down there (place_pose: where the hand holds it), then returns; O1, the target, far away
    and never grasped, is only there to make the scene a scene. Returns (exit, summary, rep)."""
    import yaml
    import resim
    points, grasp_t = straight_approach()
    swing = [GRASP_Q[0] - 0.3, GRASP_Q[1], GRASP_Q[2]]
    points = points + [(grasp_t + 2.0, swing), (grasp_t + 4.0, HOME)]
    release_t = grasp_t + 2.0
    o2 = box_at("O2", tcp_at(GRASP_Q), 0.03)
    far = np.eye(4)
    far[:3, 3] = [0.9, -0.5, 0.03]
    o2_pose = model.make_pose(o2["xyz"], o2["rpy"])
    placed = tcp_at(swing) @ model.invert(tcp_at(GRASP_Q)) @ o2_pose
    yaw = math.atan2(placed[1, 0], placed[0, 0])
    place = {"xyz": [float(v) for v in placed[:3, 3]], "rpy": [0.0, 0.0, yaw]}
    if place_edit:
        place_edit(place)
    scene = {"name": "t", "robot": "planar_dual", "objects": [box_at("O1", far), o2], "targets": ["O1"]}
    plan = {"status": "solved", "steps": [{"R1": {
        "object": "O2", "action": "remove", "grasp_t": grasp_t, "release_t": release_t,
        "place_pose": place,
        "trajectory": {"joint_names": ["R1_joint1", "R1_joint2", "R1_joint3"],
                       "points": [{"t": t, "q": q} for t, q in points]}}, "R2": None}]}
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(scene))
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    out = tmp_path / "summary.json"
    rc = resim.main([str(tmp_path / "scene.yaml"), str(tmp_path / "plan.json"), "--json", str(out),
                     "--robot-dir", os.path.join(ROOT, "data", "robots"), "--dt", "0.01"])
    sc = model.Scene(str(tmp_path / "scene.yaml"), os.path.join(ROOT, "data", "robots"))
    rep = resim.Replay(sc, model.load_plan(str(tmp_path / "plan.json"), sc), 0.01)
    return rc, json.loads(out.read_text()), rep, placed


def test_relocated_object_stands_at_its_place(tmp_path):
    rc, s, rep, placed = relocation_plan(tmp_path)
    # the plan is valid but for O1, the target, never grasped (resim does not check targets)
    assert s["place_findings"] == 0 and s["relocations"] == 1, s
    o2 = rep.objects["O2"]
    assert o2.exists[-1] and np.allclose(o2.poses[-1], placed, atol=1e-9)
    assert rep.carrier["O2"][-1] == ""


@pytest.mark.parametrize("edit,finding", [
    (lambda p: p["xyz"].__setitem__(0, p["xyz"][0] + 0.005), "let go: 5.0 mm"),
    (lambda p: p["rpy"].__setitem__(0, 0.2), "upright: tilted 0.200 rad"),
    (lambda p: p["xyz"].__setitem__(2, p["xyz"][2] + 0.01), "resting: lowest point at z=15.0 mm"),
], ids=["moved", "tilted", "raised"])
def test_placement_findings(tmp_path, edit, finding):
    rc, s, _, _ = relocation_plan(tmp_path, edit)
    assert rc == 1 and s["place_findings"] == 1, s
    assert any(finding in f.get("what", "") for f in s["worst_findings"]), s["worst_findings"]
