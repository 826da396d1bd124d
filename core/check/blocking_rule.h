// The one blocking rule: what a moving shape of a design may not meet (spec rules 5 and 6b). The
// checker (`mountwise check`), the insertion world (planner, insertion-direction map) and tool
// access all ask it, so they cannot disagree about what blocks what.
//
//   a box swept along its path:  every solid wall (the hull's and each keep-out wall K+), except for a
//                                port box on its last segment; every mount piece, its own included;
//                                the boxes and fasteners of the other parts present.
//   a fastener's insertion:      every solid wall; the mounts of other parts; the earlier fasteners
//                                of its own part; the boxes and fasteners of the other parts present.
//   an access corridor (rule 6): every mount piece, its own included; the boxes and fasteners of
//                                every other part. Walls and lids never (the export opens them).
//   a screwdriver (tool access): every solid wall; every mount piece; its own part's boxes and
//                                earlier fasteners; the boxes and fasteners of the other parts present.
//
// Which parts are present is the caller's business: the checker passes the parts inserted earlier,
// the insertion world lists blockers against all parts and lets the planner choose.
#pragma once

#include "core/model/device.h"
#include "core/model/placed_geometry.h"

#include <vector>

namespace mw {

struct Obstacle {
  enum class Kind : uint8_t { Wall, Mount, Box, Fastener };
  Kind kind = Kind::Wall;
  Shape shape;
  Aabb bounds;
  int owner = -1; // the component (Mount, Box, Fastener); -1 for a wall
  int index = -1; // Wall: index into Enclosure::walls(); Mount: piece; Box: box; Fastener: fastener
};

// What moves, with what it is exempt from.
struct Mover {
  enum class Kind : uint8_t { Box, Fastener, Corridor, Tool };
  Kind kind = Kind::Box;
  int component = -1;
  int index = -1;           // Box, Corridor: the box; Fastener, Tool: the fastener
  bool passesWalls = false; // Box: a port box on its last segment may pass through walls

  static Mover box(int c, int box, bool portOnLastSegment) { return {Kind::Box, c, box, portOnLastSegment}; }
  static Mover fastener(int c, int k) { return {Kind::Fastener, c, k, false}; }
  static Mover corridor(int c, int box) { return {Kind::Corridor, c, box, true}; }
  static Mover tool(int c, int k) { return {Kind::Tool, c, k, false}; }
};

// The rule itself: may `o` block `m`, whatever the geometry and whichever parts are present?
bool mayBlock(const Mover& m, const Obstacle& o);

// The geometry: does s (with bounds sb) overlap o by more than tol?
bool hits(const Shape& s, const Aabb& sb, const Obstacle& o, double tol);

// A layout as obstacles: the solid walls, every mount piece and each placed component's boxes and
// fasteners in their final pose. Shapes point into `device` (walls) and the placed components
// (mount polytopes): both must outlive the set and stay put.
class ObstacleSet {
public:
  // parts[c] == nullptr: component c is not placed (no boxes, fasteners or mount).
  ObstacleSet(const Device& device, const std::vector<const PlacedComponent*>& parts);
  ObstacleSet(const Device& device, const std::vector<PlacedComponent>& parts);

  const std::vector<Obstacle>& walls() const { return walls_; }
  const std::vector<Obstacle>& mounts() const { return mounts_; }
  const std::vector<Obstacle>& parts(int c) const { return parts_[size_t(c)]; } // boxes, then fasteners
  const Aabb& partBounds(int c) const { return partBounds_[size_t(c)]; }
  int size() const { return int(parts_.size()); }

  // The walls, then the mount pieces, that block m's shape s; visit(const Obstacle&) returns false
  // to stop. Returns false when stopped.
  template <class Visit>
  bool fixedBlockers(const Mover& m, const Shape& s, const Aabb& sb, double tol, Visit&& visit) const {
    for (const auto& w : walls_)
      if (mayBlock(m, w) && hits(s, sb, w, tol) && !visit(w)) return false;
    for (const auto& o : mounts_)
      if (mayBlock(m, o) && hits(s, sb, o, tol) && !visit(o)) return false;
    return true;
  }
  // The boxes and fasteners of component b that block m's shape s.
  template <class Visit>
  bool partBlockers(const Mover& m, const Shape& s, const Aabb& sb, double tol, int b, Visit&& visit) const {
    if (sb.gap(partBounds_[size_t(b)]) >= -tol) return true;
    for (const auto& o : parts_[size_t(b)])
      if (mayBlock(m, o) && hits(s, sb, o, tol) && !visit(o)) return false;
    return true;
  }
  // Everything that blocks m's shape s: fixed obstacles, then the parts b with present(b), in
  // component order.
  template <class Present, class Visit>
  bool blockers(const Mover& m, const Shape& s, const Aabb& sb, double tol, Present&& present,
                Visit&& visit) const {
    if (!fixedBlockers(m, s, sb, tol, visit)) return false;
    for (int b = 0; b < size(); ++b)
      if (present(b) && !partBlockers(m, s, sb, tol, b, visit)) return false;
    return true;
  }

private:
  std::vector<Obstacle> walls_, mounts_;
  std::vector<std::vector<Obstacle>> parts_;
  std::vector<Aabb> partBounds_;
};

// How a message names a solid wall: "the wall of face 3" or "keep-out 0's wall".
std::string wallName(const Enclosure& enc, int wall);

} // namespace mw
