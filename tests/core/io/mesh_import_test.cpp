// The mesh importer on the files of tests/core/io/meshes/ (written by make_meshes.py there).
#include "core/io/mesh_import.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "test_common.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <unistd.h>

using namespace mw;

namespace {

std::string mesh(const std::string& name) { return test::sourcePath("tests/core/io/meshes/" + name); }

std::string tempFile(const std::string& name, const std::string& bytes) {
  char tmpl[] = "/tmp/mw_mesh_import_XXXXXX";
  char* d = ::mkdtemp(tmpl);
  REQUIRE(d != nullptr);
  const std::string path = std::string(d) + "/" + name;
  REQUIRE(writeFileAtomic(path, bytes).isOk());
  return path;
}

void requireNear(const Vec3& a, const Vec3& b, double tol = 1e-6) {
  INFO("got (" << a.x() << ", " << a.y() << ", " << a.z() << "), want (" << b.x() << ", " << b.y() << ", "
               << b.z() << ")");
  REQUIRE((a - b).cwiseAbs().maxCoeff() <= tol);
}

// An imported enclosure: bounds, hull vertex and face counts, the one lid pointing up.
void requireEnclosure(const std::string& path, const Vec3& lo, const Vec3& hi, size_t vertices, size_t faces,
                      const MeshImportOptions& opt = {}, double tol = 1e-6) {
  INFO(path);
  auto enc = enclosureFromMesh(path, opt);
  INFO(enc.message());
  REQUIRE(enc.isOk());
  requireNear(enc->bounds().lo, lo, tol);
  requireNear(enc->bounds().hi, hi, tol);
  REQUIRE(enc->hullPoints().size() == vertices);
  REQUIRE(enc->faces().size() == faces);
  REQUIRE(enc->wallThickness() == opt.wallThickness);
  REQUIRE(enc->lidNormals().size() == 1);
  requireNear(enc->lidNormals()[0], Vec3(0, 0, 1), 1e-9);
  REQUIRE(enc->lidFaces().size() == 1);
  REQUIRE(enc->innerVolume() > 0);
}

// One line, bad input, naming the file, containing `mention`.
void requireBad(const Status& s, const std::string& path, const std::string& mention) {
  INFO(path);
  REQUIRE(!s.isOk());
  INFO(s.message());
  REQUIRE(s.kind() == ErrorKind::BadInput);
  REQUIRE(s.message().find('\n') == std::string::npos);
  REQUIRE_THAT(s.message(), Catch::StartsWith("'" + path + "': "));
  REQUIRE_THAT(s.message(), Catch::Contains(mention));
}
void requireBadFile(const std::string& name, const std::string& mention, const MeshImportOptions& opt = {}) {
  const std::string path = mesh(name);
  REQUIRE(test::exists(path));
  requireBad(enclosureFromMesh(path, opt).status(), path, mention);
}

} // namespace

TEST_CASE("a binary STL box (its header says solid) gives the box", "[mesh_import]") {
  requireEnclosure(mesh("box.stl"), Vec3(0, 0, 0), Vec3(80, 60, 40), 8, 6);
  auto pts = readMeshPoints(mesh("box.stl"));
  REQUIRE(pts.isOk());
  REQUIRE(pts->size() == 8); // 36 triangle corners, 8 distinct
}

TEST_CASE("an ASCII STL trapezoid prism", "[mesh_import]") {
  requireEnclosure(mesh("trapezoid.stl"), Vec3(0, 0, 0), Vec3(100, 50, 30), 8, 6);
}

TEST_CASE("a glTF is metres, y up, placed by its nodes", "[mesh_import]") {
  // Box 125 x 46.875 (up) x 62.5 mm, turned 90 degrees about up and moved by (250, 0, -125) mm
  // (glTF frame); in the device frame (x, -z, y):
  requireEnclosure(mesh("box.gltf"), Vec3(218.75, 62.5, 0), Vec3(281.25, 187.5, 46.875), 8, 6);
  MeshImportOptions raw;
  raw.applyNodeTransforms = false;
  requireEnclosure(mesh("box.gltf"), Vec3(-62.5, -31.25, 0), Vec3(62.5, 31.25, 46.875), 8, 6, raw);
}

TEST_CASE("a glb octagonal prism with interleaved positions and a node matrix", "[mesh_import]") {
  requireEnclosure(mesh("octagon.glb"), Vec3(62.5, -62.5, 0), Vec3(187.5, 62.5, 31.25), 16, 10);
}

TEST_CASE("OBJ, OFF and PLY (ASCII and binary) through OpenMesh's readers", "[mesh_import]") {
  // OBJ: quads, "i//n" and negative corners, normals, texture coordinates, a missing material file.
  requireEnclosure(mesh("box.obj"), Vec3(0, 0, 0), Vec3(80, 60, 40), 8, 6);
  // OFF with a comment line (OpenMesh's own reader would loop on it).
  requireEnclosure(mesh("trapezoid.off"), Vec3(0, 0, 0), Vec3(100, 50, 30), 8, 6);
  // PLY: 8-gon faces (ASCII); an extra vertex property (binary little-endian).
  requireEnclosure(mesh("octagon.ply"), Vec3(-62.5, -62.5, 0), Vec3(62.5, 62.5, 31.25), 16, 10);
  requireEnclosure(mesh("box-binary.ply"), Vec3(0, 0, 0), Vec3(80, 60, 40), 8, 6);
  // Same points as the STL box, whatever the format.
  auto stl = readMeshPoints(mesh("box.stl"));
  REQUIRE(stl.isOk());
  for (const char* name : {"box.obj", "box-binary.ply"}) {
    INFO(name);
    auto other = readMeshPoints(mesh(name));
    REQUIRE(other.isOk());
    REQUIRE(other.value() == stl.value());
  }
  // The format is the extension's, else the first bytes': a PLY or OFF named .mesh is read as one.
  std::string text;
  REQUIRE(readFile(mesh("octagon.ply")).isOk());
  text = readFile(mesh("octagon.ply")).value();
  requireEnclosure(tempFile("octagon.mesh", text), Vec3(-62.5, -62.5, 0), Vec3(62.5, 62.5, 31.25), 16, 10);
  text = readFile(mesh("trapezoid.off")).value();
  requireEnclosure(tempFile("trapezoid.mesh", text), Vec3(0, 0, 0), Vec3(100, 50, 30), 8, 6);
}

TEST_CASE("open and non-manifold meshes import (only the hull counts)", "[mesh_import]") {
  requireEnclosure(mesh("non-manifold.stl"), Vec3(0, 0, 0), Vec3(80, 60, 40), 8, 6);
}

TEST_CASE("faces planar only to float precision stay one face each", "[mesh_import]") {
  // The 80 x 60 x 40 box turned about z then x: 6 faces (not 12 slivers), the lid the turned top.
  auto enc = enclosureFromMesh(mesh("rotated-box.stl"));
  INFO(enc.message());
  REQUIRE(enc.isOk());
  REQUIRE(enc->hullPoints().size() == 8);
  REQUIRE(enc->faces().size() == 6);
  requireNear(enc->lidNormals()[0], Vec3(0, -std::sin(0.17), std::cos(0.17)), 1e-6);
  REQUIRE(enc->lidFaces().size() == 1);
  REQUIRE(enc->innerVolume() == Approx(76.0 * 56 * 36).epsilon(1e-6));
}

TEST_CASE("a curved mesh: a UV sphere", "[mesh_import]") {
  auto enc = enclosureFromMesh(mesh("uv-sphere.stl"));
  INFO(enc.message());
  REQUIRE(enc.isOk());
  REQUIRE(enc->hullPoints().size() == 24 * 11 + 2);
  requireNear(enc->bounds().lo, Vec3(-50, -50, -50), 1e-4); // 24 segments: points at 0, 90, 180, 270 degrees
  requireNear(enc->bounds().hi, Vec3(50, 50, 50), 1e-4);
  REQUIRE(enc->lidNormals()[0].z() > 0.98);
  REQUIRE(enc->walls().size() + enc->lidFaces().size() ==
          enc->faces().size()); // every solid face has its wall
}

namespace {
// A binary STL of a UV sphere of radius 50 (seg x rings), float coordinates.
std::string sphereStl(int seg, int rings) {
  auto at = [&](int i, int j) {
    const double th = kPi * j / rings, ph = 2 * kPi * i / seg;
    return Vec3(50 * std::sin(th) * std::cos(ph), 50 * std::sin(th) * std::sin(ph), 50 * std::cos(th));
  };
  std::vector<std::array<Vec3, 3>> tris;
  for (int i = 0; i < seg; ++i)
    for (int j = 0; j < rings; ++j) {
      if (j > 0) tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      if (j < rings - 1) tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  std::string stl(80, ' ');
  auto put = [&](const void* p, size_t n) { stl.append(static_cast<const char*>(p), n); };
  const std::uint32_t n = std::uint32_t(tris.size());
  put(&n, 4);
  for (const auto& t : tris) {
    const float zero[3] = {0, 0, 0};
    put(zero, 12);
    for (const Vec3& v : t) {
      const float f[3] = {float(v.x()), float(v.y()), float(v.z())};
      put(f, 12);
    }
    const std::uint16_t attr = 0;
    put(&attr, 2);
  }
  return stl;
}
} // namespace

TEST_CASE("a dense sphere is simplified to the hull budget and imported, not refused",
          "[mesh_import][slow]") {
  // 120 x 60: 7082 hull vertices, more than the default budget of 2000.
  const std::string path = tempFile("uv-sphere-120x60.stl", sphereStl(120, 60));
  MeshImportReport rep;
  auto enc = enclosureFromMesh(path, {}, &rep);
  INFO(enc.message());
  REQUIRE(enc.isOk());
  CHECK(rep.meshPoints >= rep.hullVertices); // float poles: near-copies inside the hull
  CHECK(rep.hullVertices == 120 * 59 + 2);
  REQUIRE(rep.simplified());
  CHECK(rep.keptHullVertices <= 2000);
  CHECK(rep.keptHullVertices >= 1900); // the budget is used, not wasted
  CHECK(enc->hull().vertices.size() == rep.keptHullVertices);
  // Kept vertices are original ones: the hull shrinks, a little (a sphere of radius 50: 523599 mm^3).
  CHECK(rep.keptVolume < rep.hullVolume);
  CHECK(rep.volumeLoss() > 0);
  CHECK(rep.volumeLoss() < 0.01);
  CHECK(rep.hullVolume == Approx(4.0 / 3 * kPi * 125000).epsilon(0.01));
  CHECK(enc->innerVolume() > 0);
  // Without a budget the full hull is used.
  MeshImportOptions all;
  all.maxHullVertices = 0;
  MeshImportReport full;
  auto whole = enclosureFromMesh(path, all, &full);
  REQUIRE(whole.isOk());
  CHECK(!full.simplified());
  CHECK(whole->hull().vertices.size() == 120 * 59 + 2);
  // A tight budget (50 vertices) loses several percent: refused at the default 5%? It says which.
  MeshImportOptions tight;
  tight.maxHullVertices = 50;
  tight.maxVolumeLoss = 1;
  MeshImportReport coarse;
  auto small = enclosureFromMesh(path, tight, &coarse);
  REQUIRE(small.isOk());
  CHECK(coarse.keptHullVertices <= 50);
  CHECK(coarse.volumeLoss() > rep.volumeLoss());
}

TEST_CASE("a dense UV sphere imports with its inner volume", "[mesh_import]") {
  // 40 x 25 segments, radius 50, as float STL: the hull's faces at tiny angles gave near-duplicate
  // inner planes (a wrong inner volume here, a refusal at 80 x 50).
  const int seg = 40, rings = 25;
  auto at = [&](int i, int j) {
    const double th = kPi * j / rings, ph = 2 * kPi * i / seg;
    return Vec3(50 * std::sin(th) * std::cos(ph), 50 * std::sin(th) * std::sin(ph), 50 * std::cos(th));
  };
  const std::string stl = sphereStl(seg, rings);
  auto enc = enclosureFromMesh(tempFile("uv-sphere-40x25.stl", stl));
  INFO(enc.message());
  REQUIRE(enc.isOk());
  REQUIRE(enc->hull().vertices.size() == size_t(seg * (rings - 1) + 2));
  requireNear(enc->bounds().lo, Vec3(-50, -50, -50), 0.2); // 25 rings: no ring at the equator
  requireNear(enc->bounds().hi, Vec3(50, 50, 50), 0.2);
  REQUIRE(enc->bounds().size().z() == Approx(100).epsilon(1e-6)); // pole to pole
  // The exact sphere's planes moved in by the wall (2 mm), to float precision.
  std::vector<Vec3> pts;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < seg; ++i) pts.push_back(at(i, j));
  auto exact = convexHull(pts);
  REQUIRE(exact);
  std::vector<double> in = exact->planeOffsets;
  for (double& o : in) o -= 2;
  auto ref = intersectHalfspaces(exact->planeNormals, in);
  REQUIRE(ref);
  REQUIRE(enc->innerVolume() == Approx(ref->volume).epsilon(1e-6));
  REQUIRE(enc->innerVolume() < enc->hull().volume);
}

TEST_CASE("scale and wall options", "[mesh_import]") {
  MeshImportOptions half;
  half.scale = 0.5;
  half.wallThickness = 1.5;
  requireEnclosure(mesh("box.stl"), Vec3(0, 0, 0), Vec3(40, 30, 20), 8, 6, half);
  MeshImportOptions metres;
  metres.scale = 1000;
  requireEnclosure(mesh("metres.stl"), Vec3(0, 0, 0), Vec3(80, 60, 40), 8, 6, metres, 1e-4);
  MeshImportOptions gltfMm;
  gltfMm.scale = 1;
  requireBadFile("box.gltf", "the enclosure is 0.0625 x 0.125 x 0.04688 mm: check the units", gltfMm);
  MeshImportOptions huge;
  huge.scale = 1000;
  requireBadFile("box.stl",
                 "the enclosure is 8e+04 x 6e+04 x 4e+04 mm, larger than 1e+04 mm: check the units", huge);
  MeshImportOptions thick;
  thick.wallThickness = 30;
  requireBadFile("box.stl", "wall_thickness", thick);
  // A budget below the hull's vertex count simplifies it; here that costs too much volume.
  MeshImportOptions few;
  few.maxHullVertices = 12;
  requireEnclosure(mesh("octagon.glb"), Vec3(62.5, -62.5, 0), Vec3(187.5, 62.5, 31.25), 16, 10, {});
  requireBadFile("octagon.glb", "simplifying its convex hull from 16 vertices to 12 loses ", few);
  requireBadFile(
      "octagon.glb",
      "% of its volume, more than 5%: allow more hull vertices (mountwise import --max-hull-vertices N)",
      few);
  few.maxHullVertices = 3;
  requireBadFile("box.stl", "the hull vertex budget must be at least 4 (or 0: no limit), not 3", few);
  few.maxHullVertices = 12;
  few.maxVolumeLoss = 1.5;
  requireBadFile("box.stl", "the largest volume loss must be a fraction in [0, 1], not 1.5", few);
  MeshImportOptions negative;
  negative.scale = -2;
  requireBadFile("box.stl", "the scale must be a number in [1e-9, 1e9] (0: the format's default), not -2",
                 negative);
  negative.scale = 1e300;
  requireBadFile("box.stl", "the scale must be a number in [1e-9, 1e9]", negative);
  negative = {};
  negative.wallThickness = 0;
  requireBadFile("box.stl", "the wall thickness must be a positive number", negative);
}

TEST_CASE("an imported device is written and read back by the device loader", "[mesh_import]") {
  for (const char* name : {"box.stl", "trapezoid.stl", "box.gltf", "octagon.glb"}) {
    INFO(name);
    auto enc = enclosureFromMesh(mesh(name));
    REQUIRE(enc.isOk());
    Device dev;
    dev.name = "imported";
    dev.enclosure = enc.value();
    const std::string path = tempFile("imported.device.json", json::write(deviceToJson(dev)));
    auto back = readDeviceFile(path);
    INFO(back.message());
    REQUIRE(back.isOk());
    REQUIRE(back->components.empty());
    REQUIRE(back->name == "imported");
    REQUIRE(back->enclosure.wallThickness() == 2.0);
    REQUIRE(back->enclosure.hullPoints().size() == enc->hullPoints().size());
    for (size_t i = 0; i < enc->hullPoints().size(); ++i)
      requireNear(back->enclosure.hullPoints()[i], enc->hullPoints()[i], 1e-12);
    REQUIRE(back->enclosure.lidNormals().size() == 1);
    requireNear(back->enclosure.lidNormals()[0], enc->lidNormals()[0], 1e-12);
    REQUIRE(back->enclosure.lidFaces() == enc->lidFaces());
    REQUIRE(back->enclosure.innerVolume() == Approx(enc->innerVolume()));
  }
}

TEST_CASE("bad STL files give one message naming the file and the problem", "[mesh_import]") {
  requireBadFile("empty.stl", "the file is empty (0 bytes)");
  requireBadFile("not-a-mesh.stl", "no triangles found (not an STL or glTF mesh)");
  requireBadFile(
      "count-mismatch.stl",
      "binary STL header says 12 triangles (684 bytes) but the file has 654 bytes (room for 11 triangles)");
  requireBadFile("truncated-ascii.stl",
                 "line 26: vertex 10 (facet 3) has 2 of 3 coordinates (the file ends there: truncated?)");
  requireBadFile("nan.stl", "binary STL triangle 5 vertex 1 is not finite (nan, ");
  requireBadFile("flat.stl",
                 "the mesh is flat or degenerate: convex hull: the points are coplanar (the hull is flat)");
  requireBadFile("degenerate.stl", "all 4 triangles are degenerate (zero area)");
  requireBadFile("metres.stl",
                 "the enclosure is 0.08 x 0.06 x 0.04 mm: is the STL in metres? Scale it by 1000");
}

TEST_CASE("bad OBJ, OFF and PLY files: our checks catch what OpenMesh's readers let through",
          "[mesh_import]") {
  // OpenMesh alone: skips the unreadable vertex and shifts every later index (nan, short), drops the
  // face silently (bad index), allocates 10^9 vertices (huge count), reads garbage past the end.
  requireBadFile("bad-index.obj",
                 "line 20: face corner 99 refers to a vertex that does not exist (8 vertices before");
  requireBadFile("nan.obj", "line 9: vertex 6 is not finite (nan, 0, 40)");
  requireBadFile("short-vertex.obj", "line 10: vertex 7 needs 3 numbers");
  requireBadFile("truncated.off", "the file ends after 8 of its 10 faces (truncated?)");
  requireBadFile("huge-count.off", "the header declares 1000000000 vertices and 10 faces, more than");
  requireBadFile("bad-index.off", "line 16: face 4 corner '66' is not a vertex index (0 to 8 - 1)");
  requireBadFile("truncated.ply",
                 "OpenMesh's PLY reader failed: Unexpected end of file while reading (truncated?)");
  requireBadFile("nan.ply", "vertex 3 is not finite (nan, 60, 0)");
  requireBadFile("no-end-header.ply", "the PLY header has no 'end_header' line (truncated?)");
}

TEST_CASE("bad glTF files give one message naming the file and the problem", "[mesh_import]") {
  requireBadFile("bad-index.gltf",
                 "meshes[0].primitives[0] POSITION accessor 7 does not exist (the file has 2 accessors)");
  requireBadFile("no-position.gltf", "no mesh primitive has a POSITION attribute");
  requireBadFile("no-meshes.gltf", "the glTF has no meshes");
  requireBadFile("sparse.gltf",
                 "accessors[0] (meshes[0].primitives[0] POSITION): sparse accessors are not supported");
  requireBadFile("stride-8.gltf", "bufferViews[0]: byteStride 8 is smaller than one element");
  requireBadFile("short-positions.gltf", "unsigned short positions are not supported (only float)");
  requireBadFile("bad-bufferview.gltf", "bufferView 3 does not exist (the file has 2 bufferViews)");
  requireBadFile("bad-buffer.gltf", "bufferViews[0]: buffer 2 does not exist (the file has 1 buffer)");
  requireBadFile("bad-indices.gltf", "index 99 at element 4 is out of range (POSITION has 8 vertices)");
  requireBadFile("count-overflow.gltf",
                 "1000000 elements (stride 12, offset 0) do not fit in bufferViews[0] (96 bytes)");
  requireBadFile("nan.gltf", "meshes[0].primitives[0] POSITION vertex 5 is not finite (nan, ");
  requireBadFile("bad-node.gltf", "node 4 does not exist (the file has 1 node)");
}

TEST_CASE("more malformed meshes, written on the fly", "[mesh_import]") {
  auto bad = [](const std::string& name, const std::string& bytes, const std::string& mention) {
    const std::string path = tempFile(name, bytes);
    requireBad(enclosureFromMesh(path).status(), path, mention);
  };
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n";
  bad("word.stl", "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 abc\n",
      "line 4: vertex 0 (facet 0) has 2 of 3 coordinates, then 'abc'");
  bad("no-end.stl", "solid x\n" + facet + facet,
      "the ASCII STL ends after facet 1 without 'endsolid' (truncated?)");
  bad("open-facet.stl", "solid x\n" + facet + "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n",
      "the file ends inside facet 1 (begun on line 9): truncated?");
  bad("two-vertices.stl",
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid x\n",
      "line 7: facet 0 has 2 vertices (expected 3)");
  bad("inf.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 inf 0\n",
      "line 4: vertex 0 (facet 0) is not finite (0, inf, 0)");
  std::string zero(84, '\0');
  bad("zero.stl", zero, "no triangles found (the binary STL header says 0 triangles)");
  bad("short.stl", std::string("\x01\x00\x02", 3), "no triangles found (3 bytes of binary data");
  const char glbJunk[] = "glTF\x02\x00\x00\x00junk";
  bad("junk.glb", std::string(glbJunk, sizeof glbJunk - 1), "not a valid glTF binary (.glb): ");
  bad("junk.gltf", "{\"asset\": ", "not a valid glTF file: ");
  bad("cycle.gltf",
      R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"children": [1]}, {"children": [0]}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}]})",
      "nodes[0] appears twice in the scene (the nodes must form a tree)");
  bad("lines.gltf",
      R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],
          "accessors": [{"componentType": 5126, "count": 0, "type": "VEC3"}]})",
      "no triangles found (only points or lines)");
  // File-system errors are readFile's (kind Io): they name the path too.
  Status missing = enclosureFromMesh("/nonexistent/x.stl").status();
  REQUIRE(missing.kind() == ErrorKind::Io);
  REQUIRE_THAT(missing.message(), Catch::StartsWith("cannot open '/nonexistent/x.stl': "));
}

TEST_CASE("isMeshPath knows the extensions in any case", "[mesh_import]") {
  REQUIRE(isMeshPath("a/b.stl"));
  REQUIRE(isMeshPath("B.STL"));
  REQUIRE(isMeshPath("c.glTF"));
  REQUIRE(isMeshPath("d.GLB"));
  REQUIRE(isMeshPath("scan.PLY"));
  REQUIRE(isMeshPath("part.obj"));
  REQUIRE(isMeshPath("shape.Off"));
  REQUIRE(!isMeshPath("e.device.json"));
  REQUIRE(!isMeshPath("stl"));
}
