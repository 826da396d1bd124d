// Printed mounts (seed paper eq. 8): convex pieces that hold a component's fastener tips and reach
// a solid wall. Mountwise builds one pillar per screw, choosing for each screw among a coaxial
// boss (continuing the screw to the wall it points at) and four sideways arms (to the wall beside
// the tip), the shortest that reaches a solid wall (a hull face's or a keep-out wall K+) without
// entering its own part or a keep-out.
#pragma once

#include "core/geometry/polytope.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mw {

struct MountPiece {
  Polytope solid;
  int fastener = -1;    // the screw it holds; -1 for a cradle under a part without screws
  int direction = 0;    // MountDirection index the builder used
  int wallFace = -1;    // enclosure face it attaches to, or -1
  int wallKeepout = -1; // keep-out whose wall K+ it attaches to, or -1
};

struct ComponentMount {
  std::vector<MountPiece> pieces;
  // Empty when every piece is sound; otherwise why not (e.g. "screw 1 points at a lid and no
  // solid wall is beside it"). The pieces are then a best effort for display.
  std::string problem;
  bool ok() const { return problem.empty(); }
};

// Direction choices per screw: 0 coaxial, 1..4 sideways (+e1, -e1, +e2, -e2 of the screw frame).
constexpr uint8_t kMountDirections = 5;
constexpr uint8_t kMountAuto = 255; // let the builder pick the shortest sound candidate

} // namespace mw
