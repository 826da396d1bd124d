#include "core/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

namespace mw {

int BlockingGraph::edgeCount() const {
  int n = 0;
  for (const auto& b : blockedBy) n += int(b.size());
  return n;
}

BlockingGraph blockingGraph(const InsertionWorld& world, const Vec3& u) {
  BlockingGraph g;
  g.u = u.normalized();
  g.blockedBy.resize(size_t(world.size()));
  g.fixed.assign(size_t(world.size()), 0);
  for (int c = 0; c < world.size(); ++c) {
    SweepHits h = world.approach(c, g.u, true);
    h.merge(world.slide(c));
    g.blockedBy[size_t(c)] = h.parts;
    g.fixed[size_t(c)] = h.fixedBlocked();
  }
  return g;
}

std::vector<Vec3> sphereGrid(double stepDeg) {
  const int rows = std::max(2, int(std::lround(180.0 / std::max(0.25, stepDeg))));
  const int cols = 2 * rows;
  std::vector<Vec3> out;
  out.reserve(size_t(rows * cols));
  for (int i = 0; i < rows; ++i) {
    double a = -kPi / 2 + (i + 0.5) * kPi / rows;
    for (int j = 0; j < cols; ++j) out.push_back(approachDirection(a, -kPi + (j + 0.5) * 2 * kPi / cols));
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

struct Direction {
  Vec3 u;
  std::string label;
};

class Planner {
public:
  Planner(const Device& d, const Design& layout, const PlanOptions& o) : dev_(d), opt_(o), layout_(layout) {}

  PlanResult run() {
    const auto t0 = Clock::now();
    const int n = int(dev_.components.size());
    // Mounts exist from the start; build the ones a hand-made layout lacks.
    layout_.mounts.resize(size_t(n));
    for (const auto& p : layout_.placements) {
      const Component& comp = dev_.components[size_t(p.component)];
      if (comp.mount && layout_.mounts[size_t(p.component)].pieces.empty() && opt_.buildMissingMounts) {
        layout_.mounts[size_t(p.component)] =
            buildMount(dev_, p.component, p.position, p.rotation, {}, opt_.mount);
        res_.notes.push_back("built the missing mount of " + comp.id);
      }
    }
    world_.emplace(dev_, layout_, opt_.world);
    const InsertionWorld& W = *world_;

    for (auto& c : candidateDirections(dev_, opt_.candidates)) cand_.push_back({c.u, c.label});
    res_.candidateCount = int(cand_.size());
    rank_.assign(size_t(n), 0);
    input_.assign(size_t(n), Vec3::Zero());
    for (size_t i = 0; i < layout_.placements.size(); ++i) {
      const Placement& p = layout_.placements[i];
      rank_[size_t(p.component)] = int(i);
      input_[size_t(p.component)] = InsertionWorld::approachOf(dev_, p);
    }
    fast_.resize(size_t(n));
    slide_.resize(size_t(n));
    cache_.assign(size_t(n), std::vector<std::optional<SweepHits>>(cand_.size() + 1));
    for (int c = 0; c < n; ++c) {
      fast_[size_t(c)] = W.fasteners(c);
      slide_[size_t(c)] = W.slide(c);
    }

    std::vector<char> present(size_t(n), 1);
    std::vector<PlanStep> removal;
    std::vector<int> byRank(static_cast<size_t>(n));
    std::iota(byRank.begin(), byRank.end(), 0);
    if (opt_.keepInputOrder)
      std::stable_sort(byRank.begin(), byRank.end(),
                       [&](int a, int b) { return rank_[size_t(a)] > rank_[size_t(b)]; });
    for (int left = n; left > 0; --left) {
      std::optional<PlanStep> step;
      for (int stage = 0; stage < 3 && !step; ++stage) {
        if ((stage == 1 && !opt_.arrangement) || (stage == 2 && !opt_.fineSearch)) continue;
        for (int c : byRank)
          if (present[size_t(c)] && (step = removable(c, present, stage))) break;
      }
      if (!step) {
        if (opt_.explainStuck) {
          explainStuck(present, removal);
        } else {
          for (int c = 0; c < n; ++c)
            if (present[size_t(c)]) res_.stuck.push_back(StuckPart{c, {}, {}, false});
        }
        break;
      }
      present[size_t(step->component)] = 0;
      removal.push_back(*step);
    }
    res_.found = res_.stuck.empty();
    if (!res_.found && !opt_.explainStuck) { // a plan move's failure: only the verdict is read
      res_.design = layout_;
      res_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return std::move(res_);
    }

    // Assembly order: the stuck parts (best effort) first, then the reverse of the removal.
    std::vector<PlanStep> steps;
    for (const auto& s : res_.stuck) steps.push_back({s.component, bestDir_[s.component], "unplanned"});
    for (auto it = removal.rbegin(); it != removal.rend(); ++it) steps.push_back(*it);
    res_.steps = steps;
    res_.design = layout_;
    res_.design.placements.clear();
    for (const auto& s : steps) {
      const Placement& in = *layout_.placementOf(s.component);
      Placement p = in;
      p.rotationMatrix = axisRotation(p.rotation).matrix();
      Vec3 u = s.direction.squaredNorm() > 0 ? s.direction : Vec3(0, 0, -1);
      p.path = W.path(s.component, u);
      res_.design.placements.push_back(std::move(p));
    }
    res_.check = checkDesign(dev_, res_.design);
    res_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    res_.design.stats = DesignStats();
    res_.design.stats.valid = res_.check.valid();
    res_.design.stats.seconds = res_.seconds;
    res_.design.stats.method = "plan";
    res_.design.stats.seed = layout_.stats.seed;
    return std::move(res_);
  }

private:
  const Device& dev_;
  PlanOptions opt_;
  Design layout_;
  std::optional<InsertionWorld> world_;
  PlanResult res_;
  std::vector<Direction> cand_;
  std::vector<int> rank_;
  std::vector<Vec3> input_;
  std::vector<SweepHits> fast_, slide_;
  std::vector<std::vector<std::optional<SweepHits>>> cache_; // [component][candidate]; last = input direction
  std::vector<Vec3> grid_;
  std::map<int, std::vector<std::optional<SweepHits>>> gridCache_;
  std::map<int, Vec3> bestDir_;

  const SweepHits& candidateHits(int c, size_t j) {
    auto& slot = cache_[size_t(c)][j];
    if (!slot) {
      const Vec3& u = j == cand_.size() ? input_[size_t(c)] : cand_[j].u;
      slot = world_->approach(c, u, false);
      res_.sweeps++;
    }
    return *slot;
  }

  const std::vector<Vec3>& grid() {
    if (grid_.empty()) {
      grid_ = sphereGrid(opt_.fineStepDeg);
      const Enclosure& enc = dev_.enclosure;
      std::stable_sort(grid_.begin(), grid_.end(), [&](const Vec3& a, const Vec3& b) {
        return lidAlignment(enc, a) > lidAlignment(enc, b);
      });
    }
    return grid_;
  }

  const SweepHits& gridHits(int c, size_t j) {
    auto& v = gridCache_[c];
    if (v.empty()) v.resize(grid().size());
    if (!v[j]) {
      v[j] = world_->approach(c, grid_[j], false);
      res_.fineSweeps++;
    }
    return *v[j];
  }

  // A step taking c out of `present` (c present), or nothing. Stage 0: the candidate directions;
  // 1: the arrangement's vertices; 2: the fine grid.
  std::optional<PlanStep> removable(int c, const std::vector<char>& present, int stage) {
    if (!fast_[size_t(c)].freeGiven(present) || !slide_[size_t(c)].freeGiven(present)) return std::nullopt;
    if (stage == 1) {
      for (const Vec3& u : arrangementDirections(*world_, c, present, opt_.arrangementOptions)) {
        res_.arrangementSweeps++;
        if (world_->approach(c, u, false).freeGiven(present)) return PlanStep{c, u, "arrangement"};
      }
      return std::nullopt;
    }
    if (stage == 0) {
      if (opt_.preferInputDirections && input_[size_t(c)].squaredNorm() > 0 &&
          candidateHits(c, cand_.size()).freeGiven(present))
        return PlanStep{c, input_[size_t(c)], "input"};
      for (size_t j = 0; j < cand_.size(); ++j)
        if (candidateHits(c, j).freeGiven(present)) return PlanStep{c, cand_[j].u, cand_[j].label};
      return std::nullopt;
    }
    for (size_t j = 0; j < grid().size(); ++j)
      if (gridHits(c, j).freeGiven(present)) return PlanStep{c, grid_[j], "grid"};
    return std::nullopt;
  }

  std::string names(const std::vector<int>& cs) const {
    std::string s;
    for (size_t i = 0; i < cs.size(); ++i) s += (i ? ", " : "") + dev_.components[size_t(cs[i])].id;
    return s;
  }

  std::string fixedWhat(const SweepHits& h) const {
    if (h.wall) return h.wallIndex >= 0 ? wallName(dev_.enclosure, h.wallIndex) : "a solid wall";
    if (h.mountOwner >= 0) return "the mount of " + dev_.components[size_t(h.mountOwner)].id;
    if (h.ownScrew) return "another of its own screws";
    return "?";
  }

  void explainStuck(const std::vector<char>& present, const std::vector<PlanStep>& removal) {
    const InsertionWorld& W = *world_;
    std::vector<int> left;
    for (int c = 0; c < W.size(); ++c)
      if (present[size_t(c)]) left.push_back(c);
    for (int c : left) {
      StuckPart s;
      s.component = c;
      const std::string& id = dev_.components[size_t(c)].id;
      std::vector<std::string> why;
      std::vector<int> blockers;
      // Screws.
      for (size_t k = 0; k < W.part(c).fasteners.size(); ++k) {
        SweepHits h = W.fastener(c, k);
        if (h.fixedBlocked()) {
          why.push_back("screw " + std::to_string(k + 1) + " hits " + fixedWhat(h) + " (no order helps)");
          s.noOrderHelps = true;
        } else if (auto b = h.presentBlockers(present); !b.empty()) {
          why.push_back("screw " + std::to_string(k + 1) + " is blocked by " + names(b));
          blockers.insert(blockers.end(), b.begin(), b.end());
        }
      }
      const SweepHits& sl = slide_[size_t(c)];
      if (sl.fixedBlocked()) {
        why.push_back("its slide hits " + fixedWhat(sl) + " (no order helps)");
        s.noOrderHelps = true;
      } else if (auto b = sl.presentBlockers(present); !b.empty()) {
        why.push_back("its slide is blocked by " + names(b));
        blockers.insert(blockers.end(), b.begin(), b.end());
      }
      // Approach: the least-blocked direction of all those searched.
      std::vector<std::pair<Vec3, std::string>> dirs;
      for (const auto& d : cand_) dirs.push_back({d.u, d.label});
      if (input_[size_t(c)].squaredNorm() > 0) dirs.push_back({input_[size_t(c)], "input"});
      if (opt_.arrangement)
        for (const auto& u : arrangementDirections(W, c, present, opt_.arrangementOptions))
          dirs.push_back({u, "arrangement"});
      if (opt_.fineSearch)
        for (const auto& u : grid()) dirs.push_back({u, "grid"});
      int bestCount = -1;
      std::vector<int> bestBlockers;
      Vec3 bestU = dirs.empty() ? Vec3(0, 0, -1) : dirs.front().first;
      std::string bestLabel;
      for (const auto& [u, label] : dirs) {
        SweepHits h = W.approach(c, u, false);
        if (h.fixedBlocked()) continue;
        auto b = h.presentBlockers(present);
        if (bestCount < 0 || int(b.size()) < bestCount) {
          bestCount = int(b.size());
          bestBlockers = b;
          bestU = u;
          bestLabel = label;
        }
      }
      bestDir_[c] = bestU;
      if (bestCount < 0) {
        why.push_back("every one of the " + std::to_string(dirs.size()) +
                      " searched approach directions meets a solid wall or a mount (no order helps)");
        s.noOrderHelps = true;
      } else if (bestCount > 0) {
        why.push_back("its least-blocked approach " + formatDirection(bestU) + " (" + bestLabel +
                      ") is blocked by " + names(bestBlockers));
        blockers.insert(blockers.end(), bestBlockers.begin(), bestBlockers.end());
      } else {
        // Free approach but screws or slide blocked: say the direction that would do.
        why.push_back("approach " + formatDirection(bestU) + " would be free");
      }
      std::sort(blockers.begin(), blockers.end());
      blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
      s.blockers = blockers;
      std::string line = id + ": ";
      for (size_t i = 0; i < why.size(); ++i) line += (i ? "; " : "") + why[i];
      s.reason = line;
      res_.stuck.push_back(std::move(s));
    }
    std::string e = "no sequential straight-line plan in the searched class: ";
    if (!removal.empty()) {
      std::vector<int> out;
      for (const auto& r : removal) out.push_back(r.component);
      e += "after taking out " + names(out) + " (last assembled first), ";
    }
    e +=
        "the remaining parts " + names(left) + " cannot be taken out one at a time along any of the " +
        std::to_string(cand_.size()) + " candidate directions" +
        (opt_.arrangement ? std::string(", the blocked-region arrangement's free vertices") : std::string()) +
        (opt_.fineSearch ? " or the " + std::to_string(grid().size()) + " grid directions" : std::string()) +
        ":";
    for (const auto& s : res_.stuck) e += "\n  " + s.reason;
    res_.explanation = e;
  }
};

} // namespace

Result<PlanResult> planAssembly(const Device& device, const Design& layout, const PlanOptions& opt) {
  std::string bad = InsertionWorld::validateLayout(device, layout);
  if (!bad.empty()) return Status::badInput(bad);
  return Planner(device, layout, opt).run();
}

bool planState(const Device& device, DesignState& state, const PlanOptions& opt, PlanResult* out) {
  Design layout = realizeDesign(device, state, opt.mount, opt.world.path);
  auto r = planAssembly(device, layout, opt);
  if (!r) return false;
  bool found = r->found;
  if (found) {
    state.order.clear();
    for (const auto& s : r->steps) {
      state.order.push_back(s.component);
      auto& cs = state.components[size_t(s.component)];
      approachAngles(s.direction, cs.alpha, cs.beta);
    }
  }
  if (out) *out = std::move(r).value();
  return found;
}

} // namespace mw
