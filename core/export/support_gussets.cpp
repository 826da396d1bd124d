#include "core/export/support_gussets.h"

#include "core/geometry/signed_distance.h"

#include <algorithm>
#include <cmath>

namespace mw::exportdetail {

namespace {

constexpr double kTol = 0.05; // the checker's penetration tolerance (mm)

Aabb boundsOf(const ConvexHull& c) {
  Aabb b;
  for (const auto& v : c.vertices) b.extend(v);
  return b;
}

// A vertical wall surface in the print orientation: points at a(x) = e . x - s >= 0 lie in front
// of it (on the enclosure's side); `inside` tells whether a point behind the surface is in the wall
// itself (the surface of a convex hull face is unbounded in its plane; K+'s is not).
struct Brace {
  Vec3 e;
  double s;
  const Polytope* keepoutWall = nullptr; // for a K+ face: the wall, to bound the face
};

std::vector<Brace> bracesFor(const Device& device, const Vec3& down) {
  const Enclosure& enc = device.enclosure;
  std::vector<Brace> out;
  for (size_t g = 0; g < enc.faces().size(); ++g) {
    const EnclosureFace& f = enc.faces()[g];
    if (f.isLid || std::abs(f.normal.dot(down)) > 1e-6) continue;
    out.push_back(Brace{-f.normal, -enc.innerOffset(g), nullptr}); // inner surface n.x = offset - t
  }
  for (const auto& k : enc.keepouts())
    for (size_t j = 0; j < k.wall.faceNormals.size(); ++j) {
      const Vec3& m = k.wall.faceNormals[j];
      if (std::abs(m.dot(down)) > 1e-6) continue;
      out.push_back(Brace{m, k.wall.faceOffsets[j], &k.wall}); // K+'s outer surface m.x = offset
    }
  return out;
}

} // namespace

PrintedClearance::PrintedClearance(const Device& device, const std::vector<PlacedComponent>& parts)
    : device_(device), parts_(parts) {}

std::string PrintedClearance::blocker(const ConvexHull& solid, int owner) const {
  auto poly = Polytope::fromPoints(solid.vertices);
  if (!poly) return "a degenerate solid";
  const Shape s = Shape::makePolytope(*poly);
  const Aabb sb = boundsOf(solid);
  auto hits = [&](const Shape& o) { return sb.gap(o.bounds()) < 0.0 && overlapsBeyond(s, o, kTol); };
  for (const PlacedComponent& pc : parts_) {
    const std::string& id = device_.components[size_t(pc.component)].id;
    for (size_t b = 0; b < pc.boxes.size(); ++b)
      if (hits(pc.boxShape(b))) return "the box of '" + id + "'";
    for (const auto& sw : pc.sweeps)
      if (hits(sw)) return "the insertion path of '" + id + "'";
    if (pc.component != owner)
      for (const auto& f : pc.fasteners)
        if (hits(f.sweep)) return "a screw of '" + id + "'";
    for (const auto& a : pc.access)
      if (hits(a.corridor)) return "the access corridor of '" + id + "'";
  }
  const auto& ks = device_.enclosure.keepouts();
  for (size_t q = 0; q < ks.size(); ++q)
    if (hits(Shape::makePolytope(ks[q].solid))) return "keep-out " + std::to_string(q);
  return "";
}

bool PrintedClearance::printedWallAt(const Vec3& p) const {
  const Enclosure& enc = device_.enclosure;
  const double eps = 1e-6;
  bool inWall = false;
  for (size_t g = 0; g < enc.faces().size(); ++g) {
    const EnclosureFace& f = enc.faces()[g];
    const double x = f.normal.dot(p);
    if (x > f.offset + eps) return false;                      // outside the hull
    if (x > enc.innerOffset(g) - eps && f.isLid) return false; // a lid's slab: the lid body's
    if (x > enc.innerOffset(g) - eps) inWall = true;
  }
  for (const auto& k : enc.keepouts()) {
    if (k.solid.planeExcess(p) < -eps) return false; // inside K: empty
    if (k.wall.planeExcess(p) <= eps) inWall = true;
  }
  return inWall;
}

std::optional<ConvexHull> gussetUnder(const ConvexHull& piece, const Vec3& down, const Device& device,
                                      const PrintedClearance& clearance, int owner, std::string& why,
                                      const GussetOptions& opt) {
  const Enclosure& enc = device.enclosure;
  const double slope = 1.0 / std::tan(opt.maxOverhangDeg * kPi / 180.0); // drop per mm toward the wall
  std::optional<ConvexHull> best;
  why = "no solid wall that is vertical in the print orientation touches it";
  for (const Brace& w : bracesFor(device, down)) {
    double aMin = kInf, aMax = -kInf;
    bool onFace = w.keepoutWall == nullptr;
    for (const auto& v : piece.vertices) {
      const double a = w.e.dot(v) - w.s;
      aMin = std::min(aMin, a);
      aMax = std::max(aMax, a);
      if (w.keepoutWall && a <= opt.touch && w.keepoutWall->planeExcess(v) <= opt.touch) onFace = true;
    }
    if (aMin > opt.touch || aMax <= opt.touch || !onFace) continue;
    std::vector<Vec3> pts = piece.vertices;
    std::vector<std::pair<Vec3, double>> feet; // dropped points at the wall, and how far in front
    for (const auto& v : piece.vertices) {
      const double a = w.e.dot(v) - w.s;
      // Behind the wall's surface (a < 0) the slope goes on, so that its face leans exactly
      // maxOverhangDeg and meets the surface below the piece's inner edge.
      const Vec3 dropped = v + slope * (aMax - a) * down;
      pts.push_back(dropped);
      if (a <= opt.touch) feet.emplace_back(dropped, a);
    }
    auto hull = convexHull(pts);
    if (!hull) continue;
    // Clipped to the enclosure's hull (a gusset that reaches the floor stands on it).
    std::vector<Vec3> n = hull->planeNormals;
    std::vector<double> d = hull->planeOffsets;
    for (const auto& f : enc.faces()) {
      n.push_back(f.normal);
      d.push_back(f.offset);
    }
    auto g = intersectHalfspaces(n, d);
    if (!g || !(g->volume > piece.volume + 1e-6)) continue;
    // Its foot must land on printed wall (not in a lid's slab, an opening or a keep-out).
    bool footed = true;
    for (const auto& [p, a] : feet) {
      Vec3 q = p - (std::max(0.0, a) + 1e-3) * w.e; // just behind the wall's surface
      for (const auto& f : enc.faces())             // dropped past the floor: clipped, it stands on the floor
        if (f.normal.dot(q) > f.offset) q -= (f.normal.dot(q) - f.offset + 1e-4) * f.normal;
      if (!clearance.printedWallAt(q)) footed = false;
    }
    if (!footed) {
      why = "the wall under it does not reach down far enough";
      continue;
    }
    std::string blocked = clearance.blocker(*g, owner);
    if (!blocked.empty()) {
      why = "a gusset would run into " + blocked;
      continue;
    }
    if (!best || g->volume < best->volume) best = std::move(g).value();
  }
  if (best) why.clear();
  return best;
}

} // namespace mw::exportdetail
