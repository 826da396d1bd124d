// Tool access (the seed paper's limit "we did not model the space needed for hands"): every screw
// needs a screwdriver, a cylinder coaxial with the screw and outside its head (from the head back
// against the screw's direction), as thick as the driver that fits the screw (ISO 7045 recess
// sizes: an M2 takes a PH0 on a 3 mm shaft, an M3 a PH1) unless a radius is given. When the screw
// goes in, the cylinder must be free of every part present then (earlier components, the screw's
// own component, its earlier screws, all mounts) and of the solid walls (keep-out walls K+
// included; the rule lives in core/check/blocking_rule.h), so that it reaches out
// through a lid opening. A box of the screw's own component that contains the screw's head is the
// exception: the screw goes through it by design (boxes are envelopes: a board's box includes its
// headers, but the board is open above its mounting holes). The check command prints these as
// warnings; the optimizer may add them to its cost on request.
#pragma once

#include "core/geometry/polytope.h"
#include "core/model/design.h"
#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

class CancelToken; // core/optim/cancel_token.h

struct ToolAccessOptions {
  double radius = 0.0;     // shaft radius (mm); 0: the driver that fits each screw (screwdriverRadius)
  double length = 120.0;   // from the head outward (mm)
  double standoff = 0.0;   // gap between the screw head point and the tool's tip (mm)
  int sides = 16;          // the cylinder is a prism circumscribing it (conservative by < 2%)
  double tolerance = 0.05; // penetration still counted as touching (the spec's)
  bool requireReachOutside = true;     // the tool's far end must be outside the hull
  const CancelToken* cancel = nullptr; // checked between screws; a cancelled check lists only some
};

enum class ToolAccessKind {
  Wall,  // the tool meets a solid wall
  Mount, // ... a mount piece
  Part,  // ... a component present when the screw goes in (its own included)
  Screw, // ... a fastener already in
  Reach, // the tool is too short to reach out of the enclosure
};
const char* toolAccessKindName(ToolAccessKind k);

struct ToolAccessIssue {
  int component = -1; // the screw's component
  int fastener = -1;  // index in the component's fasteners
  ToolAccessKind kind = ToolAccessKind::Part;
  int other = -1;      // the component met (Part, Screw) or the mount's owner (Mount); -1 otherwise
  double amount = 0;   // penetration (mm); for Reach, how far inside the hull the tool ends
  std::string message; // "tool access: the screwdriver of battery screw 1 hits controller by 2.300 mm"
};

std::vector<ToolAccessIssue> checkToolAccess(const Device& device, const Design& design,
                                             const ToolAccessOptions& opt);

// The shaft radius (mm) of the screwdriver that fits a screw of thread radius `screwRadius`, by the
// ISO 7045 cross-recess size and the blade of that size (ISO 8764-1): up to M2 a PH0 (3 mm shaft),
// M2.5-M3 a PH1 (4.5 mm), M3.5-M5 a PH2 (6 mm), larger a PH3 (8 mm). (PH1 was once counted as 5 mm,
// which made a standard micro servo's flange screws, 2.35 mm from its body, undrivable.)
double screwdriverRadius(double screwRadius);

// The radius the check uses for a screw: opt.radius when it is set, else screwdriverRadius.
double toolRadius(const ToolAccessOptions& opt, double screwRadius);

// The screwdriver solid of `radius` for a screw at `head` inserted along `dir` (for drawing).
Polytope screwdriverSolid(const Vec3& head, const Vec3& dir, double radius, const ToolAccessOptions& opt);

} // namespace mw
