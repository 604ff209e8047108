"""Penetration depth between convex primitives, for scripts/resim.py (no GJK, no Duet code).

Shapes, each in its own local frame (dims):
  BOX  half-extents (a, b, c), centred;   CYL  radius R, half-height H, axis z, centred;
  CAP  radius r, half-length L: the points within r of the segment z in [-L, L] on the z axis;
  SPH  radius r, centred.
  HULL a convex polytope (a collision mesh's convex hull), dims (hull id, 0, 0): an index into
       HULLS, registered by add_hull; its local frame is centred on its vertices' bounding ball.
Every primitive SDF below is exact (Euclidean distance outside, minus the distance to the surface inside),
so it is convex and 1-Lipschitz.

Depth of A in B: the maximum over A's witness set of (r_A - SDF_B(p)), where the witness set is
A's segment (CAP, with r_A = r), its centre (SPH, r_A = r), or its surface (BOX, CYL, r_A = 0).
It is a lower bound on the pair's minimum translation distance and positive exactly when the
shapes overlap; for two capsules or spheres, or a capsule/sphere against anything, it equals
the exact penetration of the deepest ball. For two BOX/CYL the depth is the larger of A in B and
B in A (if two convex bodies overlap, one's surface enters the other).

The maximum is found by branch and bound over surface (or segment) patches: a patch whose centre
scores f and whose points all lie within rho of the centre scores at most f + rho (Lipschitz).
Patches are split until rho <= EPS, or until they cannot beat the depth found by more than REL
of it, so the reported depth d is an attained value and the exact maximum is at most
max(d + EPS, d * (1 + REL)): every overlap deeper than EPS is found.

Hulls. Inside, the SDF of a convex polytope is exactly max_i(n_i.p - h_i) over its facet planes
(unit n_i); outside that maximum is a lower bound of the distance, and it is 1-Lipschitz (a max
of 1-Lipschitz functions). sdf_local returns that maximum for a HULL. For a surface witness (r_A
= 0) f = -SDF is then over-estimated only where it is negative, so positive depths stay exact and
f(c) + rho stays an upper bound (sound pruning). For a ball witness (capsule segment, sphere
centre, r_A > 0) the points outside B within r_A of it need the exact distance: depth_of_in
replaces the lower bound there by the exact distance to the hull's triangles. A hull's witness
set is its surface: each triangle (v0, v1, v2) is covered by patches of the unit square (u, w)
mapped by P = (1-u) v0 + u ((1-w) v1 + w v2), a bilinear map, so a patch lies in the convex hull
of its four corner images and rho = the largest corner distance from the centre's image.
"""
import math

import numpy as np

BOX, CYL, CAP, SPH, HULL = 0, 1, 2, 3, 4
EPS = 2.5e-4                  # patch radius at which refinement stops (metres)
INITIAL_PATCH = 0.05          # initial patches are at most about this long (metres)
REL = 0.02                    # an overlap already found is refined to 2 % of its depth
MAX_PATCHES = 256             # per pair: beyond this the lowest-bound patches are dropped, and
                              # their bound is kept in UNRESOLVED (flat face-on-face overlaps)
HULL_MAX_PATCHES = 4096        # the same cap for a hull's surface patches
UNRESOLVED = {"worst": 0.0}   # largest (bound of a dropped patch - reported depth) seen, metres

# patch surfaces: 0-5 box faces (axis = s // 2, sign = +1 for even s), 6 cylinder side,
# 7/8 cylinder top/bottom cap, 9 capsule segment, 10 sphere centre
SIDE, TOP, BOTTOM, SEGMENT, CENTRE = 6, 7, 8, 9, 10
TRIANGLE = 100                # 100 + k: global hull triangle k (TRIS[k]), (c0, c1) = (u, w)


class Hull:
    """A convex polytope: vertices (V,3), facet planes n.p <= h (unit n), triangles (F,3,3)."""

    def __init__(self, vertices, normals, offsets, triangles):
        self.vertices, self.normals, self.offsets = vertices, normals, offsets
        self.triangles = triangles
        self.radius = float(np.linalg.norm(vertices, axis=1).max())


HULLS = []                    # hull id -> Hull
TRIS = np.zeros((0, 3, 3))    # every hull's triangles, concatenated
TRI_START = []                # hull id -> index of its first triangle in TRIS


def add_hull(hull):
    """Register a hull; returns its id (the HULL dims[0])."""
    global TRIS
    HULLS.append(hull)
    TRI_START.append(len(TRIS))
    TRIS = np.concatenate([TRIS, hull.triangles])
    return len(HULLS) - 1


def hull_sdf_bound(ids, p):
    """max_i(n_i.p - h_i) of each point's hull: the exact SDF inside, a lower bound outside."""
    out = np.empty(len(p))
    ids = ids.astype(int)
    for h in np.unique(ids):
        rows = np.nonzero(ids == h)[0]
        hull = HULLS[h]
        for lo in range(0, len(rows), 20000):
            r = rows[lo:lo + 20000]
            out[r] = (p[r] @ hull.normals.T - hull.offsets).max(axis=1)
    return out


def support_local(kind, dims, d):
    """Support function max_{x in shape} d.x of shapes (N,) in their local frames, directions d (N,3)."""
    out = np.empty(len(d))
    m = kind == BOX
    if m.any():
        out[m] = (np.abs(d[m]) * dims[m]).sum(axis=1)
    m = kind == CYL
    if m.any():
        out[m] = dims[m, 0] * np.hypot(d[m, 0], d[m, 1]) + dims[m, 1] * np.abs(d[m, 2])
    m = kind == CAP
    if m.any():
        out[m] = dims[m, 0] * np.linalg.norm(d[m], axis=1) + dims[m, 1] * np.abs(d[m, 2])
    m = kind == SPH
    if m.any():
        out[m] = dims[m, 0] * np.linalg.norm(d[m], axis=1)
    m = kind == HULL
    if m.any():
        ids = dims[m, 0].astype(int)
        rows = np.nonzero(m)[0]
        for h in np.unique(ids):
            r = rows[ids == h]
            out[r] = (d[r] @ HULLS[h].vertices.T).max(axis=1)
    return out


def separated(kind_a, dims_a, pose_a, kind_b, dims_b, pose_b):
    """(N,) True where a plane separates A and B strictly (then every depth above is < 0).

    Tried axes: the centre line, A's and B's local axes. Along a unit axis u the gap is
    u.(c_B - c_A) - support_A(u) - support_B(-u); a positive gap on any axis separates."""
    n = len(kind_a)
    sep = np.zeros(n, bool)
    if n == 0:
        return sep
    dc = pose_b[:, :3, 3] - pose_a[:, :3, 3]
    norm = np.linalg.norm(dc, axis=1)
    axes = [np.where(norm[:, None] > 0, dc / np.where(norm > 0, norm, 1)[:, None], np.array([0.0, 0, 1]))]
    for k in range(3):
        axes += [pose_a[:, :3, k], pose_b[:, :3, k]]
    for u in axes:
        for sgn in (1.0, -1.0):
            r = np.nonzero(~sep)[0]          # only the pairs not separated yet
            if not len(r):
                return sep
            v = sgn * u[r]
            sa = support_local(kind_a[r], dims_a[r], np.einsum("nji,nj->ni", pose_a[r, :3, :3], v))
            sb = support_local(kind_b[r], dims_b[r], np.einsum("nji,nj->ni", pose_b[r, :3, :3], -v))
            sep[r] |= np.einsum("ni,ni->n", v, dc[r]) - sa - sb > 0
    return sep


def point_triangle_distance(p, a, b, c):
    """Exact distance of points p (N,3) to triangles (a, b, c) (N,3 each) (closest-point regions)."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = np.einsum("ni,ni->n", ab, ap), np.einsum("ni,ni->n", ac, ap)
    bp = p - b
    d3, d4 = np.einsum("ni,ni->n", ab, bp), np.einsum("ni,ni->n", ac, bp)
    cp = p - c
    d5, d6 = np.einsum("ni,ni->n", ab, cp), np.einsum("ni,ni->n", ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    with np.errstate(divide="ignore", invalid="ignore"):
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
        q = a + v[:, None] * ab + w[:, None] * ac                       # interior
        t_ab = np.where(d1 - d3 != 0, d1 / (d1 - d3), 0.0)
        t_ac = np.where(d2 - d6 != 0, d2 / (d2 - d6), 0.0)
        t_bc = np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0)
    # regions, applied so that earlier (vertex) regions win, as in the standard test order
    e_bc = (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)
    q = np.where(e_bc[:, None], b + t_bc[:, None] * (c - b), q)
    e_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    q = np.where(e_ac[:, None], a + t_ac[:, None] * ac, q)
    v_c = (d6 >= 0) & (d5 <= d6)
    q = np.where(v_c[:, None], c, q)
    e_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    q = np.where(e_ab[:, None], a + t_ab[:, None] * ab, q)
    v_b = (d3 >= 0) & (d4 <= d3)
    q = np.where(v_b[:, None], b, q)
    v_a = (d1 <= 0) & (d2 <= 0)
    q = np.where(v_a[:, None], a, q)
    return np.linalg.norm(p - q, axis=1)


def hull_distance_outside(ids, p):
    """Exact distance of points p (outside their hulls) to their hull: min over its triangles."""
    out = np.empty(len(p))
    ids = ids.astype(int)
    for h in np.unique(ids):
        rows = np.nonzero(ids == h)[0]
        tri = HULLS[h].triangles
        f = len(tri)
        for lo in range(0, len(rows), max(1, 20000 // f)):
            r = rows[lo:lo + max(1, 20000 // f)]
            pp = np.repeat(p[r], f, axis=0)
            t = np.tile(tri, (len(r), 1, 1))
            out[r] = point_triangle_distance(pp, t[:, 0], t[:, 1], t[:, 2]).reshape(len(r), f).min(axis=1)
    return out


def sdf_local(kind, dims, p):
    """Exact signed distance of points p (N,3) to shapes of kind (N,) and dims (N,3)."""
    out = np.empty(len(p))
    m = kind == BOX
    if m.any():
        q = np.abs(p[m]) - dims[m]
        out[m] = np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0)
    m = kind == CYL
    if m.any():
        d = np.stack([np.hypot(p[m, 0], p[m, 1]) - dims[m, 0], np.abs(p[m, 2]) - dims[m, 1]], axis=1)
        out[m] = np.linalg.norm(np.maximum(d, 0), axis=1) + np.minimum(d.max(axis=1), 0)
    m = kind == CAP
    if m.any():
        z = np.clip(p[m, 2], -dims[m, 1], dims[m, 1])
        out[m] = np.sqrt(p[m, 0] ** 2 + p[m, 1] ** 2 + (p[m, 2] - z) ** 2) - dims[m, 0]
    m = kind == SPH
    if m.any():
        out[m] = np.linalg.norm(p[m], axis=1) - dims[m, 0]
    m = kind == HULL
    if m.any():
        out[m] = hull_sdf_bound(dims[m, 0], p[m])
    return out


def initial_patches(kind, dims):
    """Patches (surface, c0, c1, h0, h1) covering a shape's witness set: centres c, half-widths h."""
    rows = []

    def grid(surface, lo0, hi0, lo1, hi1, len0, len1):
        n0 = max(1, math.ceil(len0 / INITIAL_PATCH))
        n1 = max(1, math.ceil(len1 / INITIAL_PATCH)) if hi1 > lo1 else 1
        h0, h1 = (hi0 - lo0) / (2 * n0), (hi1 - lo1) / (2 * n1)
        for i in range(n0):
            for j in range(n1):
                rows.append((surface, lo0 + (2 * i + 1) * h0, lo1 + (2 * j + 1) * h1, h0, h1))

    if kind == BOX:
        for s in range(6):
            k = s // 2
            k1, k2 = (k + 1) % 3, (k + 2) % 3
            grid(s, -dims[k1], dims[k1], -dims[k2], dims[k2], 2 * dims[k1], 2 * dims[k2])
    elif kind == CYL:
        r, h = dims[0], dims[1]
        grid(SIDE, -math.pi, math.pi, -h, h, 2 * math.pi * r, 2 * h)
        for s in (TOP, BOTTOM):
            grid(s, 0, r, -math.pi, math.pi, r, 2 * math.pi * r)
    elif kind == CAP:
        grid(SEGMENT, -dims[1], dims[1], 0, 0, 2 * dims[1], 0)
    elif kind == HULL:                  # one patch per triangle: the first pass prunes most
        h = int(dims[0])
        for k in range(len(HULLS[h].triangles)):
            rows.append((TRIANGLE + TRI_START[h] + k, 0.5, 0.5, 0.5, 0.5))
    else:
        rows.append((CENTRE, 0.0, 0.0, 0.0, 0.0))
    return np.array(rows, float)


def patch_points(kind, dims, surface, c0, c1, h0, h1):
    """Local centre points (N,3), covering radius rho (N,) and ball radius r (N,) of patches."""
    n = len(surface)
    p = np.zeros((n, 3))
    rho = np.zeros(n)
    ball = np.zeros(n)
    face = surface < 6
    if face.any():
        s = surface[face].astype(int)
        k = s // 2
        sign = np.where(s % 2 == 0, 1.0, -1.0)
        rows = np.nonzero(face)[0]
        p[rows, k] = sign * dims[rows, k]
        p[rows, (k + 1) % 3] = c0[face]
        p[rows, (k + 2) % 3] = c1[face]
        rho[face] = np.hypot(h0[face], h1[face])
    m = surface == SIDE
    if m.any():
        r = dims[m, 0]
        p[m, 0], p[m, 1], p[m, 2] = r * np.cos(c0[m]), r * np.sin(c0[m]), c1[m]
        rho[m] = np.hypot(r * h0[m], h1[m])
    m = (surface == TOP) | (surface == BOTTOM)
    if m.any():
        p[m, 0], p[m, 1] = c0[m] * np.cos(c1[m]), c0[m] * np.sin(c1[m])
        p[m, 2] = np.where(surface[m] == TOP, dims[m, 1], -dims[m, 1])
        rho[m] = h0[m] + (c0[m] + h0[m]) * h1[m]
    m = surface == SEGMENT
    if m.any():
        p[m, 2] = c0[m]
        rho[m] = h0[m]
        ball[m] = dims[m, 0]
    m = surface == CENTRE
    ball[m] = dims[m, 0]
    m = surface >= TRIANGLE
    if m.any():
        tri = TRIS[(surface[m] - TRIANGLE).astype(int)]
        v0, v1, v2 = tri[:, 0], tri[:, 1], tri[:, 2]

        def at(u, w):
            return (1 - u)[:, None] * v0 + u[:, None] * ((1 - w)[:, None] * v1 + w[:, None] * v2)

        u, w, hu, hw = c0[m], c1[m], h0[m], h1[m]
        centre = at(u, w)
        p[m] = centre
        r = np.zeros(len(u))
        for su in (-1, 1):
            for sw in (-1, 1):
                r = np.maximum(r, np.linalg.norm(at(u + su * hu, w + sw * hw) - centre, axis=1))
        rho[m] = r
    return p, rho, ball


def depth_of_in(kind_a, dims_a, pose_a, kind_b, dims_b, pose_b, floor=0.0):
    """Depth of each A in its B (N,), see the module comment; poses (N,4,4) in one frame.

    Values at or below floor are not refined (reported as found, possibly lower)."""
    n = len(kind_a)
    best = np.full(n, -np.inf)
    if n == 0:
        return best
    floor = np.broadcast_to(np.asarray(floor, float), (n,))
    rb = np.swapaxes(pose_b[:, :3, :3], 1, 2)
    rel = np.zeros((n, 4, 4))                        # A's frame in B's frame
    rel[:, :3, :3] = rb @ pose_a[:, :3, :3]
    rel[:, :3, 3] = np.einsum("nij,nj->ni", rb, pose_a[:, :3, 3] - pose_b[:, :3, 3])
    shapes, which = np.unique(np.column_stack([kind_a, dims_a]), axis=0, return_inverse=True)
    inst, rows = [], []
    for u, shape in enumerate(shapes):
        t = initial_patches(int(shape[0]), shape[1:])
        members = np.nonzero(which.ravel() == u)[0]
        inst.append(np.repeat(members, len(t)))
        rows.append(np.tile(t, (len(members), 1)))
    inst = np.concatenate(inst)
    cells = np.concatenate(rows)
    # patches kept per instance: MAX_PATCHES // 4, and for a hull HULL_MAX_PATCHES (its first
    # pass starts from one patch per triangle; dropping them would leave the bound unresolved)
    cap = np.where(np.asarray(kind_a) == HULL, HULL_MAX_PATCHES, MAX_PATCHES // 4)
    while len(inst):
        s, c0, c1, h0, h1 = cells.T
        p, rho, ball = patch_points(kind_a[inst], dims_a[inst], s, c0, c1, h0, h1)
        r = rel[inst]
        pb = np.einsum("nij,nj->ni", r[:, :3, :3], p) + r[:, :3, 3]
        sdf = sdf_local(kind_b[inst], dims_b[inst], pb)
        near = (kind_b[inst] == HULL) & (ball > 0) & (sdf > 0) & (sdf < ball)
        if near.any():               # a ball witness near a hull: the exact outside distance
            sdf[near] = hull_distance_outside(dims_b[inst][near, 0], pb[near])
        f = ball - sdf
        np.maximum.at(best, inst, f)
        ub = f + rho
        b = best[inst]
        keep = (ub > np.maximum(b + REL * np.maximum(b, 0), floor[inst])) & (rho > EPS)
        if not keep.any():
            break
        inst, cells, ub = inst[keep], cells[keep], ub[keep]
        if (np.bincount(inst, minlength=n) > cap).any():
            order = np.lexsort((-ub, inst))
            inst, cells, ub = inst[order], cells[order], ub[order]
            first = np.searchsorted(inst, inst, side="left")
            over = (np.arange(len(inst)) - first) >= cap[inst]
            if over.any():
                gap = ub[over] - best[inst[over]]
                UNRESOLVED["worst"] = max(UNRESOLVED["worst"], float(gap.max()))
                inst, cells = inst[~over], cells[~over]
        one_d = (cells[:, 4] == 0)
        children = []
        for d0 in (-0.5, 0.5):
            for d1 in (-0.5, 0.5):
                ch = cells.copy()
                ch[:, 3] /= 2
                ch[:, 4] /= 2
                ch[:, 1] += d0 * cells[:, 3]
                ch[:, 2] += d1 * cells[:, 4]
                if d1 > 0:
                    ch = ch[~one_d]
                    children.append((inst[~one_d], ch))
                else:
                    children.append((inst, ch))
        inst = np.concatenate([c[0] for c in children])
        cells = np.concatenate([c[1] for c in children])
    return best


def pair_depth(kind_a, dims_a, pose_a, big_a, kind_b, dims_b, pose_b, big_b, floor=0.0):
    floor = np.broadcast_to(np.asarray(floor, float), (len(kind_a),))
    """Penetration depth of pairs (N,): >0 when overlapping; <=0 (not meaningful) otherwise."""
    kind_a, kind_b = np.asarray(kind_a), np.asarray(kind_b)
    big_a, big_b = np.asarray(big_a, bool), np.asarray(big_b, bool)
    ball_a = (kind_a == CAP) | (kind_a == SPH)
    ball_b = (kind_b == CAP) | (kind_b == SPH)
    # sample A when it is a ball-swept shape, or B is big, or (neither ball) always too
    a_side = ball_a | big_b | (~ball_b & ~big_a)
    b_side = ~a_side | (~ball_a & ~ball_b & ~big_a & ~big_b)
    out = np.full(len(kind_a), -np.inf)
    ia = np.nonzero(a_side)[0]
    if len(ia):
        out[ia] = depth_of_in(kind_a[ia], dims_a[ia], pose_a[ia], kind_b[ia], dims_b[ia], pose_b[ia], floor[ia])
    ib = np.nonzero(b_side)[0]
    if len(ib):
        d = depth_of_in(kind_b[ib], dims_b[ib], pose_b[ib], kind_a[ib], dims_a[ib], pose_a[ib], floor[ib])
        out[ib] = np.maximum(out[ib], d)
    return out
