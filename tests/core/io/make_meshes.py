#!/usr/bin/env python3
"""Writes the mesh files of tests/core/io/mesh_import_test.cpp and the bad-input corpus into
tests/core/io/meshes/ (next to this script), or into the folder given as the one argument
(scripts/fuzz.sh: the importer fuzzer's seed corpus). Standard library only; the output is deterministic,
so running it again gives byte-identical files.

Good meshes (millimetres, z up unless said otherwise):
  box.stl            binary, 80 x 60 x 40 box; the header begins with "solid" (still binary)
  trapezoid.stl      ASCII trapezoid prism: x-z section (0,0) (100,0) (80,30) (20,30), y in [0, 50]
  box.gltf           embedded data: URI buffer, metres, y up, indexed; placed by two nodes
  octagon.glb        octagonal prism, metres, y up, interleaved positions (byteStride 16), node matrix
  non-manifold.stl   the 80 x 60 x 40 box without its top + a dangling triangle (imports fine)
  rotated-box.stl    the box turned 0.3 rad about z, then 0.17 rad about x, moved by (100, 20, 5):
                     its faces are planar only to float precision
  uv-sphere.stl      a UV sphere of radius 50, 24 segments x 12 rings (266 vertices)
  box.obj            the 80 x 60 x 40 box as OBJ: quads, "i//n" and negative corners, normals,
                     texture coordinates, groups and comments
  trapezoid.off      the trapezoid prism as ASCII OFF (quads and triangles)
  octagon.ply        an octagonal prism (radius 62.5, height 31.25), ASCII PLY, 8-gons top and bottom
  box-binary.ply     the box as binary little-endian PLY, with an extra vertex property
Bad ones: see the "bad input" section of main() and tests/bad_input/cases.txt.
"""
import base64
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "meshes")


def write(name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normal(t):
    n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
    length = math.sqrt(sum(c * c for c in n))
    return [c / length for c in n] if length > 0 else [0.0, 0.0, 0.0]


def box_triangles(x0, y0, z0, x1, y1, z1, skip_top=False):
    """12 outward triangles of an axis-aligned box (10 without the top face)."""
    v = [[x, y, z] for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    # corner index = x + 2y + 4z
    quads = [
        (0, 2, 3, 1),  # bottom, -z
        (4, 5, 7, 6),  # top, +z
        (0, 1, 5, 4),  # front, -y
        (2, 6, 7, 3),  # back, +y
        (0, 4, 6, 2),  # left, -x
        (1, 3, 7, 5),  # right, +x
    ]
    tris = []
    for k, (a, b, c, d) in enumerate(quads):
        if skip_top and k == 1:
            continue
        tris.append([v[a], v[b], v[c]])
        tris.append([v[a], v[c], v[d]])
    return tris


def binary_stl(tris, header=b"binary STL written by make_meshes.py", count=None, cut=0):
    out = bytearray(header[:80].ljust(80, b" "))
    out += struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        out += struct.pack("<3f", *normal(t))
        for p in t:
            out += struct.pack("<3f", *p)
        out += struct.pack("<H", 0)
    return bytes(out[: len(out) - cut] if cut else out)


def ascii_stl(tris, name):
    lines = ["solid " + name]
    for t in tris:
        lines.append("  facet normal %g %g %g" % tuple(normal(t)))
        lines.append("    outer loop")
        for p in t:
            lines.append("      vertex %g %g %g" % tuple(p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid " + name)
    return "\n".join(lines) + "\n"


def prism_triangles(section, y0, y1):
    """A prism over a convex polygon `section` in the x-z plane, extruded along y."""
    n = len(section)
    front = [[x, y0, z] for x, z in section]
    back = [[x, y1, z] for x, z in section]
    tris = []
    for i in range(1, n - 1):
        tris.append([front[0], front[i], front[i + 1]])
        tris.append([back[0], back[i + 1], back[i]])
    for i in range(n):
        j = (i + 1) % n
        tris.append([front[i], back[i], back[j]])
        tris.append([front[i], back[j], front[j]])
    return tris


# ---- glTF ----------------------------------------------------------------------------------------

def gltf_box_parts():
    """The indexed box of box.gltf: 8 float positions and 36 unsigned-short indices, metres, y up."""
    hx, hy, hz = 0.0625, 0.046875, 0.03125  # x in [-hx, hx], y (up) in [0, hy], z in [-hz, hz]
    pos = [[x, y, z] for z in (-hz, hz) for y in (0.0, hy) for x in (-hx, hx)]
    # Same corner numbering as box_triangles (x + 2y + 4z); winding is irrelevant for a hull.
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    idx = []
    for a, b, c, d in quads:
        idx += [a, b, c, a, c, d]
    return pos, idx


def gltf_document(pos, idx, buffers_uri=True, extra=None):
    """A one-mesh glTF dict and its buffer bytes (positions, then indices)."""
    pbytes = b"".join(struct.pack("<3f", *p) for p in pos)
    ibytes = b"".join(struct.pack("<H", i) for i in idx) if idx is not None else b""
    data = pbytes + ibytes
    data += b"\0" * (-len(data) % 4)
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    prim = {"attributes": {"POSITION": 0}}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3", "min": lo, "max": hi}]
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(pbytes), "target": 34962}]
    if idx is not None:
        prim["indices"] = 1
        accessors.append({"bufferView": 1, "componentType": 5123, "count": len(idx), "type": "SCALAR"})
        views.append({"buffer": 0, "byteOffset": len(pbytes), "byteLength": len(ibytes), "target": 34963})
    buf = {"byteLength": len(data)}
    if buffers_uri:
        buf["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    doc = {
        "asset": {"version": "2.0", "generator": "tests/core/io/make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [prim]}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [buf],
    }
    if extra:
        extra(doc)
    return doc, data


def gltf_text(doc):
    return json.dumps(doc, indent=1, sort_keys=True) + "\n"


def glb(doc, data):
    js = json.dumps(doc, sort_keys=True).encode()
    js += b" " * (-len(js) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(data), 0x004E4942) + data
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def box_gltf():
    pos, idx = gltf_box_parts()

    def nodes(doc):
        # Node 0 moves by (0.25, 0, -0.125); its child node 1 turns the box 90 degrees about y (up).
        s = math.sqrt(0.5)
        doc["nodes"] = [{"translation": [0.25, 0.0, -0.125], "children": [1]}, {"mesh": 0, "rotation": [0.0, s, 0.0, s]}]

    return gltf_text(gltf_document(pos, idx, extra=nodes)[0])


def octagon_glb():
    r, h = 0.0625, 0.03125
    ring = [(r * math.cos(k * math.pi / 4), r * math.sin(k * math.pi / 4)) for k in range(8)]
    ring = [(round(x, 12), round(z, 12)) for x, z in ring]  # exact 0 and +-r at the axes
    # In glTF y is up: the prism axis is y, the octagon lies in x-z.
    tris = []
    bottom = [[x, 0.0, z] for x, z in ring]
    top = [[x, h, z] for x, z in ring]
    for i in range(1, 7):
        tris.append([bottom[0], bottom[i + 1], bottom[i]])
        tris.append([top[0], top[i], top[i + 1]])
    for i in range(8):
        j = (i + 1) % 8
        tris.append([bottom[i], bottom[j], top[j]])
        tris.append([bottom[i], top[j], top[i]])
    pos = [p for t in tris for p in t]  # not indexed: every 3 positions are a triangle
    # Interleaved: each position followed by 4 bytes of padding (byteStride 16).
    data = b"".join(struct.pack("<3fI", p[0], p[1], p[2], 0xDEADBEEF) for p in pos)
    doc = {
        "asset": {"version": "2.0", "generator": "tests/core/io/make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        # Column-major matrix: a translation by (0.125, 0, 0).
        "nodes": [{"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.125, 0, 0, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3",
                       "min": [-r, 0.0, -r], "max": [r, h, r]}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(data), "byteStride": 16, "target": 34962}],
        "buffers": [{"byteLength": len(data)}],
    }
    return glb(doc, data)


def bad_gltf(change):
    pos, idx = gltf_box_parts()
    doc, _ = gltf_document(pos, idx, extra=change)
    return gltf_text(doc)


def set_path(path, value):
    def change(doc):
        d = doc
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    return change


def no_meshes(doc):
    for k in ("meshes", "accessors", "bufferViews", "buffers", "nodes", "scenes", "scene"):
        del doc[k]


def sparse(doc):
    doc["accessors"][0]["sparse"] = {
        "count": 1,
        "indices": {"bufferView": 1, "componentType": 5123},
        "values": {"bufferView": 0},
    }


def bad_indices_gltf():
    pos, idx = gltf_box_parts()
    idx[4] = 99  # there are 8 positions
    return gltf_text(gltf_document(pos, idx)[0])


def nan_gltf():
    pos, idx = gltf_box_parts()
    pos[5] = [float("nan"), pos[5][1], pos[5][2]]
    doc, _ = gltf_document(pos, idx)
    doc["accessors"][0]["min"] = [-1, -1, -1]  # json.dumps would write NaN here
    doc["accessors"][0]["max"] = [1, 1, 1]
    return gltf_text(doc)


def uv_sphere(r, segments, rings):
    def at(i, j):
        th, ph = math.pi * j / rings, 2 * math.pi * i / segments
        return [r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th)]
    tris = []
    for i in range(segments):
        for j in range(rings):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            tris += [[a, b, c], [a, c, d]]  # at the poles one of the two is degenerate (skipped)
    return tris


# ---- OBJ, OFF, PLY --------------------------------------------------------------------------------

BOX_CORNERS = [[x, y, z] for z in (0, 40) for y in (0, 60) for x in (0, 80)]  # corner index = x + 2y + 4z
BOX_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def box_obj(vertex_line=None, face_line=None):
    """The box as OBJ; vertex_line/face_line = (index, text) replace one 'v' or 'f' line."""
    lines = ["# the 80 x 60 x 40 mm box (make_meshes.py)", "mtllib none.mtl", "o box"]
    for i, p in enumerate(BOX_CORNERS):
        text = "v %g %g %g" % tuple(p)
        lines.append(vertex_line[1] if vertex_line and vertex_line[0] == i else text)
    lines += ["vt 0 0", "vn 0 0 -1", "vn 0 0 1", "g sides", "usemtl grey"]
    for k, q in enumerate(BOX_QUADS):
        if k == 0:
            text = "f " + " ".join("%d//1" % (i + 1) for i in q)
        elif k == 1:
            text = "f " + " ".join(str(i - 8) for i in q)  # negative: counted back from the last vertex
        else:
            text = "f " + " ".join(str(i + 1) for i in q) + "  # side"
        lines.append(face_line[1] if face_line and face_line[0] == k else text)
    return "\n".join(lines) + "\n"


def trapezoid_off(counts=None, cut_lines=0, face_line=None):
    section = [(0, 0), (100, 0), (80, 30), (20, 30)]
    pts = [[x, y, z] for y in (0, 50) for x, z in section]  # 0..3 front (y 0), 4..7 back
    faces = [(0, 1, 2, 3), (4, 7, 6, 5)] + [(i, 4 + i, 4 + (i + 1) % 4) for i in range(4)] + \
            [(i, 4 + (i + 1) % 4, (i + 1) % 4) for i in range(4)]
    lines = ["OFF", "# the trapezoid prism of trapezoid.stl", counts or "%d %d 0" % (len(pts), len(faces))]
    lines += ["%g %g %g" % tuple(p) for p in pts]
    for k, f in enumerate(faces):
        text = "%d %s" % (len(f), " ".join(str(i) for i in f))
        lines.append(face_line[1] if face_line and face_line[0] == k else text)
    if cut_lines:
        lines = lines[:-cut_lines]
    return "\n".join(lines) + "\n"


def octagon_ply():
    r, h = 62.5, 31.25
    ring = [(round(r * math.cos(k * math.pi / 4), 9), round(r * math.sin(k * math.pi / 4), 9)) for k in range(8)]
    pts = [[x, y, z] for z in (0, h) for x, y in ring]
    faces = [list(range(7, -1, -1)), list(range(8, 16))] + [[i, (i + 1) % 8, 8 + (i + 1) % 8, 8 + i] for i in range(8)]
    head = ["ply", "format ascii 1.0", "comment octagonal prism (make_meshes.py)", "element vertex %d" % len(pts),
            "property float x", "property float y", "property float z", "element face %d" % len(faces),
            "property list uchar int vertex_indices", "end_header"]
    body = ["%g %g %g" % tuple(p) for p in pts] + ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    return "\n".join(head + body) + "\n"


def box_binary_ply(nan_vertex=None, cut=0, header_extra=None):
    head = ["ply", "format binary_little_endian 1.0", "element vertex 8", "property float x", "property float y",
            "property float z", "property uchar quality", "element face 6",
            "property list uchar int vertex_indices", "end_header"]
    if header_extra:
        head = header_extra(head)
    body = b""
    for i, p in enumerate(BOX_CORNERS):
        q = [float("nan"), p[1], p[2]] if i == nan_vertex else p
        body += struct.pack("<3fB", *q, 7)
    for q in BOX_QUADS:
        body += struct.pack("<B4i", 4, *q)
    data = ("\n".join(head) + "\n").encode() + body
    return data[: len(data) - cut] if cut else data


def main():
    os.makedirs(OUT, exist_ok=True)
    box = box_triangles(0, 0, 0, 80, 60, 40)
    write("box.stl", binary_stl(box, header=b"solid box 80 x 60 x 40 mm (a binary STL whose header says solid)"))
    trapezoid = prism_triangles([(0, 0), (100, 0), (80, 30), (20, 30)], 0, 50)
    write("trapezoid.stl", ascii_stl(trapezoid, "trapezoid"))
    write("box.gltf", box_gltf())
    write("octagon.glb", octagon_glb())
    open_box = box_triangles(0, 0, 0, 80, 60, 40, skip_top=True)
    dangling = [[0, 0, 0], [80, 0, 0], [40, 30, 20]]  # a third face on the bottom front edge
    write("non-manifold.stl", binary_stl(open_box + [dangling, open_box[0]]))  # + a repeated triangle

    def turn(p, az=0.3, ax=0.17):
        x, y, z = p
        x, y = x * math.cos(az) - y * math.sin(az), x * math.sin(az) + y * math.cos(az)
        y, z = y * math.cos(ax) - z * math.sin(ax), y * math.sin(ax) + z * math.cos(ax)
        return [x + 100, y + 20, z + 5]
    write("rotated-box.stl", binary_stl([[turn(p) for p in t] for t in box]))
    write("uv-sphere.stl", binary_stl(uv_sphere(50, 24, 12)))

    # ---- bad input ----
    write("empty.stl", b"")
    write("count-mismatch.stl",
          binary_stl(box, header=b"solid box, cut short (binary)", cut=30))  # 12 in the header, 654 bytes
    text = ascii_stl(trapezoid, "trapezoid").split("\n")
    # Facet 3 (0-based) begins on line 2 + 7*3 = 23; its second vertex (vertex 10) is line 26.
    cut = text[:25] + [" ".join(text[25].split()[:3])]
    write("truncated-ascii.stl", "\n".join(cut))
    nan_box = [list(map(list, t)) for t in box]
    nan_box[5][1][0] = float("nan")
    write("nan.stl", binary_stl(nan_box))
    flat = []
    for i in range(3):
        for j in range(2):
            x, y = 20 * i, 20 * j
            flat.append([[x, y, 5], [x + 20, y, 5], [x + 20, y + 20, 5]])
            flat.append([[x, y, 5], [x + 20, y + 20, 5], [x, y + 20, 5]])
    write("flat.stl", binary_stl(flat))
    write("degenerate.stl", binary_stl([
        [[0, 0, 0], [10, 0, 0], [20, 0, 0]],   # collinear
        [[1, 1, 1], [1, 1, 1], [1, 1, 1]],     # one point
        [[0, 0, 0], [0, 0, 0], [0, 0, 30]],    # two corners coincide
        [[5, 5, 5], [6, 6, 6], [8, 8, 8]],     # collinear, diagonal
    ]))
    write("metres.stl", binary_stl(box_triangles(0, 0, 0, 0.08, 0.06, 0.04)))
    write("not-a-mesh.stl",
          "Lorem ipsum dolor sit amet, consectetur adipiscing elit, sed do eiusmod tempor\n"
          "incididunt ut labore et dolore magna aliqua. Ut enim ad minim veniam, quis nostrud\n"
          "exercitation ullamco laboris nisi ut aliquip ex ea commodo consequat.\n")
    write("bad-index.gltf", bad_gltf(set_path(["meshes", 0, "primitives", 0, "attributes", "POSITION"], 7)))
    write("no-position.gltf", bad_gltf(set_path(["meshes", 0, "primitives", 0, "attributes"], {"NORMAL": 0})))
    write("no-meshes.gltf", bad_gltf(no_meshes))
    write("sparse.gltf", bad_gltf(sparse))
    write("stride-8.gltf", bad_gltf(set_path(["bufferViews", 0, "byteStride"], 8)))
    write("short-positions.gltf", bad_gltf(set_path(["accessors", 0, "componentType"], 5123)))
    write("bad-bufferview.gltf", bad_gltf(set_path(["accessors", 0, "bufferView"], 3)))
    write("bad-buffer.gltf", bad_gltf(set_path(["bufferViews", 0, "buffer"], 2)))
    write("bad-indices.gltf", bad_indices_gltf())
    write("count-overflow.gltf", bad_gltf(set_path(["accessors", 0, "count"], 1000000)))
    write("nan.gltf", nan_gltf())
    write("bad-node.gltf", bad_gltf(set_path(["scenes", 0, "nodes"], [4])))

    # ---- OBJ, OFF, PLY (read by OpenMesh after our checks) ----
    write("box.obj", box_obj())
    write("trapezoid.off", trapezoid_off())
    write("octagon.ply", octagon_ply())
    write("box-binary.ply", box_binary_ply())
    write("bad-index.obj", box_obj(face_line=(3, "f 2 3 99 7")))
    write("nan.obj", box_obj(vertex_line=(5, "v nan 0 40")))
    write("short-vertex.obj", box_obj(vertex_line=(6, "v 0 60")))
    write("truncated.off", trapezoid_off(cut_lines=2))  # ends after 8 of its 10 faces
    write("huge-count.off", trapezoid_off(counts="1000000000 10 0"))
    write("bad-index.off", trapezoid_off(face_line=(4, "3 2 66 3")))
    write("truncated.ply", box_binary_ply(cut=10))  # room for its counts, then cut inside a face
    write("nan.ply", box_binary_ply(nan_vertex=3))
    write("no-end-header.ply", box_binary_ply(header_extra=lambda h: h[:-1]))


if __name__ == "__main__":
    main()
