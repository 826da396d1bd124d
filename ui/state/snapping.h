// Snapping of a part moved along one axis (the gizmo arrows): a face of its boxes that comes
// within a few mm of an inner wall of the enclosure (sloped walls too), or of a face of another
// part, jumps there, so parts sit flush against walls and against each other instead of 0.3 mm
// off. The frame loop turns it off while Alt is held. Pure logic over the device model.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"

#include <string>

namespace mw::ui {

struct SnapOptions {
  double distance = 3.0; // mm: how close a face must come to snap
};

struct SnapResult {
  double coordinate = 0.0; // the component origin's coordinate along the axis, snapped or not
  bool snapped = false;
  std::string target; // "the wall", or the other part's name
};

// Where component `c`, its origin at `coordinate` along `axis` (the other coordinates as in
// `state`), snaps: the nearest of its box faces touching an inner wall, touching a face of a
// part it lies against (their extents overlap across the axis), or aligned with a face of a part
// beside it (overlap on one of the other axes), within options.distance.
SnapResult snapAlongAxis(const Device& device, const DesignState& state, int c, int axis, double coordinate,
                         const SnapOptions& options = {});

// World bounds of the boxes of component `c` at its pose in `state` (fasteners aside).
Aabb partBounds(const Device& device, const DesignState& state, int c);

} // namespace mw::ui
