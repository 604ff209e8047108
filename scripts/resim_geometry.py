"""Penetration depth between convex primitives, for scripts/resim.py (no GJK, no Duet code).

Shapes, each in its own local frame (dims):
  BOX  half-extents (a, b, c), centred;   CYL  radius R, half-height H, axis z, centred;
  CAP  radius r, half-length L: the points within r of the segment z in [-L, L] on the z axis;
  SPH  radius r, centred.
Every SDF below is exact (Euclidean distance outside, minus the distance to the surface inside),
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
"""
import math

import numpy as np

BOX, CYL, CAP, SPH = 0, 1, 2, 3
EPS = 2.5e-4                  # patch radius at which refinement stops (metres)
INITIAL_PATCH = 0.05          # initial patches are at most about this long (metres)
REL = 0.02                    # an overlap already found is refined to 2 % of its depth
MAX_PATCHES = 256             # per pair: beyond this the lowest-bound patches are dropped, and
                              # their bound is kept in UNRESOLVED (flat face-on-face overlaps)
UNRESOLVED = {"worst": 0.0}   # largest (bound of a dropped patch - reported depth) seen, metres

# patch surfaces: 0-5 box faces (axis = s // 2, sign = +1 for even s), 6 cylinder side,
# 7/8 cylinder top/bottom cap, 9 capsule segment, 10 sphere centre
SIDE, TOP, BOTTOM, SEGMENT, CENTRE = 6, 7, 8, 9, 10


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
    while len(inst):
        s, c0, c1, h0, h1 = cells.T
        p, rho, ball = patch_points(kind_a[inst], dims_a[inst], s, c0, c1, h0, h1)
        r = rel[inst]
        pb = np.einsum("nij,nj->ni", r[:, :3, :3], p) + r[:, :3, 3]
        f = ball - sdf_local(kind_b[inst], dims_b[inst], pb)
        np.maximum.at(best, inst, f)
        ub = f + rho
        b = best[inst]
        keep = (ub > np.maximum(b + REL * np.maximum(b, 0), floor[inst])) & (rho > EPS)
        if not keep.any():
            break
        inst, cells, ub = inst[keep], cells[keep], ub[keep]
        if np.bincount(inst).max() > MAX_PATCHES // 4:
            order = np.lexsort((-ub, inst))
            inst, cells, ub = inst[order], cells[order], ub[order]
            first = np.searchsorted(inst, inst, side="left")
            over = (np.arange(len(inst)) - first) >= MAX_PATCHES // 4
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
