// Internal to core/export: solids the export adds on its own (lid bosses, and gussets under mount
// pieces and bosses that would need support in the print orientation), and what they must stay
// clear of. Not part of the design file: the design stays as the optimizer or the user made it.
#pragma once

#include "core/geometry/convex_hull.h"
#include "core/model/device.h"
#include "core/model/placed_geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace mw::exportdetail {

// What an added solid must stay clear of: the rules a mount piece obeys in the checker (spec rules
// 2, 3, 5 and 6, same 0.05 mm tolerance). Every component box (the owner's too: a part rests on its
// mount), every insertion sweep, every fastener and its insertion sweep except the owner's, every
// access corridor, every keep-out K. So a gusset that is clear could be a mount piece of the design.
class PrintedClearance {
public:
  PrintedClearance(const Device& device, const std::vector<PlacedComponent>& parts);
  // Empty when `solid` is clear; otherwise what it runs into ("the box of 'battery'").
  std::string blocker(const ConvexHull& solid, int owner) const;
  bool clear(const ConvexHull& solid, int owner) const { return blocker(solid, owner).empty(); }
  // Whether p is printed material of the enclosure body: a solid wall of the hull (not a lid) or a
  // keep-out wall K+, outside every keep-out K.
  bool printedWallAt(const Vec3& p) const;

private:
  const Device& device_;
  const std::vector<PlacedComponent>& parts_;
};

struct GussetOptions {
  // The gusset's underside leans this far from vertical at most: 5 degrees inside the 45-degree
  // limit of the printability report, so that rounding to the STL's floats never tips it over.
  double maxOverhangDeg = 40.0;
  double touch = 0.01; // a piece within this of a wall's surface rests on it (mm)
};

// The piece (convex, world frame) with a gusset under it in the print orientation `down`: the
// convex hull of the piece and of its points dropped along `down` by their distance from a solid wall
// that is vertical in that orientation and that the piece touches, over tan(maxOverhangDeg); so its
// underside slopes down to the wall no flatter than that. Clipped to the hull. Of the walls that
// fit (the gusset is clear and its foot lands on printed wall) the smallest gusset; nothing, with
// `why`, when none does.
std::optional<ConvexHull> gussetUnder(const ConvexHull& piece, const Vec3& down, const Device& device,
                                      const PrintedClearance& clearance, int owner, std::string& why,
                                      const GussetOptions& opt = {});

} // namespace mw::exportdetail
