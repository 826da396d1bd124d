// The insertion-direction map of one component: which straight insertion directions on the
// sphere are collision-free given the parts already inserted before it. This is the motion cone
// of the thesis (§3.4) computed for finite translations rather than infinitesimal ones: a
// direction is free when the whole straight approach along it (from outside the hull to the
// final pose, then the slide) meets no solid wall, no mount and no part present.
//
// The map is a latitude-longitude grid in the design's own approach angles (seed paper eq. 7):
// u = (cos a cos b, cos a sin b, sin a), a in [-90, 90] (a = -90: straight down), b in
// [-180, 180). A 2-degree grid has 90 x 180 cells; each cell is judged at its centre.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"
#include "core/plan/insertion_world.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mw {

class CancelToken; // core/optim/cancel_token.h

enum class DirectionStatus : uint8_t {
  Free,  // collision-free straight insertion
  Wall,  // meets a solid wall
  Mount, // meets a mount piece (blocker = its owner)
  Part,  // meets a part inserted before (blocker = the first such part)
};
const char* directionStatusName(DirectionStatus s);

// The verdict of one approach sweep: wall first, then a mount, then the first present part.
struct DirectionVerdict {
  DirectionStatus status = DirectionStatus::Free;
  int blocker = -1; // the mount's owner or the part (-1: none)
  int wall = -1;    // Wall: index into Enclosure::walls() (a keep-out wall K+ included); -1 otherwise
};
DirectionVerdict directionVerdict(const SweepHits& hits, const std::vector<char>& present);

struct DirectionCell {
  Vec3 direction = Vec3::Zero();  // travel direction into the enclosure
  double alpha = 0.0, beta = 0.0; // radians
  DirectionStatus status = DirectionStatus::Free;
  int blocker = -1;
  int wall = -1;     // Wall: index into Enclosure::walls(), so that a keep-out wall K+ can be named
  int clearance = 0; // grid steps to the nearest non-free cell (free cells; 0 otherwise)
};

struct InsertionMapOptions {
  double stepDeg = 2.0;
  InsertionWorldOptions world;
  const CancelToken* cancel = nullptr; // checked between rows of directions; none: never cancelled
};

struct InsertionMap {
  int component = -1;
  int rows = 0, cols = 0; // rows over alpha, columns over beta
  double stepDeg = 0.0;
  std::vector<DirectionCell> cells; // row-major
  // Direction-independent parts of the insertion: when these are blocked no direction helps.
  std::vector<int> slideBlockers;    // present parts on the slide
  bool slideFixedBlocked = false;    // the slide meets a wall or a mount
  std::vector<int> fastenerBlockers; // present parts on the fasteners' insertions
  bool fastenersFixedBlocked = false;
  double seconds = 0.0;
  bool cancelled = false; // stopped by the token: the cells are incomplete, do not use them

  const DirectionCell& at(int row, int col) const { return cells[size_t(row * cols + col)]; }
  int freeCount() const;
  // Free solid angle over 4 pi (cells weighted by cos alpha).
  double freeFraction() const;
  // The free cell deepest inside the free region (most clearance), nearest a lid on ties; -1 if none.
  int bestCell(const Device& device) const;
  // True when some direction is free and the slide and fasteners are clear.
  bool insertable() const;
};

// `before`: the components present when `component` goes in (any order; the component itself is
// ignored if listed). The layout (poses, mounts) comes from `layout`.
InsertionMap insertionDirectionMap(const Device& device, const Design& layout, int component,
                                   const std::vector<int>& before, const InsertionMapOptions& opt = {});
// Same on a world built once (the GUI keeps one per layout).
InsertionMap insertionDirectionMap(const InsertionWorld& world, int component, const std::vector<int>& before,
                                   double stepDeg = 2.0, const CancelToken* cancel = nullptr);

// The components inserted before `component` in the design's order.
std::vector<int> partsBefore(const Design& design, int component);

} // namespace mw
