// An independent exact signed distance, ported from ../shared/tools/verify_design.py (class Convex and
// signed_distance): conv(V) grown by r, the largest gap over candidate directions (face normals,
// edge x edge, vertex-vertex and vertex-edge directions) minus both radii. Brute force and slow: for
// tests and benchmarks only. It shares no code with core/geometry.
// Known gap: when every candidate direction is parallel (two collinear capsules) no perpendicular
// axis is tried and the overlap comes out far too deep; random pairs hit this with probability 0.
#pragma once

#include "core/base/math.h"
#include "core/geometry/shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <tuple>
#include <vector>

namespace mw::ref {

inline std::vector<Vec3> unitRows(const std::vector<Vec3>& m) {
  std::vector<Vec3> out;
  out.reserve(m.size());
  for (const Vec3& v : m) {
    const double n = v.norm();
    if (n > 1e-10) out.push_back(v / n);
  }
  return out;
}

using Key = std::tuple<long long, long long, long long>;
inline Key roundKey(const Vec3& v, double scale) {
  return Key{std::llround(v.x() * scale), std::llround(v.y() * scale), std::llround(v.z() * scale)};
}

// Unique rows by rounding, first occurrence kept (np.unique + sort of the first indices).
inline std::vector<Vec3> uniqueRounded(const std::vector<Vec3>& d, double scale) {
  std::set<Key> seen;
  std::vector<Vec3> out;
  for (const Vec3& v : d)
    if (seen.insert(roundKey(v, scale)).second) out.push_back(v);
  return out;
}

inline std::vector<Vec3> dedupeDirs(const std::vector<Vec3>& raw, bool signedDirs) {
  std::vector<Vec3> d = unitRows(raw);
  if (!signedDirs)
    for (Vec3& v : d) {
      const bool flip = v.x() < -1e-9 || (std::abs(v.x()) <= 1e-9 && v.y() < -1e-9) ||
                        (std::abs(v.x()) <= 1e-9 && std::abs(v.y()) <= 1e-9 && v.z() < 0);
      if (flip) v = -v;
    }
  return uniqueRounded(d, 1e7);
}

struct Convex {
  std::vector<Vec3> V;
  double r = 0.0;
  std::vector<Vec3> fn, edirs;
  std::vector<std::array<int, 2>> edges;

  Convex(const std::vector<Vec3>& pts, double radius) : V(uniqueRounded(pts, 1e9)), r(radius) { features(); }

  void features() {
    const int n = int(V.size());
    std::vector<Vec3> normals;
    std::vector<std::pair<Vec3, std::vector<int>>> faces;
    std::set<Key> faceKeys;
    if (n >= 3) {
      std::vector<double> side(n);
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          for (int k = j + 1; k < n; ++k) {
            Vec3 nr = (V[j] - V[i]).cross(V[k] - V[i]);
            const double len = nr.norm();
            if (!(len > 1e-10)) continue;
            nr /= len;
            bool pos = false, neg = false;
            for (int m = 0; m < n; ++m) {
              side[m] = nr.dot(V[m] - V[i]);
              pos = pos || side[m] > 1e-7;
              neg = neg || side[m] < -1e-7;
            }
            if (pos && neg) continue;
            if (pos) nr = -nr;
            normals.push_back(nr);
            if (faceKeys.insert(roundKey(nr, 1e6)).second) {
              std::vector<int> on;
              for (int m = 0; m < n; ++m)
                if (std::abs(side[m]) <= 1e-7) on.push_back(m);
              faces.push_back({nr, on});
            }
          }
    }
    const bool full = faces.size() >= 4;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (full) {
          int count = 0;
          for (const auto& f : faces) {
            const bool hi = std::find(f.second.begin(), f.second.end(), i) != f.second.end();
            const bool hj = std::find(f.second.begin(), f.second.end(), j) != f.second.end();
            count += hi && hj;
          }
          if (count < 2) continue;
        }
        edges.push_back({i, j});
      }
    std::vector<Vec3> ed;
    for (const auto& e : edges) ed.push_back(V[e[1]] - V[e[0]]);
    edirs = dedupeDirs(ed, false);
    fn = dedupeDirs(normals, true);
  }
};

inline double signedDistance(const Convex& a, const Convex& b) {
  std::vector<Vec3> cand;
  cand.insert(cand.end(), a.fn.begin(), a.fn.end());
  cand.insert(cand.end(), b.fn.begin(), b.fn.end());
  for (const Vec3& e : a.edirs)
    for (const Vec3& f : b.edirs) cand.push_back(e.cross(f));
  for (const Vec3& p : a.V)
    for (const Vec3& q : b.V) cand.push_back(q - p);
  auto vertexEdge = [&](const std::vector<Vec3>& P, const std::vector<Vec3>& Q,
                        const std::vector<std::array<int, 2>>& E) {
    for (const auto& e : E) {
      const Vec3 e0 = Q[e[0]], d = Q[e[1]] - Q[e[0]];
      const double dd = std::max(d.dot(d), 1e-9);
      for (const Vec3& p : P) {
        const double t = (p - e0).dot(d) / dd;
        cand.push_back(p - (e0 + t * d));
      }
    }
  };
  vertexEdge(a.V, b.V, b.edges);
  vertexEdge(b.V, a.V, a.edges);
  double best = -kInf;
  for (const Vec3& u0 : unitRows(cand))
    for (int sgn = -1; sgn <= 1; sgn += 2) {
      const Vec3 u = double(sgn) * u0;
      double amax = -kInf, bmin = kInf;
      for (const Vec3& p : a.V) amax = std::max(amax, u.dot(p));
      for (const Vec3& q : b.V) bmin = std::min(bmin, u.dot(q));
      best = std::max(best, bmin - amax);
    }
  return best - a.r - b.r;
}

// The same solid as a Shape, in the checker's terms.
inline Convex convexOf(const Shape& s) {
  std::vector<Vec3> v;
  auto corners = [&](const Aabb& b, const Vec3& off) {
    for (int i = 0; i < 8; ++i)
      v.push_back(
          Vec3(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z()) + off);
  };
  switch (s.kind) {
  case ShapeKind::Box:
    corners(s.box, Vec3::Zero());
    return Convex(v, 0.0);
  case ShapeKind::SweptBox:
    corners(s.box, Vec3::Zero());
    corners(s.box, s.sweep);
    return Convex(v, 0.0);
  case ShapeKind::Capsule:
    return Convex({s.a, s.b}, s.radius);
  case ShapeKind::Polytope:
    return Convex(s.poly->vertices, 0.0);
  }
  return Convex(v, 0.0);
}

inline double signedDistance(const Shape& a, const Shape& b) {
  return signedDistance(convexOf(a), convexOf(b));
}

} // namespace mw::ref
