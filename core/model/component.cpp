#include "core/model/component.h"

namespace mw {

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
