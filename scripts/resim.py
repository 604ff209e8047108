#!/usr/bin/python3
"""Independent re-simulation checker of Duet plans: own URDF reading, forward
kinematics and geometry; shares no code with Duet.

usage: resim.py SCENE.yaml PLAN.json [--robot-dir data/robots] [--dt 0.002] [--json [OUT]]
       [--threshold 0.001] [--worst 5]
Exit 0: no finding breaks rules (a)-(f); 1: some does; 2: bad input.

Replay: each arm is at home until its first trajectory, follows its trajectories linearly
between points, holds its last point in between and after. Samples every dt from 0 to the
plan's last event, plus every grasp_t, release_t, close_t and open_t. An action's object is
carried from grasp_t (pose in hand = inverse(TCP at grasp_t) * where it stands then), a removed
one until release_t, then gone, or, with a place_pose (relocation), standing there from release_t
on (an obstacle like any standing object, and grasped again from there by a later action); a
target to the end. Hand preshapes (robot YAML, optional): the
bodies of the `open` link exist only while the hand is open, those of `closed` only while it is
closed, closed from close_t (else grasp_t) to open_t (else release_t; a target: the end).
Rules:
 (a) own object: from the start of an action's trajectory until its grasp_t, any body of the
     acting arm overlapping the action's object (depth > 1 um); approach = TCP within 9 cm of
     its grasp-time position, elsewhere otherwise.
 (b) any other depth > --threshold: arm bodies vs cell bodies (not an arm's base link vs the
     link it is mounted on, nor the arm's cell_exclusions), vs objects present and not carried, vs the other arm; carried
     objects vs cell bodies (not the table while within 1 mm of where the object stood at the
     grasp, or, relocated, of where the arm lets it go at release_t), vs
     every object and arm body (not its own arm's hand links: the links rigidly attached to
     the arm's last moving joint); self: bodies of one arm whose links are not in one rigid
     group and not parent and child across a joint, minus self_collision_exclusions and the
     SRDFs' disable_collisions (which are skipped in every category); and when the robot file
     sets self_collision_sampling, minus the body pairs in contact (depth > 0) in every one of
     resim's own SELF_SAMPLES seeded uniform configurations of the arm within its joint limits
     (hulls of neighbouring links that always overlap around their joint), listed in the report.
 (c) limits of every trajectory point (1e-3 relative tolerance): URDF position limits,
     velocity (finite differences) <= URDF velocity, acceleration (second differences over the
     mid-interval times) <= the arm's max_acceleration; a trajectory not starting where its arm
     is, a zero-duration step that moves, or overlapping trajectories of one arm.
 (d) at each grasp_t the TCP distance to the object's listed grasps, else its axis (cylinder;
     box: its most vertical local axis), else centre (sphere): reported, > 5 mm flagged.
 (e) the hand's events: a removal's open_t not before its release_t; a target's hand closed to
     the plan's end (its last trajectory point), so no open_t of a target before it.
 (f) placed removals (place_pose), at release_t: only a removal with release_t has one; upright
     (the world's vertical in the object's frame within 0.01 rad of where it stood); resting
     (lowest point within 2 mm of z = 0, or of its height where it stood if that was within 1 cm
     of z = 0, and not 0.1 mm below z = 0); its footprint inside the table link's top and one of
     the scene's place_regions; clear (depth > 1 um) of every object, fixed object and cell body
     standing then but the table; let go there (the carried pose within 1 mm and 0.01 rad).
Depths: see resim_geometry (exact SDFs, branch and bound to EPS = 0.25 mm). Robot files
composed from parts, package:// meshes and SRDFs are read by resim_model; a collision mesh (STL)
is its convex hull, as docs/robots.md says Duet collides with.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import resim_geometry as geo  # noqa: E402
import resim_model as model  # noqa: E402
from resim_checks import check_grasps, check_hand, check_limits, check_places  # noqa: E402

OWN_MIN_DEPTH = 1e-6          # (a): any overlap; below a micrometre is float noise
APPROACH_RADIUS = 0.09        # (a): TCP within this of its grasp-time position = approach
TABLE_EXEMPT = 1e-3           # carried object vs table while within this of where it stood
CHUNK = 4000                  # pair instances per narrow-phase batch
SELF_SAMPLES = 200            # resim's own configurations for the always-in-contact self pairs
SELF_SEED = 20261217


def self_candidates(robot, arm):
    """Body pairs of one arm that rule (b) checks, before the sampled skips."""
    bodies = [b for b in robot.bodies if b.arm == arm.name]
    out = []
    for i, a in enumerate(bodies):
        for b in bodies[i + 1:]:
            if robot.group_of[a.link] is None and robot.group_of[b.link] is None:
                continue
            key = frozenset((a.link, b.link))
            if robot.adjacent(a.link, b.link) or key in arm.exclusions or key in robot.srdf_pairs:
                continue
            if {a.link, b.link} == {arm.open_link, arm.closed_link}:
                continue            # never there together
            out.append((a, b))
    return out


def sampled_self_skips(robot, samples=SELF_SAMPLES, seed=SELF_SEED):
    """Body-name pairs in contact in every one of `samples` uniform configurations of their arm."""
    rng = np.random.default_rng(seed)
    skips = set()
    for arm in robot.arms.values():
        cands = self_candidates(robot, arm)
        if not cands:
            continue
        lo = np.array([j.lower if j.lower is not None else -2 * math.pi for j in arm.joints])
        hi = np.array([j.upper if j.upper is not None else 2 * math.pi for j in arm.joints])
        q = lo + (hi - lo) * rng.random((samples, len(arm.joints)))
        poses = robot.forward({j.name: q[:, i] for i, j in enumerate(arm.joints)}, samples)
        for a, b in cands:
            pa, pb = poses[a.link] @ a.local, poses[b.link] @ b.local
            d = pa[:, :3, 3] - pb[:, :3, 3]
            if np.any(np.einsum("ni,ni->n", d, d) >= (a.bound_radius + b.bound_radius) ** 2):
                continue            # apart in some sample
            n = samples
            kinds = (np.full(n, a.kind), np.tile(a.dims, (n, 1)), pa, np.full(n, b.kind), np.tile(b.dims, (n, 1)), pb)
            if np.any(geo.separated(*kinds)):
                continue            # apart in some sample
            depth = geo.pair_depth(np.full(n, a.kind), np.tile(a.dims, (n, 1)), pa, np.zeros(n, bool),
                                   np.full(n, b.kind), np.tile(b.dims, (n, 1)), pb, np.zeros(n, bool))
            if np.all(depth > 0):
                skips.add(frozenset((a.name, b.name)))
    return skips


class Entity:
    """A body over time: poses (T,4,4) or (1,4,4) when static; exists (T,) bool."""

    def __init__(self, name, body, poses, exists, arm=None, link=None, obj=None):
        self.name, self.body, self.poses, self.exists = name, body, poses, exists
        self.arm, self.link, self.obj = arm, link, obj

    @property
    def moving(self):
        return self.poses.shape[0] > 1

    def at(self, idx):
        return self.poses[idx] if self.moving else np.broadcast_to(self.poses[0], (len(idx), 4, 4))

    def centres(self):
        if not hasattr(self, "_centres"):
            self._centres = np.ascontiguousarray(self.poses[:, :3, 3])
        return self._centres

    def centre_at(self, idx):
        return self.centres()[idx] if self.moving else np.broadcast_to(self.centres()[0], (len(idx), 3))


class Replay:
    def __init__(self, scene, actions, dt):
        self.scene, self.actions, self.robot = scene, actions, scene.robot
        events = []
        for a in actions:
            events += [a.times[-1], a.grasp_t, a.close_t]
            events += [v for v in (a.release_t, a.open_t) if v is not None]
        t_end = max(events) if events else 0.0
        self.t_end = t_end
        self.times = np.unique(np.concatenate([np.arange(0.0, t_end + dt / 2, dt), events]))
        T = len(self.times)
        self.q = {}
        joint_values = {}
        for arm in self.robot.arms.values():
            kt, kq, _ = model.arm_timeline(arm, actions)
            self.q[arm.name] = model.interpolate(kt, kq, arm.home, self.times)
            for i, j in enumerate(arm.joints):
                joint_values[j.name] = self.q[arm.name][:, i]
        self.link_poses = self.robot.forward(joint_values, T)
        self.tcp = {a.name: self.link_poses[a.tcp_link] for a in self.robot.arms.values()}
        self.hand_closed = {a.name: np.zeros(T, bool) for a in self.robot.arms.values()}
        for a in actions:
            end = a.open_t if a.open_t is not None else math.inf
            self.hand_closed[a.arm] |= (self.times >= a.close_t) & (self.times < end)
        self._robot_entities()
        self._object_entities()

    def index_of(self, t):
        return int(np.argmin(np.abs(self.times - t)))

    def _robot_entities(self):
        T = len(self.times)
        self.entities = []
        for b in self.robot.bodies:
            exists = np.ones(T, bool)
            arm = self.robot.arms.get(b.arm)
            if arm is not None and b.link in (arm.open_link, arm.closed_link):
                closed = self.hand_closed[arm.name]
                exists = ~closed if b.link == arm.open_link else closed.copy()
            link_pose = self.link_poses[b.link]
            moving = self.robot.group_of[b.link] is not None
            poses = link_pose @ b.local if moving else (link_pose[:1] @ b.local)
            self.entities.append(Entity(b.name, b, poses, exists, arm=b.arm, link=b.link))

    def _object_entities(self):
        """Each object stands at its scene pose until its first grasp_t, is carried to release_t
        (in the hand where it stood then), then stands at the action's place_pose if it has one
        (until a later action grasps it there) or is gone."""
        T = len(self.times)
        self.carrier = {}         # object id -> (T,) arm name or ''
        self.objects = {}
        self.stood = {}           # action -> world <- object where it stood at its grasp_t
        self.in_hand = {}         # action -> TCP <- object while it carries it
        for o in self.scene.objects:
            exists = np.ones(T, bool)
            carrier = np.full(T, "", dtype=object)
            poses = o.pose[None]
            acts = sorted((a for a in self.actions if a.object == o.id), key=lambda a: a.grasp_t)
            if acts:
                poses = np.tile(o.pose, (T, 1, 1))
                stood = o.pose
                for k, act in enumerate(acts):
                    gi = self.index_of(act.grasp_t)
                    in_hand = model.invert(self.tcp[act.arm][gi]) @ stood
                    self.stood[id(act)], self.in_hand[id(act)] = stood, in_hand
                    after = self.times >= act.grasp_t
                    carried = after.copy()
                    if act.release_t is not None:
                        carried &= self.times < act.release_t
                    poses[carried] = self.tcp[act.arm][carried] @ in_hand
                    carrier[carried] = act.arm
                    down = after & ~carried
                    if act.place_pose is not None and act.release_t is not None:
                        poses[down] = act.place_pose
                        stood = act.place_pose
                    else:
                        exists &= ~down
                        break     # dropped: gone (a later action on it is bad input)
            e = Entity(o.id, o.body, poses, exists, obj=o)
            self.entities.append(e)
            self.objects[o.id] = e
            self.carrier[o.id] = carrier

    def body_step_bound(self):
        """Largest movement of any point of an arm body between two consecutive samples (m)."""
        worst = 0.0
        for e in self.entities:
            if e.arm is None or not e.moving or len(self.times) < 2:
                continue
            dc = np.linalg.norm(np.diff(e.centres(), axis=0), axis=1)
            r = e.poses[:, :3, :3]
            rel = np.einsum("nji,njk->nik", r[:-1], r[1:])
            ang = np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1))
            worst = max(worst, float(np.max(dc + ang * e.body.bound_radius)))
        return worst


def build_pairs(rep):
    """(entity_a, entity_b, category, mask (T,)) for every pair and time the rules check."""
    robot, T = rep.robot, len(rep.times)
    table = robot.table_link
    arm_bodies = [e for e in rep.entities if e.arm is not None]
    cell_bodies = [e for e in rep.entities if e.obj is None and e.arm is None]
    objects = [e for e in rep.entities if e.obj is not None]
    pairs = []
    srdf = robot.srdf_pairs
    for i, a in enumerate(arm_bodies):
        arm = robot.arms[a.arm]
        for c in cell_bodies:
            if not a.moving:
                continue
            mount = robot.parent_joint.get(arm.base_link)
            if a.link == arm.base_link and mount is not None and c.link == mount.parent:
                continue
            if frozenset((a.link, c.link)) in srdf or frozenset((a.link, c.link)) in arm.cell_exclusions:
                continue
            pairs.append((a, c, "arm-cell", a.exists & c.exists))
        for b in arm_bodies[i + 1:]:
            if not (a.moving or b.moving):
                continue
            if frozenset((a.link, b.link)) in srdf:
                continue
            if a.arm != b.arm:
                pairs.append((a, b, "arm-arm", a.exists & b.exists))
            elif (not robot.adjacent(a.link, b.link) and frozenset((a.link, b.link)) not in arm.exclusions
                  and frozenset((a.name, b.name)) not in robot.sampled_skips):
                pairs.append((a, b, "self", a.exists & b.exists))
        for o in objects:
            base = a.exists & o.exists
            carrier = rep.carrier[o.name]
            own = np.zeros(T, bool)
            for act in rep.actions:
                if act.arm == a.arm and act.object == o.name:
                    own |= (rep.times >= act.start_t) & (rep.times < act.grasp_t)
            exempt = (carrier == a.arm) & (a.link in arm.hand_links)
            static = (carrier == "") & (not a.moving)
            held = carrier != ""
            pairs.append((a, o, "own", base & own))
            pairs.append((a, o, "arm-object", base & ~own & ~held & ~static))
            pairs.append((a, o, "carried", base & held & ~exempt))
    for i, o in enumerate(objects):
        held = rep.carrier[o.name] != ""
        if not held.any():
            continue
        for c in cell_bodies:
            mask = o.exists & held
            if c.link == table:
                mask = mask & ~near_support(rep, o)
            pairs.append((o, c, "carried", mask))
        for p in objects:
            if p is o:
                continue
            other_held = rep.carrier[p.name] != ""
            if other_held.any() and objects.index(p) < i:
                continue            # a pair of two carried objects is listed once
            pairs.append((o, p, "carried", o.exists & p.exists & (held | other_held)))
    return [p for p in pairs if p[3].any()]


def near_support(rep, o):
    """(T,) while an action carries o: within TABLE_EXEMPT of where it stood at the grasp (the
    lift) or, for a placed removal, of where the arm lets it go at release_t (the descent)."""
    near = np.zeros(len(rep.times), bool)
    for act in rep.actions:
        if act.object != o.name:
            continue
        during = rep.times >= act.grasp_t
        if act.release_t is not None:
            during &= rep.times < act.release_t
        let_go = None          # where the arm lets it go, for a placed removal
        if act.place_pose is not None and act.release_t is not None:
            let_go = rep.tcp[act.arm][rep.index_of(act.release_t)] @ rep.in_hand[id(act)]
        for ref in (rep.stood.get(id(act)), let_go):
            if ref is not None:
                near |= during & (displacement(o, ref) <= TABLE_EXEMPT)
    return near


def displacement(entity, ref=None):
    """(T,) largest movement of the entity's bounding box corners from ref (its first pose)."""
    ref = entity.poses[0] if ref is None else ref
    d = entity.body.dims
    kind = entity.body.kind
    half = d if kind == geo.BOX else (np.array([d[0], d[0], d[1]]) if kind == geo.CYL else
                                      np.array([d[0], d[0], d[0] + d[1]]))
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    p0 = corners @ ref[:3, :3].T + ref[:3, 3]
    pt = np.einsum("tij,cj->tci", entity.poses[:, :3, :3], corners) + entity.poses[:, None, :3, 3]
    return np.linalg.norm(pt - p0[None], axis=2).max(axis=1)


def narrow_phase(rep, pairs, threshold):
    """Instances (pair index, time index, depth) that may exceed their floor, with their depth.

    Broad phase: bounding spheres, then the bound depth <= R_A - SDF_B(centre_A) (and the same
    with A and B swapped), valid because every witness of A lies within R_A of its centre; for
    pairs with a hull also a separating-plane test (geo.separated: separated means depth < 0)."""
    keep = []
    for k, (a, b, cat, mask) in enumerate(pairs):
        floor = 0.0 if cat == "own" else threshold
        idx = np.nonzero(mask)[0]
        d = a.centre_at(idx) - b.centre_at(idx)
        reach = a.body.bound_radius + b.body.bound_radius + floor
        idx = idx[np.einsum("ni,ni->n", d, d) < reach * reach]
        if not len(idx):
            continue
        pa, pb = a.at(idx), b.at(idx)
        ub = np.minimum(a.body.bound_radius - _sdf_at(b.body, pb, pa[:, :3, 3]),
                        b.body.bound_radius - _sdf_at(a.body, pa, pb[:, :3, 3]))
        sel = ub > floor
        if sel.any() and geo.HULL in (a.body.kind, b.body.kind):
            # hulls: a separating plane (support functions on a few axes) proves depth < 0
            rows = np.nonzero(sel)[0]
            n = len(rows)
            sep = geo.separated(np.full(n, a.body.kind), np.tile(a.body.dims, (n, 1)), pa[rows],
                                np.full(n, b.body.kind), np.tile(b.body.dims, (n, 1)), pb[rows])
            sel[rows[sep]] = False
        if sel.any():
            keep.append((k, idx[sel], pa[sel], pb[sel], floor))
    if not keep:
        return np.zeros(0, int), np.zeros(0, int), np.zeros(0)
    inst_pair = np.concatenate([np.full(len(x[1]), x[0]) for x in keep])
    inst_t = np.concatenate([x[1] for x in keep])
    pose_a = np.concatenate([x[2] for x in keep])
    pose_b = np.concatenate([x[3] for x in keep])
    floors = np.concatenate([np.full(len(x[1]), x[4]) for x in keep])
    table = {name: np.array([getattr(pairs[k][side].body, field) for k in range(len(pairs))])
             for name, side, field in (("kind_a", 0, "kind"), ("dims_a", 0, "dims"), ("big_a", 0, "big"),
                                       ("kind_b", 1, "kind"), ("dims_b", 1, "dims"), ("big_b", 1, "big"))}
    depth = np.full(len(inst_pair), -np.inf)
    for lo in range(0, len(inst_pair), CHUNK):
        sl = slice(lo, lo + CHUNK)
        args = {name: v[inst_pair[sl]] for name, v in table.items()}
        depth[sl] = geo.pair_depth(pose_a=pose_a[sl], pose_b=pose_b[sl], floor=floors[sl], **args)
    return inst_pair, inst_t, depth


def _sdf_at(body, poses, points):
    local = np.einsum("nji,nj->ni", poses[:, :3, :3], points - poses[:, :3, 3])
    n = len(points)
    return geo.sdf_local(np.full(n, body.kind), np.tile(body.dims, (n, 1)), local)


def own_findings(rep, pairs, inst_pair, inst_t, depth):
    out = []
    sel = depth > OWN_MIN_DEPTH
    for p, ti, d in zip(inst_pair[sel], inst_t[sel], depth[sel]):
        a, o, cat, _ = pairs[p]
        if cat != "own":
            continue
        t = rep.times[ti]
        act = next(x for x in rep.actions if x.arm == a.arm and x.object == o.name
                   and x.start_t <= t < x.grasp_t)
        gi = rep.index_of(act.grasp_t)
        tcp = rep.tcp[a.arm]
        dist = float(np.linalg.norm(tcp[ti, :3, 3] - tcp[gi, :3, 3]))
        out.append(dict(rule="own", segment="approach" if dist <= APPROACH_RADIUS else "elsewhere",
                        arm=a.arm, body=a.name, object=o.name, step=act.step, depth=float(d),
                        t=float(t), before_grasp=float(act.grasp_t - t), tcp_to_grasp=dist,
                        hand="closed" if rep.hand_closed[a.arm][ti] else "open"))
    return out


def other_findings(rep, pairs, inst_pair, inst_t, depth, threshold):
    out = []
    sel = depth > threshold
    for p, ti, d in zip(inst_pair[sel], inst_t[sel], depth[sel]):
        a, b, cat, _ = pairs[p]
        if cat == "own":
            continue
        out.append(dict(rule=cat, a=a.name, b=b.name, depth=float(d), t=float(rep.times[ti])))
    return out


def worst_per_key(findings, key, n):
    best = {}
    counts = {}
    for f in findings:
        k = key(f)
        counts[k] = counts.get(k, 0) + 1
        if k not in best or f["depth"] > best[k]["depth"]:
            best[k] = f
    ranked = sorted(best.values(), key=lambda f: -f["depth"])[:n]
    return [(f, counts[key(f)]) for f in ranked]


def report(rep, own, other, limits, grasps, threshold, worst, elapsed):
    lines, listed = [], []
    for seg in ("elsewhere", "approach"):
        sel = [f for f in own if f["segment"] == seg]
        for f, n in worst_per_key(sel, lambda f: (f["step"], f["arm"], f["body"]), worst):
            listed.append(dict(f, samples=n))
            lines.append(f"OWN-OBJECT {seg}: {f['arm']} {f['body']} {f['depth'] * 1e3:.1f} mm inside "
                         f"{f['object']} at t={f['t']:.3f} s ({f['before_grasp']:.3f} s before grasp_t), "
                         f"TCP {f['tcp_to_grasp'] * 1e3:.0f} mm from grasp pose, hand {f['hand']} "
                         f"[step {f['step']}, {n} samples]")
    for f, n in worst_per_key(other, lambda f: (f["rule"], f["a"], f["b"]), worst):
        listed.append(dict(f, samples=n))
        lines.append(f"PENETRATION {f['rule']}: {f['a']} / {f['b']} {f['depth'] * 1e3:.1f} mm at "
                     f"t={f['t']:.3f} s [{n} samples]")
    for f in sorted(limits, key=lambda f: -f["excess"])[:worst]:
        listed.append(dict(f, rule="limit"))
        lines.append(f"LIMIT {f['kind']}: {f['arm']} step {f['step']} {f['joint']} {f['value']:.4g} "
                     f"beyond {f['limit']:.4g} at t={f['t']:.3f} s")
    for g in grasps:
        flag = "  > 5 mm" if g["flag"] else ""
        lines.append(f"GRASP: {g['arm']} step {g['step']} {g['object']} at grasp_t={g['t']:.3f} s: "
                     f"TCP {g['distance'] * 1e3:.1f} mm from its {g['reference']}{flag}")
    summary = summarise(own, other, limits, grasps, threshold)
    summary["samples"] = len(rep.times)
    summary["plan_seconds"] = rep.t_end
    summary["check_seconds"] = round(elapsed, 2)
    summary["max_body_step_mm"] = round(rep.body_step_bound() * 1e3, 3)
    summary["sampling_eps_mm"] = geo.EPS * 1e3
    summary["unresolved_bound_mm"] = round(geo.UNRESOLVED["worst"] * 1e3, 3)
    summary["hand_preshapes"] = any(a.open_link or a.closed_link for a in rep.robot.arms.values())
    summary["worst_findings"] = listed + [dict(g, rule="grasp") for g in grasps if g["flag"]]
    return lines, summary


def summarise(own, other, limits, grasps, threshold):
    def worst_depth(fs):
        return max((f["depth"] for f in fs), default=0.0)

    s = {"threshold_mm": threshold * 1e3}
    for seg in ("approach", "elsewhere"):
        sel = [f for f in own if f["segment"] == seg]
        s[f"own_{seg}_samples"] = len(sel)
        s[f"own_{seg}_actions"] = len({(f["step"], f["arm"]) for f in sel})
        s[f"own_{seg}_worst_mm"] = round(worst_depth(sel) * 1e3, 2)
    s["own_actions"] = len({(f["step"], f["arm"]) for f in own})
    for cat in ("arm-cell", "arm-object", "arm-arm", "self", "carried"):
        sel = [f for f in other if f["rule"] == cat]
        s[f"{cat}_samples"] = len(sel)
        s[f"{cat}_worst_mm"] = round(worst_depth(sel) * 1e3, 2)
    s["other_samples"] = len(other)
    s["other_worst_mm"] = round(worst_depth(other) * 1e3, 2)
    s["limit_findings"] = len(limits)
    s["limit_kinds"] = sorted({f["kind"] for f in limits})
    s["grasp_flags"] = sum(g["flag"] for g in grasps)
    s["grasp_worst_mm"] = round(max((g["distance"] for g in grasps), default=0.0) * 1e3, 2)
    s["valid"] = not (own or other or limits or s["grasp_flags"])
    return s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("plan")
    ap.add_argument("--robot-dir", default=None)
    ap.add_argument("--dt", type=float, default=0.002)
    ap.add_argument("--threshold", type=float, default=1e-3, help="rule (b) depth threshold, m")
    ap.add_argument("--json", nargs="?", const="-", default=None, help="summary JSON to OUT (default stdout)")
    ap.add_argument("--worst", type=int, default=5, help="findings printed per category")
    args = ap.parse_args(argv)
    robot_dir = args.robot_dir or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "robots")
    start, cpu = time.time(), time.process_time()
    try:
        if not (args.dt > 0 and math.isfinite(args.dt)):
            raise model.InputError("--dt must be positive")
        scene = model.Scene(args.scene, robot_dir)
        actions = model.load_plan(args.plan, scene)
        if scene.robot.sampling is not None:
            scene.robot.sampled_skips = sampled_self_skips(scene.robot)
        rep = Replay(scene, actions, args.dt)
    except model.InputError as e:
        print(f"resim: bad input: {e}", file=sys.stderr)
        return 2
    pairs = build_pairs(rep)
    inst_pair, inst_t, depth = narrow_phase(rep, pairs, args.threshold)
    own = own_findings(rep, pairs, inst_pair, inst_t, depth)
    other = other_findings(rep, pairs, inst_pair, inst_t, depth, args.threshold)
    limits = check_limits(scene.robot, actions)
    grasps = check_grasps(rep, actions)
    lines, summary = report(rep, own, other, limits, grasps, args.threshold, args.worst, time.time() - start)
    hand = check_hand(actions)
    for f in hand:
        lines.append(f"HAND: {f['arm']} step {f['step']} {f['what']}")
    summary["hand_findings"] = len(hand)
    summary["worst_findings"] += [dict(f, rule="hand") for f in hand]
    places = check_places(rep, actions)
    for f in places:
        lines.append(f"PLACE: {f['arm']} step {f['step']} {f['what']}")
    summary["place_findings"] = len(places)
    summary["relocations"] = sum(a.place_pose is not None for a in actions)
    summary["worst_findings"] += [dict(f, rule="place") for f in places]
    summary["valid"] = summary["valid"] and not hand and not places
    summary["check_cpu_seconds"] = round(time.process_time() - cpu, 2)
    summary["scene"], summary["plan"] = args.scene, args.plan
    if scene.robot.sampling is not None:
        names = sorted(" / ".join(sorted(p)) for p in scene.robot.sampled_skips)
        summary["self_sampled_skips"] = names
        lines.insert(0, f"SELF-SKIPPED (in contact in all {SELF_SAMPLES} own samples): "
                        f"{', '.join(names) if names else 'none'}")
    if summary["unresolved_bound_mm"] > 0:
        lines.append(f"UNRESOLVED: patches dropped beyond {geo.MAX_PATCHES // 4} per pair could exceed the "
                     f"reported depth by up to {summary['unresolved_bound_mm']} mm")
    for line in lines:
        print(line)
    print(f"SUMMARY {os.path.basename(args.plan)}: {'VALID' if summary['valid'] else 'INVALID'}; "
          f"own-object {summary['own_actions']} actions (approach {summary['own_approach_samples']} samples "
          f"worst {summary['own_approach_worst_mm']} mm, elsewhere {summary['own_elsewhere_samples']} samples "
          f"worst {summary['own_elsewhere_worst_mm']} mm); other > {args.threshold * 1e3:g} mm "
          f"{summary['other_samples']} samples worst {summary['other_worst_mm']} mm; limits "
          f"{summary['limit_findings']}; grasp > 5 mm {summary['grasp_flags']}; hand {summary['hand_findings']}; "
          f"place {summary['place_findings']} of {summary['relocations']}; "
          f"{summary['samples']} samples "
          f"(bodies move <= {summary['max_body_step_mm']} mm between samples) in {summary['check_seconds']} s "
          f"({summary['check_cpu_seconds']} s CPU)")
    if args.json is not None:
        text = json.dumps(summary, indent=1, sort_keys=True)
        if args.json == "-":
            print(text)
        else:
            with open(args.json, "w") as f:
                f.write(text + "\n")
    return 0 if summary["valid"] else 1


if __name__ == "__main__":
    sys.exit(main())
