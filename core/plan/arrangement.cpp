#include "core/plan/arrangement.h"

#include <algorithm>
#include <cmath>

namespace mw {

namespace {

struct SphPoly {
  std::vector<Vec3> v; // unit corner directions, counter-clockwise seen from outside along c
  std::vector<Vec3> n; // edge plane normals (unit): inside has n . w > 0
  Vec3 c;              // a direction inside (towards the closest point)
  double cosR = 1.0;   // every corner has c . v >= cosR
};

// Central projection of the box of offsets m (shrunk by `shrink`), or false when the origin is
// inside it (the final poses overlap: not an obstacle to plan around).
bool projectBox(const Aabb& m0, double shrink, SphPoly& out) {
  Aabb m(m0.lo.array() + shrink, m0.hi.array() - shrink);
  if (m.empty()) return false;
  Vec3 p = Vec3::Zero().cwiseMax(m.lo).cwiseMin(m.hi);
  if (p.norm() < 1e-9) return false;
  const Vec3 c = p.normalized();
  Vec3 e1, e2;
  orthonormalBasis(c, e1, e2);
  struct G {
    double x, y;
    Vec3 v;
  };
  std::vector<G> g;
  for (int i = 0; i < 8; ++i) {
    Vec3 v(i & 1 ? m.hi.x() : m.lo.x(), i & 2 ? m.hi.y() : m.lo.y(), i & 4 ? m.hi.z() : m.lo.z());
    double h = v.dot(c);
    if (h <= 0) return false; // cannot happen for a convex set beyond its closest point
    g.push_back({v.dot(e1) / h, v.dot(e2) / h, v.normalized()});
  }
  std::sort(g.begin(), g.end(),
            [](const G& a, const G& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](const G& o, const G& a, const G& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<G> h(16);
  size_t k = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], g[i]) <= 1e-15) --k;
    h[k++] = g[i];
  }
  for (size_t i = g.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], g[i]) <= 1e-15) --k;
    h[k++] = g[i];
  }
  h.resize(k - 1);
  if (h.size() < 3) return false;
  out.c = c;
  out.v.clear();
  out.n.clear();
  out.cosR = 1.0;
  for (const auto& q : h) {
    out.v.push_back(q.v);
    out.cosR = std::min(out.cosR, q.v.dot(c));
  }
  for (size_t i = 0; i < out.v.size(); ++i) {
    Vec3 nn = out.v[i].cross(out.v[(i + 1) % out.v.size()]);
    double l = nn.norm();
    if (l < 1e-15) continue;
    out.n.push_back(nn / l);
  }
  return out.n.size() >= 3;
}

bool strictlyInside(const SphPoly& P, const Vec3& w) {
  if (w.dot(P.c) < P.cosR - 1e-12) return false;
  for (const auto& n : P.n)
    if (n.dot(w) <= 1e-9) return false;
  return true;
}

bool covered(const std::vector<SphPoly>& polys, const Vec3& w) {
  for (const auto& P : polys)
    if (strictlyInside(P, w)) return true;
  return false;
}

// Rotates w by angle t towards the direction `toward` (orthogonal to w).
Vec3 tilt(const Vec3& w, const Vec3& toward, double t) {
  return (std::cos(t) * w + std::sin(t) * toward).normalized();
}

} // namespace

std::vector<Vec3> arrangementDirections(const InsertionWorld& W, int c, const std::vector<char>& present,
                                        const ArrangementOptions& opt, ArrangementStats* stats) {
  const PlacedComponent& P = W.part(c);
  const Vec3 q = -W.slideVector(c); // the approach ends at the slide's start
  const bool approachIsLast = W.slideVector(c).squaredNorm() == 0.0;
  const double shrink = 0.5 * W.tolerance();
  std::vector<SphPoly> polys;
  for (size_t k = 0; k < P.boxes.size(); ++k) {
    const Aabb a = P.boxes[k].translated(q);
    auto add = [&](const Aabb& o) {
      SphPoly sp;
      if (projectBox(Aabb(o.lo - a.hi, o.hi - a.lo), shrink, sp)) polys.push_back(std::move(sp));
    };
    if (!(P.isPort[k] && approachIsLast))
      for (const auto& w : W.wallObstacles())
        if (w.shape.kind == ShapeKind::Box) add(w.bounds);
    for (const auto& m : W.mountObstacles()) add(m.bounds);
    for (int b = 0; b < W.size(); ++b)
      if (b != c && present[size_t(b)])
        for (const auto& o : W.partObstacles(b)) add(o.bounds);
  }
  // Vertices: corners and edge crossings of polygons whose caps meet.
  std::vector<Vec3> verts;
  for (const auto& p : polys) verts.insert(verts.end(), p.v.begin(), p.v.end());
  for (size_t i = 0; i < polys.size(); ++i)
    for (size_t j = i + 1; j < polys.size(); ++j) {
      const SphPoly &A = polys[i], &B = polys[j];
      double ra = std::acos(std::clamp(A.cosR, -1.0, 1.0)), rb = std::acos(std::clamp(B.cosR, -1.0, 1.0));
      if (std::acos(std::clamp(A.c.dot(B.c), -1.0, 1.0)) > ra + rb + 1e-9) continue;
      for (size_t ea = 0; ea < A.v.size(); ++ea) {
        const Vec3 &a0 = A.v[ea], &a1 = A.v[(ea + 1) % A.v.size()];
        const Vec3 na = a0.cross(a1);
        for (size_t eb = 0; eb < B.v.size(); ++eb) {
          const Vec3 &b0 = B.v[eb], &b1 = B.v[(eb + 1) % B.v.size()];
          const Vec3 nb = b0.cross(b1);
          Vec3 L = na.cross(nb);
          double l = L.norm();
          if (l < 1e-14) continue;
          L /= l;
          for (double s : {1.0, -1.0}) {
            Vec3 x = s * L;
            if (a0.cross(x).dot(na) >= -1e-12 && x.cross(a1).dot(na) >= -1e-12 &&
                b0.cross(x).dot(nb) >= -1e-12 && x.cross(b1).dot(nb) >= -1e-12)
              verts.push_back(x);
          }
        }
      }
    }
  std::vector<Vec3> free;
  for (const auto& v : verts)
    if (!covered(polys, v)) free.push_back(v);
  if (stats) {
    stats->polygons = int(polys.size());
    stats->vertices = int(verts.size());
    stats->uncovered = int(free.size());
  }
  // Candidates: each uncovered vertex and points around it that no polygon covers.
  const double eps = opt.offsetDeg * kPi / 180.0;
  std::vector<Vec3> out;
  for (const auto& v : free) {
    out.push_back(-v);
    Vec3 e1, e2;
    orthonormalBasis(v, e1, e2);
    for (int k = 0; k < opt.offsets; ++k) {
      double t = 2 * kPi * k / std::max(1, opt.offsets);
      Vec3 w = tilt(v, std::cos(t) * e1 + std::sin(t) * e2, eps);
      if (!covered(polys, w)) out.push_back(-w);
    }
  }
  // Nearest a lid first.
  const Enclosure& enc = W.device().enclosure;
  std::vector<std::pair<double, Vec3>> keyed;
  for (const auto& u : out) keyed.push_back({-lidAlignment(enc, u), u});
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  out.clear();
  for (const auto& [k, u] : keyed) {
    if (out.size() >= opt.maxDirections) break;
    out.push_back(u);
  }
  return out;
}

} // namespace mw
