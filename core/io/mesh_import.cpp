#include "core/io/mesh_import.h"

#include "core/base/format.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/hull_simplification.h"
#include "core/io/file_io.h"
#include "core/io/mesh_triangles.h"
#include "core/io/openmesh_reader.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>

namespace mw {
namespace {

namespace fs = std::filesystem;
using Mat4 = Eigen::Matrix4d;

// glTF is read here (TinyGLTF); the others by OpenMesh (core/io/openmesh_reader.h).
enum class MeshFormat { Stl, Obj, Off, Ply, Gltf };

std::string idx(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }
// Path-less messages: readMeshPoints prefixes "'path': " once.
Status bad(const std::string& msg) { return Status::badInput(msg); }

std::string lowerExtension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
float leFloat(const unsigned char* p) {
  const uint32_t u = le32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// ---- glTF --------------------------------------------------------------------------------------

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
  return true; // images are not needed for a hull
}

std::string oneLine(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

std::string componentName(int t) {
  switch (t) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
    return "byte";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return "unsigned byte";
  case TINYGLTF_COMPONENT_TYPE_SHORT:
    return "short";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
    return "unsigned short";
  case TINYGLTF_COMPONENT_TYPE_INT:
    return "int";
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    return "unsigned int";
  case TINYGLTF_COMPONENT_TYPE_FLOAT:
    return "float";
  case TINYGLTF_COMPONENT_TYPE_DOUBLE:
    return "double";
  default:
    return "component type " + std::to_string(t);
  }
}

std::string typeName(int t) {
  switch (t) {
  case TINYGLTF_TYPE_SCALAR:
    return "SCALAR";
  case TINYGLTF_TYPE_VEC2:
    return "VEC2";
  case TINYGLTF_TYPE_VEC3:
    return "VEC3";
  case TINYGLTF_TYPE_VEC4:
    return "VEC4";
  case TINYGLTF_TYPE_MAT2:
    return "MAT2";
  case TINYGLTF_TYPE_MAT3:
    return "MAT3";
  case TINYGLTF_TYPE_MAT4:
    return "MAT4";
  default:
    return "type " + std::to_string(t);
  }
}

// An accessor's elements, every index and byte range checked against the file.
struct AccessorData {
  const unsigned char* data = nullptr;
  size_t stride = 0, count = 0, elementSize = 0;
  int componentType = 0;
};

Result<AccessorData> accessorData(const tinygltf::Model& m, int index, const std::string& what,
                                  bool positions) {
  if (index < 0 || size_t(index) >= m.accessors.size())
    return bad(what + " accessor " + std::to_string(index) + " does not exist (the file has " +
               countText(m.accessors.size(), "accessor") + ")");
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  const std::string an = idx("accessors", size_t(index)) + " (" + what + ")";
  if (a.sparse.isSparse) return bad(an + ": sparse accessors are not supported");
  AccessorData d;
  d.componentType = a.componentType;
  if (positions) {
    if (a.type != TINYGLTF_TYPE_VEC3) return bad(an + ": positions must be VEC3, not " + typeName(a.type));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      return bad(an + ": " + componentName(a.componentType) + " positions are not supported (only float)");
    d.elementSize = 12;
  } else {
    if (a.type != TINYGLTF_TYPE_SCALAR) return bad(an + ": indices must be SCALAR, not " + typeName(a.type));
    switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      d.elementSize = 1;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      d.elementSize = 2;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      d.elementSize = 4;
      break;
    default:
      return bad(an + ": " + componentName(a.componentType) + " indices are not valid glTF");
    }
  }
  d.count = a.count;
  d.stride = d.elementSize;
  if (a.count == 0) return d;
  if (a.bufferView < 0) return bad(an + ": has no bufferView (all-zero accessors are not supported)");
  if (size_t(a.bufferView) >= m.bufferViews.size())
    return bad(an + ": bufferView " + std::to_string(a.bufferView) + " does not exist (the file has " +
               countText(m.bufferViews.size(), "bufferView") + ")");
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const std::string vn = idx("bufferViews", size_t(a.bufferView));
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
    return bad(vn + ": buffer " + std::to_string(v.buffer) + " does not exist (the file has " +
               countText(m.buffers.size(), "buffer") + ")");
  const std::vector<unsigned char>& buf = m.buffers[size_t(v.buffer)].data;
  if (v.byteStride != 0 && v.byteStride < d.elementSize)
    return bad(vn + ": byteStride " + std::to_string(v.byteStride) + " is smaller than one element of " + an +
               " (" + std::to_string(d.elementSize) + " bytes)");
  if (v.byteStride) d.stride = v.byteStride;
  if (v.byteOffset > buf.size() || v.byteLength > buf.size() - v.byteOffset)
    return bad(vn + ": bytes " + std::to_string(v.byteOffset) + " to " +
               std::to_string(v.byteOffset + v.byteLength) + " lie outside " +
               idx("buffers", size_t(v.buffer)) + " (" + std::to_string(buf.size()) + " bytes)");
  if (a.byteOffset > v.byteLength || d.elementSize > v.byteLength - a.byteOffset ||
      (a.count - 1) > (v.byteLength - a.byteOffset - d.elementSize) / d.stride)
    return bad(an + ": " + std::to_string(a.count) + " elements (stride " + std::to_string(d.stride) +
               ", offset " + std::to_string(a.byteOffset) + ") do not fit in " + vn + " (" +
               std::to_string(v.byteLength) + " bytes)");
  d.data = buf.data() + v.byteOffset + a.byteOffset;
  return d;
}

// A node's local matrix: `matrix` (column-major) or translation * rotation * scale.
Result<Mat4> localMatrix(const tinygltf::Node& n, size_t i) {
  const std::string nn = idx("nodes", i);
  if (!n.matrix.empty() && n.matrix.size() != 16) return bad(nn + ".matrix: expected 16 numbers");
  if (!n.translation.empty() && n.translation.size() != 3)
    return bad(nn + ".translation: expected 3 numbers");
  if (!n.rotation.empty() && n.rotation.size() != 4) return bad(nn + ".rotation: expected 4 numbers");
  if (!n.scale.empty() && n.scale.size() != 3) return bad(nn + ".scale: expected 3 numbers");
  Mat4 m = Mat4::Identity();
  if (n.matrix.size() == 16) {
    for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = n.matrix[size_t(k)];
  } else {
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    if (!n.translation.empty()) a.translate(Vec3(n.translation[0], n.translation[1], n.translation[2]));
    if (!n.rotation.empty()) {
      Eigen::Quaterniond q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
      if (!(q.norm() > 1e-9)) return bad(nn + ".rotation: not a unit quaternion");
      a.rotate(q.normalized());
    }
    if (!n.scale.empty()) a.scale(Vec3(n.scale[0], n.scale[1], n.scale[2]));
    m = a.matrix();
  }
  if (!m.allFinite()) return bad(nn + ": the transform is not finite");
  return m;
}

struct MeshInstance {
  int mesh;
  Mat4 world;
};

// The meshes the default scene shows, each with its node's world matrix (parents first).
Result<std::vector<MeshInstance>> sceneMeshes(const tinygltf::Model& m, bool useNodes) {
  std::vector<MeshInstance> out;
  if (!useNodes || m.scenes.empty()) {
    for (size_t i = 0; i < m.meshes.size(); ++i) out.push_back({int(i), Mat4::Identity()});
    return out;
  }
  const int si = m.defaultScene >= 0 ? m.defaultScene : 0;
  if (size_t(si) >= m.scenes.size())
    return bad("scene " + std::to_string(si) + " does not exist (the file has " +
               countText(m.scenes.size(), "scene") + ")");
  std::vector<char> seen(m.nodes.size(), 0);
  std::vector<std::pair<int, Mat4>> todo;
  for (auto it = m.scenes[size_t(si)].nodes.rbegin(); it != m.scenes[size_t(si)].nodes.rend(); ++it)
    todo.emplace_back(*it, Mat4::Identity());
  while (!todo.empty()) {
    const int ni = todo.back().first;
    const Mat4 parent = todo.back().second;
    todo.pop_back();
    if (ni < 0 || size_t(ni) >= m.nodes.size())
      return bad("node " + std::to_string(ni) + " does not exist (the file has " +
                 countText(m.nodes.size(), "node") + ")");
    if (seen[size_t(ni)]++)
      return bad(idx("nodes", size_t(ni)) + " appears twice in the scene (the nodes must form a tree)");
    const tinygltf::Node& node = m.nodes[size_t(ni)];
    auto local = localMatrix(node, size_t(ni));
    if (!local) return local.status();
    const Mat4 world = parent * local.value();
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= m.meshes.size())
        return bad(idx("nodes", size_t(ni)) + ".mesh: mesh " + std::to_string(node.mesh) +
                   " does not exist (the file has " + countText(m.meshes.size(), "mesh") + ")");
      out.push_back({node.mesh, world});
    }
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) todo.emplace_back(*it, world);
  }
  if (out.empty()) return bad(idx("scenes", size_t(si)) + " (the default scene) contains no mesh");
  return out;
}

Result<std::vector<Vec3>> gltfPoints(const std::string& bytes, bool binary, const std::string& path,
                                     const MeshImportOptions& opt, std::vector<Vec3>* triangles) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  tinygltf::Model m;
  std::string err, warn;
  std::string base = fs::path(path).parent_path().string();
  if (base.empty()) base = ".";
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&m, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(bytes.data()),
                                              unsigned(bytes.size()), base)
                : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), unsigned(bytes.size()), base);
  } catch (const std::exception& e) {
    ok = false;
    err = e.what();
  }
  if (!ok)
    return bad(std::string("not a valid glTF ") + (binary ? "binary (.glb)" : "file") + ": " +
               (err.empty() ? std::string("the loader gave no reason") : oneLine(err)));
  if (m.meshes.empty()) return bad("the glTF has no meshes");
  auto instances = sceneMeshes(m, opt.applyNodeTransforms);
  if (!instances) return instances.status();
  const double s = opt.scale > 0 ? opt.scale : 1000.0;
  MeshTriangles t;
  t.corners = triangles;
  size_t withPositions = 0;
  std::vector<Vec3> p;
  std::vector<uint32_t> ix;
  for (const MeshInstance& inst : instances.value()) {
    const tinygltf::Mesh& mesh = m.meshes[size_t(inst.mesh)];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const tinygltf::Primitive& prim = mesh.primitives[pi];
      const std::string where = idx("meshes", size_t(inst.mesh)) + "." + idx("primitives", pi);
      auto it = prim.attributes.find("POSITION");
      if (it == prim.attributes.end()) continue;
      ++withPositions;
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
        return bad(where + ": mode " + std::to_string(mode) + " is not a glTF primitive mode");
      if (mode < TINYGLTF_MODE_TRIANGLES) continue; // points and lines bound no volume
      auto pos = accessorData(m, it->second, where + " POSITION", true);
      if (!pos) return pos.status();
      p.resize(pos->count);
      for (size_t k = 0; k < pos->count; ++k) {
        const unsigned char* e = pos->data + k * pos->stride;
        const Vec3 raw(leFloat(e), leFloat(e + 4), leFloat(e + 8));
        if (!isFinite(raw))
          return bad(where + " POSITION vertex " + std::to_string(k) + " is not finite " +
                     meshPointText(raw));
        const Vec3 q = (inst.world * raw.homogeneous()).head<3>();
        p[k] = Vec3(s * q.x(), -s * q.z(), s * q.y()); // y up -> z up
        if (!isFinite(p[k]))
          return bad(where + " POSITION vertex " + std::to_string(k) +
                     " is not finite after its node transform");
      }
      ix.clear();
      if (prim.indices >= 0) {
        auto ind = accessorData(m, prim.indices, where + " indices", false);
        if (!ind) return ind.status();
        ix.resize(ind->count);
        for (size_t k = 0; k < ind->count; ++k) {
          const unsigned char* e = ind->data + k * ind->stride;
          ix[k] = ind->elementSize == 1 ? e[0] : ind->elementSize == 2 ? uint32_t(e[0] | e[1] << 8) : le32(e);
          if (ix[k] >= p.size())
            return bad(idx("accessors", size_t(prim.indices)) + " (" + where + " indices): index " +
                       std::to_string(ix[k]) + " at element " + std::to_string(k) +
                       " is out of range (POSITION has " + countText(p.size(), "vertex") + ")");
        }
      } else {
        ix.resize(p.size());
        for (size_t k = 0; k < ix.size(); ++k) ix[k] = uint32_t(k);
      }
      if (mode == TINYGLTF_MODE_TRIANGLES)
        for (size_t k = 0; k + 2 < ix.size(); k += 3) t.add(p[ix[k]], p[ix[k + 1]], p[ix[k + 2]]);
      else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        for (size_t k = 0; k + 2 < ix.size(); ++k) t.add(p[ix[k]], p[ix[k + 1]], p[ix[k + 2]]);
      else
        for (size_t k = 1; k + 1 < ix.size(); ++k) t.add(p[ix[0]], p[ix[k]], p[ix[k + 1]]);
    }
  }
  if (withPositions == 0) return bad("no mesh primitive has a POSITION attribute");
  return t.finish("only points or lines");
}

// Mesh coordinates are floats, so a planar face split into triangles is planar only to ~1e-7 of
// its size, and a hull at the default tolerance (1e-9) keeps the pieces as separate faces at tiny
// angles: a box turned by 30 degrees gets 12 faces and its lid is half the top. The hull is taken
// at float precision instead (floatHullOptions), and each vertex is moved onto the intersection of
// the planes of its faces (least squares, planes refitted through their vertices): exact where
// three faces meet, and far less than the tolerance, so Enclosure::build's hull finds the faces.
ConvexHullOptions floatHullOptions() {
  ConvexHullOptions o;
  o.relativeTolerance = 1e-6;
  return o;
}

std::vector<Vec3> snapToFaces(const ConvexHull& h, double maxMove) {
  const size_t P = h.planeNormals.size();
  std::vector<std::vector<int>> planesOf(h.vertices.size());
  std::vector<double> sum(P, 0.0);
  std::vector<int> n(P, 0);
  for (size_t t = 0; t < h.triangles.size(); ++t) {
    const int pl = h.trianglePlane[t];
    for (int v : h.triangles[t]) {
      auto& ps = planesOf[size_t(v)];
      if (std::find(ps.begin(), ps.end(), pl) != ps.end()) continue;
      ps.push_back(pl);
      sum[size_t(pl)] += h.planeNormals[size_t(pl)].dot(h.vertices[size_t(v)]);
      ++n[size_t(pl)];
    }
  }
  std::vector<Vec3> out = h.vertices;
  for (size_t v = 0; v < out.size(); ++v) {
    if (planesOf[v].size() < 3) continue;
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Vec3 b = Vec3::Zero();
    for (int pl : planesOf[v]) {
      const Vec3& nv = h.planeNormals[size_t(pl)];
      a += nv * nv.transpose();
      b += nv * (sum[size_t(pl)] / n[size_t(pl)]);
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
    if (!(eig.eigenvalues()(0) > 1e-6)) continue; // nearly parallel faces: leave the vertex
    const Vec3 x = eig.eigenvectors() *
                   (eig.eigenvalues().cwiseInverse().asDiagonal() * (eig.eigenvectors().transpose() * b));
    if (isFinite(x) && (x - out[v]).norm() <= maxMove) out[v] = x;
  }
  return out;
}

Result<std::vector<Vec3>> readPoints(const std::string& path, const MeshImportOptions& opt,
                                     MeshFormat& format, std::vector<Vec3>* triangles = nullptr) {
  if (!(opt.scale == 0 || (opt.scale >= 1e-9 && opt.scale <= 1e9)))
    return Status::badInput("'" + path +
                            "': the scale must be a number in [1e-9, 1e9] (0: the format's default), not " +
                            formatNumber(opt.scale, 4));
  auto bytes = readFile(path);
  if (!bytes) return bytes.status();
  const std::string& b = bytes.value();
  const std::string ext = lowerExtension(path);
  Result<std::vector<Vec3>> r = Status::badInput("the file is empty (0 bytes)");
  format = MeshFormat::Stl;
  if (!b.empty()) {
    const bool glbMagic = b.size() >= 4 && std::memcmp(b.data(), "glTF", 4) == 0;
    const size_t first = b.find_first_not_of(" \t\r\n");
    const bool known = ext == ".stl" || ext == ".obj" || ext == ".off" || ext == ".ply";
    const bool json = ext == ".gltf" || (!known && first != std::string::npos && b[first] == '{');
    if (glbMagic || ext == ".glb" || json) {
      format = MeshFormat::Gltf;
      r = gltfPoints(b, glbMagic || ext == ".glb", path, opt, triangles);
    } else {
      // By extension, else by the first bytes; anything else is taken for an STL (as before).
      const bool plyMagic = b.compare(0, 4, "ply\n") == 0 || b.compare(0, 5, "ply\r\n") == 0;
      const bool offMagic = first != std::string::npos && b.compare(first, 3, "OFF") == 0;
      format = ext == ".obj"               ? MeshFormat::Obj
               : ext == ".off"             ? MeshFormat::Off
               : ext == ".ply"             ? MeshFormat::Ply
               : ext != ".stl" && plyMagic ? MeshFormat::Ply
               : ext != ".stl" && offMagic ? MeshFormat::Off
                                           : MeshFormat::Stl;
      const MeshFileFormat f = format == MeshFormat::Obj   ? MeshFileFormat::Obj
                               : format == MeshFormat::Off ? MeshFileFormat::Off
                               : format == MeshFormat::Ply ? MeshFileFormat::Ply
                                                           : MeshFileFormat::Stl;
      r = readOpenMeshPoints(b, f, opt.scale > 0 ? opt.scale : 1.0, triangles);
    }
  }
  if (!r) return Status::badInput("'" + path + "': " + r.message());
  return r;
}

} // namespace

bool isMeshPath(const std::string& path) {
  const std::string e = lowerExtension(path);
  return e == ".stl" || e == ".obj" || e == ".off" || e == ".ply" || e == ".gltf" || e == ".glb";
}

Result<std::vector<Vec3>> readMeshPoints(const std::string& path, const MeshImportOptions& opt) {
  MeshFormat format;
  return readPoints(path, opt, format);
}

Result<std::vector<Vec3>> readMeshTriangles(const std::string& path, const MeshImportOptions& opt) {
  MeshFormat format;
  std::vector<Vec3> corners;
  auto pts = readPoints(path, opt, format, &corners);
  if (!pts) return pts.status();
  return corners;
}

Result<Enclosure> enclosureFromMesh(const std::string& path, const MeshImportOptions& opt,
                                    MeshImportReport* report) {
  const std::string where = "'" + path + "': ";
  if (!(opt.wallThickness > 0) || !std::isfinite(opt.wallThickness))
    return Status::badInput(where + "the wall thickness must be a positive number of millimetres");
  if (opt.maxHullVertices != 0 && opt.maxHullVertices < 4)
    return Status::badInput(where + "the hull vertex budget must be at least 4 (or 0: no limit), not " +
                            std::to_string(opt.maxHullVertices));
  if (!(opt.maxVolumeLoss >= 0 && opt.maxVolumeLoss <= 1))
    return Status::badInput(where + "the largest volume loss must be a fraction in [0, 1], not " +
                            formatNumber(opt.maxVolumeLoss, 4));
  MeshFormat format;
  auto pts = readPoints(path, opt, format);
  if (!pts) return pts.status();
  auto hull = convexHull(pts.value(), floatHullOptions());
  if (!hull) return Status::badInput(where + "the mesh is flat or degenerate: " + hull.message());

  Aabb box;
  for (const Vec3& v : hull->vertices) box.extend(v);
  const Vec3 size = box.size();
  const double largest = size.maxCoeff();
  const std::string dims = "the enclosure is " + formatNumber(size.x(), 4) + " x " +
                           formatNumber(size.y(), 4) + " x " + formatNumber(size.z(), 4) + " mm";
  const bool defaultScale = !(opt.scale > 0);
  if (largest < opt.minExtent) {
    const std::string hint =
        defaultScale && format == MeshFormat::Stl
            ? "is the STL in metres? Scale it by 1000 (mountwise import --scale 1000)"
            : "check the units (mountwise import --scale S multiplies every coordinate by S)";
    return Status::badInput(where + dims + ": " + hint);
  }
  if (opt.maxExtent > 0 && largest > opt.maxExtent) {
    const std::string hint =
        defaultScale && format == MeshFormat::Gltf
            ? "is the glTF in millimetres rather than metres? Use scale 1 (mountwise import --scale 1)"
            : "check the units (mountwise import --scale S multiplies every coordinate by S)";
    return Status::badInput(where + dims + ", larger than " + formatNumber(opt.maxExtent, 4) +
                            " mm: " + hint);
  }

  MeshImportReport rep;
  rep.meshPoints = pts->size();
  rep.hullVertices = hull->vertices.size();
  rep.hullVolume = hull->volume;
  if (opt.maxHullVertices > 0 && hull->vertices.size() > opt.maxHullVertices) {
    HullSimplificationOptions so;
    so.maxVertices = opt.maxHullVertices;
    so.hull = floatHullOptions();
    auto simple = simplifyHull(hull.value(), so);
    if (!simple)
      return Status::badInput(where + "its convex hull has " + countText(hull->vertices.size(), "vertex") +
                              "; " + simple.message());
    const double loss = hull->volume > 0 ? 1 - simple->volume / hull->volume : 0;
    if (loss > opt.maxVolumeLoss)
      return Status::badInput(
          where + "simplifying its convex hull from " + countText(hull->vertices.size(), "vertex") + " to " +
          std::to_string(simple->vertices.size()) + " loses " + formatNumber(100 * loss, 4) +
          "% of its volume, more than " + formatNumber(100 * opt.maxVolumeLoss, 4) +
          "%: allow more hull vertices (mountwise import --max-hull-vertices N)");
    hull = std::move(simple);
  }
  rep.keptHullVertices = hull->vertices.size();
  rep.keptVolume = hull->volume;

  // The lid is the face whose outward normal points most nearly up (the first of equals).
  Vec3 lid(0, 0, 1);
  double best = -2;
  for (const Vec3& n : hull->planeNormals)
    if (n.z() > best) {
      best = n.z();
      lid = n;
    }
  Aabb all;
  for (const Vec3& p : pts.value()) all.extend(p);
  const std::vector<Vec3> snapped =
      snapToFaces(hull.value(), 10 * floatHullOptions().relativeTolerance * all.size().norm());
  auto enc = Enclosure::build(snapped, opt.wallThickness, {lid});
  if (!enc) {
    auto plain = Enclosure::build(hull->vertices, opt.wallThickness, {lid});
    if (plain) enc = std::move(plain);
  }
  if (!enc) {
    // Every wall slab of a convex hull has an interior, and so has the inner volume when the
    // centroid lies deeper than the wall: a failure then is numerical, not the thickness (seen with
    // finely tessellated curved meshes, whose hulls have many nearly coplanar faces).
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : hull->vertices) c += v;
    c /= double(hull->vertices.size());
    double depth = kInf;
    for (size_t k = 0; k < hull->planeNormals.size(); ++k)
      depth = std::min(depth, hull->planeOffsets[k] - hull->planeNormals[k].dot(c));
    if (depth > 1.01 * opt.wallThickness || enc.message().find("the wall of face") != std::string::npos)
      return Status::badInput(where + "the enclosure geometry failed on its convex hull of " +
                              countText(hull->vertices.size(), "vertex") + " and " +
                              countText(hull->planeNormals.size(), "face") + " (" + enc.message() +
                              "); a mesh with fewer, larger triangles may import");
    return Status::badInput(where + enc.message());
  }
  if (report) *report = rep;
  return enc;
}

} // namespace mw
