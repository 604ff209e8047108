"""Rules (c) joint limits, (d) TCP on the grasp, (e) the hand's events and (f) placed removals,
for scripts/resim.py."""
import math

import numpy as np

import resim_geometry as geo
import resim_model as model

RELATIVE_TOLERANCE = 1e-3
GRASP_FLAG = 5e-3
JUMP = 1e-6                   # rad: a trajectory must start where its arm is


def _finding(kind, arm, step, joint, value, limit, t):
    return dict(kind=kind, arm=arm, step=step, joint=joint, value=float(value), limit=float(limit),
                t=float(t), excess=float(abs(value) / limit if limit else abs(value)))


def check_limits(robot, actions):
    """Positions, finite-difference velocities and second-difference accelerations of every point."""
    out = []
    for arm in robot.arms.values():
        prev_q, prev_end = arm.home, -np.inf
        for a in sorted((x for x in actions if x.arm == arm.name), key=lambda x: x.start_t):
            t, q = a.times, a.points
            if a.start_t < prev_end:
                out.append(_finding("overlap", arm.name, a.step, "-", a.start_t, prev_end, a.start_t))
            gap = np.abs(q[0] - prev_q)
            if gap.max() > JUMP:
                j = int(gap.argmax())
                out.append(_finding("jump", arm.name, a.step, arm.joints[j].name, gap[j], JUMP, t[0]))
            prev_q, prev_end = q[-1], t[-1]
            for j, joint in enumerate(arm.joints):
                if joint.lower is not None:
                    lo = joint.lower - RELATIVE_TOLERANCE * abs(joint.lower)
                    hi = joint.upper + RELATIVE_TOLERANCE * abs(joint.upper)
                    bad = (q[:, j] < lo) | (q[:, j] > hi)
                    for i in np.nonzero(bad)[0][:1]:
                        lim = joint.lower if q[i, j] < lo else joint.upper
                        out.append(_finding("position", arm.name, a.step, joint.name, q[i, j], lim, t[i]))
            dt = np.diff(t)
            dq = np.diff(q, axis=0)
            zero = dt <= 0
            if np.any(zero & (np.abs(dq).max(axis=1) > JUMP)):
                i = int(np.nonzero(zero & (np.abs(dq).max(axis=1) > JUMP))[0][0])
                out.append(_finding("jump", arm.name, a.step, "-", float(np.abs(dq[i]).max()), JUMP, t[i]))
            keep = ~zero
            tv, v = t[:-1][keep], dq[keep] / dt[keep][:, None]
            tm = (t[:-1][keep] + t[1:][keep]) / 2
            for j, joint in enumerate(arm.joints):
                if joint.velocity is None:
                    continue
                lim = joint.velocity * (1 + RELATIVE_TOLERANCE)
                bad = np.nonzero(np.abs(v[:, j]) > lim)[0]
                if len(bad):
                    i = bad[np.argmax(np.abs(v[bad, j]))]
                    out.append(_finding("velocity", arm.name, a.step, joint.name, v[i, j], joint.velocity, tv[i]))
            if len(v) >= 2 and np.isfinite(arm.max_acceleration):
                acc = np.diff(v, axis=0) / np.diff(tm)[:, None]
                lim = arm.max_acceleration * (1 + RELATIVE_TOLERANCE)
                for j, joint in enumerate(arm.joints):
                    bad = np.nonzero(np.abs(acc[:, j]) > lim)[0]
                    if len(bad):
                        i = bad[np.argmax(np.abs(acc[bad, j]))]
                        out.append(_finding("acceleration", arm.name, a.step, joint.name, acc[i, j],
                                            arm.max_acceleration, tm[i + 1]))
    return out


def grasp_reference_distance(obj, point, pose=None):
    """TCP distance to an object's listed grasps, else to its axis (cylinder; box: its most
    vertical local axis through the centre) or centre (sphere), the object at pose (default its
    scene pose). Returns (distance, reference)."""
    pose = obj.pose if pose is None else pose
    if obj.grasps:
        pos = [(pose @ g)[:3, 3] for g in obj.grasps]
        return min(float(np.linalg.norm(point - p)) for p in pos), "nearest listed grasp"
    local = (model.invert(pose) @ np.append(point, 1.0))[:3]
    kind, dims = obj.body.kind, obj.body.dims
    if kind == geo.SPH:
        return float(np.linalg.norm(local)), "centre"
    if kind == geo.CYL:
        k, half = 2, dims[1]
    else:
        k = int(np.argmax(np.abs(pose[2, :3])))
        half = dims[k]
    on_axis = np.zeros(3)
    on_axis[k] = np.clip(local[k], -half, half)
    return float(np.linalg.norm(local - on_axis)), "axis"


def check_grasps(rep, actions):
    out = []
    for a in actions:
        gi = rep.index_of(a.grasp_t)
        tcp = rep.tcp[a.arm][gi, :3, 3]
        d, ref = grasp_reference_distance(rep.scene.by_id[a.object], tcp, rep.stood.get(id(a)))
        out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.grasp_t, distance=d, reference=ref,
                        flag=bool(d > GRASP_FLAG)))
    return out


def check_hand(actions):
    """(e) A removal's hand opens no earlier than its release_t; a target's hand stays closed to
    the plan's end (its last trajectory point), so a target's open_t, if any, is not before it."""
    out = []
    if not actions:
        return out
    plan_end = max(float(a.times[-1]) for a in actions)
    for a in actions:
        if a.open_t is None:
            continue
        if a.release_t is not None and a.open_t < a.release_t - 1e-9:
            out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.open_t,
                            what=f"opens the hand at {a.open_t:.3f} s, before it releases the object "
                                 f"at {a.release_t:.3f} s"))
        if a.kind == "grasp" and a.open_t < plan_end - 1e-9:
            out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.open_t,
                            what=f"opens the hand at {a.open_t:.3f} s while it holds target {a.object} "
                                 f"(the plan ends at {plan_end:.3f} s)"))
    return out


PLACE_DISTANCE = 1e-3         # (f): let go within this of place_pose (m) ...
PLACE_ANGLE = 0.01            # ... and this (rad)
UPRIGHT = 0.01                # the world's vertical in the object's frame as where it stood (rad)
REST = 2e-3                   # lowest point at the table top, or where it stood, within this (m)
STOOD_NEAR = 1e-2             # "where it stood" counts when its lowest point was this near z = 0
BELOW = 1e-4                  # never deeper than this below the table top; footprint tolerance
DEFAULT_TABLE = (0.0, 1.0, -1.0, 1.0)


def _extent(body, pose, direction):
    """max over the body at pose of direction . x (world)."""
    local = pose[:3, :3].T @ np.asarray(direction, float)
    s = geo.support_local(np.array([body.kind]), np.array([body.dims], float), local[None])[0]
    return float(np.dot(direction, pose[:3, 3]) + s)


def lowest(body, pose):
    return -_extent(body, pose, (0, 0, -1))


def footprint(body, pose):
    return (-_extent(body, pose, (-1, 0, 0)), _extent(body, pose, (1, 0, 0)),
            -_extent(body, pose, (0, -1, 0)), _extent(body, pose, (0, 1, 0)))


def table_top(rep):
    """(x_min, x_max, y_min, y_max) of the table link's bodies, else the default table."""
    boxes = [footprint(e.body, e.poses[0]) for e in rep.entities
             if e.obj is None and e.arm is None and e.link == rep.robot.table_link]
    if not boxes:
        return DEFAULT_TABLE
    return (min(b[0] for b in boxes), max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes))


def _inside(f, r):
    return f[0] >= r[0] - BELOW and f[1] <= r[1] + BELOW and f[2] >= r[2] - BELOW and f[3] <= r[3] + BELOW


def place_problem(rep, a, obj, stood, place, ri):
    """The first of (f)'s rules the placed removal `a` breaks, as a phrase, else None."""
    up0, up1 = stood[:3, :3].T @ np.array([0, 0, 1.0]), place[:3, :3].T @ np.array([0, 0, 1.0])
    tilt = math.acos(max(-1.0, min(1.0, float(up0 @ up1))))
    if tilt > UPRIGHT:
        return f"upright: tilted {tilt:.3f} rad from how it stood"
    low, low0 = lowest(obj.body, place), lowest(obj.body, stood)
    if low < -BELOW or not (abs(low) <= REST or (abs(low0) <= STOOD_NEAR and abs(low - low0) <= REST)):
        return f"resting: lowest point at z={low * 1e3:.1f} mm (stood at {low0 * 1e3:.1f} mm)"
    f = footprint(obj.body, place)
    if not _inside(f, table_top(rep)):
        return f"on the table: footprint x [{f[0]:.3f}, {f[1]:.3f}], y [{f[2]:.3f}, {f[3]:.3f}] off the table"
    regions = rep.scene.place_regions
    if regions and not any(_inside(f, r) for r in regions):
        return f"place region: footprint x [{f[0]:.3f}, {f[1]:.3f}], y [{f[2]:.3f}, {f[3]:.3f}] outside every place region"
    for e in rep.entities:
        if e.arm is not None or e is rep.objects.get(obj.id) or not e.exists[ri]:
            continue
        if e.obj is None and e.link == rep.robot.table_link:
            continue
        if e.obj is not None and rep.carrier[e.name][ri] != "":
            continue          # carried: rule (b)
        d = geo.pair_depth(np.array([obj.body.kind]), np.array([obj.body.dims], float), place[None], [False],
                           np.array([e.body.kind]), np.array([e.body.dims], float), e.at(np.array([ri])), [e.body.big])
        if d[0] > 1e-6:
            return f"clear: {d[0] * 1e3:.1f} mm inside {e.name}"
    held = rep.tcp[a.arm][ri] @ rep.in_hand[id(a)]
    off = float(np.linalg.norm(held[:3, 3] - place[:3, 3]))
    turn = math.acos(max(-1.0, min(1.0, (float(np.trace(place[:3, :3].T @ held[:3, :3])) - 1) / 2)))
    if off > PLACE_DISTANCE or turn > PLACE_ANGLE:
        return f"let go: {off * 1e3:.1f} mm and {turn:.3f} rad from its place_pose"
    return None


def check_places(rep, actions):
    """(f) A removal with place_pose: only a removal with release_t has one; at release_t the
    object set down upright (as it stood but for a turn about z), resting (lowest point on the
    table top or at the height it stood at, if within 1 cm of it), its footprint inside the table
    and one of the scene's place_regions, clear of everything standing then (not the table), and
    the carried object there (its arm's FK at release_t times the pose in the hand). An object
    grasped again after a drop is flagged too."""
    out = []
    for a in actions:
        obj = rep.scene.by_id[a.object]
        if id(a) not in rep.stood:
            out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.grasp_t,
                            what=f"acts on {a.object} again after it was taken off the table"))
            continue
        if a.place_pose is None:
            continue
        if a.kind != "remove" or a.release_t is None:
            out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.grasp_t,
                            what=f"has a place_pose for {a.object} but is not a removal with release_t"))
            continue
        ri = rep.index_of(a.release_t)
        bad = place_problem(rep, a, obj, rep.stood[id(a)], a.place_pose, ri)
        if bad:
            out.append(dict(arm=a.arm, step=a.step, object=a.object, t=a.release_t,
                            what=f"sets {a.object} down at {a.release_t:.3f} s: {bad}"))
    return out
