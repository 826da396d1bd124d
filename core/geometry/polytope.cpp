#include "core/geometry/polytope.h"

#include "core/geometry/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <unordered_map>

namespace mw {
namespace {

// u and -u name the same edge line: flip to a canonical sign (as ../shared/tools/verify_design.py does).
Vec3 canonicalDirection(Vec3 d) {
  const double t = 1e-9;
  const bool flip = d.x() < -t || (std::abs(d.x()) <= t && d.y() < -t) ||
                    (std::abs(d.x()) <= t && std::abs(d.y()) <= t && d.z() < 0);
  return flip ? Vec3(-d) : d;
}

// Distinct directions (first occurrence kept), by rounding to 1e-9; index[i] is the output slot of dirs[i].
std::vector<Vec3> distinctDirections(const std::vector<Vec3>& dirs, std::vector<int>& index) {
  using Key = std::tuple<int64_t, int64_t, int64_t>;
  std::vector<std::pair<Key, int>> keyed;
  keyed.reserve(dirs.size());
  for (size_t i = 0; i < dirs.size(); ++i)
    keyed.push_back({Key{std::llround(dirs[i].x() * 1e9), std::llround(dirs[i].y() * 1e9),
                         std::llround(dirs[i].z() * 1e9)},
                     int(i)});
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> first(dirs.size()); // first occurrence of each direction's group
  std::vector<int> keep;
  for (size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) keep.push_back(keyed[i].second);
    first[size_t(keyed[i].second)] = keep.back();
  }
  std::sort(keep.begin(), keep.end());
  std::vector<int> slot(dirs.size(), -1);
  std::vector<Vec3> out;
  out.reserve(keep.size());
  for (int i : keep) {
    slot[size_t(i)] = int(out.size());
    out.push_back(dirs[size_t(i)]);
  }
  index.resize(dirs.size());
  for (size_t i = 0; i < dirs.size(); ++i) index[i] = slot[size_t(first[i])];
  return out;
}

// Sets p.isOrientedBox and its box: 8 vertices, 6 faces, 3 edge lines, two orthogonal face normals
// (the third axis their cross product), the centre the vertices' mean, and every vertex within
// kOrientedBoxFit of the diagonal from a distinct corner of the fitted box. The Hausdorff distance
// between the hull and the fitted box is at most that largest vertex offset, which bounds what the
// kernels' closed forms for the box can differ by from the hull's exact values.
void fitOrientedBox(Polytope& p) {
  p.isOrientedBox = false;
  if (p.isAabb || p.vertices.size() != 8 || p.faceNormals.size() != 6 || p.edgeDirs.size() != 3) return;
  const Vec3 u0 = p.faceNormals[0];
  int j = -1;
  for (int k = 1; k < 6 && j < 0; ++k)
    if (std::abs(u0.dot(p.faceNormals[size_t(k)])) < 1e-9) j = k;
  if (j < 0) return;
  const Vec3 n1 = p.faceNormals[size_t(j)];
  const Vec3 u1 = (n1 - n1.dot(u0) * u0).normalized();
  Mat3 r;
  r.row(0) = u0.transpose();
  r.row(1) = u1.transpose();
  r.row(2) = u0.cross(u1).normalized().transpose();
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : p.vertices) c += v - p.vertices[0];
  c /= 8.0;
  Vec3 h = Vec3::Zero();
  for (const Vec3& v : p.vertices) h += (r * (v - p.vertices[0] - c)).cwiseAbs();
  h /= 8.0;
  const double tol = kOrientedBoxFit * 2.0 * h.norm();
  if (!(h.minCoeff() > tol)) return;
  unsigned seen = 0;
  for (const Vec3& v : p.vertices) {
    const Vec3 q = r * (v - p.vertices[0] - c);
    int code = 0;
    Vec3 corner;
    for (int k = 0; k < 3; ++k) {
      code |= (q[k] > 0) << k;
      corner[k] = q[k] > 0 ? h[k] : -h[k];
    }
    if ((q - corner).norm() > tol) return;
    seen |= 1u << code;
  }
  if (seen != 0xffu) return;
  p.isOrientedBox = true;
  p.obCentreRel = c;
  p.obHalf = h;
  p.obAxes = r;
}

bool equalsItsBounds(const std::vector<Vec3>& verts, const Aabb& b) {
  const double tol = 1e-9 * std::max(b.size().norm(), 1e-300);
  if ((b.size().array() <= tol).any()) return false;
  bool seen[8] = {false, false, false, false, false, false, false, false};
  for (const Vec3& v : verts) {
    int code = 0;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(v[k] - b.hi[k]) <= tol)
        code |= 1 << k;
      else if (std::abs(v[k] - b.lo[k]) > tol)
        return false;
    }
    seen[code] = true;
  }
  return std::all_of(seen, seen + 8, [](bool s) { return s; });
}

} // namespace

Result<Polytope> Polytope::fromPoints(const std::vector<Vec3>& points) {
  auto hull = convexHull(points);
  if (!hull) return hull.status();
  const ConvexHull& h = hull.value();
  Polytope p;
  p.vertices = h.vertices;
  p.faceNormals = h.planeNormals;
  p.faceOffsets = h.planeOffsets;
  for (const Vec3& v : p.vertices) p.bounds.extend(v);
  // Edges of the polytope: triangle edges between two different face planes.
  std::unordered_map<uint64_t, int> triOfEdge;
  triOfEdge.reserve(h.triangles.size() * 3);
  auto key = [](int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); };
  for (size_t t = 0; t < h.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) triOfEdge[key(h.triangles[t][k], h.triangles[t][(k + 1) % 3])] = int(t);
  std::vector<Vec3> dirs;
  for (size_t t = 0; t < h.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = h.triangles[t][k], b = h.triangles[t][(k + 1) % 3];
      if (a > b) continue; // each undirected edge once
      auto it = triOfEdge.find(key(b, a));
      if (it == triOfEdge.end() || h.trianglePlane[it->second] == h.trianglePlane[t]) continue;
      const Vec3 d = p.vertices[b] - p.vertices[a];
      const double len = d.norm();
      if (!(len > 0)) continue;
      dirs.push_back(canonicalDirection(d / len));
      p.edges.push_back({0, a, b, h.trianglePlane[t], h.trianglePlane[it->second]});
    }
  std::vector<int> dirIndex;
  p.edgeDirs = distinctDirections(dirs, dirIndex);
  for (size_t i = 0; i < p.edges.size(); ++i) p.edges[i].dir = dirIndex[i];
  p.isAabb = equalsItsBounds(p.vertices, p.bounds);
  p.cacheBoxAxes();
  return p;
}

Polytope Polytope::fromAabb(const Aabb& box) {
  Polytope p;
  p.assignAabb(box);
  return p;
}

void Polytope::assignAabb(const Aabb& box) {
  MW_ASSERT(!box.empty(), "fromAabb of an empty box");
  // No growth reallocations, and no box axes (a polytope equal to its bounds always takes the
  // kernels' box path).
  Polytope& p = *this;
  p.vertices.clear();
  p.faceNormals.clear();
  p.faceOffsets.clear();
  p.edgeDirs.clear();
  p.edges.clear();
  p.boxAxes.clear();
  p.satTable.clear();
  p.faceEdgeMask.clear();
  p.boxAxesReady = false;
  p.isOrientedBox = false;
  p.vertices.reserve(8);
  p.faceNormals.reserve(6);
  p.faceOffsets.reserve(6);
  p.edgeDirs.reserve(3);
  p.edges.reserve(12);
  for (int i = 0; i < 8; ++i)
    p.vertices.push_back(Vec3(i & 1 ? box.hi.x() : box.lo.x(), i & 2 ? box.hi.y() : box.lo.y(),
                              i & 4 ? box.hi.z() : box.lo.z()));
  for (int k = 0; k < 3; ++k) {
    p.faceNormals.push_back(-Vec3::Unit(k)); // face 2k: the lo side, 2k + 1: the hi side
    p.faceOffsets.push_back(-box.lo[k]);
    p.faceNormals.push_back(Vec3::Unit(k));
    p.faceOffsets.push_back(box.hi[k]);
    p.edgeDirs.push_back(Vec3::Unit(k));
  }
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    for (int i = 0; i < 8; ++i)
      if (!(i & (1 << k)))
        p.edges.push_back({k, i, i | (1 << k), 2 * j + ((i >> j) & 1), 2 * l + ((i >> l) & 1)});
  }
  p.bounds = box;
  p.isAabb = true;
}

void Polytope::cacheBoxAxes() {
  boxAxes.clear();
  satTable.clear();
  faceEdgeMask.clear();
  boxAxesReady = false;
  fitOrientedBox(*this);
  if (vertices.empty() || edges.empty()) return;
  if (edges.size() <= 64 &&
      std::none_of(edges.begin(), edges.end(), [](const Edge& e) { return e.face0 == e.face1; })) {
    faceEdgeMask.assign(faceNormals.size(), 0);
    for (size_t i = 0; i < edges.size(); ++i)
      for (int f : {edges[i].face0, edges[i].face1}) faceEdgeMask[size_t(f)] |= uint64_t(1) << i;
  }
  // (dir, k) is kept when the arc of an edge with that direction crosses (or touches) the great
  // circle normal to e_k.
  std::vector<uint8_t> crosses(edgeDirs.size(), 0);
  for (const Edge& e : edges)
    for (int k = 0; k < 3; ++k)
      if (faceNormals[size_t(e.face0)][k] * faceNormals[size_t(e.face1)][k] <= 1e-12)
        crosses[size_t(e.dir)] |= uint8_t(1 << k);
  for (size_t i = 0; i < edgeDirs.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (!(crosses[i] & (1 << k))) continue;
      const Vec3 c = edgeDirs[i].cross(Vec3::Unit(k));
      const double l2 = c.squaredNorm();
      if (l2 <= kParallelAxis2) continue;
      const Vec3 u = c / std::sqrt(l2);
      double mn = kInf, mx = -kInf;
      for (const Vec3& v : vertices) {
        const double x = u.dot(v - vertices[0]);
        mn = std::min(mn, x);
        mx = std::max(mx, x);
      }
      boxAxes.push_back({u, 0.5 * (mn + mx), 0.5 * (mx - mn), int(i), k});
    }
  const size_t nf = faceNormals.size(), na = boxAxes.size();
  satTable.resize(4 * nf + 5 * na);
  for (size_t f = 0; f < nf; ++f) {
    for (int j = 0; j < 3; ++j) satTable[size_t(j) * nf + f] = faceNormals[f][j];
    satTable[3 * nf + f] = faceOffsets[f] - faceNormals[f].dot(vertices[0]);
  }
  double* ax = satTable.data() + 4 * nf;
  for (size_t i = 0; i < na; ++i) {
    for (int j = 0; j < 3; ++j) ax[size_t(j) * na + i] = boxAxes[i].u[j];
    ax[3 * na + i] = boxAxes[i].centre;
    ax[4 * na + i] = boxAxes[i].halfWidth;
  }
  boxAxesReady = true;
}

double Polytope::volume() const {
  if (isAabb) return bounds.volume();
  auto h = convexHull(vertices);
  return h ? h->volume : 0.0;
}

double Polytope::planeExcess(const Vec3& p) const {
  double worst = -kInf;
  for (size_t k = 0; k < faceNormals.size(); ++k)
    worst = std::max(worst, faceNormals[k].dot(p) - faceOffsets[k]);
  return worst;
}

} // namespace mw
