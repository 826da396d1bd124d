#!/usr/bin/env python3
"""Writes concave (L- and U-shaped) benchmark scenes and their convex twins (format:
../shared/spec/device-format.md). Extends ../shared/tools/gen_device.py's `random` scenes in our own
tools (the shared one is read-only):

    gen_shapes.py convex|L|U --n 8 --fill 0.2 --seed 1 > device.json
    gen_shapes.py twin DEVICE.json > device.json   # the convex twin of a concave device

The parts are n cuboid modules with two screws each, drawn as gen_device.py's `random` draws them.
`convex` is a box open at the top whose inner volume gives the requested fill ratio (component
volume / inner volume). `L` cuts a keep-out from one corner of a larger box (x >= 0.2 hx,
y >= 0.1 hy of the half sides), `U` a notch from the middle of the +y side (|x| <= 0.3 hx, y >= 0.1 hy,
as ../shared/devices/ushape-n8.json); the box is scaled so that the usable inner volume (the inner
volume less the keep-out wall's share, the checker's fill denominator) gives the same fill ratio as
the convex twin. The keep-out pokes 10 mm out of the hull on its open sides and top and bottom.
`twin` gives a box device with the parts of an existing concave one (e.g. ushape-n8) whose inner
volume equals that device's usable inner volume (same height, same footprint aspect).
"""
import argparse
import json
import random
import sys

WALL = 2.0
SCREW_R = 1.5
BITE = 6.0


def box(lo, hi):
    return {"min": [round(v, 3) for v in lo], "max": [round(v, 3) for v in hi]}


def module(cid, sx, sy, sz):
    inset = 3.0
    pts = [(inset, inset), (sx - inset, sy - inset)]
    return {"id": cid, "boxes": [box([-sx / 2, -sy / 2, 0], [sx / 2, sy / 2, sz])],
            "fasteners": [{"head": [round(x - sx / 2, 3), round(y - sy / 2, 3), sz], "dir": [0, 0, -1],
                           "length": round(sz + BITE, 3), "radius": SCREW_R} for x, y in pts],
            "mount": True, "rotations": "z4"}


def parts(n, seed):
    rng = random.Random(seed)
    comps, vol = [], 0.0
    for i in range(n):
        sx, sy, sz = (rng.uniform(12, 60) for _ in range(3))
        sz = min(sz, 35.0)
        vol += sx * sy * sz
        comps.append(module(f"part{i:02d}", sx, sy, sz))
    return comps, vol


def keepout_box(shape, hx, hy, sz):
    """The keep-out K of a box with half sides hx, hy and height sz, as (lo, hi)."""
    if shape == "L":
        return [0.2 * hx, 0.1 * hy, -10.0], [hx + 10, hy + 10, sz + 10]
    return [-0.3 * hx, 0.1 * hy, -10.0], [0.3 * hx, hy + 10, sz + 10]


def usable(shape, hx, hy, sz):
    """Inner volume less the keep-out wall's share of it (K grown by the wall thickness)."""
    ix, iy, iz = 2 * hx - 2 * WALL, 2 * hy - 2 * WALL, sz - 2 * WALL
    inner = ix * iy * iz
    if shape == "convex":
        return inner
    lo, hi = keepout_box(shape, hx, hy, sz)
    share = 1.0
    for a, (l, h) in enumerate(zip(lo, hi)):
        il, ih = (-hx + WALL, -hy + WALL, WALL)[a], (hx - WALL, hy - WALL, sz - WALL)[a]
        share *= max(0.0, min(ih, h + WALL) - max(il, l - WALL))
    return inner - share


def scene(shape, n, fill, seed):
    comps, vol = parts(n, seed)
    side = (vol / fill) ** (1 / 3)
    ix, iy, iz = side * 1.25, side * 1.0, side * 0.8
    scale = (vol / fill / (ix * iy * iz)) ** (1 / 3)
    hx, hy, sz = (ix * scale) / 2 + WALL, (iy * scale) / 2 + WALL, iz * scale + 2 * WALL
    if shape != "convex":  # grow the footprint (not the height) until the usable fill matches
        lo, hi = 1.0, 3.0
        for _ in range(60):
            k = 0.5 * (lo + hi)
            if vol / usable(shape, hx * k, hy * k, sz) > fill:
                lo = k
            else:
                hi = k
        hx, hy = hx * hi, hy * hi
    enc = {"hull": [[x, y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (0, sz)],
           "wall_thickness": WALL, "lids": [[0, 0, 1]]}
    if shape != "convex":
        lo, hi = keepout_box(shape, hx, hy, sz)
        enc["keepouts"] = [{"hull": [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                                     for z in (lo[2], hi[2])]}]
    name = f"{shape.lower()}shape-n{n}-f{int(round(fill * 100))}-s{seed}" if shape != "convex" else \
        f"convex-n{n}-f{int(round(fill * 100))}-s{seed}"
    return {"format": "device/1", "name": name, "enclosure": enc, "margin": 1.0, "components": comps}


def twin(path):
    """The convex twin of a box device with axis-aligned box keep-outs (as gen_shapes and ushape-n8)."""
    dev = json.load(open(path))
    enc = dev["enclosure"]
    xs, ys, zs = zip(*enc["hull"])
    hx, hy, sz = (max(xs) - min(xs)) / 2, (max(ys) - min(ys)) / 2, max(zs) - min(zs)
    t = enc["wall_thickness"]
    inner = (2 * hx - 2 * t) * (2 * hy - 2 * t) * (sz - 2 * t)
    for k in enc.get("keepouts", []):
        kx, ky, kz = zip(*k["hull"])
        share = 1.0
        for lo, hi, il, ih in ((min(kx), max(kx), min(xs) + t, max(xs) - t), (min(ky), max(ky), min(ys) + t, max(ys) - t),
                               (min(kz), max(kz), min(zs) + t, max(zs) - t)):
            share *= max(0.0, min(ih, hi + t) - max(il, lo - t))
        inner -= share
    k = ((inner / (sz - 2 * t)) / ((2 * hx - 2 * t) * (2 * hy - 2 * t))) ** 0.5
    ix, iy = (2 * hx - 2 * t) * k, (2 * hy - 2 * t) * k
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    hx, hy = ix / 2 + t, iy / 2 + t
    out = dict(dev, name=dev.get("name", "device") + "-convex-twin")
    out["enclosure"] = {"hull": [[cx + x, cy + y, z] for x in (-hx, hx) for y in (-hy, hy) for z in (min(zs), max(zs))],
                        "wall_thickness": t, "lids": enc.get("lids", [])}
    return out


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "twin":
        json.dump(twin(sys.argv[2]), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("shape", choices=["convex", "L", "U"])
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--fill", type=float, default=0.2)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    json.dump(scene(a.shape, a.n, a.fill, a.seed), sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
