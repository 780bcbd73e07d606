#!/usr/bin/env python3
"""Writes four closed triangle meshes of everyday objects for grasp planning.

Files (metres, z up, axis-aligned bounding box centred on the origin, outward normals):
  mug.obj          mug with a handle: one closed surface of genus 1
  bottle.stl       bottle with a shoulder and a neck (binary STL)
  rounded_box.obj  box 0.06 x 0.09 x 0.16 m with edges rounded to 0.012 m
  bowl.stl         bowl with a rounded rim and a flat foot (binary STL)

Each mesh is checked before it is written (every edge shared by exactly two triangles in opposite
directions, one connected piece, manifold vertex fans, no zero-area triangle, no two triangles
crossing, positive volume, Euler characteristic, longest edge <= 8 mm, centred bounding box, no
two vertices equal after rounding to the file's precision); a failed check stops the script with
an error. The output is deterministic: a re-run writes byte-identical files.

Run (Python 3 standard library only):
  python3 scripts/make_object_meshes.py [--out DIR]
DIR defaults to examples/objects in the repository that holds this script.
"""

import argparse
import bisect
import math
import os
import statistics
import struct
import sys

MAX_EDGE = 0.008  # m, no edge may be longer
MIN_AREA = 1e-10  # m^2, no triangle may be smaller
CENTRE_TOL = 1e-6  # m, bounding-box centre distance from the origin per axis


class MeshError(RuntimeError):
    pass


class Mesh:
    def __init__(self):
        self.v = []
        self.t = []

    def add(self, p):
        self.v.append((float(p[0]), float(p[1]), float(p[2])))
        return len(self.v) - 1

    def tri(self, a, b, c):
        self.t.append((a, b, c))

    def compact(self):
        """Drops vertices that no triangle uses and renumbers the rest in order of first use."""
        remap = {}
        verts = []
        tris = []
        for tr in self.t:
            out = []
            for i in tr:
                if i not in remap:
                    remap[i] = len(verts)
                    verts.append(self.v[i])
                out.append(remap[i])
            tris.append(tuple(out))
        self.v, self.t = verts, tris


# --------------------------------------------------------------------------------------------
# small vector helpers


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def dist(a, b):
    return norm(sub(a, b))


# --------------------------------------------------------------------------------------------
# profile curves in the (r, z) half-plane


def line(p, q):
    return lambda u: (p[0] + (q[0] - p[0]) * u, p[1] + (q[1] - p[1]) * u)


def arc(centre, radius, a0, a1):
    """Circular arc from angle a0 to a1 (radians, measured from +r towards +z)."""
    return lambda u: (centre[0] + radius * math.cos(a0 + (a1 - a0) * u),
                      centre[1] + radius * math.sin(a0 + (a1 - a0) * u))


def sample(f, step, n=None, even=False, dense=2048):
    """Points of the curve f(u), u in [0, 1], at (nearly) equal arc length, about `step` apart."""
    us = [k / dense for k in range(dense + 1)]
    pts = [f(u) for u in us]
    cum = [0.0]
    for a, b in zip(pts, pts[1:]):
        cum.append(cum[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
    length = cum[-1]
    if n is None:
        n = max(1, math.ceil(length / step - 1e-9))
        if even and n % 2:
            n += 1
    out = []
    for k in range(n + 1):
        if k == 0:
            u = 0.0
        elif k == n:
            u = 1.0
        else:
            s = length * k / n
            i = min(bisect.bisect_right(cum, s) - 1, dense - 1)
            frac = (s - cum[i]) / (cum[i + 1] - cum[i])
            u = (i + frac) / dense
        out.append(f(u))
    return out


def profile(pieces):
    """Joins sampled pieces [(curve, step, options)] into one polyline; returns the points and
    the index of each piece's first point."""
    pts = []
    starts = []
    for f, step, opts in pieces:
        seg = sample(f, step, **opts)
        if pts:
            if math.hypot(seg[0][0] - pts[-1][0], seg[0][1] - pts[-1][1]) > 1e-12:
                raise MeshError("profile pieces do not join")
            starts.append(len(pts) - 1)
            pts.extend(seg[1:])
        else:
            starts.append(0)
            pts.extend(seg)
    return [(0.0 if abs(r) < 1e-12 else r, z) for r, z in pts], starts


# --------------------------------------------------------------------------------------------
# surfaces of revolution about the z axis


def ring_count(r, spacing):
    """Vertices on a ring of radius r: a multiple of 4, at least 8, spacing at most `spacing`."""
    return max(8, 4 * math.ceil(2.0 * math.pi * r / (4.0 * spacing) - 1e-9))


def cos_sin(k, n):
    """cos and sin of 2 pi k / n with exact values at the quarter turns (k, n integers, or k a
    half-integer)."""
    if float(k).is_integer() and (4 * int(k)) % n == 0:
        return ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[(4 * int(k) // n) % 4]
    a = 2.0 * math.pi * k / n
    return math.cos(a), math.sin(a)


def revolve(mesh, pts, spacing, grid=None, skip=None):
    """Revolves the profile pts [(r, z)], which starts and ends on the axis and keeps the
    material on its left in the (r, z) plane drawn with r to the right and z up (then the
    triangles are counter-clockwise seen from outside). Ring k has ring_count(r)
    vertices, every other ring rotated by half a step (not the first ring of the largest
    radius, so that the bounding box reaches that radius), so neighbouring rings of equal count
    form near-equilateral triangles. grid: {k: n} rings with a fixed count n and no rotation;
    the strip between two consecutive grid rings is a quad grid (column i spans angles
    2 pi i/n .. 2 pi (i+1)/n) whose quads (k, i) with skip(k, i) true are left out.
    Returns the rings as lists of vertex indices (ring k, vertex i at angle 2 pi (i + o_k)/n)."""
    grid = grid or {}
    widest = max(range(len(pts)), key=lambda k: pts[k][0])  # first ring of the largest radius
    rings = []
    offsets = []
    for k, (r, z) in enumerate(pts):
        if r == 0.0:
            rings.append([mesh.add((0.0, 0.0, z))])
            offsets.append(0.0)
            continue
        n = grid.get(k, ring_count(r, spacing))
        o = 0.0 if k in grid else 0.5 * ((k - widest) % 2)
        ring = []
        for i in range(n):
            c, s = cos_sin(i + o, n)
            ring.append(mesh.add((r * c, r * s, z)))
        rings.append(ring)
        offsets.append(o)
    for k in range(len(rings) - 1):
        a, b = rings[k], rings[k + 1]
        na, nb = len(a), len(b)
        if na == 1 and nb == 1:
            raise MeshError("two consecutive profile points on the axis")
        if na == 1:
            for j in range(nb):
                mesh.tri(a[0], b[(j + 1) % nb], b[j])
        elif nb == 1:
            for i in range(na):
                mesh.tri(a[i], a[(i + 1) % na], b[0])
        elif k in grid and k + 1 in grid and na == nb:
            for i in range(na):
                if skip is not None and skip(k, i):
                    continue
                i1 = (i + 1) % na
                mesh.tri(a[i], a[i1], b[i1])
                mesh.tri(a[i], b[i1], b[i])
        else:
            # merge the two rings by angle: advance on the ring whose next edge has the
            # smaller mid-angle (integer comparison of (i + 1/2 + o) / n)
            oa, ob = int(round(4 * offsets[k])), int(round(4 * offsets[k + 1]))
            i = j = 0
            while i < na or j < nb:
                adv_a = j == nb or (i < na and (4 * i + 2 + oa) * nb <= (4 * j + 2 + ob) * na)
                if adv_a:
                    mesh.tri(a[i % na], a[(i + 1) % na], b[j % nb])
                    i += 1
                else:
                    mesh.tri(a[i % na], b[(j + 1) % nb], b[j % nb])
                    j += 1
    return rings


# --------------------------------------------------------------------------------------------
# the objects


def make_bottle():
    """Solid of revolution: flat bottom with a 4 mm edge fillet, body of radius 32 mm up to
    z = 120 mm, a cosine shoulder (vertical tangents at both ends) to the neck of radius 13 mm at
    z = 155 mm, the neck up to the flat top at z = 200 mm with a 3 mm edge fillet."""
    R, rn, zb, zs, H = 0.032, 0.013, 0.12, 0.155, 0.20  # body, neck radius; shoulder z; height
    fb, ft = 0.004, 0.003  # bottom and top edge fillets
    h = 0.0046  # profile step
    s = 0.0052  # ring spacing

    def shoulder(u):
        return (rn + (R - rn) * 0.5 * (1.0 + math.cos(math.pi * u)), zb + (zs - zb) * u)

    pts, _ = profile([
        (line((0.0, 0.0), (R - fb, 0.0)), h, {}),
        (arc((R - fb, fb), fb, -0.5 * math.pi, 0.0), h, {}),
        (line((R, fb), (R, zb)), h, {}),
        (shoulder, h, {}),
        (line((rn, zs), (rn, H - ft)), h, {}),
        (arc((rn - ft, H - ft), ft, 0.0, 0.5 * math.pi), h, {}),
        (line((rn - ft, H), (0.0, H)), h, {}),
    ])
    mesh = Mesh()
    revolve(mesh, pts, s)
    return mesh


def make_bowl():
    """Shell of revolution: flat foot of radius 28 mm, outer wall a quarter ellipse from the
    foot (horizontal tangent) to the rim radius 75 mm (vertical tangent), semicircular rim of
    diameter 5 mm at the top z = 60 mm, inner wall the outer one moved 5 mm inwards along its
    normal, flat inside bottom 5 mm above the foot."""
    Rr, H, t, rf = 0.075, 0.06, 0.005, 0.028  # rim radius, height, wall, foot radius
    zr = H - 0.5 * t  # height of the rim's centre line
    A, B = Rr - rf, zr  # semi-axes of the outer wall (quarter ellipse from the foot to the rim)
    h = 0.0050
    s = 0.0060

    def outer(phi):
        return (rf + A * math.sin(phi), zr - B * math.cos(phi))

    def outer_normal(phi):
        nr, nz = B * math.sin(phi), -A * math.cos(phi)
        ln = math.hypot(nr, nz)
        return nr / ln, nz / ln

    def outer_wall(u):
        return outer(0.5 * math.pi * u)

    def inner_wall(u):  # the outer wall moved inwards by t along its normal, rim to foot
        phi = 0.5 * math.pi * (1.0 - u)
        (r, z), (nr, nz) = outer(phi), outer_normal(phi)
        return (r - t * nr, z - t * nz)

    pts, _ = profile([
        (line((0.0, 0.0), (rf, 0.0)), h, {}),
        (outer_wall, h, {}),
        (arc((Rr - 0.5 * t, zr), 0.5 * t, 0.0, math.pi), h, {"even": True}),
        (inner_wall, h, {}),
        (line((rf, t), (0.0, t)), h, {}),
    ])
    mesh = Mesh()
    revolve(mesh, pts, s)
    return mesh


def make_mug():
    """Shell of revolution (outer radius 40 mm, wall 5 mm, height 95 mm, bottom 6 mm, outer
    bottom edge fillet 3 mm, inner corner fillet 4 mm, semicircular rim) and a handle tube whose
    ends are stitched into two holes of the outer wall: one closed surface of genus 1."""
    R, H, t, bt = 0.040, 0.095, 0.005, 0.006  # outer radius, height, wall, bottom thickness
    fo, fi = 0.003, 0.004  # outer bottom edge and inner bottom corner fillets
    n_wall, rows = 64, 20  # outer wall quad grid: columns around, rows up
    c_low, c_up = 4, 15  # the handle ends are centred between wall rings c and c + 1
    h = 0.0045
    s = 0.0050
    wall_top = H - 0.5 * t
    pts, starts = profile([
        (line((0.0, 0.0), (R - fo, 0.0)), h, {}),
        (arc((R - fo, fo), fo, -0.5 * math.pi, 0.0), h, {}),
        (line((R, fo), (R, wall_top)), h, {"n": rows}),
        (arc((R - 0.5 * t, wall_top), 0.5 * t, 0.0, math.pi), h, {"even": True}),
        (line((R - t, wall_top), (R - t, bt + fi)), h, {}),
        (arc((R - t - fi, bt + fi), fi, 0.0, -0.5 * math.pi), h, {}),
        (line((R - t - fi, bt), (0.0, bt)), h, {}),
    ])
    k0 = starts[2]  # profile index of the outer wall's lowest ring
    grid = {k0 + m: n_wall for m in range(rows + 1)}
    hole_strips = {k0 + c + d for c in (c_low, c_up) for d in (-1, 0, 1)}
    hole_cols = {n_wall - 2, n_wall - 1, 0, 1}

    def skip(k, i):
        return k in hole_strips and i in hole_cols

    mesh = Mesh()
    rings = revolve(mesh, pts, s, grid=grid, skip=skip)

    # Handle: a tube with a chamfered-rectangle cross-section (14 vertices, 12 mm along y,
    # 8 mm in the x-z plane) swept along a half ellipse in the x-z half-plane x > 0. Each end
    # leaves the wall along the x axis and is joined by a collar of triangles to the boundary
    # of a block of 4 x 3 wall quads left out of the grid (columns at angles -11.25 .. 11.25
    # degrees, rows c - 1 .. c + 1). The hole's boundary cycle as (column, ring) offsets from
    # (theta = 0, ring c), each with the matching cross-section point (mm, along y and z).
    cycle = [((-2, -1), (-5.3, -3.3)), ((-1, -1), (-3.0, -4.0)), ((0, -1), (0.0, -4.0)),
             ((1, -1), (3.0, -4.0)), ((2, -1), (5.3, -3.3)), ((2, 0), (6.0, -1.2)),
             ((2, 1), (6.0, 1.2)), ((2, 2), (5.3, 3.3)), ((1, 2), (3.0, 4.0)),
             ((0, 2), (0.0, 4.0)), ((-1, 2), (-3.0, 4.0)), ((-2, 2), (-5.3, 3.3)),
             ((-2, 1), (-6.0, 1.2)), ((-2, 0), (-6.0, -1.2))]
    wall_edges = set()
    for a, b, c in mesh.t:
        wall_edges.update(((a, b), (b, c), (c, a)))
    hole_up = [rings[k0 + c_up + dr][dc % n_wall] for (dc, dr), _ in cycle]
    if (hole_up[0], hole_up[1]) not in wall_edges:
        cycle.reverse()
        hole_up = hole_up[::-1]
    if (hole_up[0], hole_up[1]) not in wall_edges:
        raise MeshError("mug: the upper hole's boundary is not a boundary of the wall")
    # at the lower end the tube runs along -x, so its cross-section appears mirrored in z
    hole_low = [rings[k0 + c_low + 1 - dr][dc % n_wall] for (dc, dr), _ in cycle]
    section = [(1e-3 * a, 1e-3 * b) for _, (a, b) in cycle]

    z_low = 0.5 * (pts[k0 + c_low][1] + pts[k0 + c_low + 1][1])  # centres of the hole rows
    z_up = 0.5 * (pts[k0 + c_up][1] + pts[k0 + c_up + 1][1])
    xc, zc = R + 0.003, 0.5 * (z_up + z_low)  # tube ends stand 3 mm off the wall
    ax, az = 0.023, 0.5 * (z_up - z_low)  # reach of the handle beyond its ends, half span

    def path(u):
        phi = 0.5 * math.pi - math.pi * u
        return (xc + ax * math.cos(phi), zc + az * math.sin(phi))

    centre = sample(path, 0.0045, even=True)  # a ring at the far side
    tube = []
    for j, (px, pz) in enumerate(centre):
        if j == 0:
            tx, tz = 1.0, 0.0
        elif j == len(centre) - 1:
            tx, tz = -1.0, 0.0
        else:
            # tangent of the sampled path at this point (direction of travel)
            qx, qz = centre[j + 1]
            ox, oz = centre[j - 1]
            tx, tz = qx - ox, qz - oz
            ln = math.hypot(tx, tz)
            tx, tz = tx / ln, tz / ln
        nx, nz = -tz, tx  # N = T x y: +z at the upper end, +x at the far side
        tube.append([mesh.add((px + b * nx, a, pz + b * nz)) for a, b in section])
    loops = [hole_up] + tube + [hole_low]
    m = len(cycle)
    for la, lb in zip(loops, loops[1:]):
        for k in range(m):
            k1 = (k + 1) % m
            mesh.tri(la[k1], la[k], lb[k])
            mesh.tri(la[k1], lb[k], lb[k1])
    return mesh


def make_rounded_box():
    """Grid on the faces of the 60 x 90 x 160 mm box; each grid point is clamped to the inner
    box (half sizes minus the radius) and put at the radius from the clamped point along the
    direction to it. The flat faces stay, the edges become quarter cylinders of radius 12 mm and
    the corners sphere octants; in the 12 mm bands the grid sits at r tan(22.5 deg), which
    gives steps of 22.5 degrees around the rounded edges."""
    size = (0.06, 0.09, 0.16)
    r = 0.012
    step = 0.0043  # grid step on the flat faces

    def axis(half):
        flat = half - r
        n = math.ceil(2.0 * flat / step - 1e-9)
        pos = [flat * (2.0 * k - n) / n for k in range(n // 2 + 1, n + 1)]
        if n % 2 == 0:
            pos = [0.0] + pos
        # two steps of 22.5 degrees over the rounded band
        pos = pos + [flat + r * math.tan(math.pi / 8.0), half]
        neg = [-p for p in reversed(pos) if p != 0.0]
        return neg + pos

    ax = [axis(0.5 * s) for s in size]
    nx, ny, nz = (len(a) - 1 for a in ax)
    inner = [0.5 * s - r for s in size]

    def place(i, j, k):
        p = (ax[0][i], ax[1][j], ax[2][k])
        q = tuple(max(-inner[d], min(inner[d], p[d])) for d in range(3))
        d = sub(p, q)
        ln = norm(d)
        return tuple(q[c] + r * d[c] / ln for c in range(3))

    mesh = Mesh()
    index = {}

    def vid(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = mesh.add(place(i, j, k))
        return index[key]

    def quad(p0, p1, p2, p3):  # counter-clockwise seen from outside
        v = [vid(*p) for p in (p0, p1, p2, p3)]
        x = [mesh.v[i] for i in v]
        if dist(x[0], x[2]) <= dist(x[1], x[3]) + 1e-12:
            mesh.tri(v[0], v[1], v[2])
            mesh.tri(v[0], v[2], v[3])
        else:
            mesh.tri(v[0], v[1], v[3])
            mesh.tri(v[1], v[2], v[3])

    for j in range(ny):  # faces x = -, x = + (corners ordered y then z: y x z = +x)
        for k in range(nz):
            quad((nx, j, k), (nx, j + 1, k), (nx, j + 1, k + 1), (nx, j, k + 1))
            quad((0, j, k), (0, j, k + 1), (0, j + 1, k + 1), (0, j + 1, k))
    for k in range(nz):  # faces y = -, y = + (z then x: z x x = +y)
        for i in range(nx):
            quad((i, ny, k), (i, ny, k + 1), (i + 1, ny, k + 1), (i + 1, ny, k))
            quad((i, 0, k), (i + 1, 0, k), (i + 1, 0, k + 1), (i, 0, k + 1))
    for i in range(nx):  # faces z = -, z = + (x then y: x x y = +z)
        for j in range(ny):
            quad((i, j, nz), (i + 1, j, nz), (i + 1, j + 1, nz), (i, j + 1, nz))
            quad((i, j, 0), (i, j + 1, 0), (i + 1, j + 1, 0), (i + 1, j, 0))
    return mesh


# --------------------------------------------------------------------------------------------
# centring, quantisation, checks, output


def centre(mesh):
    lo = [min(p[c] for p in mesh.v) for c in range(3)]
    hi = [max(p[c] for p in mesh.v) for c in range(3)]
    mid = [0.5 * (lo[c] + hi[c]) for c in range(3)]
    mesh.v = [tuple(p[c] - mid[c] for c in range(3)) for p in mesh.v]


def quantise_obj(x):
    return float("%.5f" % x) + 0.0  # + 0.0 turns -0.0 into 0.0


def quantise_f32(x):
    if abs(x) < 1e-12:
        x = 0.0
    return struct.unpack("<f", struct.pack("<f", x))[0] + 0.0


def quantised(name, mesh, q):
    verts = [tuple(q(c) for c in p) for p in mesh.v]
    if len(set(verts)) != len(verts):
        raise MeshError("%s: two vertices coincide after rounding to the file's precision" % name)
    return verts


def seg_hits_tri(p, q, a, b, c):
    """Does the closed segment pq meet the closed triangle abc? A segment (nearly) parallel to
    the triangle's plane counts as missing it."""
    d = sub(q, p)
    e1, e2 = sub(b, a), sub(c, a)
    h = cross(d, e2)
    det = dot(e1, h)
    if abs(det) <= 1e-9 * norm(d) * norm(cross(e1, e2)):
        return False
    inv = 1.0 / det
    sv = sub(p, a)
    u = dot(sv, h) * inv
    if u < 0.0 or u > 1.0:
        return False
    qv = cross(sv, e1)
    v = dot(d, qv) * inv
    if v < 0.0 or u + v > 1.0:
        return False
    w = dot(e2, qv) * inv
    return 0.0 <= w <= 1.0


def crossing_pairs(verts, tris, cell=0.006):
    """Pairs of triangles that cross each other (triangles sharing an edge: folded onto each
    other; sharing a corner: the opposite edge of one meets the other)."""
    grid = {}
    boxes = []
    for ti, tr in enumerate(tris):
        ps = [verts[i] for i in tr]
        lo = tuple(min(p[c] for p in ps) for c in range(3))
        hi = tuple(max(p[c] for p in ps) for c in range(3))
        boxes.append((lo, hi))
        r = [range(math.floor(lo[c] / cell), math.floor(hi[c] / cell) + 1) for c in range(3)]
        for i in r[0]:
            for j in r[1]:
                for k in r[2]:
                    grid.setdefault((i, j, k), []).append(ti)
    normals = []
    for tr in tris:
        n = cross(sub(verts[tr[1]], verts[tr[0]]), sub(verts[tr[2]], verts[tr[0]]))
        ln = norm(n)
        normals.append((n[0] / ln, n[1] / ln, n[2] / ln))
    seen = set()
    bad = 0
    nt = len(tris)
    for members in grid.values():
        for x in range(len(members)):
            ti = members[x]
            lo1, hi1 = boxes[ti]
            for y in range(x + 1, len(members)):
                tj = members[y]
                key = ti * nt + tj
                if key in seen:
                    continue
                seen.add(key)
                lo2, hi2 = boxes[tj]
                if (lo1[0] > hi2[0] or lo2[0] > hi1[0] or lo1[1] > hi2[1] or lo2[1] > hi1[1]
                        or lo1[2] > hi2[2] or lo2[2] > hi1[2]):
                    continue
                t1, t2 = tris[ti], tris[tj]
                shared = set(t1) & set(t2)
                p1 = [verts[i] for i in t1]
                p2 = [verts[i] for i in t2]
                if len(shared) >= 2:
                    if dot(normals[ti], normals[tj]) < -0.95:
                        bad += 1
                    continue
                if len(shared) == 1:
                    v = shared.pop()
                    e1 = [verts[i] for i in t1 if i != v]
                    e2 = [verts[i] for i in t2 if i != v]
                    if seg_hits_tri(e1[0], e1[1], *p2) or seg_hits_tri(e2[0], e2[1], *p1):
                        bad += 1
                    continue
                hit = False
                for u in range(3):
                    if (seg_hits_tri(p1[u], p1[(u + 1) % 3], *p2)
                            or seg_hits_tri(p2[u], p2[(u + 1) % 3], *p1)):
                        hit = True
                        break
                if hit:
                    bad += 1
    return bad


def check(name, verts, tris, euler):
    """Checks the mesh as it is written; returns its statistics or raises MeshError."""

    def fail(msg):
        raise MeshError("%s: %s" % (name, msg))

    nv, nt = len(verts), len(tris)
    used = set()
    directed = {}
    for ti, (a, b, c) in enumerate(tris):
        if len({a, b, c}) != 3:
            fail("triangle %d repeats a vertex" % ti)
        used.update((a, b, c))
        for e in ((a, b), (b, c), (c, a)):
            if e in directed:
                fail("directed edge %s used twice (inconsistent orientation or non-manifold)"
                     % (e,))
            directed[e] = ti
    if len(used) != nv:
        fail("%d vertices are not used by any triangle" % (nv - len(used)))
    for a, b in directed:
        if (b, a) not in directed:
            fail("edge (%d, %d) belongs to one triangle only (open boundary)" % (a, b))
    edges = [(a, b) for a, b in directed if a < b]
    # each vertex's triangles form one closed fan
    fan = {}
    for a, b, c in tris:
        fan.setdefault(a, {})[b] = c
        fan.setdefault(b, {})[c] = a
        fan.setdefault(c, {})[a] = b
    for v, nxt in fan.items():
        start = next(iter(nxt))
        x, steps = start, 0
        while True:
            x = nxt[x]
            steps += 1
            if x == start or steps > len(nxt):
                break
        if steps != len(nxt):
            fail("the triangles around vertex %d form more than one fan" % v)
    # one connected piece
    parent = list(range(nv))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in edges:
        ra, rb = root(a), root(b)
        if ra != rb:
            parent[ra] = rb
    if len({root(i) for i in range(nv)}) != 1:
        fail("the mesh has more than one connected piece")
    chi = nv - len(edges) + nt
    if chi != euler:
        fail("Euler characteristic %d, expected %d" % (chi, euler))
    volume = 0.0
    min_area = float("inf")
    for a, b, c in tris:
        pa, pb, pc = verts[a], verts[b], verts[c]
        volume += dot(pa, cross(pb, pc)) / 6.0
        min_area = min(min_area, 0.5 * norm(cross(sub(pb, pa), sub(pc, pa))))
    if min_area <= MIN_AREA:
        fail("a triangle has area %.3g m^2 <= %g" % (min_area, MIN_AREA))
    if volume <= 0.0:
        fail("signed volume %.6g <= 0 (normals point inwards)" % volume)
    lengths = sorted(dist(verts[a], verts[b]) for a, b in edges)
    if lengths[-1] > MAX_EDGE:
        fail("longest edge %.5f m > %g m" % (lengths[-1], MAX_EDGE))
    lo = [min(p[c] for p in verts) for c in range(3)]
    hi = [max(p[c] for p in verts) for c in range(3)]
    mid = [0.5 * (lo[c] + hi[c]) for c in range(3)]
    if max(abs(m) for m in mid) > CENTRE_TOL:
        fail("bounding box centre %s is not the origin" % (mid,))
    crossings = crossing_pairs(verts, tris)
    if crossings:
        fail("%d pairs of triangles cross each other" % crossings)
    in_range = sum(1 for x in lengths if 0.0025 <= x <= 0.006) / len(lengths)
    return {
        "vertices": nv, "triangles": nt, "edges": len(edges), "euler": chi,
        "min_edge": lengths[0], "median_edge": statistics.median(lengths),
        "max_edge": lengths[-1], "in_range": in_range, "volume": volume,
        "min_area": min_area, "size": [hi[c] - lo[c] for c in range(3)],
    }


def obj_bytes(title, verts, tris):
    lines = ["# %s" % title, "# metres, z up, bounding box centred on the origin, "
             "counter-clockwise faces seen from outside",
             "# %d vertices, %d triangles" % (len(verts), len(tris))]
    lines += ["v %.5f %.5f %.5f" % p for p in verts]
    lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in tris]
    return ("\n".join(lines) + "\n").encode("ascii")


def stl_bytes(title, verts, tris):
    header = ("binary STL: %s; metres, z up, bounding box centred on the origin" % title)
    header = header.encode("ascii")[:80].ljust(80, b" ")
    out = [header, struct.pack("<I", len(tris))]
    for a, b, c in tris:
        pa, pb, pc = verts[a], verts[b], verts[c]
        n = cross(sub(pb, pa), sub(pc, pa))
        ln = norm(n)
        out.append(struct.pack("<12fH", n[0] / ln, n[1] / ln, n[2] / ln,
                               *pa, *pb, *pc, 0))
    return b"".join(out)


OBJECTS = [
    # file, builder, Euler characteristic, title
    ("mug.obj", make_mug, 0, "mug with a handle (one closed surface, genus 1)"),
    ("bottle.stl", make_bottle, 2, "bottle"),
    ("rounded_box.obj", make_rounded_box, 2, "box 0.06 x 0.09 x 0.16 m, edges rounded 0.012 m"),
    ("bowl.stl", make_bowl, 2, "bowl"),
]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.join(root, "examples", "objects"),
                        help="output directory (default: examples/objects in the repository)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    header = "%-16s %6s %6s %8s %8s %8s %8s %9s  %-20s %8s" % (
        "file", "verts", "tris", "min mm", "med mm", "max mm", "2.5-6mm", "vol cm^3",
        "bbox mm", "bytes")
    print(header)
    for fname, build, euler, title in OBJECTS:
        mesh = build()
        mesh.compact()
        centre(mesh)
        stl = fname.endswith(".stl")
        verts = quantised(fname, mesh, quantise_f32 if stl else quantise_obj)
        try:
            st = check(fname, verts, mesh.t, euler)
        except MeshError as e:
            sys.exit("make_object_meshes: check failed: %s" % e)
        data = (stl_bytes if stl else obj_bytes)(title, verts, mesh.t)
        path = os.path.join(args.out, fname)
        with open(path, "wb") as f:
            f.write(data)
        print("%-16s %6d %6d %8.2f %8.2f %8.2f %7.0f%% %9.1f  %-20s %8d" % (
            fname, st["vertices"], st["triangles"], 1e3 * st["min_edge"],
            1e3 * st["median_edge"], 1e3 * st["max_edge"], 100.0 * st["in_range"],
            1e6 * st["volume"], " x ".join("%.1f" % (1e3 * x) for x in st["size"]),
            os.path.getsize(path)))


if __name__ == "__main__":
    main()
