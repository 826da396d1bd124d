// The cost J = J_c + J_b of the seed paper (eq. 12-14), split into per-component and
// per-pair terms so that a move of one component re-evaluates O(n) terms, not O(n^2).
//
//   self(c):   c's body boxes and screws against the inner volume and the keep-out walls K+ (J_b),
//              c's mount pieces against the keep-outs K (contact allowed), c's swept boxes and screw
//              sweeps against the solid walls, K+ included (port boxes exempt on the last segment),
//              c's sweep against its own mount (contact allowed), c's later screws against its
//              earlier screws, each access port's reach excess and its corridor against c's own
//              mount (rule 6), and a penalty when c's mount cannot be built.
//   pair(i,j): i inserted before j: j's sweeps and screw sweeps against i's boxes, screws and
//              mount; i's sweeps and screw sweeps against j's mount (mounts exist from the start);
//              and, whatever the order, each one's access corridors against the other's boxes,
//              screws and mount.
//
// Every term is o(delta) of a signed distance or slack (C^2 in delta, eq. 20).
// The terms are enumerated in one place (cost_terms.h) for every visitor: the cost below, and the
// analytic gradient (cost_gradient.h), which needs to know how each shape moves with the variables. Together
// the terms cover every rule of a valid design (spec rules 2, 3, 5, 6; rule 4 holds by construction of the
// mounts), so "every term has delta >= 0 and every mount is sound" implies the checker's verdict;
// tests/core/cost/cost_model_test.cpp compares the two on random designs.
#pragma once

#include "core/cost/overlap_cost.h"
#include "core/model/design.h"
#include "core/model/placed_geometry.h"

#include <vector>

namespace mw {

struct CostOptions {
  double stiffness = 100.0;       // a1 of o(delta): 1 mm of penetration costs 50 + the margin term
  double mountFailurePenalty = 4; // per component whose mount cannot be built, in units of o(0)
  MountOptions mount;
  PathOptions path;
};

// What a term found: its cost and the deepest penetration among its shape pairs.
struct TermValue {
  double cost = 0.0;
  double worst = 0.0; // max over pairs of (-delta), 0 when nothing penetrates
  void add(double c, double penetration) {
    cost += c;
    if (penetration > worst) worst = penetration;
  }
  void add(const TermValue& t) {
    cost += t.cost;
    if (t.worst > worst) worst = t.worst;
  }
};

// Which shape of the design a term sees, for visitors that differentiate (cost_gradient.h).
enum class ShapeRole : uint8_t {
  Fixed,    // a wall, a keep-out: moves with nothing
  Rigid,    // a body box, a screw, a screw sweep: translates with the owner's position
  Sweep,    // the box swept along path segment `index`: its ends move with the path points
  Corridor, // access corridor `index`: its near end translates, its far end follows the exit distance
  Mount,    // mount piece `index`: rebuilt from the owner's position (not a rigid motion)
};
struct ShapeRef {
  const PlacedComponent* owner = nullptr; // null for Fixed
  ShapeRole role = ShapeRole::Fixed;
  int index = 0;
};
// A slack term o(s): s = inner offset - support of a box or screw along a face normal (ds/dx =
// -normal), or an access port's reach minus its exit distance (access >= 0: ds/dx = -grad exit).
struct SlackRef {
  const PlacedComponent* owner = nullptr;
  Vec3 normal = Vec3::Zero();
  int access = -1;
};

class CostModel {
public:
  explicit CostModel(const Device& device, const CostOptions& opt = {});
  CostModel(const CostModel&) = delete;
  CostModel& operator=(const CostModel&) = delete;

  const Device& device() const { return device_; }
  const CostOptions& options() const { return opt_; }
  const OverlapCost& overlap() const { return cost_; }

  // Path, mount and world shapes of component c in state cs.
  void place(int c, const ComponentState& cs, PlacedComponent& out) const;

  TermValue selfTerm(const PlacedComponent& p) const;
  TermValue pairTerm(const PlacedComponent& earlier, const PlacedComponent& later) const;

  // Every shape pair and slack of selfTerm / pairTerm, handed to `v` (cost_terms.h):
  //   v.shapes(a, aBounds, aRef, b, bBounds, bRef)  a term o(delta(a, b)) (zero beyond the margin)
  //   v.contact(a, aRef, b, bRef)                    a term o(delta + eps) for delta < 0 only
  //   v.slack(s, ref)                                a term o(s)
  //   v.mountFailure(p)                              p's mount cannot be built
  template <class V>
  void visitSelf(const PlacedComponent& p, V& v) const;
  template <class V>
  void visitPair(const PlacedComponent& earlier, const PlacedComponent& later, V& v) const;

private:
  // a's access corridors against b's boxes, screws and mount pieces.
  template <class V>
  void visitAccess(const PlacedComponent& a, const PlacedComponent& b, V& v) const;

  const Device& device_;
  CostOptions opt_;
  OverlapCost cost_;
  std::vector<Shape> walls_; // every solid wall, keep-out walls K+ included
  std::vector<Aabb> wallBounds_;
  std::vector<Shape> keepoutWalls_, keepouts_; // K+ and K of each keep-out
  std::vector<Aabb> keepoutWallBounds_, keepoutBounds_;
};

// The terms of one design state, cached: what a chain of the optimizer carries.
// Moves change some components' states (and maybe the order); update() re-evaluates only the
// affected terms and can be rolled back.
class CostCache {
public:
  CostCache() = default;

  // Evaluates everything. `active[c]` false leaves c out of the design (incremental stages).
  void reset(const CostModel& model, const DesignState& state, const std::vector<uint8_t>& active);

  // After `state` changed for `changed` components (and, when orderChanged, its order), updates
  // the terms. Returns the new total. A rollback() restores the cache to before the update.
  double update(const DesignState& state, const std::vector<int>& changed, bool orderChanged);
  void commit() {
    undo_.clear();
    for (auto& entry : undoPlaced_) spare_.push_back(std::move(entry.second));
    undoPlaced_.clear();
    undoRank_.clear();
  }
  void rollback();

  double total() const { return total_; }
  // No active term penetrates by more than tol and every active mount is sound.
  bool valid(double tol = 1e-6) const;
  // Sum of the terms that involve c (its self term and all its pairs).
  double componentCost(int c) const;
  // Deepest penetration among the terms that involve c (infinite when its mount is unsound);
  // 0 when c is only within the margin of others.
  double componentPenetration(int c) const;
  const PlacedComponent& placed(int c) const { return placed_[size_t(c)]; }
  const std::vector<uint8_t>& active() const { return active_; }
  bool isActive(int c) const { return active_[size_t(c)] != 0; }
  // a comes before b in the cached order.
  bool before(int a, int b) const { return rank_[size_t(a)] < rank_[size_t(b)]; }
  const CostModel& model() const { return *model_; }
  uint64_t evaluations() const { return evaluations_; }

  // Cost of the terms involving c if c had state `trial` (others as cached); for gradients.
  double trialComponentCost(int c, const ComponentState& trial, PlacedComponent& scratch) const;

private:
  TermValue& pair(int a, int b) { return pairs_[size_t(a < b ? a * n_ + b : b * n_ + a)]; }
  const TermValue& pair(int a, int b) const { return pairs_[size_t(a < b ? a * n_ + b : b * n_ + a)]; }
  TermValue evalPair(int a, int b) const;
  void recomputeTotal();

  const CostModel* model_ = nullptr;
  int n_ = 0;
  std::vector<uint8_t> active_;
  std::vector<int> rank_; // position of each component in the order
  std::vector<PlacedComponent> placed_;
  std::vector<TermValue> self_;
  std::vector<TermValue> pairs_;
  double total_ = 0.0;
  mutable uint64_t evaluations_ = 0;

  struct UndoTerm {
    int index; // >= 0: pairs_ index; < 0: self_ index (-1 - c)
    TermValue value;
  };
  std::vector<UndoTerm> undo_;
  std::vector<std::pair<int, PlacedComponent>> undoPlaced_;
  // Placements replaced by committed or rolled-back updates, kept with their buffers: the next
  // update builds into one of them instead of allocating a placement's dozen arrays (and, with
  // chain threads, freeing memory another thread allocated).
  std::vector<PlacedComponent> spare_;
  std::vector<uint8_t> isChanged_; // update()'s scratch
  std::vector<int> oldRank_;
  std::vector<int> undoRank_;
  double undoTotal_ = 0.0;
};

} // namespace mw
