#include "core/cost/cost_model.h"

#include "core/cost/cost_terms.h"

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
  buildMount(device_, c, cs.position, cs.rotation, cs.mountChoice, opt_.mount, out.mount);
  placeComponentAroundMount(device_, c, cs.position, cs.rotation, buildPath(device_, c, cs, opt_.path), out);
}

namespace {

// The cost of the terms a visit hands over, with the deepest penetration.
struct CostVisitor {
  const OverlapCost& cost;
  double failurePenalty;
  TermValue t;

  void shapes(const Shape& a, const Aabb& aBounds, const ShapeRef&, const Shape& b, const Aabb& bBounds,
              const ShapeRef&) {
    const double eps = cost.margin();
    if (aBounds.gap(bBounds) >= eps) return;
    double d = signedDistanceBelow(a, b, eps);
    if (d >= eps) return;
    t.add(cost(d), -d);
  }
  // Pairs meant to touch (a part on its own mount): only penetration costs.
  void contact(const Shape& a, const ShapeRef&, const Shape& b, const ShapeRef&) {
    if (a.bounds().gap(b.bounds()) >= 0.0) return;
    double d = signedDistanceBelow(a, b, 0.0);
    if (d >= 0.0) return;
    t.add(cost(d + cost.margin()), -d);
  }
  void slack(double s, const SlackRef&) { t.add(cost(s), -s); }
  void mountFailure(const PlacedComponent&) { t.add(failurePenalty, 0.0); }
};

} // namespace

TermValue CostModel::selfTerm(const PlacedComponent& p) const {
  CostVisitor v{cost_, opt_.mountFailurePenalty * std::max(cost_.atContact(), 1.0), {}};
  visitSelf(p, v);
  return v.t;
}

TermValue CostModel::pairTerm(const PlacedComponent& e, const PlacedComponent& l) const {
  CostVisitor v{cost_, opt_.mountFailurePenalty * std::max(cost_.atContact(), 1.0), {}};
  visitPair(e, l, v);
  return v.t;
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
  std::vector<uint8_t>& isChanged = isChanged_;
  isChanged.assign(size_t(n_), 0);
  for (int c : changed) {
    if (!active_[size_t(c)] || isChanged[size_t(c)]) continue;
    isChanged[size_t(c)] = 1;
    undoPlaced_.emplace_back(c, PlacedComponent());
    if (!spare_.empty()) { // built into a spare's buffers (place() fills every field)
      std::swap(undoPlaced_.back().second, spare_.back());
      spare_.pop_back();
    }
    std::swap(undoPlaced_.back().second, placed_[size_t(c)]);
    model_->place(c, state.components[size_t(c)], placed_[size_t(c)]);
    undo_.push_back({-1 - c, self_[size_t(c)]});
    self_[size_t(c)] = model_->selfTerm(placed_[size_t(c)]);
    ++evaluations_;
  }
  std::vector<int>& oldRank = oldRank_;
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
