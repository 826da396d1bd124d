#!/usr/bin/env python3
"""Checks the asset library against the interchange format (../shared/spec/device-format.md).

    validate_assets.py [ASSETS_DIR] [--markdown] [--design-with MOUNTWISE [--time-limit S] [--verify CHECKER]]

Loads every asset:
  components/*.json  one component object each, plus library metadata ("name", "category",
                     "source", "mass_g"; "note" optional). Checked field by field against the spec
                     (rule 6's "access" only on port boxes, its dir one of the six axis directions,
                     clearance and reach finite and >= 0) and against the library's conventions
                     (fasteners point down, -z; a screw passes through its own part and its tip ends
                     beyond it, where the printed boss goes; a part with screws has "mount": true;
                     every port box has a "name"; access states its clearance and reach; no box of
                     the part lies in front of an access face; "mass_g" is a positive number of
                     grams). Every part must fit, in one of its allowed rotations, in at least one
                     library enclosure.
  enclosures/*.json  enclosure objects ("hull", "wall_thickness", "lids"; "id"/"name"/"note").
                     The hull must be solid, every lid must match a hull face (2.6 degrees, as
                     the program), one face at least must stay solid, the inner volume non-empty.
  devices/*.json     device files ("format": "device/1") are checked against the spec; design
                     files are skipped (tools/verify_design.py checks those). maker-*.json and
                     example.device.json (the library's devices) must also be feasible on their
                     face: fill ratio <= 25 %, every part fits its enclosure, every part is a
                     library part (same boxes and fasteners; a device may drop the access of a
                     port it does not use).

--markdown prints the parts table of docs/components.md. --design-with runs the program's
`design` and `check` on every library device (slow: time limit per device, 120 s default);
--verify also runs the shared checker (../shared/tools/verify_design.py) on each design.
Exit 0 when nothing is wrong, 1 when something is (each problem printed), 2 on bad usage, 77
without numpy (ctest's "assets" test then reports a skip).
Needs python3 and numpy only.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:  # ctest runs this; without numpy it is skipped, not passed
    print("SKIP: tools/validate_assets.py needs numpy")
    sys.exit(77)

CATEGORIES = {"board", "motor", "power", "sensor", "display", "input", "output", "misc"}
ROTATION_SETS = {"axis24", "z4", "none"}
COMPONENT_KEYS = {"id", "boxes", "fasteners", "mount", "slide", "rotations", "lock"}
METADATA_KEYS = {"name", "category", "source", "note", "mass_g", "holding"}
# How the real part is held (core/model/component.h, docs/components.md); our extension key.
HOLDINGS = {"auto", "screws", "panel", "clip", "cradle", "wedge"}
BOX_KEYS = ("min", "max", "role", "name", "access")  # "name" is an extension key (ignored by the spec)
ACCESS_KEYS = ("dir", "clearance", "reach")
AXES = [np.array(v, dtype=float) for v in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))]
ENCLOSURE_KEYS = {"hull", "wall_thickness", "lids"}
LID_COS = math.cos(math.radians(2.6))
MAX_MAKER_FILL = 0.25
MIN_BITE = 2.0        # mm a screw tip must reach past its own part (into the printed boss)
BOSS_CLEARANCE = 0.8  # boss half-width = screw radius + this (as the program's mount builder)


class Problems:
    def __init__(self):
        self.items = []

    def add(self, where, what):
        self.items.append(f"{where}: {what}")


# ----------------------------------------------------------------- field readers

def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def report_unknown_keys(obj, allowed, where, probs, hint=""):
    for k in obj:
        if k not in allowed:
            probs.add(where, f"unknown key '{k}'{hint}")


def read_vec(v, where, probs):
    if not isinstance(v, list) or len(v) != 3 or not all(is_num(x) for x in v):
        probs.add(where, "expected an array of 3 finite numbers")
        return None
    return np.array(v, dtype=float)


def unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 1e-12 else None


# ----------------------------------------------------------------- rotations

def all_rotations():
    out = []
    for perm in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
        for signs in np.ndindex(2, 2, 2):
            m = np.zeros((3, 3))
            for row, col in enumerate(perm):
                m[row, col] = -1.0 if signs[row] else 1.0
            if np.linalg.det(m) > 0:
                out.append(m)
    return out


ROT24 = all_rotations()
ROT_Z4 = [m for m in ROT24 if m[2, 2] == 1.0]
ROT_NONE = [np.eye(3)]


def rotation_choices(rotations, lock_rot):
    allowed = {"axis24": ROT24, "z4": ROT_Z4, "none": ROT_NONE}[rotations]
    if lock_rot is not None:
        return [lock_rot]
    return allowed


# ----------------------------------------------------------------- convex geometry

def hull_planes(points):
    """Face planes (unit normal n, offset d: n.x <= d inside) of the convex hull of points."""
    p = np.asarray(points, dtype=float)
    n = len(p)
    if n < 4:
        return None, None
    scale = max(1.0, float(np.abs(p).max()))
    eps = 1e-7 * scale
    idx = np.array([(i, j, k) for i in range(n) for j in range(i + 1, n) for k in range(j + 1, n)])
    a, b, c = p[idx[:, 0]], p[idx[:, 1]], p[idx[:, 2]]
    nrm = np.cross(b - a, c - a)
    ln = np.linalg.norm(nrm, axis=1)
    keep = ln > 1e-9 * scale * scale
    nrm, a = nrm[keep] / ln[keep, None], a[keep]
    off = np.einsum("ij,ij->i", nrm, a)
    side = p @ nrm.T - off  # (n points, planes)
    pos = (side > eps).any(axis=0)
    neg = (side < -eps).any(axis=0)
    normals, offsets = [], []
    for sgn, ok in ((1.0, ~pos), (-1.0, ~neg)):
        normals.append(sgn * nrm[ok])
        offsets.append(sgn * off[ok])
    normals, offsets = np.vstack(normals), np.concatenate(offsets)
    uniq_n, uniq_d = [], []
    for nn, dd in zip(normals, offsets):
        if any(np.dot(nn, un) > 1 - 1e-9 and abs(dd - ud) < eps for un, ud in zip(uniq_n, uniq_d)):
            continue
        uniq_n.append(nn)
        uniq_d.append(dd)
    if len(uniq_n) < 4:
        return None, None
    return np.array(uniq_n), np.array(uniq_d)


def max_slack(normals, offsets, start):
    """max s such that normals @ x + s <= offsets for some x: the depth of the deepest point of
    {x : normals @ x <= offsets} (negative when that set is empty). Dense simplex, Bland's rule,
    started from the feasible point (start, s0)."""
    A = np.asarray(normals, dtype=float)
    m = len(A)
    s0 = float(np.min(offsets - A @ start))
    c = offsets - A @ start - s0  # >= 0: the origin of (p, q, u) is feasible
    # Variables: p (3) >= 0, q (3) >= 0 with x = start + p - q; u >= 0 with s = s0 + u; slacks (m).
    nv = 7 + m
    T = np.zeros((m + 1, nv + 1))
    T[:m, 0:3] = A
    T[:m, 3:6] = -A
    T[:m, 6] = 1.0
    T[:m, 7:7 + m] = np.eye(m)
    T[:m, -1] = np.maximum(c, 0.0)
    T[m, 6] = -1.0  # maximise u: reduced costs in the last row
    basis = list(range(7, 7 + m))
    for _ in range(50 * (m + 7)):
        cols = np.where(T[m, :nv] < -1e-10)[0]
        if len(cols) == 0:
            break
        e = int(cols[0])
        col = T[:m, e]
        rows = np.where(col > 1e-12)[0]
        if len(rows) == 0:
            return math.inf  # unbounded: cannot happen for a closed hull
        ratios = T[rows, -1] / col[rows]
        best = ratios.min()
        cand = rows[np.abs(ratios - best) <= 1e-12 * max(1.0, abs(best))]
        r = int(min(cand, key=lambda i: basis[i]))
        T[r] /= T[r, e]
        for i in range(m + 1):
            if i != r and T[i, e] != 0.0:
                T[i] -= T[i, e] * T[r]
        basis[r] = e
    return s0 + float(T[m, -1])


def polytope_vertices(normals, offsets, tol=1e-7):
    m = len(normals)
    idx = np.array([(i, j, k) for i in range(m) for j in range(i + 1, m) for k in range(j + 1, m)])
    A = normals[idx]
    det = np.linalg.det(A)
    ok = np.abs(det) > 1e-9
    A, idx = A[ok], idx[ok]
    b = offsets[idx]
    x = np.linalg.solve(A, b[:, :, None])[:, :, 0]
    inside = (x @ normals.T - offsets <= tol * max(1.0, float(np.abs(offsets).max()))).all(axis=1)
    v = x[inside]
    if len(v) == 0:
        return v
    # dedupe
    out = []
    for p in v:
        if not any(np.linalg.norm(p - q) < 1e-6 for q in out):
            out.append(p)
    return np.array(out)


def polytope_volume(normals, offsets):
    v = polytope_vertices(normals, offsets)
    if len(v) < 4:
        return 0.0
    centre = v.mean(axis=0)
    vol = 0.0
    for n, d in zip(normals, offsets):
        on = v[np.abs(v @ n - d) < 1e-6 * max(1.0, abs(d))]
        if len(on) < 3:
            continue
        fc = on.mean(axis=0)
        e1 = unit(on[0] - fc)
        if e1 is None:
            continue
        e2 = np.cross(n, e1)
        ang = np.arctan2((on - fc) @ e2, (on - fc) @ e1)
        poly = on[np.argsort(ang)]
        area = 0.0
        for i in range(len(poly)):
            area += np.dot(np.cross(poly[i] - fc, poly[(i + 1) % len(poly)] - fc), n) / 2.0
        vol += abs(area) * (d - np.dot(n, centre)) / 3.0
    return vol


class Enclosure:
    def __init__(self, name, hull, wall, lids):
        self.name = name
        self.hull = np.asarray(hull, dtype=float)
        self.wall = wall
        self.lids = lids
        self.normals, self.offsets = hull_planes(self.hull)
        self.inner_offsets = None if self.normals is None else self.offsets - wall
        self.centre = self.hull.mean(axis=0)

    def fit_slack(self, points, radii, rotations, lock_pos):
        """Largest clearance to the inner volume over the allowed rotations (negative: no fit)."""
        best = -math.inf
        N, b = self.normals, self.inner_offsets
        for R in rotations:
            q = points @ R.T
            need = (q @ N.T + radii[:, None]).max(axis=0)  # per plane: reach of the shape
            normals, offsets = N, b - need
            if lock_pos:
                # Locked coordinates are fixed; the depth is taken over the free ones.
                start = self.centre.copy()
                for axis, val in lock_pos.items():
                    start[axis] = val
                free = [a for a in range(3) if a not in lock_pos]
                shifted = offsets - normals @ start
                if not free:
                    s = float(np.min(shifted))
                else:
                    sub = np.zeros((len(normals), 3))
                    sub[:, :len(free)] = normals[:, free]
                    s = max_slack(sub, shifted, np.zeros(3))
            else:
                s = max_slack(normals, offsets, self.centre)
            best = max(best, s)
        return best


# ----------------------------------------------------------------- components

def parse_component(obj, where, probs, library):
    """Returns a dict with numpy geometry, or None. `library` adds the metadata conventions."""
    if not isinstance(obj, dict):
        probs.add(where, "expected a JSON object")
        return None
    out = {}
    cid = obj.get("id")
    if not isinstance(cid, str) or not cid:
        probs.add(where, "'id' must be a non-empty string")
        return None
    where = f"{where} '{cid}'"
    out["id"] = cid
    allowed = COMPONENT_KEYS | METADATA_KEYS
    if library:
        report_unknown_keys(obj, allowed, where, probs,
                            f" (the program would silently drop it; allowed: {', '.join(sorted(allowed))})")
        for k in ("name", "source"):
            if not isinstance(obj.get(k), str) or not obj.get(k).strip():
                probs.add(where, f"'{k}' must be a non-empty string (library metadata)")
        if obj.get("category") not in CATEGORIES:
            probs.add(where, f"'category' must be one of {', '.join(sorted(CATEGORIES))}")
        if "lock" in obj:
            probs.add(where, "library parts carry no 'lock' (locks belong to a device)")
    else:
        for k in ("name", "category", "source", "note"):
            if k in obj and not isinstance(obj[k], str):
                probs.add(where, f"'{k}' should be a string")
    if "holding" in obj and obj["holding"] not in HOLDINGS:
        probs.add(where, f"'holding' must be one of {', '.join(sorted(HOLDINGS))}")
    if library or "mass_g" in obj:
        m = obj.get("mass_g")
        if not is_num(m) or m <= 0:
            probs.add(where, "'mass_g' must be a positive number of grams" + (" (library metadata)" if library else ""))

    boxes = obj.get("boxes")
    if not isinstance(boxes, list) or not boxes:
        probs.add(where, "'boxes' must be a non-empty array")
        return None
    out["boxes"] = []
    for i, b in enumerate(boxes):
        bw = f"{where}: boxes[{i}]"
        if not isinstance(b, dict):
            probs.add(bw, "expected an object")
            continue
        report_unknown_keys(b, BOX_KEYS, bw, probs)
        lo = read_vec(b.get("min"), bw + ".min", probs)
        hi = read_vec(b.get("max"), bw + ".max", probs)
        role = b.get("role", "body")
        if role not in ("body", "port"):
            probs.add(bw + ".role", f'expected "body" or "port", got {json.dumps(role)}')
            continue
        name = b.get("name")
        if "name" in b and (not isinstance(name, str) or not name.strip()):
            probs.add(bw + ".name", "must be a non-empty string")
            name = None
        if library and role == "port" and name is None:
            probs.add(bw, "a port box needs a \"name\" (\"USB-B socket\"), used in messages")
        access = read_access(b, role, bw, probs, library) if "access" in b else None
        if lo is None or hi is None:
            continue
        if not (hi > lo).all():
            probs.add(bw + ".max", "must exceed min on every axis")
            continue
        out["boxes"].append((lo, hi, role))
        out.setdefault("access", []).append(access)
        out.setdefault("box_names", []).append(name)
    if not any(r == "body" for _, _, r in out["boxes"]):
        probs.add(where, "needs at least one body box")

    out["fasteners"] = []
    fs = obj.get("fasteners", [])
    if not isinstance(fs, list):
        probs.add(where, "'fasteners' must be an array")
        fs = []
    for i, f in enumerate(fs):
        fw = f"{where}: fasteners[{i}]"
        if not isinstance(f, dict):
            probs.add(fw, "expected an object")
            continue
        report_unknown_keys(f, ("head", "dir", "length", "radius"), fw, probs)
        head = read_vec(f.get("head"), fw + ".head", probs)
        d = read_vec(f.get("dir"), fw + ".dir", probs)
        length, radius = f.get("length"), f.get("radius")
        if not is_num(length) or length <= 0:
            probs.add(fw + ".length", "must be a positive number")
            continue
        if not is_num(radius) or radius <= 0:
            probs.add(fw + ".radius", "must be a positive number")
            continue
        if head is None or d is None:
            continue
        u = unit(d)
        if u is None:
            probs.add(fw + ".dir", "must not be zero")
            continue
        out["fasteners"].append((head, u, float(length), float(radius)))

    mount = obj.get("mount", False)
    if not isinstance(mount, bool):
        probs.add(where + ": mount", "expected true or false")
        mount = False
    out["mount"] = mount

    out["slide"] = None
    if "slide" in obj:
        s = obj["slide"]
        if not isinstance(s, dict):
            probs.add(where + ": slide", "expected an object")
        else:
            d = read_vec(s.get("dir"), where + ": slide.dir", probs)
            length = s.get("length")
            if d is not None and unit(d) is None:
                probs.add(where + ": slide.dir", "must not be zero")
            elif not is_num(length) or length <= 0:
                probs.add(where + ": slide.length", "must be a positive number")
            elif d is not None:
                out["slide"] = (unit(d), float(length))

    rot = obj.get("rotations", "axis24")
    if rot not in ROTATION_SETS:
        probs.add(where + ": rotations", f'expected "axis24", "z4" or "none", got {json.dumps(rot)}')
        rot = "axis24"
    out["rotations"] = rot

    out["lock_pos"], out["lock_rot"] = {}, None
    if "lock" in obj:
        lk = obj["lock"]
        if not isinstance(lk, dict):
            probs.add(where + ": lock", "expected an object")
        else:
            for a, key in enumerate("xyz"):
                if key in lk:
                    if is_num(lk[key]):
                        out["lock_pos"][a] = float(lk[key])
                    else:
                        probs.add(f"{where}: lock.{key}", "expected a finite number")
            if "rotation" in lk:
                m = np.array(lk["rotation"], dtype=float) if isinstance(lk["rotation"], list) else None
                if m is None or m.shape != (3, 3):
                    probs.add(where + ": lock.rotation", "expected a 3x3 matrix")
                else:
                    match = [R for R in ROT24 if np.abs(R - m).max() < 1e-9]
                    if not match:
                        probs.add(where + ": lock.rotation", "must be a proper rotation that maps axes to axes")
                    elif not any(np.abs(R - m).max() < 1e-9 for R in rotation_choices(rot, None)):
                        probs.add(where + ": lock.rotation", f"not in the component's allowed set '{rot}'")
                    else:
                        out["lock_rot"] = match[0]

    if library:
        check_library_conventions(out, where, probs)
    return out


def read_access(b, role, bw, probs, library):
    """Rule 6's access object of a box: (unit dir, clearance or None, reach or None), or None."""
    aw = bw + ".access"
    if role != "port":
        probs.add(aw, "only a box with \"role\": \"port\" may have access")
        return None
    a = b["access"]
    if not isinstance(a, dict):
        probs.add(aw, "expected an object")
        return None
    report_unknown_keys(a, ACCESS_KEYS, aw, probs)
    d = read_vec(a.get("dir"), aw + ".dir", probs) if "dir" in a else None
    if "dir" not in a:
        probs.add(aw + ".dir", "is required")
    if d is not None and not any(np.array_equal(d, x) for x in AXES):
        probs.add(aw + ".dir", f"must be one of the part's six axis directions, e.g. [0, -1, 0], not {list(a['dir'])}")
        d = None
    vals = []
    for k in ("clearance", "reach"):
        v = a.get(k)
        if k not in a:
            if library:
                probs.add(f"{aw}.{k}", "library access states its clearance and reach (from the part's datasheet)")
            vals.append(None)
        elif not is_num(v) or v < 0:
            probs.add(f"{aw}.{k}", "must be a finite number >= 0")
            vals.append(None)
        else:
            vals.append(float(v))
    if d is None:
        return None
    return (d, vals[0], vals[1])


def check_access_faces(c, where, probs):
    """No box of the part may stand in front of an access face (rule 6 lets a part's own boxes into
    its corridor, so a face buried behind its own body would pass unnoticed)."""
    for i, acc in enumerate(c.get("access", [])):
        if acc is None:
            continue
        d, clearance, _ = acc
        lo, hi = c["boxes"][i][0], c["boxes"][i][1]
        ax = int(np.argmax(np.abs(d)))
        s = d[ax]
        grow = (clearance or 0.0) * (1 - np.abs(d))
        glo, ghi = lo - grow, hi + grow
        face = hi[ax] if s > 0 else lo[ax]
        for j, (blo, bhi, _) in enumerate(c["boxes"]):
            if j == i:
                continue
            across = all(bhi[k] > glo[k] + 1e-9 and blo[k] < ghi[k] - 1e-9 for k in range(3) if k != ax)
            beyond = bhi[ax] > face + 1e-9 if s > 0 else blo[ax] < face - 1e-9
            if across and beyond:
                probs.add(f"{where}: boxes[{i}].access", f"its face is behind the part's own boxes[{j}] "
                                                         "(move the face to the real opening)")


def seg_box_hits(a, b, lo, hi, r):
    """Whether the capsule a-b with radius r meets the box [lo, hi] (conservative: box grown by r)."""
    lo, hi = lo - r, hi + r
    d = b - a
    t0, t1 = 0.0, 1.0
    for k in range(3):
        if abs(d[k]) < 1e-12:
            if a[k] < lo[k] or a[k] > hi[k]:
                return False
        else:
            ta, tb = (lo[k] - a[k]) / d[k], (hi[k] - a[k]) / d[k]
            t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
            if t0 > t1:
                return False
    return True


def check_library_conventions(c, where, probs):
    check_access_faces(c, where, probs)
    if c["fasteners"] and not c["mount"]:
        probs.add(where, "has screws but \"mount\": false (a screw needs a printed boss to bite into)")
    for i, (head, u, length, radius) in enumerate(c["fasteners"]):
        fw = f"{where}: fasteners[{i}]"
        if np.abs(u - np.array([0.0, 0.0, -1.0])).max() > 1e-9:
            probs.add(fw + ".dir", "library screws point down, [0, 0, -1], in the part's frame")
        tip = head + length * u
        if not any(seg_box_hits(head, tip, lo, hi, 0.0) for lo, hi, _ in c["boxes"]):
            probs.add(fw, "does not pass through its own part: it holds nothing")
        # Where the printed boss goes: the tip must end past every own box under the boss footprint.
        h = radius + BOSS_CLEARANCE
        s_tip = float(np.dot(u, tip))
        e = [k for k in range(3) if abs(u[k]) < 0.5]
        reach = -math.inf
        for lo, hi, _ in c["boxes"]:
            if all(hi[k] > tip[k] - h + 1e-9 and lo[k] < tip[k] + h - 1e-9 for k in e):
                proj = [float(np.dot(u, lo)), float(np.dot(u, hi))]
                if min(proj) < s_tip:
                    reach = max(reach, max(proj))
        if reach > -math.inf and s_tip - reach < MIN_BITE - 1e-9:
            probs.add(fw, f"tip ends {s_tip - reach:.2f} mm past its own part (needs {MIN_BITE} mm of boss "
                          f"to bite into)")


def shape_points(c):
    pts, radii = [], []
    for lo, hi, role in c["boxes"]:
        if role != "body":
            continue
        for i in range(8):
            pts.append([hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]])
            radii.append(0.0)
    for head, u, length, radius in c["fasteners"]:
        pts += [head, head + length * u]
        radii += [radius, radius]
    return np.array(pts, dtype=float), np.array(radii, dtype=float)


def body_volume(c):
    return sum(float(np.prod(hi - lo)) for lo, hi, r in c["boxes"] if r == "body")


def bounds(c):
    lo = np.min([b[0] for b in c["boxes"]], axis=0)
    hi = np.max([b[1] for b in c["boxes"]], axis=0)
    return lo, hi


# ----------------------------------------------------------------- enclosures

def parse_enclosure(obj, where, probs, library):
    if not isinstance(obj, dict):
        probs.add(where, "expected an object")
        return None
    if library:
        report_unknown_keys(obj, ENCLOSURE_KEYS | {"id", "name", "note"}, where, probs)
        if not isinstance(obj.get("name"), str) or not obj.get("name"):
            probs.add(where, "'name' must be a non-empty string")
    hull = obj.get("hull")
    if not isinstance(hull, list) or len(hull) < 4:
        probs.add(where + ".hull", "needs at least 4 points [x, y, z]")
        return None
    pts = []
    for i, p in enumerate(hull):
        v = read_vec(p, f"{where}.hull[{i}]", probs)
        if v is not None:
            pts.append(v)
    wall = obj.get("wall_thickness")
    if not is_num(wall) or wall <= 0:
        probs.add(where + ".wall_thickness", "must be a positive number")
        return None
    lids = []
    for i, l in enumerate(obj.get("lids", [])):
        v = read_vec(l, f"{where}.lids[{i}]", probs)
        if v is not None:
            lids.append(v)
    if len(pts) < 4:
        return None
    enc = Enclosure(where, pts, float(wall), lids)
    if enc.normals is None:
        probs.add(where + ".hull", "is flat (its points span no volume)")
        return None
    lid_faces = set()
    for i, l in enumerate(lids):
        n = unit(l)
        if n is None:
            probs.add(f"{where}.lids[{i}]", "must not be zero")
            continue
        k = int(np.argmax(enc.normals @ n))
        if enc.normals[k] @ n < LID_COS:
            probs.add(f"{where}.lids[{i}]", f"no hull face has the outward normal {list(l)} (within 2.6 degrees)")
        lid_faces.add(k)
    if len(lid_faces) >= len(enc.normals):
        probs.add(where + ".lids", "every face is a lid: no solid wall is left for mounts")
    depth = max_slack(enc.normals, enc.inner_offsets, enc.centre)
    if depth <= 0:
        probs.add(where + ".wall_thickness", f"{wall} mm leaves no inner volume")
    enc.depth = depth
    return enc


# ----------------------------------------------------------------- files

def load_json(path, probs):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        probs.add(os.path.basename(path), f"cannot be read: {e}")
        return None


def check_device(path, obj, probs, library_parts):
    name = os.path.basename(path)
    maker = name.startswith("maker-") or name == "example.device.json"
    if obj.get("format") != "device/1":
        probs.add(name, 'format: expected "device/1"')
        return None
    if "name" in obj and not isinstance(obj["name"], str):
        probs.add(name, "name: expected a string")
    margin = obj.get("margin", 1.0)
    if not is_num(margin) or margin < 0:
        probs.add(name, "margin: must be a non-negative number")
    if "enclosure" not in obj:
        probs.add(name, "missing required key 'enclosure'")
        return None
    enc = parse_enclosure(obj["enclosure"], f"{name}: enclosure", probs, library=False)
    comps = obj.get("components")
    if not isinstance(comps, list):
        probs.add(name, "components: expected an array")
        return None
    parsed, ids = [], set()
    for i, c in enumerate(comps):
        pc = parse_component(c, f"{name}: components[{i}]", probs, library=False)
        if pc is None:
            continue
        if pc["id"] in ids:
            probs.add(f"{name}: components[{i}]", f"duplicate id '{pc['id']}'")
        ids.add(pc["id"])
        parsed.append(pc)
    if not maker or enc is None:
        return enc, parsed, None
    # Maker devices: feasible on their face, and made of library parts.
    if not parsed:
        probs.add(name, "has no components")
        return enc, parsed, None
    inner = polytope_volume(enc.normals, enc.inner_offsets)
    fill = sum(body_volume(c) for c in parsed) / inner if inner > 0 else math.inf
    if fill > MAX_MAKER_FILL:
        probs.add(name, f"fill ratio {fill:.1%} is over {MAX_MAKER_FILL:.0%}")
    for c in parsed:
        pts, radii = shape_points(c)
        s = enc.fit_slack(pts, radii, rotation_choices(c["rotations"], c["lock_rot"]), c["lock_pos"])
        if s < 0:
            probs.add(f"{name}: '{c['id']}'", f"does not fit the enclosure in any allowed rotation "
                                              f"(short by {-s:.1f} mm)")
        if not any(same_geometry(c, lib) for lib in library_parts.values()):
            probs.add(f"{name}: '{c['id']}'", "is not a library part (no assets/components file has the same "
                                              "boxes and fasteners)")
    return enc, parsed, fill


def same_geometry(a, b):
    if len(a["boxes"]) != len(b["boxes"]) or len(a["fasteners"]) != len(b["fasteners"]):
        return False
    for (l1, h1, r1), (l2, h2, r2) in zip(a["boxes"], b["boxes"]):
        if r1 != r2 or np.abs(l1 - l2).max() > 1e-9 or np.abs(h1 - h2).max() > 1e-9:
            return False
    for f1, f2 in zip(a["fasteners"], b["fasteners"]):
        if (np.abs(f1[0] - f2[0]).max() > 1e-9 or np.abs(f1[1] - f2[1]).max() > 1e-9
                or abs(f1[2] - f2[2]) > 1e-9 or abs(f1[3] - f2[3]) > 1e-9):
            return False
    return True


def fmt(v):
    return f"{v:.1f}".rstrip("0").rstrip(".")


AXIS_NAMES = {(1, 0, 0): "+x", (-1, 0, 0): "-x", (0, 1, 0): "+y", (0, -1, 0): "-y", (0, 0, 1): "+z", (0, 0, -1): "-z"}


def ports_cell(c):
    """The part's port boxes: name (access dir, clearance, reach in mm), repeated names counted."""
    items = []
    for (lo, hi, role), acc, name in zip(c["boxes"], c.get("access", []), c.get("box_names", [])):
        if role != "port":
            continue
        if acc is None:
            text = f"{name or 'port'} (no access)"
        else:
            d, cl, re_ = acc
            text = (f"{name or 'port'} ({AXIS_NAMES[tuple(int(v) for v in d)]}, {fmt(cl or 0.0)}, "
                    f"{'wall+2' if re_ is None else fmt(re_)})")
        if items and items[-1][0] == text:
            items[-1][1] += 1
        else:
            items.append([text, 1])
    return "; ".join(t if n == 1 else f"{t} x{n}" for t, n in items) or "-"


def markdown_table(parts, raw):
    lines = ["| part | id | category | mass (g) | body (mm) | screws (hole span x by y, mm) | mount | rotations | "
             "ports: name (access dir, clearance, reach in mm) | source |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    order = sorted(parts, key=lambda k: (raw[k]["category"], raw[k]["name"]))
    for k in order:
        c, r = parts[k], raw[k]
        blo = np.min([b[0] for b in c["boxes"] if b[2] == "body"], axis=0)
        bhi = np.max([b[1] for b in c["boxes"] if b[2] == "body"], axis=0)
        body = " x ".join(fmt(v) for v in bhi - blo)
        if c["fasteners"]:
            radii = sorted({f[3] for f in c["fasteners"]})
            screw = "/".join({0.8: "M1.6", 1.0: "M2", 1.25: "M2.5", 1.5: "M3", 2.0: "M4"}.get(x, f"r{x}")
                             for x in radii)
            xy = sorted({(round(f[0][0], 2), round(f[0][1], 2)) for f in c["fasteners"]})
            xs = sorted({p[0] for p in xy})
            ys = sorted({p[1] for p in xy})
            pattern = f"{fmt(xs[-1] - xs[0])} x {fmt(ys[-1] - ys[0])}" if len(xy) > 1 else "single"
            holes = f"{len(c['fasteners'])} x {screw}, {pattern}"
        else:
            holes = "none"
        mount = "screwed" if c["fasteners"] else ("cradle" if c["mount"] else "panel (no mount)")
        if c["slide"] is not None:
            mount += ", slide"
        src = r["source"].replace("|", "/")
        mass = r.get("mass_g")
        mass = f"{mass:g}" if is_num(mass) else "?"
        lines.append(f"| {r['name']} | `{k}` | {r['category']} | {mass} | {body} | {holes} | {mount} | "
                     f"{c['rotations']} | {ports_cell(c)} | {src} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("assets", nargs="?", default=os.path.join(here, "..", "assets"))
    ap.add_argument("--markdown", action="store_true", help="print the parts table of docs/components.md")
    ap.add_argument("--design-with", metavar="MOUNTWISE", help="also run `design` + `check` on maker devices")
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--verify", metavar="CHECKER", help="with --design-with: also run this verify_design.py")
    args = ap.parse_args()

    probs = Problems()
    comp_dir = os.path.join(args.assets, "components")
    enc_dir = os.path.join(args.assets, "enclosures")
    dev_dir = os.path.join(args.assets, "devices")

    enclosures = {}
    for path in sorted(glob.glob(os.path.join(enc_dir, "*.json"))):
        obj = load_json(path, probs)
        if obj is None:
            continue
        stem = os.path.splitext(os.path.basename(path))[0]
        if isinstance(obj, dict) and obj.get("id") not in (None, stem):
            probs.add(os.path.basename(path), f"id '{obj.get('id')}' differs from the file name")
        enc = parse_enclosure(obj, os.path.basename(path), probs, library=True)
        if enc is not None:
            enclosures[stem] = enc
    if not enclosures:
        probs.add(enc_dir, "no enclosures")

    parts, raw = {}, {}
    for path in sorted(glob.glob(os.path.join(comp_dir, "*.json"))):
        obj = load_json(path, probs)
        if obj is None:
            continue
        stem = os.path.splitext(os.path.basename(path))[0]
        c = parse_component(obj, os.path.basename(path), probs, library=True)
        if c is None:
            continue
        if c["id"] != stem:
            probs.add(os.path.basename(path), f"id '{c['id']}' differs from the file name")
        parts[c["id"]] = c
        raw[c["id"]] = obj

    fits = {}
    for k, c in parts.items():
        pts, radii = shape_points(c)
        rots = rotation_choices(c["rotations"], None)
        fits[k] = [e for e, enc in enclosures.items() if enc.fit_slack(pts, radii, rots, {}) >= 0]
        if enclosures and not fits[k]:
            probs.add(f"{k}.json", "fits in none of the library enclosures")

    devices = []
    for path in sorted(glob.glob(os.path.join(dev_dir, "*.json"))):
        obj = load_json(path, probs)
        if not isinstance(obj, dict):
            continue
        if obj.get("format") == "design/1":
            continue
        res = check_device(path, obj, probs, parts)
        if res is not None and res[2] is not None:
            devices.append((path, res[2], len(res[1])))

    if args.design_with:
        for path, _, _ in devices:
            with tempfile.TemporaryDirectory() as tmp:
                out = os.path.join(tmp, "design.json")
                r = subprocess.run([args.design_with, "design", path, "-o", out, "--time-limit",
                                    str(args.time_limit), "--seed", "1"], capture_output=True, text=True)
                if r.returncode != 0:
                    probs.add(os.path.basename(path), f"design exited {r.returncode}: {r.stderr.strip()[:300]}")
                    continue
                r = subprocess.run([args.design_with, "check", path, out], capture_output=True, text=True)
                if r.returncode != 0:
                    probs.add(os.path.basename(path), f"check of the design failed: {r.stdout.strip()[:300]}")
                if args.verify:
                    r = subprocess.run([sys.executable, args.verify, path, out], capture_output=True, text=True)
                    if r.returncode != 0:
                        probs.add(os.path.basename(path), f"the shared checker rejects the design: "
                                                          f"{(r.stdout + r.stderr).strip()[:600]}")

    if args.markdown:
        print(markdown_table(parts, raw))
        return 0

    print(f"{len(parts)} components, {len(enclosures)} enclosures, {len(devices)} maker devices")
    for path, fill, n in devices:
        print(f"  {os.path.basename(path)}: {n} parts, fill ratio {fill:.1%}")
    for k in sorted(parts):
        lo, hi = bounds(parts[k])
        print(f"  {k}: {' x '.join(fmt(v) for v in hi - lo)} mm, fits {', '.join(fits.get(k, [])) or 'nothing'}")
    for p in probs.items:
        print("PROBLEM " + p)
    if probs.items:
        print(f"{len(probs.items)} problem(s)")
        return 1
    print("all assets OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
