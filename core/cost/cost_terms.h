// The terms of J, enumerated once for every visitor (CostModel::visitSelf / visitPair): the cost
// (cost_model.cpp) and the analytic gradient (cost_gradient.cpp) see the same shape pairs, so the
// gradient cannot drift from the cost it differentiates. Include only from those two files.
#pragma once

#include "core/cost/cost_model.h"

#include <algorithm>
#include <cmath>

namespace mw {

template <class V>
void CostModel::visitSelf(const PlacedComponent& p, V& v) const {
  const Enclosure& enc = device_.enclosure;
  const auto& faces = enc.faces();
  const double eps = cost_.margin();
  const ShapeRef rigid{&p, ShapeRole::Rigid, 0}, fixed{};
  auto mountRef = [&](size_t k) { return ShapeRef{&p, ShapeRole::Mount, int(k)}; };
  // J_b: body boxes and screws inside the inner volume.
  for (size_t i = 0; i < p.boxes.size(); ++i) {
    if (p.isPort[i]) continue;
    Vec3 c = p.boxes[i].center(), h = 0.5 * p.boxes[i].size();
    for (size_t f = 0; f < faces.size(); ++f) {
      const Vec3& n = faces[f].normal;
      double slack = enc.innerOffset(f) -
                     (n.dot(c) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z());
      if (slack < eps) v.slack(slack, SlackRef{&p, n, -1});
    }
  }
  for (const auto& f : p.fasteners)
    for (size_t k = 0; k < faces.size(); ++k) {
      const Vec3& n = faces[k].normal;
      double slack = enc.innerOffset(k) - std::max(n.dot(f.head), n.dot(f.tip)) - f.radius;
      if (slack < eps) v.slack(slack, SlackRef{&p, n, -1});
    }
  // J_b of keep-outs: body boxes and screws stay out of each keep-out wall K+, mount pieces out of K.
  for (size_t q = 0; q < keepoutWalls_.size(); ++q) {
    for (size_t i = 0; i < p.boxes.size(); ++i)
      if (!p.isPort[i])
        v.shapes(Shape::makeBox(p.boxes[i]), p.boxes[i], rigid, keepoutWalls_[q], keepoutWallBounds_[q],
                 fixed);
    for (const auto& f : p.fasteners)
      v.shapes(f.capsule, f.capsule.bounds(), rigid, keepoutWalls_[q], keepoutWallBounds_[q], fixed);
    for (size_t k = 0; k < p.mount.pieces.size(); ++k)
      if (p.mount.pieces[k].solid.bounds.gap(keepoutBounds_[q]) < 0.0)
        v.contact(p.mountShape(k), mountRef(k), keepouts_[q], fixed);
  }
  // Rule 6: each access port within its reach of the outside (the slack is C^2 through o), and its
  // corridor clear of the part's own mount.
  for (size_t x = 0; x < p.access.size(); ++x) {
    const auto& a = p.access[x];
    const double slack = -a.excess();
    if (slack < eps) v.slack(slack, SlackRef{&p, Vec3::Zero(), int(x)});
    const Aabb cb = a.corridor.bounds();
    for (size_t k = 0; k < p.mount.pieces.size(); ++k)
      v.shapes(a.corridor, cb, ShapeRef{&p, ShapeRole::Corridor, int(x)}, p.mountShape(k),
               p.mount.pieces[k].solid.bounds, mountRef(k));
  }
  // Sweeps against the solid walls and the part's own mount.
  const size_t ns = p.segmentCount();
  for (size_t g = 0; g < ns; ++g)
    for (size_t i = 0; i < p.boxes.size(); ++i) {
      const Shape& s = p.sweep(g, i);
      const ShapeRef sr{&p, ShapeRole::Sweep, int(g)};
      Aabb sb = s.bounds();
      if (!(p.isPort[i] && g + 1 == ns))
        for (size_t w = 0; w < walls_.size(); ++w) v.shapes(s, sb, sr, walls_[w], wallBounds_[w], fixed);
      for (size_t k = 0; k < p.mount.pieces.size(); ++k) v.contact(s, sr, p.mountShape(k), mountRef(k));
    }
  for (size_t k = 0; k < p.fasteners.size(); ++k) {
    const Shape& s = p.fasteners[k].sweep;
    Aabb sb = s.bounds();
    for (size_t w = 0; w < walls_.size(); ++w) v.shapes(s, sb, rigid, walls_[w], wallBounds_[w], fixed);
    for (size_t j = 0; j < k; ++j) {
      const Shape& o = p.fasteners[j].capsule;
      v.shapes(s, sb, rigid, o, o.bounds(), rigid);
    }
  }
  if (!p.mount.ok()) v.mountFailure(p);
}

template <class V>
void CostModel::visitPair(const PlacedComponent& e, const PlacedComponent& l, V& v) const {
  const double eps = cost_.margin();
  const ShapeRef eRigid{&e, ShapeRole::Rigid, 0}, lRigid{&l, ShapeRole::Rigid, 0};
  Aabb eStatic = e.boxBounds;
  eStatic.extend(e.fastenerBounds);
  eStatic.extend(e.mountBounds);
  const size_t lBoxes = std::max<size_t>(1, l.boxes.size()), eBoxes = std::max<size_t>(1, e.boxes.size());
  // The later part's sweeps against everything of the earlier part.
  // One sweep of l against the earlier part's boxes, fasteners and mount pieces.
  auto sweepAgainstEarlier = [&](const Shape& s, const ShapeRef& sr) {
    const Aabb sb = s.bounds();
    if (sb.gap(eStatic) >= eps) return;
    for (const auto& b : e.boxes) v.shapes(s, sb, sr, Shape::makeBox(b), b, eRigid);
    for (const auto& f : e.fasteners) v.shapes(s, sb, sr, f.capsule, f.capsule.bounds(), eRigid);
    for (size_t k = 0; k < e.mount.pieces.size(); ++k)
      v.shapes(s, sb, sr, e.mountShape(k), e.mount.pieces[k].solid.bounds,
               ShapeRef{&e, ShapeRole::Mount, int(k)});
  };
  if (!l.sweepBounds.empty() && l.sweepBounds.gap(eStatic) < eps)
    for (size_t si = 0; si < l.sweeps.size(); ++si)
      sweepAgainstEarlier(l.sweeps[si], ShapeRef{&l, ShapeRole::Sweep, int(si / lBoxes)});
  if (!l.fastenerSweepBounds.empty() && l.fastenerSweepBounds.gap(eStatic) < eps)
    for (const auto& f : l.fasteners) sweepAgainstEarlier(f.sweep, lRigid);
  // Access corridors (rule 6), whichever part comes first: each part's against the other's boxes,
  // screws and mount.
  visitAccess(e, l, v);
  visitAccess(l, e, v);
  // The earlier part was inserted past the later part's mount, which exists from the start.
  if (!l.mount.pieces.empty()) {
    if (!e.sweepBounds.empty() && e.sweepBounds.gap(l.mountBounds) < eps)
      for (size_t si = 0; si < e.sweeps.size(); ++si) {
        const Shape& s = e.sweeps[si];
        const ShapeRef sr{&e, ShapeRole::Sweep, int(si / eBoxes)};
        Aabb sb = s.bounds();
        if (sb.gap(l.mountBounds) >= eps) continue;
        for (size_t k = 0; k < l.mount.pieces.size(); ++k)
          v.shapes(s, sb, sr, l.mountShape(k), l.mount.pieces[k].solid.bounds,
                   ShapeRef{&l, ShapeRole::Mount, int(k)});
      }
    if (!e.fastenerSweepBounds.empty() && e.fastenerSweepBounds.gap(l.mountBounds) < eps)
      for (const auto& f : e.fasteners) {
        Aabb sb = f.sweep.bounds();
        if (sb.gap(l.mountBounds) >= eps) continue;
        for (size_t k = 0; k < l.mount.pieces.size(); ++k)
          v.shapes(f.sweep, sb, eRigid, l.mountShape(k), l.mount.pieces[k].solid.bounds,
                   ShapeRef{&l, ShapeRole::Mount, int(k)});
      }
  }
}

template <class V>
void CostModel::visitAccess(const PlacedComponent& a, const PlacedComponent& b, V& v) const {
  if (a.access.empty()) return;
  const double eps = cost_.margin();
  const ShapeRef bRigid{&b, ShapeRole::Rigid, 0};
  Aabb bStatic = b.boxBounds;
  bStatic.extend(b.fastenerBounds);
  bStatic.extend(b.mountBounds);
  if (a.accessBounds.gap(bStatic) >= eps) return;
  for (size_t xi = 0; xi < a.access.size(); ++xi) {
    const auto& x = a.access[xi];
    const ShapeRef cr{&a, ShapeRole::Corridor, int(xi)};
    const Aabb cb = x.corridor.bounds();
    if (cb.gap(bStatic) >= eps) continue;
    for (const auto& box : b.boxes) v.shapes(x.corridor, cb, cr, Shape::makeBox(box), box, bRigid);
    for (const auto& f : b.fasteners) v.shapes(x.corridor, cb, cr, f.capsule, f.capsule.bounds(), bRigid);
    for (size_t k = 0; k < b.mount.pieces.size(); ++k)
      v.shapes(x.corridor, cb, cr, b.mountShape(k), b.mount.pieces[k].solid.bounds,
               ShapeRef{&b, ShapeRole::Mount, int(k)});
  }
}

} // namespace mw
