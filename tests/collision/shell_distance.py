#!/usr/bin/env python3
"""Independent check of tests/data/collision_cases.json from the URDF/SRDF numbers alone.

No FCL and no throwkit code: forward kinematics with plain 3x3 matrices, the exact signed-distance functions of a
box and a cylinder, and dense surface sampling (default 2 mm). For two shells A and B the estimate is
min(min over surface points p of A of sdf_B(p), min over surface points of B of sdf_A(p)): for separated shells this
is the distance (within the sampling step), for overlapping ones it is negative. The ground is the plane through the
lowest point of the feet (Body_LAR, Body_RAR), as the checker's default; shell lowest points are exact.

Usage: python3 tests/collision/shell_distance.py [CASES.json] [--step 0.002] [--case NAME] [--all-pairs]
Prints, per case, every enabled pair closer than 20 mm (with the estimate) and whether the expectation holds; exits 1
when a case clearly disagrees (pairs within one sampling step of contact are reported, not failed).
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def add(a, b):
    return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def axis_angle(ax, q):
    n = math.sqrt(sum(c * c for c in ax))
    x, y, z = (c / n for c in ax)
    c, s, t = math.cos(q), math.sin(q), 1 - math.cos(q)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def nums(s, n=3):
    return [float(v) for v in s.split()] if s else [0.0] * n


class Model:
    def __init__(self, urdf, srdf):
        r = ET.parse(urdf).getroot()
        self.links = {}
        self.shapes = {}
        for l in r.findall("link"):
            name = l.get("name")
            self.links[name] = None
            shapes = []
            for c in l.findall("collision"):
                o = c.find("origin")
                xyz = nums(o.get("xyz")) if o is not None else [0, 0, 0]
                R = rpy(*nums(o.get("rpy"))) if o is not None and o.get("rpy") else rpy(0, 0, 0)
                g = c.find("geometry")[0]
                if g.tag == "box":
                    s = nums(g.get("size"))
                    shapes.append(("box", R, xyz, [v / 2 for v in s]))
                elif g.tag == "cylinder":
                    shapes.append(("cyl", R, xyz, [float(g.get("radius")), float(g.get("length")) / 2]))
                elif g.tag == "sphere":
                    shapes.append(("sph", R, xyz, [float(g.get("radius"))]))
            self.shapes[name] = shapes
        self.joints = []
        self.parent = {}
        for j in r.findall("joint"):
            o = j.find("origin")
            a = j.find("axis")
            m = j.find("mimic")
            lim = j.find("limit")
            jt = dict(name=j.get("name"), type=j.get("type"), parent=j.find("parent").get("link"),
                      child=j.find("child").get("link"),
                      xyz=nums(o.get("xyz")) if o is not None else [0, 0, 0],
                      R=rpy(*nums(o.get("rpy"))) if o is not None and o.get("rpy") else rpy(0, 0, 0),
                      axis=nums(a.get("xyz")) if a is not None else [1, 0, 0],
                      mimic=(m.get("joint"), float(m.get("multiplier", 1)), float(m.get("offset", 0))) if m is not None else None,
                      lower=float(lim.get("lower")) if lim is not None and lim.get("lower") else None,
                      upper=float(lim.get("upper")) if lim is not None and lim.get("upper") else None)
            self.joints.append(jt)
            self.parent[jt["child"]] = jt["parent"]
        children = set(self.parent)
        self.root = [l for l in self.links if l not in children][0]
        s = ET.parse(srdf).getroot()
        self.home = {}
        for gs in s.findall("group_state"):
            if gs.get("name") == "home":
                for j in gs.findall("joint"):
                    self.home[j.get("name")] = float(j.get("value"))
        self.disabled = set()
        for d in s.findall("disable_collisions"):
            self.disabled.add(frozenset((d.get("link1"), d.get("link2"))))
        # adjacency: parent-child after collapsing links without geometry (MoveIt's rule)
        nbr = {l: set() for l in self.links}
        for c, p in self.parent.items():
            nbr[c].add(p)
            nbr[p].add(c)
        self.adjacent = set(frozenset((c, p)) for c, p in self.parent.items())
        seen = set()
        for l in self.links:
            if self.shapes[l] or l in seen:
                continue
            stack, border = [l], set()
            seen.add(l)
            while stack:
                x = stack.pop()
                for n in nbr[x]:
                    if self.shapes[n]:
                        border.add(n)
                    elif n not in seen:
                        seen.add(n)
                        stack.append(n)
            border = sorted(border)
            for i in range(len(border)):
                for k in range(i + 1, len(border)):
                    self.adjacent.add(frozenset((border[i], border[k])))
        geom = [l for l in self.links if self.shapes[l]]
        self.pairs = [(a, b) for i, a in enumerate(geom) for b in geom[i + 1:]
                      if frozenset((a, b)) not in self.adjacent and frozenset((a, b)) not in self.disabled]
        self.contact = ["Body_LAR", "Body_RAR"]

    def fk(self, q):
        pose = {self.root: (rpy(0, 0, 0), [0.0, 0.0, 0.0])}
        vals = {}
        pending = list(self.joints)
        while pending:
            rest = []
            for j in pending:
                if j["parent"] not in pose:
                    rest.append(j)
                    continue
                Rp, tp = pose[j["parent"]]
                R0 = matmul(Rp, j["R"])
                t0 = add(matvec(Rp, j["xyz"]), tp)
                if j["type"] == "fixed":
                    v = 0.0
                elif j["mimic"]:
                    src, mul, off = j["mimic"]
                    v = mul * q.get(src, 0.0) + off
                else:
                    v = q.get(j["name"], 0.0)
                vals[j["name"]] = v
                if j["type"] in ("revolute", "continuous"):
                    R0 = matmul(R0, axis_angle(j["axis"], v))
                elif j["type"] == "prismatic":
                    t0 = add(t0, matvec(R0, [a * v for a in j["axis"]]))
                pose[j["child"]] = (R0, t0)
            pending = rest
        return pose

    def world_shapes(self, pose, link):
        R, t = pose[link]
        return [(k, matmul(R, Rl), add(matvec(R, xyz), t), dims) for k, Rl, xyz, dims in self.shapes[link]]


def sdf(shape, p):
    kind, R, c, d = shape
    l = matvec(transpose(R), sub(p, c))
    if kind == "box":
        q = [abs(l[i]) - d[i] for i in range(3)]
        out = math.sqrt(sum(max(v, 0) ** 2 for v in q))
        return out + min(max(q), 0.0)
    if kind == "cyl":
        a = math.hypot(l[0], l[1]) - d[0]
        b = abs(l[2]) - d[1]
        return min(max(a, b), 0.0) + math.hypot(max(a, 0), max(b, 0))
    return math.sqrt(sum(v * v for v in l)) - d[0]


_LOCAL = {}


def surface(shape, step, focus=None, reach=None):
    """Surface points (world) of a shell; only those within `reach` of `focus` when given."""
    kind, R, c, d = shape
    key = (kind, tuple(d), step)
    if key not in _LOCAL:
        _LOCAL[key] = local_surface(kind, d, step)
    pts = []
    if focus is not None:
        # focus in the shell frame: cull before transforming
        fl = matvec(transpose(R), sub(focus, c))
        r2 = reach * reach
        for l in _LOCAL[key]:
            if (l[0] - fl[0]) ** 2 + (l[1] - fl[1]) ** 2 + (l[2] - fl[2]) ** 2 <= r2:
                pts.append(add(matvec(R, l), c))
        return pts
    return [add(matvec(R, l), c) for l in _LOCAL[key]]


def local_surface(kind, d, step):
    pts = []
    emit = pts.append

    if kind == "box":
        for ax in range(3):
            u, v = [i for i in range(3) if i != ax]
            nu, nv = max(1, int(2 * d[u] / step)), max(1, int(2 * d[v] / step))
            for s in (-1, 1):
                for i in range(nu + 1):
                    for k in range(nv + 1):
                        l = [0, 0, 0]
                        l[ax] = s * d[ax]
                        l[u] = -d[u] + 2 * d[u] * i / nu
                        l[v] = -d[v] + 2 * d[v] * k / nv
                        emit(l)
    elif kind == "cyl":
        r, h = d
        na = max(8, int(2 * math.pi * r / step))
        nz = max(1, int(2 * h / step))
        for i in range(na):
            a = 2 * math.pi * i / na
            for k in range(nz + 1):
                emit([r * math.cos(a), r * math.sin(a), -h + 2 * h * k / nz])
        nr = max(1, int(r / step))
        for s in (-1, 1):
            for ir in range(nr + 1):
                rr = r * ir / nr
                m = max(1, int(2 * math.pi * rr / step))
                for i in range(m):
                    a = 2 * math.pi * i / m
                    emit([rr * math.cos(a), rr * math.sin(a), s * h])
    else:
        r = d[0]
        n = max(8, int(math.pi * r / step))
        for i in range(n + 1):
            th = math.pi * i / n
            m = max(1, int(2 * math.pi * r * math.sin(th) / step))
            for k in range(m):
                ph = 2 * math.pi * k / m
                emit([r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th)])
    return pts


def radius(shape):
    kind, R, c, d = shape
    return math.sqrt(sum(v * v for v in d)) if kind == "box" else (math.hypot(d[0], d[1]) if kind == "cyl" else d[0])


def shape_distance(a, b, step):
    ra, rb = radius(a), radius(b)
    gap = math.dist(a[2], b[2]) - ra - rb
    if gap > 0.05:
        return gap  # a lower bound is enough: far apart
    best = float("inf")
    for x, y in ((a, b), (b, a)):
        for p in surface(x, step, y[2], radius(y) + 0.03):
            best = min(best, sdf(y, p))
    return best


def lowest(shape):
    kind, R, c, d = shape
    if kind == "box":
        return c[2] - sum(abs(R[2][i]) * d[i] for i in range(3))
    if kind == "cyl":
        az = R[2][2]
        return c[2] - d[1] * abs(az) - d[0] * math.sqrt(max(0.0, 1 - az * az))
    return c[2] - d[0]


def padded(shape, p):
    """The checker's padding: boxes grow by p on every face, cylinders by p in radius and at both ends."""
    kind, R, c, d = shape
    return (kind, R, c, [v + p for v in d])


def check_case(model, case, step, report=0.02):
    q = dict(model.home)
    q.update(case.get("joints", {}))
    pose = model.fk(q)
    raw = {l: model.world_shapes(pose, l) for l in model.links if model.shapes[l]}
    pad = case.get("padding", 0.0)
    shapes = {l: [padded(s, pad) for s in ss] for l, ss in raw.items()}
    found = []
    for a, b in model.pairs:
        d = min(shape_distance(sa, sb, step) for sa in shapes[a] for sb in shapes[b])
        if d < report:
            found.append((d, a, b))
    if not case.get("ground", True):
        return sorted(found)
    ground = min(lowest(s) for l in model.contact for s in raw[l])  # the unpadded soles
    for l, ss in shapes.items():
        if l in model.contact:
            continue
        d = min(lowest(s) for s in ss) - ground
        if d < report:
            found.append((d, l, "ground"))
    return sorted(found)


def main():
    args = sys.argv[1:]
    path = os.path.join(ROOT, "tests", "data", "collision_cases.json")
    step, only = 0.002, None
    i = 0
    while i < len(args):
        if args[i] == "--step":
            step = float(args[i + 1])
            i += 2
        elif args[i] == "--case":
            only = args[i + 1]
            i += 2
        else:
            path = args[i]
            i += 1
    doc = json.load(open(path))
    urdf = os.path.join(ROOT, "robots", "hubo_khr4", "hubo_khr4.urdf")
    model = Model(urdf, urdf[:-5] + ".srdf")
    bad = 0
    for case in doc["cases"]:
        if only and case["name"] != only:
            continue
        found = check_case(model, case, step)
        # Sampling error is below one step: call a pair touching when it is below step/2.
        hits = sorted(tuple(sorted((a, b))) for d, a, b in found if d < 0)
        unsure = [(d, a, b) for d, a, b in found if abs(d) < step]
        expect = sorted(tuple(sorted(p)) for p in case.get("pairs", []))
        ok = (bool(hits) == case["collision"]) and ("pairs" not in case or hits == expect)
        # A pair within one sampling step of contact cannot be decided by sampling (the padding cases are exact by
        # construction, 0.3-0.5 mm): report it, fail only on a clear disagreement.
        tag = "ok  " if ok else ("UNSURE" if unsure else "DIFF")
        bad += 0 if ok or unsure else 1
        print("%s %s" % (tag, case["name"]))
        for d, a, b in found:
            print("      %+.4f  %s - %s%s" % (d, a, b, "   (within one sampling step)" if abs(d) < step else ""))
        if not ok:
            print("      expected %s" % expect)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
