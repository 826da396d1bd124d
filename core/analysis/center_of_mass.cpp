#include "core/analysis/center_of_mass.h"

#include "core/geometry/convex_hull.h"

#include <cstdio>

namespace mw {

namespace {

constexpr double kPerCubicMm = 1e-3; // g/cm^3 -> g/mm^3

// Volume (mm^3, as `mass`) and first moment of a closed, outward-oriented triangle surface: signed
// tetrahedra from a point on it.
MassSum hullVolume(const ConvexHull& h) {
  MassSum s;
  if (h.vertices.empty()) return s;
  const Vec3& o = h.vertices[0];
  for (const auto& t : h.triangles) {
    const Vec3 &a = h.vertices[size_t(t[0])], &b = h.vertices[size_t(t[1])], &c = h.vertices[size_t(t[2])];
    const double v = (a - o).dot((b - o).cross(c - o)) / 6.0;
    s.add(v, (o + a + b + c) / 4.0);
  }
  return s;
}

MassSum scaled(const MassSum& volume, double density) {
  MassSum s;
  s.mass = volume.mass * density * kPerCubicMm;
  s.moment = volume.moment * density * kPerCubicMm;
  return s;
}

} // namespace

double partMass(const Component& c, const MassOptions& opt, bool* estimated) {
  if (estimated) *estimated = !c.massGrams.has_value();
  if (c.massGrams) return *c.massGrams;
  double v = c.bodyVolume();
  if (v <= 0)
    for (const auto& b : c.boxes) v += b.box.volume();
  return v * opt.estimateDensity * kPerCubicMm;
}

Vec3 partCentroid(const Component& c) {
  MassSum body, all;
  for (const auto& b : c.boxes) {
    all.add(b.box.volume(), b.box.center());
    if (b.role == BoxRole::Body) body.add(b.box.volume(), b.box.center());
  }
  return body.mass > 0 ? body.center() : all.center();
}

MassSum convexSolidMass(const std::vector<Vec3>& points, double density) {
  auto h = convexHull(points);
  if (!h) return MassSum();
  return scaled(hullVolume(*h), density);
}

MassModel::MassModel(const Device& device, const MassOptions& opt) : opt_(opt) {
  parts_.resize(device.components.size());
  for (size_t c = 0; c < device.components.size(); ++c) {
    const Component& comp = device.components[c];
    Part& p = parts_[c];
    bool est = false;
    p.mass = partMass(comp, opt, &est);
    if (est) estimated_.push_back(int(c));
    p.centroid = partCentroid(comp);
    if (opt.fasteners)
      for (const auto& f : comp.fasteners)
        p.fasteners.add(kPi * f.radius * f.radius * f.length * opt.fastenerDensity * kPerCubicMm,
                        0.5 * (f.head + f.tip()));
  }
  if (opt.enclosure) {
    MassSum shell = hullVolume(device.enclosure.hull());
    const MassSum inner = hullVolume(device.enclosure.inner());
    shell.mass -= inner.mass;
    shell.moment -= inner.moment;
    enclosure_ = scaled(shell, opt.printDensity * opt.printFill);
  }
}

MassSum MassModel::component(int c, const Vec3& position, const Mat3& rotation) const {
  const Part& p = parts_[size_t(c)];
  MassSum s;
  s.add(p.mass, rotation * p.centroid + position);
  if (p.fasteners.mass > 0) s.add(p.fasteners.mass, rotation * p.fasteners.center() + position);
  return s;
}

MassSum MassModel::component(int c, const Vec3& position, int rotation) const {
  return component(c, position, axisRotation(rotation).matrix());
}

MassSum MassModel::mount(const ComponentMount& m) const {
  MassSum s;
  if (!opt_.mounts) return s;
  for (const auto& piece : m.pieces)
    s.add(convexSolidMass(piece.solid.vertices, opt_.printDensity * opt_.printFill));
  return s;
}

MassProperties centerOfMass(const Device& device, const Design& design, const MassOptions& opt) {
  MassModel model(device, opt);
  MassProperties r;
  r.estimated = model.estimated();
  MassSum total = model.enclosure();
  r.enclosureMass = model.enclosure().mass;
  std::vector<char> placed(device.components.size(), 0);
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size() || placed[size_t(p.component)])
      continue; // a repeated placement is the checker's to report, counted once here
    placed[size_t(p.component)] = 1;
    const Mat3 rot = p.rotation >= 0 ? axisRotation(p.rotation).matrix() : p.rotationMatrix;
    const MassSum s = model.component(p.component, p.position, rot);
    total.add(s);
    r.fastenersMass += model.part(p.component).fasteners.mass;
    r.partsMass += model.part(p.component).mass;
  }
  for (size_t c = 0; c < device.components.size(); ++c)
    if (!placed[c]) r.unplaced.push_back(int(c));
  for (size_t c = 0; c < design.mounts.size(); ++c) {
    const MassSum m = model.mount(design.mounts[c]);
    r.mountsMass += m.mass;
    total.add(m);
  }
  r.mass = total.mass;
  r.center = total.center();
  if (device.balance) r.balanceDistance = device.balance->distance(r.center);
  return r;
}

std::string massSummary(const Device& device, const MassProperties& m, const MassOptions& opt) {
  char buf[320];
  std::snprintf(
      buf, sizeof buf,
      "centre of mass (%.1f, %.1f, %.1f) mm, %.0f g (parts %.0f, screws %.0f, mounts %.0f, enclosure %.0f)",
      m.center.x(), m.center.y(), m.center.z(), m.mass, m.partsMass, m.fastenersMass, m.mountsMass,
      m.enclosureMass);
  std::string s = buf;
  if (!m.estimated.empty()) {
    std::snprintf(buf, sizeof buf, "; mass estimated from the body volume at %.2g g/cm^3 for ",
                  opt.estimateDensity);
    s += buf;
    for (size_t i = 0; i < m.estimated.size(); ++i)
      s += (i ? ", " : "") + device.components[size_t(m.estimated[i])].id;
  }
  if (m.balanceDistance) {
    std::snprintf(buf, sizeof buf, "; balance goal distance %.2f mm", *m.balanceDistance);
    s += buf;
  }
  return s;
}

} // namespace mw
