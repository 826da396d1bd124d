#include "core/cost/cost_model.h"

#include "core/geometry/signed_distance.h"
#include "core/model/mount_builder.h"

#include <algorithm>

namespace mw {

CostModel::CostModel(const Device& device, const CostOptions& opt)
    : device_(device), opt_(opt), cost_(opt.stiffness, device.margin) {
  for (const auto& w : device.enclosure.walls()) {
    walls_.push_back(Shape::makePolytope(w.solid));
    wallBounds_.push_back(w.solid.bounds);
  }
  for (const auto& k : device.enclosure.keepouts()) {
    keepoutWalls_.push_back(Shape::makePolytope(k.wall));
    keepoutWallBounds_.push_back(k.wall.bounds);
    keepouts_.push_back(Shape::makePolytope(k.solid));
    keepoutBounds_.push_back(k.solid.bounds);
  }
}

void CostModel::place(int c, const ComponentState& cs, PlacedComponent& out) const {
  ComponentMount mount = buildMount(device_, c, cs.position, cs.rotation, cs.mountChoice, opt_.mount);
  placeComponent(device_, c, cs.position, cs.rotation, buildPath(device_, c, cs, opt_.path), std::move(mount),
                 out);
}

double CostModel::shapeCost(const Shape& a, const Aabb& aBounds, const Shape& b, const Aabb& bBounds,
                            TermValue& t) const {
  const double eps = cost_.margin();
  if (aBounds.gap(bBounds) >= eps) return 0.0;
  double d = signedDistanceBelow(a, b, eps);
  if (d >= eps) return 0.0;
  double c = cost_(d);
  t.add(c, -d);
  return c;
}

// Pairs meant to touch (a part on its own mount): only penetration costs.
double CostModel::contactCost(const Shape& a, const Shape& b, TermValue& t) const {
  if (a.bounds().gap(b.bounds()) >= 0.0) return 0.0;
  double d = signedDistanceBelow(a, b, 0.0);
  if (d >= 0.0) return 0.0;
  double c = cost_(d + cost_.margin());
  t.add(c, -d);
  return c;
}

TermValue CostModel::selfTerm(const PlacedComponent& p) const {
  TermValue t;
  const Enclosure& enc = device_.enclosure;
  const auto& faces = enc.faces();
  const double eps = cost_.margin();
  // J_b: body boxes and screws inside the inner volume.
  for (size_t i = 0; i < p.boxes.size(); ++i) {
    if (p.isPort[i]) continue;
    Vec3 c = p.boxes[i].center(), h = 0.5 * p.boxes[i].size();
    for (size_t f = 0; f < faces.size(); ++f) {
      const Vec3& n = faces[f].normal;
      double slack = enc.innerOffset(f) -
                     (n.dot(c) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z());
      if (slack < eps) t.add(cost_(slack), -slack);
    }
  }
  for (const auto& f : p.fasteners)
    for (size_t k = 0; k < faces.size(); ++k) {
      const Vec3& n = faces[k].normal;
      double slack = enc.innerOffset(k) - std::max(n.dot(f.head), n.dot(f.tip)) - f.radius;
      if (slack < eps) t.add(cost_(slack), -slack);
    }
  // J_b of keep-outs: body boxes and screws stay out of each keep-out wall K+, mount pieces out of K.
  for (size_t q = 0; q < keepoutWalls_.size(); ++q) {
    for (size_t i = 0; i < p.boxes.size(); ++i)
      if (!p.isPort[i])
        shapeCost(Shape::makeBox(p.boxes[i]), p.boxes[i], keepoutWalls_[q], keepoutWallBounds_[q], t);
    for (const auto& f : p.fasteners)
      shapeCost(f.capsule, f.capsule.bounds(), keepoutWalls_[q], keepoutWallBounds_[q], t);
    for (size_t k = 0; k < p.mount.pieces.size(); ++k)
      if (p.mount.pieces[k].solid.bounds.gap(keepoutBounds_[q]) < 0.0)
        contactCost(p.mountShape(k), keepouts_[q], t);
  }
  // Rule 6: each access port within its reach of the outside (the slack is C^2 through o), and its
  // corridor clear of the part's own mount.
  for (const auto& a : p.access) {
    const double slack = -a.excess();
    if (slack < eps) t.add(cost_(slack), -slack);
    const Aabb cb = a.corridor.bounds();
    for (size_t k = 0; k < p.mount.pieces.size(); ++k)
      shapeCost(a.corridor, cb, p.mountShape(k), p.mount.pieces[k].solid.bounds, t);
  }
  // Sweeps against the solid walls and the part's own mount.
  const size_t ns = p.segmentCount();
  for (size_t g = 0; g < ns; ++g)
    for (size_t i = 0; i < p.boxes.size(); ++i) {
      const Shape& s = p.sweep(g, i);
      Aabb sb = s.bounds();
      if (!(p.isPort[i] && g + 1 == ns))
        for (size_t w = 0; w < walls_.size(); ++w) shapeCost(s, sb, walls_[w], wallBounds_[w], t);
      for (size_t k = 0; k < p.mount.pieces.size(); ++k) contactCost(s, p.mountShape(k), t);
    }
  for (size_t k = 0; k < p.fasteners.size(); ++k) {
    const Shape& s = p.fasteners[k].sweep;
    Aabb sb = s.bounds();
    for (size_t w = 0; w < walls_.size(); ++w) shapeCost(s, sb, walls_[w], wallBounds_[w], t);
    for (size_t j = 0; j < k; ++j) {
      const Shape& o = p.fasteners[j].capsule;
      shapeCost(s, sb, o, o.bounds(), t);
    }
  }
  if (!p.mount.ok()) t.add(opt_.mountFailurePenalty * std::max(cost_.atContact(), 1.0), 0.0);
  return t;
}

TermValue CostModel::pairTerm(const PlacedComponent& e, const PlacedComponent& l) const {
  TermValue t;
  const double eps = cost_.margin();
  Aabb eStatic = e.boxBounds;
  eStatic.extend(e.fastenerBounds);
  eStatic.extend(e.mountBounds);
  // The later part's sweeps against everything of the earlier part.
  if (!l.sweepBounds.empty() && l.sweepBounds.gap(eStatic) < eps) {
    for (const auto& s : l.sweeps) {
      Aabb sb = s.bounds();
      if (sb.gap(eStatic) >= eps) continue;
      for (const auto& b : e.boxes) shapeCost(s, sb, Shape::makeBox(b), b, t);
      for (const auto& f : e.fasteners) shapeCost(s, sb, f.capsule, f.capsule.bounds(), t);
      for (size_t k = 0; k < e.mount.pieces.size(); ++k)
        shapeCost(s, sb, e.mountShape(k), e.mount.pieces[k].solid.bounds, t);
    }
  }
  if (!l.fastenerSweepBounds.empty() && l.fastenerSweepBounds.gap(eStatic) < eps) {
    for (const auto& f : l.fasteners) {
      const Shape& s = f.sweep;
      Aabb sb = s.bounds();
      if (sb.gap(eStatic) >= eps) continue;
      for (const auto& b : e.boxes) shapeCost(s, sb, Shape::makeBox(b), b, t);
      for (const auto& g : e.fasteners) shapeCost(s, sb, g.capsule, g.capsule.bounds(), t);
      for (size_t k = 0; k < e.mount.pieces.size(); ++k)
        shapeCost(s, sb, e.mountShape(k), e.mount.pieces[k].solid.bounds, t);
    }
  }
  // Access corridors (rule 6), whichever part comes first: each part's against the other's boxes,
  // screws and mount.
  accessCost(e, l, t);
  accessCost(l, e, t);
  // The earlier part was inserted past the later part's mount, which exists from the start.
  if (!l.mount.pieces.empty()) {
    if (!e.sweepBounds.empty() && e.sweepBounds.gap(l.mountBounds) < eps)
      for (const auto& s : e.sweeps) {
        Aabb sb = s.bounds();
        if (sb.gap(l.mountBounds) >= eps) continue;
        for (size_t k = 0; k < l.mount.pieces.size(); ++k)
          shapeCost(s, sb, l.mountShape(k), l.mount.pieces[k].solid.bounds, t);
      }
    if (!e.fastenerSweepBounds.empty() && e.fastenerSweepBounds.gap(l.mountBounds) < eps)
      for (const auto& f : e.fasteners) {
        Aabb sb = f.sweep.bounds();
        if (sb.gap(l.mountBounds) >= eps) continue;
        for (size_t k = 0; k < l.mount.pieces.size(); ++k)
          shapeCost(f.sweep, sb, l.mountShape(k), l.mount.pieces[k].solid.bounds, t);
      }
  }
  return t;
}

void CostModel::accessCost(const PlacedComponent& a, const PlacedComponent& b, TermValue& t) const {
  if (a.access.empty()) return;
  const double eps = cost_.margin();
  Aabb bStatic = b.boxBounds;
  bStatic.extend(b.fastenerBounds);
  bStatic.extend(b.mountBounds);
  if (a.accessBounds.gap(bStatic) >= eps) return;
  for (const auto& x : a.access) {
    const Aabb cb = x.corridor.bounds();
    if (cb.gap(bStatic) >= eps) continue;
    for (const auto& box : b.boxes) shapeCost(x.corridor, cb, Shape::makeBox(box), box, t);
    for (const auto& f : b.fasteners) shapeCost(x.corridor, cb, f.capsule, f.capsule.bounds(), t);
    for (size_t k = 0; k < b.mount.pieces.size(); ++k)
      shapeCost(x.corridor, cb, b.mountShape(k), b.mount.pieces[k].solid.bounds, t);
  }
}

// ---- CostCache ---------------------------------------------------------------------------------

void CostCache::reset(const CostModel& model, const DesignState& state, const std::vector<uint8_t>& active) {
  model_ = &model;
  n_ = int(model.device().components.size());
  active_ = active;
  active_.resize(size_t(n_), 1);
  rank_.assign(size_t(n_), 0);
  for (size_t i = 0; i < state.order.size(); ++i) rank_[size_t(state.order[i])] = int(i);
  placed_.resize(size_t(n_));
  self_.assign(size_t(n_), TermValue());
  pairs_.assign(size_t(n_ * n_), TermValue());
  for (int c = 0; c < n_; ++c) {
    if (!active_[size_t(c)]) continue;
    model.place(c, state.components[size_t(c)], placed_[size_t(c)]);
    self_[size_t(c)] = model.selfTerm(placed_[size_t(c)]);
    ++evaluations_;
  }
  for (int a = 0; a < n_; ++a)
    for (int b = a + 1; b < n_; ++b)
      if (active_[size_t(a)] && active_[size_t(b)]) pair(a, b) = evalPair(a, b);
  recomputeTotal();
  commit();
}

TermValue CostCache::evalPair(int a, int b) const {
  ++evaluations_;
  if (rank_[size_t(a)] < rank_[size_t(b)]) return model_->pairTerm(placed_[size_t(a)], placed_[size_t(b)]);
  return model_->pairTerm(placed_[size_t(b)], placed_[size_t(a)]);
}

void CostCache::recomputeTotal() {
  double t = 0.0;
  for (int c = 0; c < n_; ++c)
    if (active_[size_t(c)]) t += self_[size_t(c)].cost;
  for (int a = 0; a < n_; ++a)
    for (int b = a + 1; b < n_; ++b) t += pairs_[size_t(a * n_ + b)].cost;
  total_ = t;
}

double CostCache::update(const DesignState& state, const std::vector<int>& changed, bool orderChanged) {
  MW_ASSERT(model_, "CostCache used before reset");
  if (undo_.empty() && undoPlaced_.empty() && undoRank_.empty()) undoTotal_ = total_;
  std::vector<uint8_t> isChanged(size_t(n_), 0);
  for (int c : changed) {
    if (!active_[size_t(c)] || isChanged[size_t(c)]) continue;
    isChanged[size_t(c)] = 1;
    undoPlaced_.emplace_back(c, PlacedComponent());
    std::swap(undoPlaced_.back().second, placed_[size_t(c)]);
    model_->place(c, state.components[size_t(c)], placed_[size_t(c)]);
    undo_.push_back({-1 - c, self_[size_t(c)]});
    self_[size_t(c)] = model_->selfTerm(placed_[size_t(c)]);
    ++evaluations_;
  }
  std::vector<int> oldRank;
  if (orderChanged) {
    oldRank = rank_;
    if (undoRank_.empty()) undoRank_ = rank_;
    for (size_t i = 0; i < state.order.size(); ++i) rank_[size_t(state.order[i])] = int(i);
  }
  for (int a = 0; a < n_; ++a) {
    if (!active_[size_t(a)]) continue;
    for (int b = a + 1; b < n_; ++b) {
      if (!active_[size_t(b)]) continue;
      bool flipped = orderChanged &&
                     ((oldRank[size_t(a)] < oldRank[size_t(b)]) != (rank_[size_t(a)] < rank_[size_t(b)]));
      if (!isChanged[size_t(a)] && !isChanged[size_t(b)] && !flipped) continue;
      undo_.push_back({a * n_ + b, pair(a, b)});
      pair(a, b) = evalPair(a, b);
    }
  }
  recomputeTotal();
  return total_;
}

void CostCache::rollback() {
  for (auto it = undo_.rbegin(); it != undo_.rend(); ++it) {
    if (it->index >= 0)
      pairs_[size_t(it->index)] = it->value;
    else
      self_[size_t(-1 - it->index)] = it->value;
  }
  for (auto it = undoPlaced_.rbegin(); it != undoPlaced_.rend(); ++it)
    std::swap(placed_[size_t(it->first)], it->second);
  if (!undoRank_.empty()) rank_ = undoRank_;
  total_ = undoTotal_;
  commit();
}

bool CostCache::valid(double tol) const {
  for (int c = 0; c < n_; ++c) {
    if (!active_[size_t(c)]) continue;
    if (self_[size_t(c)].worst > tol || !placed_[size_t(c)].mount.ok()) return false;
  }
  for (int a = 0; a < n_; ++a)
    for (int b = a + 1; b < n_; ++b)
      if (active_[size_t(a)] && active_[size_t(b)] && pairs_[size_t(a * n_ + b)].worst > tol) return false;
  return true;
}

double CostCache::componentCost(int c) const {
  if (!active_[size_t(c)]) return 0.0;
  double t = self_[size_t(c)].cost;
  for (int o = 0; o < n_; ++o)
    if (o != c && active_[size_t(o)]) t += pair(c, o).cost;
  return t;
}

double CostCache::componentPenetration(int c) const {
  if (!active_[size_t(c)]) return 0.0;
  if (!placed_[size_t(c)].mount.ok()) return kInf;
  double w = self_[size_t(c)].worst;
  for (int o = 0; o < n_; ++o)
    if (o != c && active_[size_t(o)]) w = std::max(w, pair(c, o).worst);
  return w;
}

double CostCache::trialComponentCost(int c, const ComponentState& trial, PlacedComponent& scratch) const {
  if (!active_[size_t(c)]) return 0.0; // not in the design at this stage
  model_->place(c, trial, scratch);
  double t = model_->selfTerm(scratch).cost;
  ++evaluations_;
  for (int o = 0; o < n_; ++o) {
    if (o == c || !active_[size_t(o)]) continue;
    ++evaluations_;
    if (rank_[size_t(o)] < rank_[size_t(c)])
      t += model_->pairTerm(placed_[size_t(o)], scratch).cost;
    else
      t += model_->pairTerm(scratch, placed_[size_t(o)]).cost;
  }
  return t;
}

} // namespace mw
