#include "core/check/blocking_rule.h"

#include "core/geometry/signed_distance.h"

namespace mw {

bool mayBlock(const Mover& m, const Obstacle& o) {
  const bool own = o.owner == m.component;
  switch (o.kind) {
  case Obstacle::Kind::Wall:
    return !m.passesWalls; // a corridor always passes: its mover sets passesWalls
  case Obstacle::Kind::Mount:
    return !(own && m.kind == Mover::Kind::Fastener); // a screw goes into its own mount
  case Obstacle::Kind::Box:
    return !own || m.kind == Mover::Kind::Tool;
  case Obstacle::Kind::Fastener:
    if (!own) return true;
    return (m.kind == Mover::Kind::Fastener || m.kind == Mover::Kind::Tool) && o.index < m.index;
  }
  return true;
}

bool hits(const Shape& s, const Aabb& sb, const Obstacle& o, double tol) {
  if (sb.gap(o.bounds) >= -tol) return false;
  return overlapsBeyond(s, o.shape, tol);
}

ObstacleSet::ObstacleSet(const Device& device, const std::vector<PlacedComponent>& parts)
    : ObstacleSet(device, [&] {
        std::vector<const PlacedComponent*> p;
        for (const auto& x : parts) p.push_back(&x);
        return p;
      }()) {}

ObstacleSet::ObstacleSet(const Device& device, const std::vector<const PlacedComponent*>& parts) {
  const auto& walls = device.enclosure.walls();
  for (size_t w = 0; w < walls.size(); ++w)
    walls_.push_back(
        {Obstacle::Kind::Wall, Shape::makePolytope(walls[w].solid), walls[w].solid.bounds, -1, int(w)});
  const size_t n = parts.size();
  parts_.resize(n);
  partBounds_.resize(n);
  for (size_t c = 0; c < n; ++c) {
    const PlacedComponent* P = parts[c];
    if (!P || P->component < 0) continue;
    for (size_t k = 0; k < P->mount.pieces.size(); ++k)
      mounts_.push_back(
          {Obstacle::Kind::Mount, P->mountShape(k), P->mount.pieces[k].solid.bounds, int(c), int(k)});
    Aabb b;
    for (size_t k = 0; k < P->boxes.size(); ++k) {
      parts_[c].push_back({Obstacle::Kind::Box, P->boxShape(k), P->boxes[k], int(c), int(k)});
      b.extend(P->boxes[k]);
    }
    for (size_t k = 0; k < P->fasteners.size(); ++k) {
      const Aabb fb = P->fasteners[k].capsule.bounds();
      parts_[c].push_back({Obstacle::Kind::Fastener, P->fasteners[k].capsule, fb, int(c), int(k)});
      b.extend(fb);
    }
    partBounds_[c] = b;
  }
}

std::string wallName(const Enclosure& enc, int wall) {
  const Wall& w = enc.walls()[size_t(wall)];
  if (w.keepout >= 0) return "keep-out " + std::to_string(w.keepout) + "'s wall";
  return "the wall of face " + std::to_string(w.face);
}

} // namespace mw
