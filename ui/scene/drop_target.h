// Where a part dragged from the palette lands: on the floor under the cursor, or on the top of the
// part under it, never on the glass. The enclosure is drawn transparent, so the first thing the
// pointer's ray meets is usually the lid: a drop there used to land at the front of the box
// (issue 16, item 3). Pure logic over the camera ray and the device's inner volume.
#pragma once

#include "render/math/ray.h"
#include "ui/state/app_state.h"

#include <glm/vec3.hpp>

namespace mw::ui {

struct DropTarget {
  glm::vec3 point{0.0f}; // addComponent's `where`: the footprint centre, z the height it rests at
  bool onPart = false;   // on top of a component rather than on the floor
  int part = -1;         // that component
};

// The ray through the pointer (Camera::screenRay):
// - the first component (or mount) it hits inside the case: on its top face, the point there; on a
//   side face, the floor below that point;
// - else where it leaves the inner volume, dropped to the floor (looking down at an empty floor,
//   that is the floor itself; through a wall, the floor along that wall);
// - else where it meets the floor's plane; with no enclosure, the camera target's plane.
DropTarget dropTarget(const AppState& state, const render::Ray& ray);

} // namespace mw::ui
