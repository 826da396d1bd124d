// Panel parts (Holding::Panel: pushbuttons, toggle and slide switches, DC jacks, LEDs in clips) are
// held by the wall they pass through: a nut or a clip on the bushing clamps the wall between itself
// and the part's shoulder. A part is seated when, for one of its access ports, the wall (or closed
// lid) that the port's access ray leaves the hull through faces the port (normal . dir >= minCos) and
// some box of the part passes through that wall's inner surface by at least `engage` (the bushing
// in the hole). The nut is a bought part; the wall gets the hole from the access opening.
#pragma once

#include "core/model/placed_geometry.h"

namespace mw {

struct PanelSeatOptions {
  double engage = 1.0; // mm a box must reach past the wall's inner surface (capped at the wall)
  double minCos = 0.7; // the wall may be slanted up to about 45 degrees to the port's direction
  double tolerance = 1e-6;
};

struct PanelSeat {
  bool seated = false;
  int face = -1;           // the hull face (wall or lid) the port passes through; -1: none faces it
  int access = -1;         // index into PlacedComponent::access
  Vec3 dir = Vec3::Zero(); // the port's world direction
  // How far to move the part along dir to seat it (0 when seated); negative when it cannot be
  // seated that way (its body would leave the inner volume first).
  double shift = -1.0;
};

PanelSeat panelSeat(const Device& device, const PlacedComponent& part, const PanelSeatOptions& opt = {});

} // namespace mw
