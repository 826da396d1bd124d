#include "core/optim/balance_refiner.h"

#include "core/base/rng.h"
#include "core/optim/optimizer.h"
#include "core/plan/planner.h"

#include <algorithm>
#include <chrono>

namespace mw {

namespace {

using Clock = std::chrono::steady_clock;

class Refiner {
public:
  Refiner(const Device& device, const BalanceGoal& goal, const BalanceRefinerOptions& opt)
      : device_(device), goal_(goal), opt_(opt), model_(device, opt.cost), mass_(device, opt.mass),
        rng_(opt.seed, 0x3ba1a9ce) {
    n_ = int(device.components.size());
    plan_.mount = opt.cost.mount;
    plan_.world.path = opt.cost.path;
    plan_.world.tolerance = opt.validTolerance;
    // The candidate directions only: the arrangement and the grid cost far more than a move, and a
    // layout they alone can plan is rare.
    plan_.arrangement = false;
    plan_.fineSearch = false;
    plan_.explainStuck = false; // a failed move is dropped unexplained
    for (const auto& v : device.enclosure.inner().vertices) inner_.extend(v);
    for (int c = 0; c < n_; ++c) {
      const Component& comp = device.components[size_t(c)];
      int freeAxes = 0;
      for (int a = 0; a < 3; ++a) freeAxes += comp.lock.locksPosition(a) ? 0 : 1;
      if (freeAxes > 0) movable_.push_back(c);
      if (freeAxes == 3) swappable_.push_back(c);
    }
  }

  Status start(const DesignState& s) {
    if (s.components.size() != size_t(n_) || s.order.size() != size_t(n_))
      return Status::badInput("balance: the start design does not place every component");
    state_ = s;
    resetCache();
    if (!cache_.valid(opt_.validTolerance))
      return Status::badInput(
          "balance: the start design is not valid (the cost model finds a penetration above " +
          std::to_string(opt_.validTolerance) + " mm or an unsound mount)");
    CheckReport rep = checkDesign(device_, realize(state_), opt_.check);
    if (!rep.valid())
      return Status::badInput("balance: the start design is not valid: " + rep.issues.front().message);
    steps_.assign(size_t(n_), opt_.initialStep);
    result_.startCenter = result_.center = center();
    result_.startDistance = result_.distance = goal_.distance(result_.startCenter);
    result_.startObjective = result_.objective = objective();
    result_.mass = totalMass().mass;
    result_.state = state_;
    current_ = result_.objective;
    return Status::ok();
  }

  BalanceResult run(CancelToken* token, const BalanceCallback& onImprove) {
    t0_ = Clock::now();
    token_ = token;
    onImprove_ = &onImprove;
    resolvePhase();
    for (int k = 0; k < opt_.maxProposals && !movable_.empty() && keepGoing(); ++k) {
      ++result_.proposals;
      if (rng_.uniform() < opt_.relocateShare)
        relocate();
      else
        translate();
    }
    result_.seconds = elapsed();
    return result_;
  }

private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count() - paused_; }
  // Polls the token (blocking while paused) and the time budget.
  bool keepGoing() {
    if (result_.cancelled || result_.timeLimited) return false;
    if (token_) {
      const auto before = Clock::now();
      const bool go = token_->checkpoint();
      paused_ += std::chrono::duration<double>(Clock::now() - before).count();
      if (!go) {
        result_.cancelled = true;
        return false;
      }
    }
    if (opt_.timeBudget > 0 && elapsed() >= opt_.timeBudget) {
      result_.timeLimited = true;
      return false;
    }
    return true;
  }

  // Re-solves: for each free part, heaviest first, a line search along the goal's pull on it. Each
  // probe pins the part at a point of that line (and the parts already done where they are) in a
  // copy of the device and lets the optimizer place the rest; the line search keeps the farthest
  // point that the optimizer could complete (bisection), and the state when F drops.
  void resolvePhase() {
    std::vector<int> parts = swappable_;
    std::stable_sort(parts.begin(), parts.end(),
                     [&](int a, int b) { return mass_.part(a).mass > mass_.part(b).mass; });
    std::vector<int> pinned;
    for (int pass = 0; pass < 2; ++pass) {
      for (int c : parts) {
        if (result_.resolves >= opt_.maxResolves || !keepGoing()) return;
        const Vec3 g = pull(c);
        if (g.norm() < 1e-9) continue;
        const Vec3 dir = g.normalized();
        const Vec3 from = partCenter(c, state_.components[size_t(c)]);
        // Farthest t keeping the centroid in the inner box.
        double hi = kInf;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(dir[a]) < 1e-12) continue;
          const double lim = dir[a] > 0 ? inner_.hi[a] - from[a] : inner_.lo[a] - from[a];
          hi = std::min(hi, std::max(0.0, lim / dir[a]));
        }
        double lo = 0.0;
        for (int k = 0; k < opt_.resolveSteps && hi - lo > 1.0; ++k) {
          if (result_.resolves >= opt_.maxResolves || !keepGoing()) return;
          const double t = k == 0 ? hi : 0.5 * (lo + hi);
          std::vector<int> fixed = pinned;
          (resolve(c, from + t * dir, fixed) ? lo : hi) = t;
        }
        if (std::find(pinned.begin(), pinned.end(), c) == pinned.end()) pinned.push_back(c);
      }
      pinned.clear();
    }
  }

  // One probe: c's centroid pinned at `target` (its rotation kept), `pinned` parts where they are.
  // True when the optimizer completed a design; kept when it is valid here and lowers F.
  bool resolve(int c, const Vec3& target, const std::vector<int>& pinned) {
    ComponentState cs = state_.components[size_t(c)];
    cs.position += target - partCenter(c, cs);
    // Cheap first: c alone against the walls, and against the parts that stay.
    PlacedComponent p;
    model_.place(c, cs, p);
    const TermValue self = model_.selfTerm(p);
    if (self.worst > opt_.validTolerance || !p.mount.ok()) return false;
    for (int o = 0; o < n_; ++o) {
      const bool stays = device_.components[size_t(o)].lock.fullyLocked() ||
                         std::find(pinned.begin(), pinned.end(), o) != pinned.end();
      if (o == c || !stays) continue;
      for (size_t i = 0; i < p.boxes.size(); ++i)
        for (size_t j = 0; j < cache_.placed(o).boxes.size(); ++j)
          if (p.boxes[i].overlaps(cache_.placed(o).boxes[j], -opt_.validTolerance)) return false;
    }
    ++result_.resolves;
    Device probe = device_;
    auto pin = [&](int k, const ComponentState& at) {
      Lock& lock = probe.components[size_t(k)].lock;
      lock.x = at.position.x();
      lock.y = at.position.y();
      lock.z = at.position.z();
      lock.rotation = at.rotation;
    };
    pin(c, cs);
    for (int k : pinned) pin(k, state_.components[size_t(k)]);
    OptimizerOptions oo = opt_.optimizer;
    oo.seed = opt_.seed * 1000003u + uint64_t(result_.resolves);
    oo.cost = opt_.cost;
    oo.validTolerance = opt_.validTolerance;
    Optimizer optimizer(probe, oo);
    DesignState start = state_;
    start.components[size_t(c)] = cs;
    optimizer.begin(start);
    InlineRunner inline_;
    for (int it = 0; it < opt_.resolveIterations && !optimizer.iterate(inline_); ++it)
      if (it % 64 == 0 && !keepGoing()) return false;
    if (!optimizer.converged()) return false;
    ++result_.resolvesConverged;
    const DesignState saved = state_;
    state_ = optimizer.bestState();
    resetCache();
    if (cache_.valid(opt_.validTolerance)) {
      const double f = objective();
      if (lowers(f)) {
        confirm(f);
        return true;
      }
    }
    state_ = saved;
    resetCache();
    return true;
  }

  Design realize(const DesignState& s) const {
    return realizeDesign(device_, s, opt_.cost.mount, opt_.cost.path);
  }

  std::vector<int> everyComponent() const {
    std::vector<int> all(static_cast<size_t>(n_));
    for (int c = 0; c < n_; ++c) all[size_t(c)] = c;
    return all;
  }

  void resetCache() {
    cache_.reset(model_, state_, std::vector<uint8_t>(size_t(n_), 1));
    parts_.resize(size_t(n_));
    mounts_.resize(size_t(n_));
    for (int c = 0; c < n_; ++c) refreshMass(c);
  }

  void refreshMass(int c) {
    const ComponentState& cs = state_.components[size_t(c)];
    parts_[size_t(c)] = mass_.component(c, cs.position, cs.rotation);
    mounts_[size_t(c)] = mass_.mount(cache_.placed(c).mount);
  }
  MassSum totalMass() const {
    MassSum s = mass_.enclosure();
    for (int c = 0; c < n_; ++c) {
      s.add(parts_[size_t(c)]);
      s.add(mounts_[size_t(c)]);
    }
    return s;
  }
  Vec3 center() const { return totalMass().center(); }
  double objective() const {
    const double d = goal_.distance(center());
    return goal_.weight * d * d + cache_.total();
  }
  bool lowers(double f) const { return f < current_ - 1e-9 * std::max(1.0, current_); }

  // World centroid of c's part in state cs.
  Vec3 partCenter(int c, const ComponentState& cs) const {
    return axisRotation(cs.rotation).apply(mass_.part(c).centroid) + cs.position;
  }
  // The pull of the goal on a part: -axes .* (centre - target), with c's locked axes zeroed.
  Vec3 pull(int c) const {
    Vec3 g = -(goal_.axes.array() * (center() - goal_.target).array()).matrix();
    const Lock& lock = device_.components[size_t(c)].lock;
    for (int a = 0; a < 3; ++a)
      if (lock.locksPosition(a)) g[a] = 0;
    return g;
  }
  int randomFreeAxis(int c) {
    const Lock& lock = device_.components[size_t(c)].lock;
    int axes[3], n = 0;
    for (int a = 0; a < 3; ++a)
      if (!lock.locksPosition(a)) axes[n++] = a;
    return axes[rng_.below(n)];
  }
  // A movable part, heavier ones more often: they move the centre of mass more.
  int pickMovable() {
    double total = 0;
    for (int c : movable_) total += parts_[size_t(c)].mass + 1.0;
    double x = rng_.uniform() * total;
    for (int c : movable_) {
      x -= parts_[size_t(c)].mass + 1.0;
      if (x < 0) return c;
    }
    return movable_.back();
  }

  // A new confirmed best, or false. The state is accepted (F dropped); a result must also be no
  // farther from the goal than the start, and the checker must agree.
  bool confirm(double f) {
    current_ = f;
    ++result_.accepted;
    const Vec3 com = center();
    const double d = goal_.distance(com);
    if (d > result_.startDistance) return false;
    if (!checkDesign(device_, realize(state_), opt_.check).valid()) {
      ++result_.checkerRejected;
      state_ = result_.state; // back to the last confirmed state
      resetCache();
      current_ = objective();
      return false;
    }
    result_.state = state_;
    result_.center = com;
    result_.distance = d;
    result_.objective = f;
    ++result_.improvements;
    if (*onImprove_) {
      result_.seconds = elapsed();
      (*onImprove_)(result_);
    }
    return true;
  }

  // A small move of one part (toward the goal, or along one free axis), kept when the design stays
  // valid and F drops.
  bool translate() {
    const int c = pickMovable();
    DesignState trial = state_;
    auto& cs = trial.components[size_t(c)];
    Vec3 dir = Vec3::Zero();
    if (rng_.uniform() < opt_.directedShare) {
      const Vec3 g = pull(c);
      if (g.norm() > 1e-12) {
        if (rng_.chance(0.5)) {
          dir = g.normalized(); // straight toward the goal
        } else {
          // One axis, chosen in proportion to its share of the pull: slides along a surface.
          double pick = rng_.uniform() * g.cwiseAbs().sum();
          int a = 0;
          while (a < 2 && pick >= std::abs(g[a])) pick -= std::abs(g[a++]);
          dir = Vec3::Unit(a) * (g[a] > 0 ? 1.0 : -1.0);
        }
      }
    }
    if (dir.isZero()) dir = Vec3::Unit(randomFreeAxis(c)) * (rng_.chance(0.5) ? 1.0 : -1.0);
    cs.position += dir * steps_[size_t(c)] * rng_.uniform(0.5, 1.0);
    applyLocks(device_, c, cs);
    std::vector<int> changed = {c};

    cache_.update(trial, changed, false);
    bool ok = cache_.valid(opt_.validTolerance);
    if (!ok && rng_.chance(opt_.replanProbability)) {
      DesignState planned = trial;
      ++result_.plans;
      if (planState(device_, planned, plan_)) {
        ++result_.plansFound;
        changed = everyComponent();
        cache_.update(planned, changed, true);
        ok = cache_.valid(opt_.validTolerance);
        if (ok) trial = std::move(planned);
      }
    }
    double f = 0;
    std::vector<MassSum> oldParts, oldMounts;
    if (ok) {
      oldParts = parts_;
      oldMounts = mounts_;
      std::swap(state_, trial);
      for (int m : changed) refreshMass(m);
      f = objective();
      ok = lowers(f);
      if (!ok) {
        std::swap(state_, trial);
        parts_ = std::move(oldParts);
        mounts_ = std::move(oldMounts);
      }
    }
    if (!ok) {
      cache_.rollback();
      steps_[size_t(c)] = std::max(opt_.minStep, steps_[size_t(c)] * 0.6);
      return false;
    }
    cache_.commit();
    steps_[size_t(c)] = std::min(opt_.maxStep, steps_[size_t(c)] * 1.5);
    return confirm(f);
  }

  // A large change (an exchange of two parts, a jump, a rotation), then a repair of what it broke
  // (pattern search on J over the parts in conflict), then a new assembly plan if still needed.
  bool relocate() {
    const DesignState saved = state_;
    DesignState trial = state_;
    std::vector<int> changed;
    const double r = rng_.uniform();
    if (r < 0.35 && swappable_.size() >= 2) {
      const int i = rng_.below(int(swappable_.size()));
      int j = rng_.below(int(swappable_.size()) - 1);
      if (j >= i) ++j;
      const int a = swappable_[size_t(i)], b = swappable_[size_t(j)];
      auto &sa = trial.components[size_t(a)], &sb = trial.components[size_t(b)];
      const Vec3 ca = partCenter(a, sa), cb = partCenter(b, sb);
      sa.position += cb - ca;
      sb.position += ca - cb;
      sa.mountChoice.clear();
      sb.mountChoice.clear();
      changed = {a, b};
    } else if (r < 0.55) {
      const int c = pickMovable();
      const std::vector<int> choices = device_.components[size_t(c)].rotationChoices();
      if (choices.size() < 2) return false;
      auto& cs = trial.components[size_t(c)];
      int rot = cs.rotation;
      while (rot == cs.rotation) rot = choices[size_t(rng_.below(int(choices.size())))];
      const Vec3 before = partCenter(c, cs);
      cs.rotation = rot;
      cs.position += before - partCenter(c, cs);
      cs.mountChoice.clear();
      applyLocks(device_, c, cs);
      changed = {c};
    } else {
      // A jump toward the goal, or to a random spot of the inner box nearer to it.
      const int c = pickMovable();
      auto& cs = trial.components[size_t(c)];
      const Vec3 from = partCenter(c, cs);
      Vec3 to = from;
      const Vec3 g = pull(c);
      if (r < 0.8 && g.norm() > 1e-12) {
        to = from + g.normalized() * rng_.uniform(opt_.initialStep, opt_.maxStep);
      } else {
        const Lock& lock = device_.components[size_t(c)].lock;
        for (int a = 0; a < 3; ++a)
          if (!lock.locksPosition(a)) to[a] = rng_.uniform(inner_.lo[a], inner_.hi[a]);
        if (goal_.distance(to) >= goal_.distance(from)) return false;
      }
      to = to.cwiseMax(inner_.lo).cwiseMin(inner_.hi);
      cs.position += to - from;
      applyLocks(device_, c, cs);
      changed = {c};
    }

    cache_.update(trial, changed, false);
    cache_.commit();
    state_ = std::move(trial);
    bool ok = cache_.valid(opt_.validTolerance) || repair();
    if (!ok) {
      DesignState planned = state_;
      ++result_.plans;
      if (planState(device_, planned, plan_)) {
        ++result_.plansFound;
        cache_.update(planned, everyComponent(), true);
        cache_.commit();
        state_ = std::move(planned);
        ok = cache_.valid(opt_.validTolerance);
      }
    }
    if (ok) {
      for (int c = 0; c < n_; ++c) refreshMass(c);
      const double f = objective();
      if (lowers(f)) return confirm(f);
    }
    state_ = saved;
    resetCache();
    return false;
  }

  // Pattern search on J: each movable part in conflict tries the six axis steps (its free axes) and
  // takes the best that lowers its terms; its step halves when none does. True once valid.
  bool repair() {
    std::vector<double> step(size_t(n_), opt_.repairStep);
    PlacedComponent scratch;
    for (int round = 0; round < opt_.repairRounds; ++round) {
      bool any = false;
      for (int c : movable_) {
        if (cache_.componentPenetration(c) <= opt_.validTolerance) continue;
        if (step[size_t(c)] < opt_.minStep) continue;
        any = true;
        const double now = cache_.componentCost(c);
        double best = now;
        ComponentState bestState;
        const Lock& lock = device_.components[size_t(c)].lock;
        for (int a = 0; a < 3; ++a) {
          if (lock.locksPosition(a)) continue;
          for (double sign : {-1.0, 1.0}) {
            ComponentState t = state_.components[size_t(c)];
            t.position[a] += sign * step[size_t(c)];
            const double cost = cache_.trialComponentCost(c, t, scratch);
            if (cost < best) {
              best = cost;
              bestState = t;
            }
          }
        }
        if (best < now) {
          state_.components[size_t(c)] = bestState;
          cache_.update(state_, {c}, false);
          cache_.commit();
        } else {
          step[size_t(c)] *= 0.5;
        }
      }
      if (cache_.valid(opt_.validTolerance)) return true;
      if (!any) return false;
    }
    return cache_.valid(opt_.validTolerance);
  }

  const Device& device_;
  BalanceGoal goal_;
  BalanceRefinerOptions opt_;
  CostModel model_;
  MassModel mass_;
  Rng rng_;
  PlanOptions plan_;
  Aabb inner_; // bounds of the inner volume
  int n_ = 0;
  std::vector<int> movable_, swappable_; // parts with a free position axis / with no position lock
  DesignState state_;
  CostCache cache_;
  std::vector<MassSum> parts_, mounts_;
  std::vector<double> steps_;
  double current_ = 0.0;
  BalanceResult result_;
  Clock::time_point t0_;
  double paused_ = 0.0;
  CancelToken* token_ = nullptr;
  const BalanceCallback* onImprove_ = nullptr;
};

} // namespace

Result<BalanceResult> refineBalance(const Device& device, const DesignState& start, const BalanceGoal& goal,
                                    const BalanceRefinerOptions& opt, CancelToken* token,
                                    const BalanceCallback& onImprove) {
  Refiner r(device, goal, opt);
  Status s = r.start(start);
  if (!s) return s;
  return r.run(token, onImprove);
}

} // namespace mw
