#include "core/plan/insertion_world.h"

#include "core/geometry/signed_distance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mw {

void SweepHits::merge(const SweepHits& o) {
  if (o.wall && !wall) {
    wall = true;
    wallFace = o.wallFace;
    wallIndex = o.wallIndex;
  }
  if (mountOwner < 0) mountOwner = o.mountOwner;
  ownScrew |= o.ownScrew;
  std::vector<int> all = parts;
  all.insert(all.end(), o.parts.begin(), o.parts.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  parts = std::move(all);
}

std::string InsertionWorld::validateLayout(const Device& device, const Design& layout) {
  std::vector<int> count(device.components.size(), 0);
  for (const auto& p : layout.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size())
      return "a placement names an unknown component";
    const std::string& id = device.components[size_t(p.component)].id;
    if (p.rotation < 0) return id + ": the rotation is not one of the 24 axis rotations";
    if (!isFinite(p.position)) return id + ": the position is not finite";
    count[size_t(p.component)]++;
  }
  for (size_t c = 0; c < count.size(); ++c) {
    if (count[c] == 0)
      return device.components[c].id + " is not placed (a plan needs every part's final pose)";
    if (count[c] > 1) return device.components[c].id + " is placed " + std::to_string(count[c]) + " times";
  }
  return {};
}

InsertionWorld::InsertionWorld(const Device& device, const Design& layout, const InsertionWorldOptions& opt)
    : dev_(device), layout_(layout), tol_(opt.tolerance), pathOpt_(opt.path) {
  const size_t n = device.components.size();
  layout_.mounts.resize(n);
  parts_.resize(n);
  for (const auto& p : layout_.placements) {
    const int c = p.component;
    if (c < 0 || size_t(c) >= n || p.rotation < 0) continue; // not a usable pose: absent
    placeComponent(device, c, p.position, p.rotation, {p.position}, layout_.mounts[size_t(c)],
                   parts_[size_t(c)]);
  }
  // Shapes point into parts_ (mount polytopes) and the device (walls): built after parts_ is final.
  world_.emplace(device, parts_); // parts never placed keep component -1: no obstacles
}

Vec3 InsertionWorld::slideVector(int c) const {
  const Component& comp = dev_.components[size_t(c)];
  if (!comp.slide) return Vec3::Zero();
  return axisRotation(parts_[size_t(c)].rotation).apply(comp.slide->dir) * comp.slide->length;
}

std::vector<Vec3> InsertionWorld::path(int c, const Vec3& u) const {
  ComponentState cs;
  cs.position = parts_[size_t(c)].position;
  cs.rotation = parts_[size_t(c)].rotation;
  approachAngles(u, cs.alpha, cs.beta);
  return buildPath(dev_, c, cs, pathOpt_);
}

SweepHits InsertionWorld::sweepSegment(int c, const Vec3& from, const Vec3& delta, bool last,
                                       bool complete) const {
  SweepHits h;
  const PlacedComponent& P = parts_[size_t(c)];
  const Vec3 shift = from - P.position;
  std::vector<Shape> sweeps;
  std::vector<Aabb> bounds;
  Aabb all;
  for (size_t k = 0; k < P.boxes.size(); ++k) {
    sweeps.push_back(Shape::makeSweptBox(P.boxes[k].translated(shift), delta));
    bounds.push_back(sweeps.back().bounds());
    all.extend(bounds.back());
  }
  const Enclosure& enc = dev_.enclosure;
  // Fixed obstacles first: a direction that meets a wall or a mount is useless whatever the order.
  for (size_t k = 0; k < sweeps.size(); ++k) {
    const Mover m = Mover::box(c, int(k), P.isPort[k] && last);
    bool go = world_->fixedBlockers(m, sweeps[k], bounds[k], tol_, [&](const Obstacle& o) {
      if (o.kind == Obstacle::Kind::Wall) {
        if (h.wall) return true;
        h.wall = true;
        h.wallIndex = o.index;
        h.wallFace = enc.walls()[size_t(o.index)].face;
      } else {
        if (h.mountOwner >= 0) return true;
        h.mountOwner = o.owner;
      }
      return complete;
    });
    if (!go) return h;
  }
  for (int b = 0; b < world_->size(); ++b) {
    if (b == c || all.gap(world_->partBounds(b)) >= -tol_) continue;
    bool hit = false;
    for (size_t k = 0; k < sweeps.size() && !hit; ++k)
      world_->partBlockers(Mover::box(c, int(k), P.isPort[k] && last), sweeps[k], bounds[k], tol_, b,
                           [&](const Obstacle&) {
                             hit = true;
                             return false;
                           });
    if (hit) h.parts.push_back(b);
  }
  return h;
}

SweepHits InsertionWorld::approach(int c, const Vec3& u, bool complete) const {
  std::vector<Vec3> p = path(c, u);
  return sweepSegment(c, p[0], p[1] - p[0], p.size() == 2, complete);
}

SweepHits InsertionWorld::slide(int c) const {
  Vec3 s = slideVector(c);
  if (s.squaredNorm() == 0.0) return {};
  return sweepSegment(c, parts_[size_t(c)].position - s, s, true, true);
}

SweepHits InsertionWorld::fastener(int c, size_t k) const {
  SweepHits h;
  const PlacedComponent& P = parts_[size_t(c)];
  const Shape& sw = P.fasteners[k].sweep;
  const Aabb sb = sw.bounds();
  const Mover m = Mover::fastener(c, int(k));
  world_->fixedBlockers(m, sw, sb, tol_, [&](const Obstacle& o) {
    if (o.kind == Obstacle::Kind::Wall && !h.wall) {
      h.wall = true;
      h.wallIndex = o.index;
      h.wallFace = dev_.enclosure.walls()[size_t(o.index)].face;
    } else if (o.kind == Obstacle::Kind::Mount && h.mountOwner < 0) {
      h.mountOwner = o.owner;
    }
    return true;
  });
  // Its own part's earlier screws (the rule exempts the part's boxes), then the other parts.
  world_->partBlockers(m, sw, sb, tol_, c, [&](const Obstacle&) {
    h.ownScrew = true;
    return false;
  });
  for (int b = 0; b < world_->size(); ++b) {
    if (b == c) continue;
    world_->partBlockers(m, sw, sb, tol_, b, [&](const Obstacle&) {
      h.parts.push_back(b);
      return false;
    });
  }
  return h;
}

SweepHits InsertionWorld::fasteners(int c) const {
  SweepHits h;
  for (size_t k = 0; k < parts_[size_t(c)].fasteners.size(); ++k) h.merge(fastener(c, k));
  return h;
}

Vec3 InsertionWorld::approachOf(const Device& device, const Placement& p) {
  const size_t n = p.path.size();
  if (n < 2 || p.component < 0) return Vec3::Zero();
  const Component& comp = device.components[size_t(p.component)];
  size_t end = comp.slide && n >= 3 ? n - 2 : n - 1;
  Vec3 d = p.path[end] - p.path[end - 1];
  if (!(d.norm() > 1e-9) || !isFinite(d)) return Vec3::Zero();
  return d.normalized();
}

// ---- Candidate directions ---------------------------------------------------------------------

namespace {} // namespace

double lidAlignment(const Enclosure& enc, const Vec3& u) {
  double best = -2;
  for (int f : enc.lidFaces()) best = std::max(best, u.dot(-enc.faces()[size_t(f)].normal));
  return enc.lidFaces().empty() ? u.dot(Vec3(0, 0, -1)) : best;
}

std::vector<CandidateDirection> candidateDirections(const Device& device, const CandidateOptions& opt) {
  const Enclosure& enc = device.enclosure;
  std::vector<int> lids = enc.lidFaces();
  std::stable_sort(lids.begin(), lids.end(),
                   [&](int a, int b) { return (a == enc.mainLid()) > (b == enc.mainLid()); });
  std::vector<Vec3> lidIn;
  for (int f : lids) lidIn.push_back(-enc.faces()[size_t(f)].normal);

  std::vector<CandidateDirection> out;
  auto add = [&](const Vec3& u, const std::string& label) {
    Vec3 v = u.normalized();
    for (const auto& c : out)
      if (c.u.dot(v) > 1.0 - 1e-9) return;
    out.push_back({v, label});
  };
  if (opt.lidNormals)
    for (size_t i = 0; i < lids.size(); ++i) add(lidIn[i], "through lid " + std::to_string(i));

  struct Sample {
    Vec3 u;
    double angle;
    std::string label;
  };
  std::vector<Sample> cone;
  const double step = std::max(0.5, opt.coneStepDeg) * kPi / 180.0;
  const double half = std::clamp(opt.coneHalfAngleDeg, 0.0, 180.0) * kPi / 180.0;
  for (size_t i = 0; i < lids.size() && half > 0; ++i) {
    Vec3 e1, e2;
    orthonormalBasis(lidIn[i], e1, e2);
    for (double th = step; th <= half + 1e-9; th += step) {
      int m = std::max(6, int(std::lround(2 * kPi * std::sin(th) / step)));
      for (int j = 0; j < m; ++j) {
        double ph = 2 * kPi * j / m;
        Vec3 u = std::cos(th) * lidIn[i] + std::sin(th) * (std::cos(ph) * e1 + std::sin(ph) * e2);
        double best = kPi;
        for (const auto& l : lidIn) best = std::min(best, std::acos(std::clamp(u.dot(l), -1.0, 1.0)));
        char buf[64];
        std::snprintf(buf, sizeof buf, "cone of lid %zu (%.0f deg)", i, th * 180 / kPi);
        cone.push_back({u, best, buf});
      }
    }
  }
  std::stable_sort(cone.begin(), cone.end(),
                   [](const Sample& a, const Sample& b) { return a.angle < b.angle - 1e-12; });
  for (const auto& s : cone) add(s.u, s.label);

  if (opt.cubeDirections) {
    // Axes, then face diagonals, then body diagonals; nearest the main lid first within each.
    std::vector<std::pair<int, Vec3>> cube;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          int nz = (dx != 0) + (dy != 0) + (dz != 0);
          if (nz) cube.emplace_back(nz, Vec3(dx, dy, dz).normalized());
        }
    const Vec3 ref = lidIn.empty() ? Vec3(0, 0, -1) : lidIn[0];
    std::stable_sort(cube.begin(), cube.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      return a.second.dot(ref) > b.second.dot(ref) + 1e-12;
    });
    for (const auto& [nz, u] : cube)
      add(u, std::string(nz == 1   ? "axis "
                         : nz == 2 ? "face diagonal "
                                   : "body diagonal ") +
                 formatDirection(u));
  }
  return out;
}

std::string formatDirection(const Vec3& u) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", u.x() == 0 ? 0.0 : u.x(), u.y() == 0 ? 0.0 : u.y(),
                u.z() == 0 ? 0.0 : u.z());
  return buf;
}

} // namespace mw
