#include "core/optim/access_moves.h"

#include "core/geometry/signed_distance.h"

#include <cmath>

namespace mw {
namespace {

// A surface where the outside begins: m . x = o, the device on the side m . x < o.
struct Surface {
  int rotation;
  Vec3 m;
  double o;
  bool hullFace;
};

double support(const Aabb& b, const Vec3& n) {
  const Vec3 c = b.center(), h = 0.5 * b.size();
  return n.dot(c) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
}

} // namespace

bool proposeAccessPose(const Device& device, int c, ComponentState& cs, Rng& rng, const Aabb& innerBox,
                       const AccessMoveOptions& opt) {
  const Component& comp = device.components[size_t(c)];
  std::vector<size_t> ports;
  for (size_t i = 0; i < comp.boxes.size(); ++i)
    if (comp.boxes[i].access) ports.push_back(i);
  if (ports.empty()) return false;
  const size_t port = ports[size_t(rng.below(int(ports.size())))];
  const Access& acc = *comp.boxes[port].access;
  const Enclosure& enc = device.enclosure;

  std::vector<Surface> surfaces;
  for (int r : comp.rotationChoices()) {
    const Vec3 d = axisRotation(r).apply(acc.dir);
    for (const auto& f : enc.faces())
      if (d.dot(f.normal) >= opt.alignment) surfaces.push_back({r, f.normal, f.offset, true});
    for (const auto& k : enc.keepouts()) // the ray enters K through a face whose normal points at it
      for (size_t j = 0; j < k.hull.planeNormals.size(); ++j)
        if (-d.dot(k.hull.planeNormals[j]) >= opt.alignment)
          surfaces.push_back({r, -k.hull.planeNormals[j], -k.hull.planeOffsets[j], false});
  }
  if (surfaces.empty()) return false;
  const Surface& s = surfaces[size_t(rng.below(int(surfaces.size())))];
  const AxisRotation& R = axisRotation(s.rotation);
  const Vec3 d = R.apply(acc.dir);
  const int axis = std::abs(d.x()) > 0.5 ? 0 : std::abs(d.y()) > 0.5 ? 1 : 2;
  cs.rotation = s.rotation;
  cs.mountChoice.clear();
  const Aabb body = R.apply(comp.insideBounds());

  // A new spot along a hull face now and then (a keep-out face is small: stay where the ray meets it).
  if (s.hullFace && rng.chance(opt.lateralResample))
    for (int a = 0; a < 3; ++a) {
      if (a == axis || comp.lock.locksPosition(a)) continue;
      const double lo = innerBox.lo[a] - body.lo[a], hi = innerBox.hi[a] - body.hi[a];
      cs.position[a] = lo <= hi ? rng.uniform(lo, hi) : 0.5 * (lo + hi);
    }
  if (comp.lock.locksPosition(axis)) return true;

  // The port's outer face (grown by the clearance across d) at the current position.
  Aabb grown = R.apply(comp.boxes[port].box).translated(cs.position);
  Vec3 face = grown.center();
  face[axis] = d[axis] > 0 ? grown.hi[axis] : grown.lo[axis];
  const double md = s.m.dot(d);
  if (!(md > 1e-9)) return true;
  const double toSurface = (s.o - s.m.dot(face)) / md;
  const double depth = rng.uniform(0.0, acc.reachFor(enc.wallThickness()));
  double shift = toSurface - depth;
  // Keep the body and screws in the inner volume along d.
  const Aabb at = body.translated(cs.position);
  double most = kInf, least = -kInf;
  for (size_t f = 0; f < enc.faces().size(); ++f) {
    const Vec3& n = enc.faces()[f].normal;
    const double nd = n.dot(d), slack = enc.innerOffset(f) - support(at, n);
    if (nd > 1e-9) most = std::min(most, slack / nd);
    if (nd < -1e-9) least = std::max(least, slack / nd);
  }
  shift = std::max(std::min(shift, most), least);
  if (std::isfinite(shift)) cs.position += shift * d;
  return true;
}

bool entersKeepoutWall(const Device& device, int c, const ComponentState& cs) {
  const auto& ks = device.enclosure.keepouts();
  if (ks.empty()) return false;
  const Component& comp = device.components[size_t(c)];
  const AxisRotation& R = axisRotation(cs.rotation);
  for (const auto& k : ks) {
    const Shape wall = Shape::makePolytope(k.wall);
    for (const auto& b : comp.boxes) {
      if (b.role != BoxRole::Body) continue;
      const Aabb w = R.apply(b.box).translated(cs.position);
      if (w.gap(k.wall.bounds) < 0.0 && overlapsBeyond(Shape::makeBox(w), wall, 0.0)) return true;
    }
    for (const auto& f : comp.fasteners) {
      const Shape s =
          Shape::makeCapsule(R.apply(f.head) + cs.position, R.apply(f.tip()) + cs.position, f.radius);
      if (s.bounds().gap(k.wall.bounds) < 0.0 && overlapsBeyond(s, wall, 0.0)) return true;
    }
  }
  return false;
}

} // namespace mw
