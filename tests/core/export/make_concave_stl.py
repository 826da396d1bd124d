#!/usr/bin/env python3
"""Writes the concave test meshes of the concave import (issue 12): closed, outward, binary STL
prisms of an L and a U outline, no third-party data.

  make_concave_stl.py OUTDIR      writes OUTDIR/l-shape.stl, u-shape.stl and comb.stl

l-shape: 130 x 100 mm outline less the corner x > 60, y > 50; 50 mm tall. Hull minus mesh is one
         triangular prism: 0.5 * 70 * 50 * 50 = 87500 mm^3; the mesh is 475000 mm^3.
u-shape: 150 x 110 mm outline less the slot 50 < x < 100, y > 50; 60 mm tall (a robot body around
         a wheel, like ../shared/devices/ushape-n8). Hull minus mesh is the slot box:
         50 * 60 * 60 = 180000 mm^3; the mesh is 810000 mm^3.
comb:    170 x 80 mm outline with three 30 x 40 mm slots from the top between 20 mm teeth; 30 mm
         tall. Hull minus mesh is three boxes of 36000 mm^3; merged two at a time, a tooth
         (20 * 40 * 30 = 24000 mm^3) is given away.
"""
import os
import struct
import sys

L_OUTLINE = [(0, 0), (130, 0), (130, 50), (60, 50), (60, 100), (0, 100)]
COMB_OUTLINE = [(0, 0), (170, 0), (170, 80), (150, 80), (150, 40), (120, 40), (120, 80), (100, 80),
                (100, 40), (70, 40), (70, 80), (50, 80), (50, 40), (20, 40), (20, 80), (0, 80)]
U_OUTLINE = [(0, 0), (150, 0), (150, 110), (100, 110), (100, 50), (50, 50), (50, 110), (0, 110)]


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def inside(p, a, b, c):
    return cross(a, b, p) > 0 and cross(b, c, p) > 0 and cross(c, a, p) > 0


def ear_clip(poly):
    """Triangles (index triples, counter-clockwise) of a simple counter-clockwise polygon."""
    idx = list(range(len(poly)))
    tris = []
    while len(idx) > 3:
        for k in range(len(idx)):
            i, j, m = idx[k - 1], idx[k], idx[(k + 1) % len(idx)]
            a, b, c = poly[i], poly[j], poly[m]
            if cross(a, b, c) <= 0:
                continue  # reflex or collinear corner
            if any(inside(poly[q], a, b, c) for q in idx if q not in (i, j, m)):
                continue
            tris.append((i, j, m))
            idx.pop(k)
            break
        else:
            raise ValueError("not a simple counter-clockwise polygon")
    tris.append(tuple(idx))
    return tris


def prism(poly, height):
    """Outward triangles of the outline extruded from z = 0 to z = height."""
    n = len(poly)
    lo = [(x, y, 0.0) for x, y in poly]
    hi = [(x, y, float(height)) for x, y in poly]
    out = []
    for i, j, k in ear_clip(poly):
        out.append((hi[i], hi[j], hi[k]))  # top, normal +z
        out.append((lo[i], lo[k], lo[j]))  # bottom, normal -z
    for i in range(n):
        j = (i + 1) % n
        out.append((lo[i], lo[j], hi[j]))
        out.append((lo[i], hi[j], hi[i]))
    return out


def write_stl(path, tris, name):
    with open(path, "wb") as f:
        f.write(name.encode().ljust(80, b" ")[:80])
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            u = [b[q] - a[q] for q in range(3)]
            v = [c[q] - a[q] for q in range(3)]
            nrm = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            s = sum(x * x for x in nrm) ** 0.5 or 1.0
            f.write(struct.pack("<3f", *(x / s for x in nrm)))
            for p in (a, b, c):
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_concave_stl.py OUTDIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    write_stl(os.path.join(out, "l-shape.stl"), prism(L_OUTLINE, 50), "mountwise test: L-shaped prism")
    write_stl(os.path.join(out, "u-shape.stl"), prism(U_OUTLINE, 60), "mountwise test: U-shaped prism")
    write_stl(os.path.join(out, "comb.stl"), prism(COMB_OUTLINE, 30), "mountwise test: three-slot comb")


if __name__ == "__main__":
    main()
