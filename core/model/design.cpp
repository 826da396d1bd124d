#include "core/model/design.h"

#include "core/model/device.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mw {

const Placement* Design::placementOf(int component) const {
  for (const auto& p : placements)
    if (p.component == component) return &p;
  return nullptr;
}

Vec3 approachDirection(double alpha, double beta) {
  return Vec3(std::cos(alpha) * std::cos(beta), std::cos(alpha) * std::sin(beta), std::sin(alpha));
}

void approachAngles(const Vec3& direction, double& alpha, double& beta) {
  Vec3 u = direction.normalized();
  alpha = std::asin(std::clamp(u.z(), -1.0, 1.0));
  double c = std::hypot(u.x(), u.y());
  beta = c > 1e-12 ? std::atan2(u.y(), u.x()) : 0.0;
}

std::vector<Vec3> buildPath(const Device& device, int component, const ComponentState& state,
                            const PathOptions& opt) {
  const Component& comp = device.components[size_t(component)];
  const AxisRotation& R = axisRotation(state.rotation);
  const Vec3 x = state.position;
  Vec3 slide = Vec3::Zero();
  if (comp.slide) slide = R.apply(comp.slide->dir) * comp.slide->length;
  const Vec3 q = x - slide;
  const Vec3 u = approachDirection(state.alpha, state.beta);
  // Back off along u until a plane normal to u separates every box from the hull.
  double boxMax = -kInf;
  for (const auto& b : comp.boxes) {
    Aabb w = R.apply(b.box).translated(q);
    Vec3 c = w.center(), h = 0.5 * w.size();
    boxMax = std::max(boxMax,
                      u.dot(c) + std::abs(u.x()) * h.x() + std::abs(u.y()) * h.y() + std::abs(u.z()) * h.z());
  }
  double hullMin = kInf;
  for (const auto& v : device.enclosure.hull().vertices) hullMin = std::min(hullMin, u.dot(v));
  double r = std::max(0.0, boxMax - hullMin) + opt.startClearance;
  std::vector<Vec3> path;
  path.push_back(q - r * u);
  if (comp.slide) path.push_back(q);
  path.push_back(x);
  return path;
}

void applyLocks(const Device& device, int component, ComponentState& state) {
  const Lock& lock = device.components[size_t(component)].lock;
  for (int a = 0; a < 3; ++a)
    if (lock.locksPosition(a)) state.position[a] = lock.value(a);
  if (lock.rotation) state.rotation = *lock.rotation;
}

std::vector<int> heuristicOrder(const Device& device, const DesignState& state) {
  const Enclosure& enc = device.enclosure;
  Vec3 n = Vec3(0, 0, 1);
  double d = enc.bounds().hi.z();
  if (enc.mainLid() >= 0) {
    n = enc.faces()[size_t(enc.mainLid())].normal;
    d = enc.faces()[size_t(enc.mainLid())].offset;
  }
  std::vector<int> order = state.order;
  if (order.empty()) {
    order.resize(device.components.size());
    std::iota(order.begin(), order.end(), 0);
  }
  std::vector<double> depth(device.components.size(), 0.0);
  for (int c : order) depth[size_t(c)] = d - n.dot(state.components[size_t(c)].position);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return depth[size_t(a)] > depth[size_t(b)]; });
  return order;
}

DesignState initialState(const Device& device) {
  DesignState s;
  const size_t n = device.components.size();
  s.components.resize(n);
  Vec3 centre = Vec3::Zero();
  for (const auto& v : device.enclosure.inner().vertices) centre += v;
  if (!device.enclosure.inner().vertices.empty()) centre /= double(device.enclosure.inner().vertices.size());
  Vec3 down = device.enclosure.mainLid() >= 0
                  ? -device.enclosure.faces()[size_t(device.enclosure.mainLid())].normal
                  : Vec3(0, 0, -1);
  for (size_t c = 0; c < n; ++c) {
    auto& cs = s.components[c];
    cs.position = centre;
    cs.rotation = 0;
    approachAngles(down, cs.alpha, cs.beta);
    applyLocks(device, int(c), cs);
  }
  s.order.resize(n);
  std::iota(s.order.begin(), s.order.end(), 0);
  s.order = heuristicOrder(device, s);
  return s;
}

DesignState stateFromDesign(const Device& device, const Design& design) {
  DesignState s = initialState(device);
  s.order.clear();
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size()) continue;
    auto& cs = s.components[size_t(p.component)];
    cs.position = p.position;
    if (p.rotation >= 0) cs.rotation = p.rotation;
    // The approach segment is the last one before the slide (or the last one).
    const Component& comp = device.components[size_t(p.component)];
    size_t n = p.path.size();
    if (n >= 2) {
      size_t end = comp.slide && n >= 3 ? n - 2 : n - 1;
      Vec3 d = p.path[end] - p.path[end - 1];
      if (d.norm() > 1e-9) approachAngles(d, cs.alpha, cs.beta);
    }
    // The mount directions are not in the file, only the pieces: find the choices that rebuild them.
    if (size_t(p.component) < design.mounts.size() && p.rotation >= 0)
      cs.mountChoice = recoverMountChoices(device, p.component, cs.position, cs.rotation,
                                           design.mounts[size_t(p.component)]);
    s.order.push_back(p.component);
  }
  // Components the file lacks go last, in device order.
  for (size_t c = 0; c < device.components.size(); ++c)
    if (std::find(s.order.begin(), s.order.end(), int(c)) == s.order.end()) s.order.push_back(int(c));
  return s;
}

Design realizeDesign(const Device& device, const DesignState& state, const MountOptions& mountOpt,
                     const PathOptions& pathOpt) {
  Design d;
  d.device = device.name;
  d.mounts.resize(device.components.size());
  for (int c : state.order) {
    const ComponentState& cs = state.components[size_t(c)];
    Placement p;
    p.component = c;
    p.position = cs.position;
    p.rotation = cs.rotation;
    p.rotationMatrix = axisRotation(cs.rotation).matrix();
    p.path = buildPath(device, c, cs, pathOpt);
    d.placements.push_back(std::move(p));
    d.mounts[size_t(c)] = buildMount(device, c, cs.position, cs.rotation, cs.mountChoice, mountOpt);
  }
  return d;
}

} // namespace mw
