"""Scene, robot (YAML + URDF), plan and forward kinematics for scripts/resim.py.

Written from the file formats alone (docs/robots.md, docs/formats.md, the URDF and SRDF
standards); it shares no code with Duet. Transforms are 4x4 numpy arrays; arrays of them have
shape (T, 4, 4).

Robot files may compose the cell from `parts` (each a URDF with a name prefix, fixed on a parent
link at a pose; a part root named `world` without geometry is merged into the parent), name
`package://`, `file://` or relative URIs (package search path: the robot file's package_path,
then $ROS_PACKAGE_PATH, then the repository's data/robots), SRDF disable_collisions pairs, and
`<mesh filename scale>` collision elements: STL (binary or ASCII, read here with numpy) or COLLADA
(.dae: the vertex positions of every geometry its scene instantiates, through the node transforms,
in its <unit meter>; its up axis is ignored, as ROS does), scaled, replaced by their convex hull
(scipy.spatial.ConvexHull); any other mesh format is an InputError.
"""
import copy
import json
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import yaml

import resim_geometry as geo
from resim_mesh import InputError, read_collada, read_stl
from resim_geometry import BOX, CAP, CYL, HULL, SPH

REPO_ROBOTS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "robots"))


def rpy_matrix(rpy):
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    # URDF: R = Rz(yaw) Ry(pitch) Rx(roll)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def make_pose(xyz, rpy=(0, 0, 0)):
    m = np.eye(4)
    m[:3, :3] = rpy_matrix(rpy)
    m[:3, 3] = [float(v) for v in xyz]
    return m


def axis_rotations(axis, angles):
    """(T,4,4) rotations by angles (T,) about a unit axis (Rodrigues)."""
    k = np.asarray(axis, float)
    k = k / np.linalg.norm(k)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    c, s = np.cos(angles)[:, None, None], np.sin(angles)[:, None, None]
    out = np.tile(np.eye(4), (len(angles), 1, 1))
    out[:, :3, :3] = np.eye(3) + s * kx + (1 - c) * (kx @ kx)
    return out


def invert(m):
    out = np.zeros_like(m)
    rt = np.swapaxes(m[..., :3, :3], -1, -2)
    out[..., :3, :3] = rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, m[..., :3, 3])
    out[..., 3, 3] = 1
    return out


def _floats(text, n, what):
    vals = [float(v) for v in (text or " ".join(["0"] * n)).split()]
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise InputError(f"{what}: expected {n} finite numbers, got {text!r}")
    return vals


class Joint:
    def __init__(self, el):
        self.name = el.get("name")
        self.type = el.get("type")
        if self.type not in ("revolute", "continuous", "fixed"):
            raise InputError(f"joint {self.name}: unsupported type {self.type}")
        self.parent = el.find("parent").get("link")
        self.child = el.find("child").get("link")
        origin = el.find("origin")
        xyz = _floats(origin.get("xyz") if origin is not None else None, 3, self.name + " origin xyz")
        rpy = _floats(origin.get("rpy") if origin is not None else None, 3, self.name + " origin rpy")
        self.origin = make_pose(xyz, rpy)
        axis = el.find("axis")
        self.axis = _floats(axis.get("xyz") if axis is not None else "1 0 0", 3, self.name + " axis")
        limit = el.find("limit")
        self.lower = self.upper = self.velocity = None
        if limit is not None:
            self.velocity = float(limit.get("velocity")) if limit.get("velocity") else None
            if self.type == "revolute":
                self.lower, self.upper = float(limit.get("lower", 0)), float(limit.get("upper", 0))

    @property
    def moving(self):
        return self.type != "fixed"


class Body:
    """One convex collision primitive rigidly attached to a link (or an object)."""

    def __init__(self, name, link, kind, dims, local):
        self.name, self.link, self.kind, self.dims, self.local = name, link, kind, np.array(dims, float), local
        self.arm = None          # arm name for bodies moved by (or mounted as base of) an arm
        self.big = False         # cell bodies: never sampled, only their SDF is used
        self.bound_radius = bounding_radius(kind, self.dims)


def bounding_radius(kind, dims):
    if kind == HULL:
        return geo.HULLS[int(dims[0])].radius
    if kind == BOX:
        return float(np.linalg.norm(dims))
    if kind == CYL:
        return float(math.hypot(dims[0], dims[1]))
    if kind == CAP:
        return float(dims[0] + dims[1])
    return float(dims[0])


_HULL_CACHE = {}


def mesh_hull(path, scale):
    """(hull id, centre): the convex hull of the scaled mesh, centred on its bounding box."""
    key = (os.path.realpath(path), tuple(scale))
    if key in _HULL_CACHE:
        return _HULL_CACHE[key]
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".stl", ".dae"):
        raise InputError(f"mesh {path}: only STL and COLLADA meshes are supported by resim (got {ext or 'no extension'})")
    v = (read_stl(path) if ext == ".stl" else read_collada(path)) * np.asarray(scale, float)
    if not np.all(np.isfinite(v)):
        raise InputError(f"mesh {path}: non-finite vertices")
    from scipy.spatial import ConvexHull, QhullError
    try:
        hull = ConvexHull(np.unique(v, axis=0))
    except (QhullError, ValueError) as e:
        raise InputError(f"mesh {path}: its convex hull is flat or degenerate ({str(e).splitlines()[0]})")
    if hull.volume <= 0:
        raise InputError(f"mesh {path}: its convex hull has no volume")
    pts = hull.points[hull.vertices]
    centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
    normals = hull.equations[:, :3]
    offsets = -hull.equations[:, 3] - normals @ centre
    tris = hull.points[hull.simplices] - centre
    hid = geo.add_hull(geo.Hull(pts - centre, normals, offsets, tris))
    _HULL_CACHE[key] = (hid, centre)
    return hid, centre


def _collision_body(link, index, el):
    name = el.get("name") or f"{link}_{index}"
    origin = el.find("origin")
    xyz = _floats(origin.get("xyz") if origin is not None else None, 3, name + " origin xyz")
    rpy = _floats(origin.get("rpy") if origin is not None else None, 3, name + " origin rpy")
    geom = el.find("geometry")
    shape = geom[0] if geom is not None and len(geom) else None
    if shape is None:
        raise InputError(f"collision {name}: no geometry")
    if shape.tag == "box":
        dims = [v / 2 for v in _floats(shape.get("size"), 3, name + " size")]
        kind = BOX
    elif shape.tag == "cylinder":
        r, length = float(shape.get("radius")), float(shape.get("length"))
        kind = CAP if name.endswith("capsule") else CYL
        dims = [r, length / 2, 0]
    elif shape.tag == "sphere":
        kind, dims = SPH, [float(shape.get("radius")), 0, 0]
    elif shape.tag == "mesh":
        path = shape.get("resolved_path")
        if path is None:
            raise InputError(f"collision {name}: mesh {shape.get('filename')!r} was not resolved")
        scale = _floats(shape.get("scale") or "1 1 1", 3, name + " mesh scale")
        hid, centre = mesh_hull(path, scale)
        local = make_pose(xyz, rpy)
        local[:3, 3] += local[:3, :3] @ centre
        return Body(name, link, HULL, [hid, 0, 0], local)
    else:
        raise InputError(f"collision {name}: unsupported geometry {shape.tag}")
    return Body(name, link, kind, dims, make_pose(xyz, rpy))


class Arm:
    def __init__(self, name, spec, robot):
        self.name = name
        for key in ("base_link", "tip_link", "tcp_link", "home"):
            if key not in spec:
                raise InputError(f"arm {name}: missing {key}")
        self.base_link, self.tip_link, self.tcp_link = spec["base_link"], spec["tip_link"], spec["tcp_link"]
        chain, link = [], self.tip_link
        while link != self.base_link:
            j = robot.parent_joint.get(link)
            if j is None:
                raise InputError(f"arm {name}: {self.tip_link} is not below {self.base_link}")
            chain.append(j)
            link = j.parent
        self.joints = [j for j in reversed(chain) if j.moving]
        self.joint_names = [j.name for j in self.joints]
        self.home = np.array(spec["home"], float)
        if len(self.home) != len(self.joints):
            raise InputError(f"arm {name}: home has {len(self.home)} values, chain has {len(self.joints)} joints")
        self.max_acceleration = float(spec.get("max_acceleration", math.inf))
        self.exclusions = {frozenset(p) for p in spec.get("self_collision_exclusions", []) or []}
        self.cell_exclusions = {frozenset(p) for p in spec.get("cell_exclusions", []) or []}
        pre = spec.get("hand_preshapes") or {}
        self.open_link, self.closed_link = pre.get("open"), pre.get("closed")
        for link in (self.base_link, self.tcp_link, self.open_link, self.closed_link):
            if link is not None and link not in robot.group_of:
                raise InputError(f"arm {name}: no link {link} in the URDF")
        self.links = robot.subtree(self.base_link)
        for link in (self.tcp_link, self.open_link, self.closed_link):
            if link is not None and link not in self.links:
                raise InputError(f"arm {name}: {link} is not moved by the arm")
        last = self.joints[-1].name
        self.hand_links = {l for l in self.links if robot.group_of[l] == last}


def resolve_uri(uri, base_dir, search_path, what):
    """A file named by package://PKG/rest, file:///abs or a path relative to base_dir."""
    uri = str(uri)
    if uri.startswith("package://"):
        rest = uri[len("package://"):]
        pkg, _, sub = rest.partition("/")
        if pkg == "duet":  # Duet's own parts (data/robots), from a robot file anywhere
            path = os.path.join(REPO_ROBOTS, sub)
        else:
            for d in search_path:
                if os.path.isdir(os.path.join(d, pkg)):
                    path = os.path.join(d, pkg, sub)
                    break
                if os.path.basename(os.path.normpath(d)) == pkg and os.path.isdir(d):
                    path = os.path.join(d, sub)
                    break
            else:
                raise InputError(f"{what}: package '{pkg}' of {uri!r} is on no package path (searched {search_path})")
    elif uri.startswith("file://"):
        path = uri[len("file://"):]
    else:
        path = os.path.join(base_dir, uri)
    if not os.path.isfile(path):
        raise InputError(f"{what}: {uri!r}: no such file {path}")
    return os.path.normpath(path)


def _parse_xml(path):
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise InputError(f"{path}: {e}")


def _pose_spec(spec, what):
    spec = spec or {}
    if not isinstance(spec, dict):
        raise InputError(f"{what}: pose must be a map with xyz and rpy")
    xyz = spec.get("xyz", [0, 0, 0])
    rpy = spec.get("rpy", [0, 0, 0])
    try:
        m = make_pose(xyz, rpy)
    except (TypeError, ValueError, IndexError) as e:
        raise InputError(f"{what}: {e}")
    if len(xyz) != 3 or len(rpy) != 3 or not np.all(np.isfinite(m)):
        raise InputError(f"{what}: expected xyz and rpy of 3 finite numbers")
    return m


def srdf_pairs(path, prefix=""):
    """The <disable_collisions link1 link2/> pairs of an SRDF, with prefix put before each name."""
    root = _parse_xml(path)
    out = set()
    for el in root.iter("disable_collisions"):
        a, b = el.get("link1"), el.get("link2")
        if not a or not b:
            raise InputError(f"{path}: disable_collisions without link1 and link2")
        out.add(frozenset((prefix + a, prefix + b)))
    return out


def _urdf_part(path, prefix, search_path):
    """(link elements, joints, root name) of a URDF with prefixed names and resolved meshes."""
    root = _parse_xml(path)
    links = []
    for l in root.findall("link"):
        l = copy.deepcopy(l)
        l.set("name", prefix + l.get("name"))
        for i, c in enumerate(l.findall("collision")):
            if c.get("name"):
                c.set("name", prefix + c.get("name"))
            for m in c.iter("mesh"):
                m.set("resolved_path", resolve_uri(m.get("filename"), os.path.dirname(path), search_path,
                                                   f"{path}: link {l.get('name')} mesh"))
        links.append(l)
    joints = []
    for j in root.findall("joint"):
        j = copy.deepcopy(j)
        j.set("name", prefix + j.get("name"))
        for tag in ("parent", "child"):
            if j.find(tag) is None:
                raise InputError(f"{path}: joint {j.get('name')} has no {tag}")
            j.find(tag).set("link", prefix + j.find(tag).get("link"))
        joints.append(Joint(j))
    children = {j.child for j in joints}
    roots = [l.get("name") for l in links if l.get("name") not in children]
    if len(roots) != 1:
        raise InputError(f"{path}: expected one root link, found {roots}")
    return links, joints, roots[0]


class Robot:
    def __init__(self, yaml_path):
        spec = _load_yaml(yaml_path)
        if not isinstance(spec, dict) or "arms" not in spec or not ("urdf" in spec or "parts" in spec):
            raise InputError(f"{yaml_path}: robot file needs arms and urdf or parts")
        ydir = os.path.dirname(os.path.abspath(yaml_path))
        search = [d if os.path.isabs(d) else os.path.join(ydir, d) for d in spec.get("package_path") or []]
        search += [d for d in os.environ.get("ROS_PACKAGE_PATH", "").split(":") if d]
        search.append(REPO_ROBOTS)
        self.package_path = search
        if "urdf" in spec:
            urdf = resolve_uri(spec["urdf"], ydir, search, f"{yaml_path}: urdf")
            link_els, self.joints, cell_root = _urdf_part(urdf, "", search)
        else:
            link_els, self.joints, cell_root = [ET.Element("link", name="world")], [], "world"
        self.srdf_pairs = set()
        if spec.get("srdf"):
            self.srdf_pairs |= srdf_pairs(resolve_uri(spec["srdf"], ydir, search, f"{yaml_path}: srdf"))
        for k, part in enumerate(spec.get("parts") or []):
            what = f"{yaml_path}: parts[{k}]"
            if not isinstance(part, dict) or "urdf" not in part:
                raise InputError(f"{what}: expected a map with urdf")
            prefix = str(part.get("prefix") or "")
            path = resolve_uri(part["urdf"], ydir, search, what + " urdf")
            links, joints, root = _urdf_part(path, prefix, search)
            parent = str(part.get("parent", cell_root))
            names = {l.get("name") for l in link_els}
            if parent not in names:
                raise InputError(f"{what}: parent {parent!r} is not a link of the cell so far")
            pose = _pose_spec(part.get("pose"), what + " pose")
            root_el = next(l for l in links if l.get("name") == root)
            if root == prefix + "world" and root_el.find("collision") is None:
                links = [l for l in links if l is not root_el]   # merged into the parent
                for j in joints:
                    if j.parent == root:
                        j.parent, j.origin = parent, pose @ j.origin
            else:
                el = ET.Element("joint", name=f"{prefix}{root}__part{k}_fixed", type="fixed")
                ET.SubElement(el, "parent", link=parent)
                ET.SubElement(el, "child", link=root)
                fixed = Joint(el)
                fixed.origin = pose
                joints = [fixed] + joints
            clash = names & {l.get("name") for l in links}
            clash |= {j.name for j in self.joints} & {j.name for j in joints}
            if clash:
                raise InputError(f"{what}: names the cell already has: {sorted(clash)}")
            link_els += links
            self.joints += joints
            if part.get("srdf"):
                self.srdf_pairs |= srdf_pairs(resolve_uri(part["srdf"], ydir, search, what + " srdf"), prefix)
        self.table_link = spec.get("table_link", "table")
        self.links = [l.get("name") for l in link_els]
        self.parent_joint = {j.child: j for j in self.joints}
        self.children = {}
        for j in self.joints:
            self.children.setdefault(j.parent, []).append(j)
        roots = [l for l in self.links if l not in self.parent_joint]
        if len(roots) != 1:
            raise InputError(f"{yaml_path}: expected one root link, found {roots}")
        self.root = roots[0]
        self.order = []          # joints parent-first
        stack = [self.root]
        while stack:
            link = stack.pop()
            for j in self.children.get(link, []):
                self.order.append(j)
                stack.append(j.child)
        # rigid group of a link = name of the nearest moving joint above it (None: the world)
        self.group_of = {self.root: None}
        for j in self.order:
            self.group_of[j.child] = j.name if j.moving else self.group_of[j.parent]
        self.bodies = []
        for l in link_els:
            for i, c in enumerate(l.findall("collision")):
                self.bodies.append(_collision_body(l.get("name"), i, c))
        self.arms = {name: Arm(name, a, self) for name, a in spec["arms"].items()}
        arm_of_link = {}
        for arm in self.arms.values():
            for l in arm.links:
                arm_of_link[l] = arm.name
        for b in self.bodies:
            b.arm = arm_of_link.get(b.link)
            b.big = b.arm is None
        self.arm_of_joint = {j.name: a.name for a in self.arms.values() for j in a.joints}
        self.sampling = spec.get("self_collision_sampling")
        self.sampled_skips = set()   # filled by resim: link pairs in contact in every own sample

    def subtree(self, link):
        out, stack = set(), [link]
        while stack:
            l = stack.pop()
            out.add(l)
            stack.extend(j.child for j in self.children.get(l, []))
        return out

    def adjacent(self, link_a, link_b):
        """Same rigid group, or parent and child directly across a joint."""
        if self.group_of[link_a] == self.group_of[link_b]:
            return True
        ja, jb = self.parent_joint.get(link_a), self.parent_joint.get(link_b)
        return (ja is not None and ja.parent == link_b) or (jb is not None and jb.parent == link_a)

    def forward(self, joint_values, count):
        """World poses (count,4,4) of every link; joint_values: name -> (count,) array."""
        poses = {self.root: np.tile(np.eye(4), (count, 1, 1))}
        for j in self.order:
            m = poses[j.parent] @ j.origin
            if j.moving and j.name in joint_values:
                m = m @ axis_rotations(j.axis, joint_values[j.name])
            poses[j.child] = m
        return poses


def _load_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise InputError(f"{path}: {e}")


class SceneObject:
    def __init__(self, spec, fixed):
        try:
            self.id = str(spec["id"])
            shape = spec["shape"]
            pose = make_pose(spec["xyz"], spec.get("rpy", (0, 0, 0)))
            if shape == "cylinder":
                kind, dims = CYL, [float(spec["radius"]), float(spec["height"]) / 2, 0]
            elif shape == "box":
                kind, dims = BOX, [float(v) / 2 for v in spec["size"]]
            elif shape == "sphere":
                kind, dims = SPH, [float(spec["radius"]), 0, 0]
            else:
                raise InputError(f"object {self.id}: unknown shape {shape}")
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"object {spec!r}: {e}")
        if not np.all(np.isfinite(pose)) or not all(math.isfinite(d) and d >= 0 for d in dims):
            raise InputError(f"object {self.id}: non-finite or negative geometry")
        self.fixed = fixed
        self.pose = pose
        self.body = Body(self.id, None, kind, dims, np.eye(4))
        self.grasps = [make_pose(g["xyz"], g.get("rpy", (0, 0, 0))) for g in spec.get("grasps", []) or []]


class Scene:
    def __init__(self, path, robot_dir):
        spec = _load_yaml(path)
        if not isinstance(spec, dict) or "robot" not in spec:
            raise InputError(f"{path}: not a geometric scene (no robot)")
        name = str(spec["robot"])
        candidates = [os.path.join(robot_dir, name + ".yaml")]
        if name.endswith(".yaml") or "/" in name:
            candidates = [os.path.join(os.path.dirname(os.path.abspath(path)), name), name] + candidates
        robot_yaml = next((c for c in candidates if os.path.isfile(c)), None)
        if robot_yaml is None:
            raise InputError(f"robot {name}: none of {candidates}")
        self.robot = Robot(robot_yaml)
        self.objects = [SceneObject(o, False) for o in spec.get("objects", []) or []]
        self.objects += [SceneObject(o, True) for o in spec.get("fixed", []) or []]
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise InputError(f"{path}: duplicate object ids")
        self.by_id = {o.id: o for o in self.objects}
        self.place_regions = []       # (x_min, x_max, y_min, y_max); none: the table top
        for r in spec.get("place_regions", []) or []:
            try:
                self.place_regions.append((float(r["x"][0]), float(r["x"][1]), float(r["y"][0]), float(r["y"][1])))
            except (KeyError, TypeError, ValueError, IndexError) as e:
                raise InputError(f"{path}: place_regions: {e}")


class Action:
    def __init__(self, arm, spec, step):
        try:
            self.arm, self.step = arm, step
            self.object, self.kind = str(spec["object"]), spec["action"]
            traj = spec["trajectory"]
            self.joint_names = list(traj["joint_names"])
            self.times = np.array([float(p["t"]) for p in traj["points"]])
            self.points = np.array([[float(v) for v in p["q"]] for p in traj["points"]])
            self.grasp_t = float(spec["grasp_t"])
            self.release_t = float(spec["release_t"]) if spec.get("release_t") is not None else None
            self.close_t = float(spec["close_t"]) if spec.get("close_t") is not None else self.grasp_t
            open_t = spec.get("open_t")
            self.open_t = float(open_t) if open_t is not None else self.release_t
            place = spec.get("place_pose")
            self.place_pose = None if place is None else make_pose(
                [float(v) for v in place["xyz"]], [float(v) for v in place["rpy"]])
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"step {step} {arm}: {e}")
        if self.kind not in ("remove", "grasp"):
            raise InputError(f"step {step} {arm}: unknown action {self.kind}")
        if self.kind == "remove" and self.release_t is None:
            raise InputError(f"step {step} {arm}: remove without release_t")
        if len(self.times) == 0 or self.points.shape != (len(self.times), len(self.joint_names)):
            raise InputError(f"step {step} {arm}: malformed trajectory")
        if not (np.all(np.isfinite(self.times)) and np.all(np.isfinite(self.points))):
            raise InputError(f"step {step} {arm}: non-finite trajectory")
        if np.any(np.diff(self.times) < 0):
            raise InputError(f"step {step} {arm}: trajectory times decrease")

    @property
    def start_t(self):
        return float(self.times[0])


def load_plan(path, scene):
    try:
        with open(path) as f:
            plan = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: {e}")
    if not isinstance(plan, dict) or plan.get("status") != "solved":
        raise InputError(f"{path}: status is not solved")
    actions = []
    for i, step in enumerate(plan.get("steps", [])):
        if not isinstance(step, dict):
            raise InputError(f"step {i}: not an object")
        for arm in scene.robot.arms:
            spec = step.get(arm)
            if spec is None:
                continue
            a = Action(arm, spec, i)
            if a.object not in scene.by_id or scene.by_id[a.object].fixed:
                raise InputError(f"step {i} {arm}: unknown removable object {a.object}")
            order = scene.robot.arms[arm].joint_names
            if sorted(a.joint_names) != sorted(order):
                raise InputError(f"step {i} {arm}: joint_names {a.joint_names} are not the arm's {order}")
            a.points = a.points[:, [a.joint_names.index(n) for n in order]]
            a.joint_names = order
            actions.append(a)
    return actions


def arm_timeline(arm, actions):
    """Knots (t, q) of an arm: home, then its trajectories in time order, holding in between."""
    mine = sorted((a for a in actions if a.arm == arm.name), key=lambda a: a.start_t)
    ts, qs = [], []
    last = arm.home
    for a in mine:
        if ts:
            ts.append(a.start_t)
            qs.append(last)
        ts.extend(a.times)
        qs.extend(a.points)
        last = a.points[-1]
    return np.array(ts), np.array(qs).reshape(len(ts), len(arm.joints)), mine


def interpolate(knot_t, knot_q, home, times):
    """Piecewise-linear q at times; home before the first knot, the last knot after."""
    out = np.tile(home, (len(times), 1))
    if len(knot_t) == 0:
        return out
    idx = np.searchsorted(knot_t, times, side="right") - 1
    inside = idx >= 0
    i = np.clip(idx, 0, len(knot_t) - 1)
    j = np.clip(i + 1, 0, len(knot_t) - 1)
    span = knot_t[j] - knot_t[i]
    w = np.where(span > 0, (times - knot_t[i]) / np.where(span > 0, span, 1), 0.0)
    w = np.clip(w, 0, 1)[:, None]
    q = knot_q[i] * (1 - w) + knot_q[j] * w
    out[inside] = q[inside]
    return out
