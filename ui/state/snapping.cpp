#include "ui/state/snapping.h"

#include "core/model/rotation.h"

#include <cmath>
#include <limits>

namespace mw::ui {
namespace {

std::string nameOf(const Component& c) { return c.name.empty() ? c.id : c.name; }

bool overlaps(const Aabb& a, const Aabb& b, int axis) {
  return a.lo[axis] < b.hi[axis] && b.lo[axis] < a.hi[axis];
}

// Largest n . x over the box's corners.
double support(const Aabb& b, const Vec3& n) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s += n[k] * (n[k] > 0 ? b.hi[k] : b.lo[k]);
  return s;
}

} // namespace

Aabb partBounds(const Device& dev, const DesignState& state, int c) {
  const Component& comp = dev.components[size_t(c)];
  const ComponentState& cs = state.components[size_t(c)];
  const AxisRotation r = axisRotation(cs.rotation);
  Aabb out;
  out.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  out.hi = -out.lo;
  for (const ComponentBox& b : comp.boxes) {
    const Aabb w = r.apply(b.box);
    out.lo = out.lo.cwiseMin(w.lo + cs.position);
    out.hi = out.hi.cwiseMax(w.hi + cs.position);
  }
  return out;
}

SnapResult snapAlongAxis(const Device& dev, const DesignState& state, int c, int axis, double coordinate,
                         const SnapOptions& o) {
  SnapResult best;
  best.coordinate = coordinate;
  if (c < 0 || size_t(c) >= dev.components.size() || size_t(c) >= state.components.size() || axis < 0 ||
      axis > 2)
    return best;
  DesignState moved = state;
  moved.components[size_t(c)].position[axis] = coordinate;
  const Aabb me = partBounds(dev, moved, c);
  double bestShift = o.distance + 1e-9;
  auto consider = [&](double shift, const std::string& target) {
    if (std::abs(shift) < std::abs(bestShift)) {
      bestShift = shift;
      best.coordinate = coordinate + shift;
      best.snapped = true;
      best.target = target;
    }
  };
  // Inner walls: the shift along the axis that makes the box touch the plane from inside.
  const Enclosure& enc = dev.enclosure;
  for (size_t k = 0; k < enc.faces().size(); ++k) {
    const Vec3& n = enc.faces()[k].normal;
    if (std::abs(n[axis]) < 0.2) continue; // nearly parallel to the motion: it never reaches it
    consider((enc.innerOffset(k) - support(me, n)) / n[axis], "the wall");
  }
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  for (int j = 0; j < int(dev.components.size()); ++j) {
    if (j == c || size_t(j) >= state.components.size()) continue;
    const Aabb other = partBounds(dev, state, j);
    const bool across1 = overlaps(me, other, a1), across2 = overlaps(me, other, a2);
    const std::string name = nameOf(dev.components[size_t(j)]);
    if (across1 && across2) { // in line: flush against it from either side
      consider(other.lo[axis] - me.hi[axis], name);
      consider(other.hi[axis] - me.lo[axis], name);
    }
    if (across1 || across2) { // beside it: line the faces up
      consider(other.lo[axis] - me.lo[axis], name);
      consider(other.hi[axis] - me.hi[axis], name);
    }
  }
  return best;
}

} // namespace mw::ui
