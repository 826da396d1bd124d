#include "core/model/component.h"

#include <algorithm>

namespace mw {

const char* holdingName(Holding h) {
  switch (h) {
  case Holding::Auto:
    return "auto";
  case Holding::Screws:
    return "screws";
  case Holding::Panel:
    return "panel";
  case Holding::Clip:
    return "clip";
  case Holding::Cradle:
    return "cradle";
  case Holding::Wedge:
    return "wedge";
  }
  return "?";
}

bool parseHolding(const std::string& s, Holding& out) {
  for (Holding h :
       {Holding::Auto, Holding::Screws, Holding::Panel, Holding::Clip, Holding::Cradle, Holding::Wedge})
    if (s == holdingName(h)) {
      out = h;
      return true;
    }
  return false;
}

Holding Component::effectiveHolding() const {
  if (holding != Holding::Auto) return holding;
  if (!fasteners.empty() && mount) return Holding::Screws;
  if (mount) return Holding::Cradle;
  // No screws, no printed piece, a port a finger or a cable reaches through a wall: a switch, a
  // jack or an LED, which a real maker fits in the wall with its nut or clip.
  const bool port =
      std::any_of(boxes.begin(), boxes.end(), [](const ComponentBox& b) { return b.role == BoxRole::Port; });
  return fasteners.empty() && port ? Holding::Panel : Holding::Wedge;
}

double Component::bodyVolume() const {
  double v = 0.0;
  for (const auto& b : boxes)
    if (b.role == BoxRole::Body) v += b.box.volume();
  return v;
}

Aabb Component::localBounds() const {
  Aabb r;
  for (const auto& b : boxes) r.extend(b.box);
  for (const auto& f : fasteners) {
    r.extend(Aabb(f.head, f.head).inflated(f.radius));
    r.extend(Aabb(f.tip(), f.tip()).inflated(f.radius));
  }
  return r;
}

Aabb Component::insideBounds() const {
  Aabb r;
  for (const auto& b : boxes)
    if (b.role == BoxRole::Body) r.extend(b.box);
  for (const auto& f : fasteners) {
    r.extend(Aabb(f.head, f.head).inflated(f.radius));
    r.extend(Aabb(f.tip(), f.tip()).inflated(f.radius));
  }
  return r;
}

std::vector<int> Component::rotationChoices() const {
  if (lock.rotation) return {*lock.rotation};
  return allowedRotations(rotations);
}

bool Component::hasAccess() const {
  for (const auto& b : boxes)
    if (b.access) return true;
  return false;
}

std::string Component::boxLabel(size_t i) const {
  const ComponentBox& b = boxes[i];
  if (!b.name.empty()) return b.name;
  return std::string(b.role == BoxRole::Port ? "port box " : "box ") + std::to_string(i);
}

} // namespace mw
