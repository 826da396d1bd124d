#include "core/model/placed_geometry.h"

#include <cmath>

namespace mw {

Aabb accessGrownBox(const Aabb& worldBox, const Vec3& dir, double clearance) {
  const int axis = std::abs(dir.x()) > 0.5 ? 0 : std::abs(dir.y()) > 0.5 ? 1 : 2;
  Vec3 grow = Vec3::Constant(clearance);
  grow[axis] = 0.0;
  return Aabb(worldBox.lo - grow, worldBox.hi + grow);
}

void placeComponent(const Device& device, int component, const Vec3& position, int rotation,
                    const std::vector<Vec3>& path, ComponentMount mount, PlacedComponent& out) {
  out.mount = std::move(mount);
  placeComponentAroundMount(device, component, position, rotation, path, out);
}

void placeComponentAroundMount(const Device& device, int component, const Vec3& position, int rotation,
                               const std::vector<Vec3>& path, PlacedComponent& out) {
  const Component& c = device.components[size_t(component)];
  const AxisRotation& R = axisRotation(rotation);
  out.component = component;
  out.position = position;
  out.rotation = rotation;
  out.boxes.resize(c.boxes.size());
  out.isPort.resize(c.boxes.size());
  out.boxBounds = Aabb();
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    out.boxes[i] = R.apply(c.boxes[i].box).translated(position);
    out.isPort[i] = c.boxes[i].role == BoxRole::Port;
    out.boxBounds.extend(out.boxes[i]);
  }

  const double reach = 2.0 * device.enclosure.diameter();
  out.fasteners.resize(c.fasteners.size());
  out.fastenerBounds = Aabb();
  out.fastenerSweepBounds = Aabb();
  for (size_t k = 0; k < c.fasteners.size(); ++k) {
    const Fastener& f = c.fasteners[k];
    PlacedFastener& pf = out.fasteners[k];
    pf.head = R.apply(f.head) + position;
    pf.tip = R.apply(f.tip()) + position;
    pf.dir = R.apply(f.dir);
    pf.radius = f.radius;
    pf.capsule = Shape::makeCapsule(pf.head, pf.tip, f.radius);
    double back = reach + f.length;
    pf.sweep = Shape::makeCapsule(pf.head - back * pf.dir, pf.tip, f.radius);
    out.fastenerBounds.extend(pf.capsule.bounds());
    out.fastenerSweepBounds.extend(pf.sweep.bounds());
  }

  out.path = path;
  const size_t nb = out.boxes.size();
  const size_t ns = out.segmentCount();
  out.sweeps.resize(ns * nb);
  out.sweepBounds = Aabb();
  for (size_t g = 0; g < ns; ++g) {
    Vec3 from = path[g] - position, delta = path[g + 1] - path[g];
    for (size_t i = 0; i < nb; ++i) {
      Shape s = Shape::makeSweptBox(out.boxes[i].translated(from), delta);
      out.sweepBounds.extend(s.bounds());
      out.sweeps[g * nb + i] = s;
    }
  }

  out.access.clear();
  out.accessBounds = Aabb();
  const Enclosure& enc = device.enclosure;
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    if (!c.boxes[i].access) continue;
    const Access& acc = *c.boxes[i].access;
    PlacedAccess a;
    a.box = int(i);
    a.dir = R.apply(acc.dir);
    const int axis = std::abs(a.dir.x()) > 0.5 ? 0 : std::abs(a.dir.y()) > 0.5 ? 1 : 2;
    a.grown = accessGrownBox(out.boxes[i], a.dir, acc.clearance);
    a.face = a.grown.center();
    a.face[axis] = a.dir[axis] > 0 ? a.grown.hi[axis] : a.grown.lo[axis];
    a.reach = acc.reachFor(enc.wallThickness());
    a.exit = enc.exitDistance(a.face, a.dir);
    a.corridor = Shape::makeSweptBox(a.grown, (a.exit + enc.diameter() + 1.0) * a.dir);
    out.accessBounds.extend(a.corridor.bounds());
    out.access.push_back(a);
  }

  out.mountBounds = Aabb();
  for (const auto& p : out.mount.pieces) out.mountBounds.extend(p.solid.bounds);
}

} // namespace mw
