#include "core/optim/optimizer.h"

#include "core/base/assert.h"
#include "core/check/checker.h"
#include "core/cost/cost_gradient.h"
#include "core/optim/access_moves.h"
#include "core/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <thread>
#include <time.h>

namespace mw {

const char* searchMethodName(SearchMethod m) {
  switch (m) {
  case SearchMethod::Interleaved:
    return "interleaved";
  case SearchMethod::PtOnly:
    return "pt";
  case SearchMethod::PtThenBfgs:
    return "pt-bfgs";
  case SearchMethod::BfgsOnly:
    return "bfgs";
  }
  return "?";
}

bool parseSearchMethod(const std::string& s, SearchMethod& out) {
  for (SearchMethod m :
       {SearchMethod::Interleaved, SearchMethod::PtOnly, SearchMethod::PtThenBfgs, SearchMethod::BfgsOnly})
    if (s == searchMethodName(m)) {
      out = m;
      return true;
    }
  return false;
}

namespace {

constexpr double kAngleScale = 100.0; // mm per radian: makes angle steps commensurate with moves

bool fullyLocked(const Component& c) { return c.lock.fullyLocked(); }

using Var = StateVar;

double& varRef(DesignState& s, const Var& v) {
  auto& cs = s.components[size_t(v.comp)];
  if (v.which < 3) return cs.position[v.which];
  return v.which == 3 ? cs.alpha : cs.beta;
}

double varScale(const Var& v) { return v.which < 3 ? 1.0 : kAngleScale; }

// The calling thread's CPU seconds (SearchStats).
double threadSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double threadCpuSeconds() { return threadSeconds(); } // OptimizerTimings

// Adds the caller's CPU time between construction and destruction, minus what it spent inside
// batches meanwhile (counted there), to `serial` (OptimizerOptions::timings).
class SerialTimer {
public:
  SerialTimer(bool on, OptimizerTimings& t) : on_(on), t_(t) {
    if (!on_) return;
    cpu0_ = threadCpuSeconds();
    batch0_ = t_.callerBatchCpu;
  }
  ~SerialTimer() {
    if (on_) t_.serialCpu += threadCpuSeconds() - cpu0_ - (t_.callerBatchCpu - batch0_);
  }
  SerialTimer(const SerialTimer&) = delete;
  SerialTimer& operator=(const SerialTimer&) = delete;

private:
  bool on_;
  OptimizerTimings& t_;
  double cpu0_ = 0.0, batch0_ = 0.0;
};

} // namespace

struct Optimizer::Chain {
  DesignState state;
  CostCache cache;
  Rng rng;
  double sigma = 5.0;       // Gaussian position step (mm), tuned toward the target acceptance
  double acceptance = 0.23; // running estimate of the position-move acceptance
  bool valid = false;
  PlacedComponent scratch;
  double blockSeconds = 0.0; // wall time of its last block: only for the thread schedule
  // Which replica (state, cost cache, scratch) the chain holds: a swap exchanges them between two
  // temperatures, and the replica keeps its home thread (settleHomes), so that its data stays in
  // one core's cache. Only the timing depends on it.
  int replica = 0;
  // BFGS state (PtThenBfgs, BfgsOnly)
  std::vector<Var> bfgsVars;
  Eigen::MatrixXd bfgsH;
  Eigen::VectorXd bfgsGrad;
  int bfgsStall = 0;
  uint64_t iterations = 0; // chainStep calls in this slot (OptimizerOptions::gradientInterval)
  uint64_t jam = 0;        // SearchStats: the state's current run of gradient steps without progress
};

Optimizer::Optimizer(const Device& device, const OptimizerOptions& opt)
    : device_(device), opt_(opt), model_(device, opt.cost), master_(opt.seed, 0x5eed) {
  for (const auto& v : device.enclosure.inner().vertices) innerBox_.extend(v);
  for (const auto& c : device.components) hasAccess_ |= c.hasAccess();
}

Optimizer::~Optimizer() { dropPlan(); }

std::vector<double> Optimizer::betas() const {
  std::vector<double> b;
  for (double l : logBeta_) b.push_back(std::exp(l));
  return b;
}

std::vector<double> Optimizer::acceptanceRates() const {
  std::vector<double> r;
  for (const auto& c : chains_) r.push_back(c->acceptance);
  return r;
}

std::vector<double> Optimizer::swapRates() const {
  std::vector<double> r;
  for (size_t k = 0; k < swapTried_.size(); ++k)
    r.push_back(swapTried_[k] ? double(swapAccepted_[k]) / swapTried_[k] : 0.0);
  return r;
}

SearchStats Optimizer::searchStats() const {
  SearchStats t;
  for (const SearchStats& s : slotStats_) {
    t.blockSeconds += s.blockSeconds;
    t.gradientStepSeconds += s.gradientStepSeconds;
    t.gradientSeconds += s.gradientSeconds;
    t.iterations += s.iterations;
    t.proposals += s.proposals;
    t.proposalsAccepted += s.proposalsAccepted;
    t.proposalDecrease += s.proposalDecrease;
    t.proposalIncrease += s.proposalIncrease;
    t.gradientSteps += s.gradientSteps;
    t.gradientAccepted += s.gradientAccepted;
    t.lineSearchTries += s.lineSearchTries;
    t.gradientDecrease += s.gradientDecrease;
    t.acceptedMove += s.acceptedMove;
    t.gradientFlat += s.gradientFlat;
    t.jamSteps += s.jamSteps;
    t.jamEpisodes += s.jamEpisodes;
    t.longestJam = std::max(t.longestJam, s.longestJam);
    t.jamCost += s.jamCost;
    t.bfgsSteps += s.bfgsSteps;
    t.bfgsDecrease += s.bfgsDecrease;
  }
  return t;
}

SearchReport Optimizer::searchReport() const {
  SearchReport r;
  r.total = searchStats();
  r.slots = slotStats_;
  r.betas = betas();
  r.swapRates = swapRates();
  r.chainDistance = meanChainDistance();
  r.distinctOrders = meanDistinctOrders();
  r.bfgsStartCost = bfgsStartCost_;
  return r;
}

// Diversity of the chains' states (SearchStats): the mean over chain pairs and active parts of the
// distance between a part's positions, and the number of distinct orders.
void Optimizer::sampleDiversity() {
  double sum = 0.0;
  uint64_t count = 0;
  std::set<std::vector<int>> orders;
  for (size_t a = 0; a < chains_.size(); ++a) {
    orders.insert(chains_[a]->state.order);
    for (size_t b = a + 1; b < chains_.size(); ++b)
      for (size_t c = 0; c < device_.components.size(); ++c) {
        if (!active_[c] || fullyLocked(device_.components[c])) continue;
        sum += (chains_[a]->state.components[c].position - chains_[b]->state.components[c].position).norm();
        ++count;
      }
  }
  distanceSum_ += count ? sum / double(count) : 0.0;
  ordersSum_ += double(orders.size());
  ++diversitySamples_;
}

void Optimizer::begin(const DesignState& start, TaskRunner* runner) {
  timings_ = OptimizerTimings();
  SerialTimer serial(opt_.timings, timings_);
  start_ = start;
  slotStats_.assign(opt_.collectStats ? size_t(std::max(1, opt_.chains)) : 0, SearchStats());
  distanceSum_ = ordersSum_ = 0.0;
  diversitySamples_ = 0;
  bfgsStartCost_ = -1.0;
  restartBudget_ = opt_.restartIterations;
  backtrack_ = size_t(std::max(0, opt_.backtrackStages));
  evaluationsBefore_ = 0;
  learnedOrder_.clear();
  startSearch(start, runner, 0);
}

// A stalled stage: back `backtrack_` stages (to the valid design found there) with fresh random
// streams, the back-off doubling at each stall; once it would reach the first stage, a full restart.
void Optimizer::stalled(TaskRunner& runner) {
  if (backtrack_ == 0 || backtrack_ >= history_.size()) {
    backtrack_ = size_t(std::max(0, opt_.backtrackStages));
    restartSearch(runner);
    return;
  }
  const size_t stalledIndex = stageIndex_;
  history_.resize(history_.size() - backtrack_);
  backtrack_ *= 2;
  StageRecord& h = history_.back();
  // h restarts the stage that adds stageOrder_[h.index - 1]; the parts up to stalledIndex go out.
  if (opt_.promoteStalled && h.index >= 1) {
    promoteCostliest(h.index - 1, stalledIndex);
    std::fill(h.active.begin(), h.active.end(), 0);
    for (size_t i = 0; i < h.index; ++i) h.active[size_t(stageOrder_[i])] = 1;
    for (size_t c = 0; c < device_.components.size(); ++c)
      if (fullyLocked(device_.components[c])) h.active[c] = 1;
  }
  stageIndex_ = h.index;
  progress_.stage = h.stage;
  stageBase_ = h.base;
  active_ = h.active;
  dropPlan(); // a plan move is for the final stage's layout
  ++progress_.backtracks;
  const uint64_t stream = uint64_t(progress_.restarts + progress_.backtracks);
  for (size_t k = 0; k < chains_.size(); ++k)
    chains_[k]->rng.reseed(opt_.seed, (stream << 32) | uint64_t(k + 1));
  startStage(stageBase_, runner);
}

// Moves the part of stageOrder_[front, end) that carries the most cost in the best chain (among
// those that penetrate; else the last, the part the stalled stage added) to position `front`.
void Optimizer::promoteCostliest(size_t front, size_t end) {
  end = std::min(end, stageOrder_.size());
  if (front + 1 >= end) return;
  const Chain& b = *chains_[size_t(bestChain())];
  size_t pick = end - 1;
  double most = 0.0;
  for (size_t i = front; i < end; ++i) {
    const int c = stageOrder_[i];
    if (!b.cache.isActive(c) || !(b.cache.componentPenetration(c) > opt_.validTolerance)) continue;
    const double cost = b.cache.componentCost(c);
    if (cost > most) {
      most = cost;
      pick = i;
    }
  }
  if (pick == front) return;
  std::rotate(stageOrder_.begin() + std::ptrdiff_t(front), stageOrder_.begin() + std::ptrdiff_t(pick),
              stageOrder_.begin() + std::ptrdiff_t(pick + 1));
  ++progress_.promotions;
  progress_.lastPromoted = stageOrder_[front];
  learnedOrder_ = stageOrder_;
}

// Back to the first stage with fresh random streams; the counts in progress_ go on.
void Optimizer::restartSearch(TaskRunner& runner) {
  const OptimizerProgress before = progress_;
  evaluationsBefore_ = before.evaluations;
  restartBudget_ *= 2;
  startSearch(start_, &runner, uint64_t(before.restarts + before.backtracks + 1));
  progress_.iterations = before.iterations;
  progress_.evaluations = before.evaluations;
  progress_.planMoves = before.planMoves;
  progress_.planMovesFound = before.planMovesFound;
  progress_.restarts = before.restarts + 1;
  progress_.backtracks = before.backtracks;
  progress_.promotions = before.promotions;
  progress_.lastPromoted = before.lastPromoted;
}

void Optimizer::startSearch(const DesignState& start, TaskRunner* runner, uint64_t stream) {
  const int n = int(device_.components.size());
  const int N = std::max(1, opt_.chains);
  chains_.clear();
  for (int k = 0; k < N; ++k) {
    auto ch = std::make_unique<Chain>();
    ch->rng.reseed(opt_.seed, (stream << 32) | uint64_t(k + 1)); // stream 0: the streams before restarts
    ch->sigma = 0.05 * innerBox_.size().maxCoeff();
    ch->replica = k;
    chains_.push_back(std::move(ch));
  }
  logBeta_.assign(size_t(N), 0.0);
  const double gap = N > 1 ? std::log(1.0 / opt_.betaMin) / (N - 1) : 0.0;
  for (int k = 0; k < N; ++k) logBeta_[size_t(k)] = -gap * k;
  swapTried_.assign(size_t(std::max(0, N - 1)), 0);
  swapAccepted_.assign(size_t(std::max(0, N - 1)), 0);

  DesignState base = start;
  for (int c = 0; c < n; ++c) applyLocks(device_, c, base.components[size_t(c)]);
  if (base.order.size() != size_t(n)) base.order = initialState(device_).order;

  // Free components by body volume, largest first (ties by index for determinism).
  stageOrder_.clear();
  for (int c = 0; c < n; ++c)
    if (!fullyLocked(device_.components[size_t(c)])) stageOrder_.push_back(c);
  std::stable_sort(stageOrder_.begin(), stageOrder_.end(), [&](int a, int b) {
    return device_.components[size_t(a)].bodyVolume() > device_.components[size_t(b)].bodyVolume();
  });
  if (stream > 0 && opt_.promoteStalled && learnedOrder_.size() == stageOrder_.size())
    stageOrder_ = learnedOrder_;
  active_.assign(size_t(n), 0);
  converged_ = false;
  bfgsStarted_ = false;
  dropPlan();
  progress_ = OptimizerProgress();
  const bool incremental = opt_.incremental && opt_.method != SearchMethod::BfgsOnly;
  if (incremental) {
    for (int c = 0; c < n; ++c)
      if (fullyLocked(device_.components[size_t(c)])) active_[size_t(c)] = 1;
    bool anyLocked = std::any_of(active_.begin(), active_.end(), [](uint8_t a) { return a; });
    stageIndex_ = anyLocked ? 0 : 1;
    if (!anyLocked && !stageOrder_.empty()) active_[size_t(stageOrder_[0])] = 1;
    progress_.stages = int(stageOrder_.size()) + (anyLocked ? 1 : 0);
    progress_.stage = 1;
  } else {
    std::fill(active_.begin(), active_.end(), 1);
    stageIndex_ = stageOrder_.size();
    progress_.stages = 1;
    progress_.stage = 1;
  }
  stageBase_ = base;
  history_.assign(1, StageRecord{stageIndex_, progress_.stage, base, active_});
  schedule_.resize(size_t(N));
  std::iota(schedule_.begin(), schedule_.end(), 0);
  InlineRunner inl;
  startStage(base, runner ? *runner : inl);
}

// Sets up every chain for the current active set (Algorithm 1, lines 1-10). Each chain uses only
// its own random stream, so the chains are set up in parallel.
void Optimizer::startStage(const DesignState& base, TaskRunner& runner) {
  const int N = int(chains_.size());
  const bool incremental = opt_.incremental && opt_.method != SearchMethod::BfgsOnly;
  // The component this stage adds, if any.
  int added = -1;
  if (incremental && stageIndex_ >= 1 && stageIndex_ <= stageOrder_.size())
    added = stageOrder_[stageIndex_ - 1];
  stageIterations_ = 0;
  stageImproved_ = 0;
  stageBest_ = kInf;
  settleHomes(runner.threads(), false);
  home_.resize(size_t(N));
  for (int k = 0; k < N; ++k) home_[size_t(k)] = replicaHome_[size_t(chains_[size_t(k)]->replica)];
  runBatch(
      runner, N, [&](int k) { setUpChain(k, base, added); }, timings_.setupCpu, homedStage(), 0);
}

void Optimizer::setUpChain(int k, const DesignState& base, int added) {
  const int N = int(chains_.size());
  const bool incremental = opt_.incremental && opt_.method != SearchMethod::BfgsOnly;
  Chain& ch = *chains_[size_t(k)];
  ch.state = base;
  bool cold = incremental && k < N / 2;
  if (cold && added >= 0) {
    placeNewComponent(ch, added);
  } else if (!cold) {
    randomizeActive(ch);
  }
  ch.cache.reset(model_, ch.state, active_);
  ch.valid = ch.cache.valid(opt_.validTolerance);
  ch.bfgsVars.clear();
}

bool Optimizer::samplePosition(const ComponentState& cs, int c, Rng& rng, Vec3& out) const {
  const Component& comp = device_.components[size_t(c)];
  Aabb b = axisRotation(cs.rotation).apply(comp.insideBounds());
  for (int attempt = 0; attempt < 30; ++attempt) {
    Vec3 p = cs.position;
    for (int a = 0; a < 3; ++a) {
      if (comp.lock.locksPosition(a)) continue;
      double lo = innerBox_.lo[a] - b.lo[a], hi = innerBox_.hi[a] - b.hi[a];
      p[a] = lo <= hi ? rng.uniform(lo, hi) : 0.5 * (lo + hi);
    }
    // Inside the inner volume's planes (the box may still be outside a slanted face).
    Aabb w = b.translated(p);
    bool inside = true;
    const auto& faces = device_.enclosure.faces();
    for (size_t f = 0; f < faces.size() && inside; ++f) {
      const Vec3& n = faces[f].normal;
      Vec3 ctr = w.center(), h = 0.5 * w.size();
      double s = n.dot(ctr) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
      inside = s <= device_.enclosure.innerOffset(f) + 1e-9;
    }
    if (inside && !device_.enclosure.keepouts().empty()) { // no proposals wasted in keep-out walls
      ComponentState at = cs;
      at.position = p;
      inside = !entersKeepoutWall(device_, c, at);
    }
    if (inside || attempt == 29) {
      out = p;
      return inside;
    }
  }
  return false;
}

Vec3 Optimizer::sampleApproach(Rng& rng) const {
  std::vector<int> lids = device_.enclosure.lidFaces();
  Vec3 axis =
      lids.empty()
          ? Vec3(0, 0, -1)
          : Vec3(-device_.enclosure.faces()[size_t(lids[size_t(rng.below(int(lids.size())))])].normal);
  if (rng.chance(0.3)) return axis;
  // Uniform on the spherical cap of the cone around the lid's inward normal.
  double cmax = std::cos(opt_.pathConeDegrees * kPi / 180.0);
  double ct = 1.0 - rng.uniform() * (1.0 - cmax);
  double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
  double phi = rng.uniform(0.0, 2 * kPi);
  Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  return (ct * axis + st * (std::cos(phi) * e1 + std::sin(phi) * e2)).normalized();
}

void Optimizer::randomizeActive(Chain& ch) {
  for (size_t c = 0; c < device_.components.size(); ++c) {
    if (!active_[c]) continue;
    const Component& comp = device_.components[c];
    ComponentState& cs = ch.state.components[c];
    approachAngles(sampleApproach(ch.rng), cs.alpha, cs.beta);
    if (fullyLocked(comp)) continue;
    const auto& rots = comp.rotationChoices();
    cs.rotation = rots[size_t(ch.rng.below(int(rots.size())))];
    cs.mountChoice.clear();
    samplePosition(cs, int(c), ch.rng, cs.position);
    if (comp.hasAccess() && ch.rng.chance(0.5)) proposeAccessPose(device_, int(c), cs, ch.rng, innerBox_);
    applyLocks(device_, int(c), cs);
  }
  ch.state.order = heuristicOrder(device_, ch.state);
}

// Best of opt_.initSamples placements of c into the chain's (valid) partial design, inserted last.
void Optimizer::placeNewComponent(Chain& ch, int c) {
  auto& order = ch.state.order;
  order.erase(std::remove(order.begin(), order.end(), c), order.end());
  order.push_back(c);
  std::vector<uint8_t> others = active_;
  others[size_t(c)] = 0;
  CostCache cache;
  cache.reset(model_, ch.state, others);
  ch.state.components[size_t(c)] = bestSampledPose(ch, c, cache, opt_.initSamples);
}

// The cheapest under `cache` of `samples` random poses of c (rotation, approach, position, an
// access pose half the time), each drawn from the chain's stream.
ComponentState Optimizer::bestSampledPose(Chain& ch, int c, const CostCache& cache, int samples) {
  const Component& comp = device_.components[size_t(c)];
  ComponentState best = ch.state.components[size_t(c)];
  double bestCost = kInf;
  for (int s = 0; s < std::max(1, samples); ++s) {
    ComponentState cs = ch.state.components[size_t(c)];
    const auto& rots = comp.rotationChoices();
    cs.rotation = rots[size_t(ch.rng.below(int(rots.size())))];
    cs.mountChoice.clear();
    approachAngles(sampleApproach(ch.rng), cs.alpha, cs.beta);
    samplePosition(cs, c, ch.rng, cs.position);
    if (comp.hasAccess() && ch.rng.chance(0.5)) proposeAccessPose(device_, c, cs, ch.rng, innerBox_);
    applyLocks(device_, c, cs);
    const double cost = cache.trialComponentCost(c, cs, ch.scratch);
    if (cost < bestCost) {
      bestCost = cost;
      best = cs;
    }
  }
  return best;
}

namespace {

// Continuous variables of the chain's active components that carry cost (the others have a zero
// gradient: their terms are all beyond the margin).
std::vector<Var> costlyVars(const Device& device, const CostCache& cache, bool all) {
  std::vector<Var> vars;
  for (size_t c = 0; c < device.components.size(); ++c) {
    if (!cache.isActive(int(c))) continue;
    // Gradients cost a pass over the component's terms (the numeric baseline 2 per variable):
    // spend them only on the parts in conflict (penetrating or with an unsound mount), not on parts merely
    // within the margin of a neighbour.
    if (!all && !(cache.componentPenetration(int(c)) > 1e-9)) continue;
    const Component& comp = device.components[c];
    for (int a = 0; a < 3; ++a)
      if (!comp.lock.locksPosition(a)) vars.push_back({int(c), a});
    vars.push_back({int(c), 3});
    vars.push_back({int(c), 4});
  }
  return vars;
}

// dJ in the scaled variables: analytic (cost_gradient.h) or, as the baseline, central differences
// (2 evaluations of the component's terms per variable).
Eigen::VectorXd scaledGradient(const CostCache& cache, const DesignState& s, const std::vector<Var>& vars,
                               bool analytic, bool mountDifferences) {
  GradientOptions go;
  go.ownMountDifferences = go.exitDifferences = mountDifferences;
  Eigen::VectorXd g = analytic ? costGradient(cache, s, vars, go) : numericCostGradient(cache, s, vars);
  for (size_t i = 0; i < vars.size(); ++i) g[Eigen::Index(i)] /= varScale(vars[i]);
  return g;
}

std::vector<int> varComponents(const std::vector<Var>& vars) {
  std::vector<int> cs;
  for (const auto& v : vars)
    if (cs.empty() || cs.back() != v.comp) cs.push_back(v.comp);
  return cs;
}

// Moves the state by `step` (scaled variables); keeps positions inside the inner box.
void applyStep(DesignState& s, const std::vector<Var>& vars, const Eigen::VectorXd& step) {
  for (size_t i = 0; i < vars.size(); ++i) varRef(s, vars[i]) += step[Eigen::Index(i)] / varScale(vars[i]);
}

} // namespace

// One gradient step with a backtracking line search (seed paper eq. 16); `st` (collectStats)
// gets its counts and clocks.
void Optimizer::gradientStep(Chain& ch, SearchStats* st) {
  if (ch.cache.total() <= 0.0 || ch.valid) return;
  const double J0 = ch.cache.total();
  const double c0 = st ? threadSeconds() : 0.0;
  // Counts a step that made no progress (a jam) or that moved; ends the clock.
  auto account = [&](bool moved, double J, double move) {
    if (!st) return;
    if (moved) {
      ++st->gradientAccepted;
      st->gradientDecrease += J0 - J;
      st->acceptedMove += move;
      ch.jam = 0;
    } else {
      if (ch.jam == 0) ++st->jamEpisodes;
      ++ch.jam;
      ++st->jamSteps;
      st->jamCost += J0;
      st->longestJam = std::max(st->longestJam, ch.jam);
    }
    st->gradientStepSeconds += threadSeconds() - c0;
  };
  std::vector<Var> vars = costlyVars(device_, ch.cache, false);
  if (vars.empty()) {
    if (st) ++st->gradientFlat;
    account(false, J0, 0.0);
    return;
  }
  Eigen::VectorXd g =
      scaledGradient(ch.cache, ch.state, vars, opt_.analyticGradient, opt_.gradientMountDifferences);
  if (st) {
    ++st->gradientSteps;
    st->gradientSeconds += threadSeconds() - c0;
  }
  double g2 = g.squaredNorm();
  if (!(g2 > 1e-18)) {
    if (st) ++st->gradientFlat;
    account(false, J0, 0.0);
    return;
  }
  std::vector<int> comps = varComponents(vars);
  const double gMax = g.cwiseAbs().maxCoeff();
  if (opt_.gradientFixedStep > 0.0) { // the ablation: one step of a fixed length, kept
    applyStep(ch.state, vars, -(opt_.gradientFixedStep / gMax) * g);
    const double J = ch.cache.update(ch.state, comps, false);
    ch.cache.commit();
    if (st) ++st->lineSearchTries;
    account(true, J, opt_.gradientFixedStep);
    return;
  }
  // Newton's step for a single quadratic overlap is 1/a1; never move more than 3 mm at once.
  double t = std::min(1.5 / opt_.cost.stiffness, 3.0 / gMax);
  DesignState saved = ch.state;
  for (int tries = 0; tries < 6; ++tries, t *= 0.5) {
    applyStep(ch.state, vars, -t * g);
    double J = ch.cache.update(ch.state, comps, false);
    if (st) ++st->lineSearchTries;
    if (J <= J0 - 1e-4 * t * g2) {
      ch.cache.commit();
      account(true, J, t * gMax);
      return;
    }
    ch.cache.rollback();
    ch.state = saved;
  }
  account(false, J0, 0.0);
}

// Moves component c (in conflict) to the cheapest of opt_.relocateSamples random poses, as
// placeNewComponent places a new part; the caller accepts or rejects it like any proposal.
void Optimizer::relocate(Chain& ch, int c, std::vector<std::pair<int, ComponentState>>& old,
                         std::vector<int>& changed) {
  ComponentState best = bestSampledPose(ch, c, ch.cache, opt_.relocateSamples);
  old.emplace_back(c, ch.state.components[size_t(c)]);
  ch.state.components[size_t(c)] = best;
  changed.push_back(c);
}

// One Metropolis-Hastings update with one of the proposals of Appendix C.
bool Optimizer::proposeAndAccept(Chain& ch, double beta) {
  const int n = int(device_.components.size());
  DesignState& s = ch.state;
  Rng& rng = ch.rng;
  std::vector<int> free, activeList;
  for (int c = 0; c < n; ++c) {
    if (!active_[size_t(c)]) continue;
    activeList.push_back(c);
    if (!fullyLocked(device_.components[size_t(c)])) free.push_back(c);
  }
  if (activeList.empty()) return false;
  const double J0 = ch.cache.total();
  std::vector<int> changed;
  bool orderChanged = false;
  std::vector<std::pair<int, ComponentState>> old;
  std::vector<int> oldOrder;
  auto save = [&](int c) { old.emplace_back(c, s.components[size_t(c)]); };
  bool positionMove = false;

  // Access ports (rule 6): now and then turn a part so that a port faces a wall or a lid, and move it
  // there. Drawn only on devices with access ports, so that other devices see the same proposals.
  std::vector<int> withAccess;
  if (hasAccess_)
    for (int c : free)
      if (device_.components[size_t(c)].hasAccess()) withAccess.push_back(c);
  double r = withAccess.empty() || !rng.chance(opt_.accessMoveProbability) ? rng.uniform() : -1.0;
  // A position move picks its part first. One in conflict jumps, now and then, to the best of a few
  // sampled poses: at high fill the free room is often far away, beyond what Gaussian steps of a
  // tuned sigma reach through the overlaps.
  int c0 = -1;
  bool relocateMove = false;
  if (r >= 0 && r < 0.40 && !free.empty()) {
    c0 = free[size_t(rng.below(int(free.size())))];
    relocateMove = opt_.relocateProbability > 0 && ch.cache.componentPenetration(c0) > opt_.validTolerance &&
                   rng.chance(opt_.relocateProbability);
  }
  if (r < 0) { // the targeted turn
    int c = withAccess[size_t(rng.below(int(withAccess.size())))];
    ComponentState cs = s.components[size_t(c)];
    if (!proposeAccessPose(device_, c, cs, rng, innerBox_)) return false;
    applyLocks(device_, c, cs);
    save(c);
    s.components[size_t(c)] = cs;
    changed.push_back(c);
  } else if (relocateMove) {
    relocate(ch, c0, old, changed);
  } else if (r < 0.40 && !free.empty()) { // Gaussian position step, rejection-sampled inside
    int c = c0;
    const Component& comp = device_.components[size_t(c)];
    Aabb b = axisRotation(s.components[size_t(c)].rotation).apply(comp.insideBounds());
    Vec3 p;
    bool ok = false;
    for (int attempt = 0; attempt < 10 && !ok; ++attempt) {
      p = s.components[size_t(c)].position;
      for (int a = 0; a < 3; ++a)
        if (!comp.lock.locksPosition(a)) p[a] += ch.sigma * rng.gauss();
      ok = device_.enclosure.innerExcess(p) < 0 &&
           (b.translated(p).lo.array() >= innerBox_.lo.array() - 1e-9).all() &&
           (b.translated(p).hi.array() <= innerBox_.hi.array() + 1e-9).all();
      if (ok && !device_.enclosure.keepouts().empty()) {
        ComponentState at = s.components[size_t(c)];
        at.position = p;
        ok = !entersKeepoutWall(device_, c, at);
      }
    }
    if (!ok) return false;
    save(c);
    s.components[size_t(c)].position = p;
    changed.push_back(c);
    positionMove = true;
  } else if (r < 0.52 && !free.empty()) { // an orientation from the allowed set
    int c = free[size_t(rng.below(int(free.size())))];
    const auto& rots = device_.components[size_t(c)].rotationChoices();
    if (rots.size() < 2) return false;
    save(c);
    s.components[size_t(c)].rotation = rots[size_t(rng.below(int(rots.size())))];
    s.components[size_t(c)].mountChoice.clear();
    changed.push_back(c);
  } else if (r < 0.60 && free.size() >= 2) { // swap the positions of two components
    int a = free[size_t(rng.below(int(free.size())))], b = free[size_t(rng.below(int(free.size())))];
    const auto &la = device_.components[size_t(a)].lock, &lb = device_.components[size_t(b)].lock;
    if (a == b || la.x || la.y || la.z || lb.x || lb.y || lb.z) return false;
    save(a);
    save(b);
    std::swap(s.components[size_t(a)].position, s.components[size_t(b)].position);
    changed = {a, b};
  } else if (r < 0.65 && free.size() >= 2) { // swap the orientations of two components
    int a = free[size_t(rng.below(int(free.size())))], b = free[size_t(rng.below(int(free.size())))];
    const Component &ca = device_.components[size_t(a)], &cb = device_.components[size_t(b)];
    int ra = s.components[size_t(a)].rotation, rb = s.components[size_t(b)].rotation;
    if (a == b || ra == rb || ca.lock.rotation || cb.lock.rotation || !isAllowed(ca.rotations, rb) ||
        !isAllowed(cb.rotations, ra))
      return false;
    save(a);
    save(b);
    std::swap(s.components[size_t(a)].rotation, s.components[size_t(b)].rotation);
    s.components[size_t(a)].mountChoice.clear();
    s.components[size_t(b)].mountChoice.clear();
    changed = {a, b};
  } else if (r < 0.80) { // assembly path angles around a lid direction
    int c = activeList[size_t(rng.below(int(activeList.size())))];
    save(c);
    approachAngles(sampleApproach(rng), s.components[size_t(c)].alpha, s.components[size_t(c)].beta);
    changed.push_back(c);
  } else if (r < 0.90) { // the order: a swap now and then, the heuristic order otherwise
    oldOrder = s.order;
    if (rng.chance(opt_.orderSwapProbability) && activeList.size() >= 2) {
      int a = activeList[size_t(rng.below(int(activeList.size())))],
          b = activeList[size_t(rng.below(int(activeList.size())))];
      if (a == b) return false;
      auto ia = std::find(s.order.begin(), s.order.end(), a),
           ib = std::find(s.order.begin(), s.order.end(), b);
      std::iter_swap(ia, ib);
    } else {
      s.order = heuristicOrder(device_, s);
    }
    if (s.order == oldOrder) return false;
    orderChanged = true;
  } else { // the wall a screw's pillar goes to
    std::vector<int> screwed;
    for (int c : activeList)
      if (device_.components[size_t(c)].mount && !device_.components[size_t(c)].fasteners.empty())
        screwed.push_back(c);
    if (screwed.empty()) return false;
    int c = screwed[size_t(rng.below(int(screwed.size())))];
    save(c);
    auto& mc = s.components[size_t(c)].mountChoice;
    mc.resize(device_.components[size_t(c)].fasteners.size(), kMountAuto);
    int k = rng.below(int(mc.size()));
    int choice = rng.below(kMountDirections + 1);
    mc[size_t(k)] = choice == kMountDirections ? kMountAuto : uint8_t(choice);
    changed.push_back(c);
  }

  double J = ch.cache.update(s, changed, orderChanged);
  bool accept = J <= J0 || rng.uniform() < std::exp(-beta * (J - J0));
  if (accept) {
    ch.cache.commit();
  } else {
    ch.cache.rollback();
    for (auto& o : old) s.components[size_t(o.first)] = std::move(o.second);
    if (orderChanged) s.order = std::move(oldOrder);
  }
  if (positionMove) {
    // Robbins-Monro on log sigma toward the target acceptance (Appendix C).
    ch.acceptance = 0.98 * ch.acceptance + 0.02 * (accept ? 1.0 : 0.0);
    ch.sigma *= std::exp(0.05 * ((accept ? 1.0 : 0.0) - opt_.targetAcceptance));
    ch.sigma = std::clamp(ch.sigma, 0.02, 0.5 * innerBox_.size().maxCoeff());
  }
  return accept;
}

bool Optimizer::usesTempering() const {
  if (opt_.method == SearchMethod::BfgsOnly) return false;
  if (opt_.method == SearchMethod::PtThenBfgs && bfgsStarted_) return false;
  return true;
}

// One quasi-Newton iteration on every free continuous variable of the chain (Table 2's BFGS).
void Optimizer::bfgsStep(Chain& ch) {
  const double J0 = ch.cache.total();
  if (ch.bfgsVars.empty()) {
    ch.bfgsVars = costlyVars(device_, ch.cache, true);
    if (ch.bfgsVars.empty()) return;
    ch.bfgsH = Eigen::MatrixXd::Identity(Eigen::Index(ch.bfgsVars.size()), Eigen::Index(ch.bfgsVars.size()));
    ch.bfgsGrad =
        scaledGradient(ch.cache, ch.state, ch.bfgsVars, opt_.analyticGradient, opt_.gradientMountDifferences);
    ch.bfgsStall = 0;
  }
  const auto& vars = ch.bfgsVars;
  Eigen::VectorXd g = ch.bfgsGrad;
  bool stuck = !(g.squaredNorm() > 1e-14) || J0 <= 0.0;
  if (!stuck) {
    Eigen::VectorXd d = -ch.bfgsH * g;
    if (g.dot(d) >= 0) {
      ch.bfgsH.setIdentity();
      d = -g;
    }
    double t = 1.0;
    if (ch.bfgsH.isIdentity(1e-12))
      t = std::min(1.5 / opt_.cost.stiffness, 3.0 / std::max(1e-12, d.cwiseAbs().maxCoeff()));
    std::vector<int> comps = varComponents(vars);
    DesignState saved = ch.state;
    bool moved = false;
    for (int tries = 0; tries < 10; ++tries, t *= 0.5) {
      applyStep(ch.state, vars, t * d);
      double J = ch.cache.update(ch.state, comps, false);
      if (J <= J0 + 1e-4 * t * g.dot(d)) {
        ch.cache.commit();
        moved = true;
        break;
      }
      ch.cache.rollback();
      ch.state = saved;
    }
    if (moved) {
      Eigen::VectorXd gNew =
          scaledGradient(ch.cache, ch.state, vars, opt_.analyticGradient, opt_.gradientMountDifferences);
      Eigen::VectorXd sv = t * d, y = gNew - g;
      double sy = sv.dot(y);
      if (sy > 1e-12) {
        const Eigen::Index m = sv.size();
        Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
        double rho = 1.0 / sy;
        ch.bfgsH = (I - rho * sv * y.transpose()) * ch.bfgsH * (I - rho * y * sv.transpose()) +
                   rho * sv * sv.transpose();
      }
      ch.bfgsGrad = gNew;
      ch.bfgsStall = ch.cache.total() < J0 - 1e-9 * (1 + J0) ? 0 : ch.bfgsStall + 1;
    } else {
      ch.bfgsH.setIdentity();
      ++ch.bfgsStall;
    }
    stuck = ch.bfgsStall >= 5;
  }
  // A local minimum with cost left: BFGS alone cannot leave it; start again at random.
  if (stuck && J0 > 0.0 && opt_.method == SearchMethod::BfgsOnly) {
    randomizeActive(ch);
    ch.cache.reset(model_, ch.state, active_);
    ch.bfgsVars.clear();
  }
}

// Whether chain slot k takes the interleaved method's gradient step in this iteration (the
// ablations of OptimizerOptions::gradientChains, gradientInterval, gradientBelowPenetration).
bool Optimizer::takesGradient(int k, const Chain& ch) const {
  const int N = int(chains_.size());
  if (opt_.gradientChains == GradientChains::Coldest && k != 0) return false;
  if (opt_.gradientChains == GradientChains::Hot && k < N / 2) return false;
  if (opt_.gradientInterval > 1 && ch.iterations % uint64_t(opt_.gradientInterval) != 0) return false;
  return opt_.gradientBelowPenetration == kInf || deepestPenetration(ch) < opt_.gradientBelowPenetration;
}

// The deepest penetration (mm) among the chain's active parts (infinite with an unsound mount).
double Optimizer::deepestPenetration(const Chain& ch) const {
  double d = 0.0;
  for (size_t c = 0; c < device_.components.size(); ++c)
    if (ch.cache.isActive(int(c))) d = std::max(d, ch.cache.componentPenetration(int(c)));
  return d;
}

void Optimizer::chainStep(int k) {
  Chain& ch = *chains_[size_t(k)];
  SearchStats* st = slotStats_.empty() ? nullptr : &slotStats_[size_t(k)];
  const double beta = std::exp(logBeta_[size_t(k)]);
  auto propose = [&] {
    const double J0 = ch.cache.total();
    const bool accepted = proposeAndAccept(ch, beta);
    if (!st) return;
    ++st->proposals;
    if (!accepted) return;
    ++st->proposalsAccepted;
    const double dJ = ch.cache.total() - J0;
    (dJ < 0 ? st->proposalDecrease : st->proposalIncrease) += std::abs(dJ);
  };
  auto bfgs = [&] {
    const double J0 = ch.cache.total();
    bfgsStep(ch);
    if (!st) return;
    ++st->bfgsSteps;
    st->bfgsDecrease += J0 - ch.cache.total();
  };
  switch (opt_.method) {
  case SearchMethod::Interleaved:
    if (takesGradient(k, ch)) gradientStep(ch, st); // by default every chain, every iteration (Algorithm 1)
    propose();
    break;
  case SearchMethod::PtOnly:
    propose();
    break;
  case SearchMethod::PtThenBfgs:
    if (bfgsStarted_)
      bfgs();
    else
      propose();
    break;
  case SearchMethod::BfgsOnly:
    bfgs();
    break;
  }
  ++ch.iterations;
  if (st) ++st->iterations;
  ch.valid = ch.cache.valid(opt_.validTolerance);
}

// Iterations of the next block: the largest power of two not above the stage's iteration count,
// from 1 up to blockIterations. A stage that ends at iteration t has run at most max(2t, t + the
// largest block) iterations in its chains.
int Optimizer::blockLength() const {
  const uint64_t cap = uint64_t(std::max(1, opt_.blockIterations));
  uint64_t m = 1;
  while (m * 2 <= stageIterations_ && m * 2 <= cap) m *= 2;
  return int(std::min(m, cap));
}

// A chain's share of a block: up to `steps` iterations, stopping early when it turns valid (its
// state is then the one the stage change or the checker gets).
void Optimizer::chainBlock(int k, int steps) {
  Chain& ch = *chains_[size_t(k)];
  SearchStats* st = slotStats_.empty() ? nullptr : &slotStats_[size_t(k)];
  const double c0 = st ? threadSeconds() : 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    chainStep(k);
    if (ch.valid) break;
  }
  if (k == 0 && opt_.polishSteps > 0 && usesTempering() && opt_.method != SearchMethod::Interleaved) {
    for (int s = 0; s < opt_.polishSteps && !ch.valid; ++s) {
      const double before = ch.cache.total();
      gradientStep(ch, st);
      ch.valid = ch.cache.valid(opt_.validTolerance);
      if (!(ch.cache.total() < before)) break;
    }
  }
  ch.blockSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (st) st->blockSeconds += threadSeconds() - c0;
}

void Optimizer::swapChains() {
  const int N = int(chains_.size());
  if (N < 2) return;
  int k = master_.below(N - 1);
  Chain &a = *chains_[size_t(k)], &b = *chains_[size_t(k + 1)];
  double ba = std::exp(logBeta_[size_t(k)]), bb = std::exp(logBeta_[size_t(k + 1)]);
  double x = (ba - bb) * (a.cache.total() - b.cache.total());
  bool accept = x >= 0 || master_.uniform() < std::exp(x);
  swapTried_[size_t(k)]++;
  windowTried_[size_t(k)]++;
  if (!accept) return;
  swapAccepted_[size_t(k)]++;
  windowAccepted_[size_t(k)]++;
  std::swap(a.state, b.state);
  std::swap(a.cache, b.cache);
  std::swap(a.valid, b.valid);
  std::swap(a.jam, b.jam);
  std::swap(a.scratch, b.scratch); // a work buffer: goes with the replica's data
  std::swap(a.replica, b.replica);
}

// Appendix E: widen the temperature gap of pairs that swap too often, narrow it where they
// rarely swap, keeping the coldest chain at beta = 1.
void Optimizer::adaptTemperatures() {
  const size_t N = chains_.size();
  if (N < 2) return;
  std::vector<double> gaps(N - 1);
  for (size_t k = 0; k + 1 < N; ++k) {
    gaps[k] = logBeta_[k] - logBeta_[k + 1];
    if (windowTried_[k] == 0) continue;
    double rate = double(windowAccepted_[k]) / windowTried_[k];
    gaps[k] = std::clamp(gaps[k] * std::exp(0.8 * (rate - opt_.targetSwapRate)), 1e-3, 8.0);
    windowTried_[k] = windowAccepted_[k] = 0;
  }
  for (size_t k = 0; k + 1 < N; ++k) logBeta_[k + 1] = logBeta_[k] - gaps[k];
}

int Optimizer::bestChain() const {
  int best = 0;
  for (size_t k = 1; k < chains_.size(); ++k) {
    const Chain &c = *chains_[k], &b = *chains_[size_t(best)];
    if ((c.valid && !b.valid) || (c.valid == b.valid && c.cache.total() < b.cache.total())) best = int(k);
  }
  return best;
}

// The search often finds a collision-free layout long before it finds an order and paths that
// assemble it; for a fixed layout the planner decides that directly. A plan costs as much as many
// blocks: it runs beside them, on a thread of its own when the runner has a spare one (in one
// block it left the other thread idle for most of the plan).
void Optimizer::launchPlan(int chain, TaskRunner& runner) {
  PlanOptions po;
  po.mount = opt_.cost.mount;
  po.world.path = opt_.cost.path;
  po.world.tolerance = opt_.validTolerance;
  po.fineSearch = false;   // the grid costs thousands of sweeps: not worth it per move
  po.explainStuck = false; // a failed move is dropped unexplained
  auto plan = std::make_shared<PendingPlan>();
  plan->chain = chain;
  plan->state = chains_[size_t(chain)]->state;
  const Device& device = device_;
  const bool timed = opt_.timings;
  planTask_ = runner.runAside([plan, &device, po, timed] {
    const double t0 = timed ? threadCpuSeconds() : 0.0;
    plan->found = planState(device, plan->state, po);
    if (timed) {
      plan->cpu = threadCpuSeconds() - t0;
      plan->thread = std::this_thread::get_id();
    }
  });
  pendingPlan_ = std::move(plan);
}

void Optimizer::applyPlan() {
  if (!planTask_) return;
  planTask_->wait();
  planTask_.reset();
  const PendingPlan& p = *pendingPlan_;
  timings_.planCpu += p.cpu;
  if (p.thread == std::this_thread::get_id()) timings_.serialCpu -= p.cpu; // ran inline: not serial work
  ++progress_.planMoves;
  if (p.found) {
    ++progress_.planMovesFound;
    Chain& ch = *chains_[size_t(p.chain)];
    ch.state = p.state;
    ch.cache.reset(model_, ch.state, active_);
    ch.valid = ch.cache.valid(opt_.validTolerance);
    ch.bfgsVars.clear();
  }
  pendingPlan_.reset();
}

void Optimizer::dropPlan() {
  if (planTask_) planTask_->drop();
  if (planTask_ && pendingPlan_) {
    timings_.planCpu += pendingPlan_->cpu;
    if (pendingPlan_->thread == std::this_thread::get_id()) timings_.serialCpu -= pendingPlan_->cpu;
  }
  planTask_.reset();
  pendingPlan_.reset();
}

// Home threads of the replicas (ThreadSchedule::Homes): replica r starts on thread
// r mod threads; when the chains' last blocks say one thread would carry clearly more than another,
// the replica that evens them best moves for good. A replica's data (its state, cost cache and the
// memory they allocate) then stays in one core's cache from block to block, also across replica
// swaps, which hand the replicas to other temperatures. Timing only.
void Optimizer::settleHomes(int threads, bool rebalance) {
  threads = std::max(1, threads);
  const size_t N = chains_.size();
  bool fresh = replicaHome_.size() != N;
  for (int h : replicaHome_) fresh |= h >= threads;
  if (fresh) {
    replicaHome_.resize(N);
    for (size_t r = 0; r < N; ++r) replicaHome_[r] = int(r) % threads;
  }
  if (!rebalance || threads < 2) return;
  std::vector<double> load(size_t(threads), 0.0);
  double total = 0.0;
  for (const auto& ch : chains_) {
    load[size_t(replicaHome_[size_t(ch->replica)])] += ch->blockSeconds;
    total += ch->blockSeconds;
  }
  const double slack = 0.05 * total / threads; // smaller gains are not worth a move
  for (size_t moves = 0; moves < N; ++moves) {
    const int heavy = int(std::max_element(load.begin(), load.end()) - load.begin());
    const int light = int(std::min_element(load.begin(), load.end()) - load.begin());
    const double gap = load[size_t(heavy)] - load[size_t(light)];
    const Chain* pick = nullptr;
    double bestMax = load[size_t(heavy)] - slack;
    for (const auto& ch : chains_) {
      if (replicaHome_[size_t(ch->replica)] != heavy || !(ch->blockSeconds < gap)) continue;
      const double m =
          std::max(load[size_t(heavy)] - ch->blockSeconds, load[size_t(light)] + ch->blockSeconds);
      if (m < bestMax) {
        bestMax = m;
        pick = ch.get();
      }
    }
    if (!pick) break;
    replicaHome_[size_t(pick->replica)] = light;
    load[size_t(heavy)] -= pick->blockSeconds;
    load[size_t(light)] += pick->blockSeconds;
  }
}

// ThreadSchedule::Adaptive: homes pay where a replica's data is large (many active parts), the
// shared queue's balance where it is small. Timing only.
bool Optimizer::homedStage() const {
  switch (opt_.schedule) {
  case ThreadSchedule::Homes:
    return true;
  case ThreadSchedule::Shared:
    return false;
  case ThreadSchedule::Adaptive:
    break;
  }
  const int parts = int(std::count(active_.begin(), active_.end(), uint8_t(1)));
  return parts >= opt_.homesFromParts;
}

void Optimizer::runBatch(TaskRunner& runner, int count, const std::function<void(int)>& task, double& cpu,
                         bool homed, int steps) {
  MW_ASSERT(home_.size() >= size_t(count), "runBatch: a home thread for every task");
  if (!opt_.timings) {
    if (homed)
      runner.parallelFor(count, task, home_);
    else
      runner.parallelFor(count, task);
    return;
  }
  const auto caller = std::this_thread::get_id();
  std::vector<double> taskCpu(size_t(std::max(0, count)), 0.0);
  std::vector<std::thread::id> ranOn(taskCpu.size());
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuSeconds();
  const auto timed = [&](int i) {
    const double t0 = threadCpuSeconds();
    task(i);
    taskCpu[size_t(i)] = threadCpuSeconds() - t0;
    ranOn[size_t(i)] = std::this_thread::get_id();
  };
  if (homed)
    runner.parallelFor(count, timed, home_);
  else
    runner.parallelFor(count, timed);
  timings_.callerBatchCpu += threadCpuSeconds() - c0;
  timings_.batchWall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  ++timings_.batches;
  timings_.homedBatches += homed ? 1 : 0;
  if (timedThreads_.empty()) timedThreads_.push_back(caller);
  std::vector<int> thread(taskCpu.size(), 0);
  for (size_t i = 0; i < taskCpu.size(); ++i) {
    const auto at = std::find(timedThreads_.begin(), timedThreads_.end(), ranOn[i]);
    thread[i] = int(at - timedThreads_.begin());
    if (at == timedThreads_.end()) timedThreads_.push_back(ranOn[i]);
  }
  const int threads = std::max(1, runner.threads());
  std::vector<double> perThread(std::max(size_t(threads), timedThreads_.size()), 0.0);
  double sum = 0.0, longest = 0.0;
  for (size_t i = 0; i < taskCpu.size(); ++i) {
    cpu += taskCpu[i];
    if (thread[i] == 0) timings_.callerTaskCpu += taskCpu[i];
    timings_.tasks++;
    if (homed && runner.threads() == 2 && (thread[i] == 0) != (home_[i] == 0)) timings_.awayTasks++;
    perThread[size_t(thread[i])] += taskCpu[i];
    sum += taskCpu[i];
    longest = std::max(longest, taskCpu[i]);
  }
  if (steps <= 0) return; // the set-up's balance is not counted
  const double makespan = *std::max_element(perThread.begin(), perThread.end());
  const double ideal = std::max(sum / threads, longest);
  timings_.makespanCpu += makespan;
  timings_.idealCpu += ideal;
  if (steps < opt_.blockIterations) {
    timings_.shortMakespanCpu += makespan;
    timings_.shortIdealCpu += ideal;
    timings_.shortBlockCpu += sum;
    ++timings_.shortBatches;
  }
  if (opt_.timingsTrace) {
    OptimizerTimings::Batch b;
    b.steps = steps;
    b.parts = int(std::count(active_.begin(), active_.end(), uint8_t(1)));
    b.homed = homed;
    for (size_t i = 0; i < taskCpu.size(); ++i) {
      b.cpu.push_back(float(taskCpu[i]));
      b.thread.push_back(int8_t(thread[i]));
      b.home.push_back(int8_t(home_[i]));
      b.slot.push_back(int8_t(schedule_[i]));
      b.replica.push_back(int8_t(chains_[size_t(schedule_[i])]->replica));
    }
    timings_.trace.push_back(std::move(b));
  }
}

bool Optimizer::iterate(TaskRunner& runner) {
  if (converged_) return true;
  if (chains_.empty()) return false;
  SerialTimer serial(opt_.timings, timings_);
  ++timings_.blocks;
  if (opt_.method == SearchMethod::PtThenBfgs && !bfgsStarted_ && elapsed_ >= opt_.ptShare * timeBudget_) {
    bfgsStarted_ = true;
    for (auto& ch : chains_) ch->bfgsVars.clear();
    bfgsStartCost_ = kInf;
    for (const auto& ch : chains_) bfgsStartCost_ = std::min(bfgsStartCost_, ch->cache.total());
  }
  if (windowTried_.size() != swapTried_.size()) {
    windowTried_.assign(swapTried_.size(), 0);
    windowAccepted_.assign(swapTried_.size(), 0);
  }
  const int steps = blockLength();
  // Longest block first, so that the threads finish together (chains differ in cost: hot chains
  // carry more overlaps). Only the timing depends on this order, never the result.
  std::stable_sort(schedule_.begin(), schedule_.end(), [this](int a, int b) {
    return chains_[size_t(a)]->blockSeconds > chains_[size_t(b)]->blockSeconds;
  });
  settleHomes(runner.threads(), true);
  for (size_t i = 0; i < schedule_.size(); ++i)
    home_[i] = replicaHome_[size_t(chains_[size_t(schedule_[i])]->replica)];
  runBatch(
      runner, int(chains_.size()), [this, steps](int i) { chainBlock(schedule_[size_t(i)], steps); },
      timings_.blockCpu, homedStage(), steps);
  if (opt_.collectStats) sampleDiversity();
  const uint64_t before = progress_.iterations;
  progress_.iterations += uint64_t(steps);
  stageIterations_ += uint64_t(steps);
  // Whether a multiple of `interval` was passed in this block.
  auto due = [&](int interval) {
    const uint64_t n = uint64_t(std::max(1, interval));
    return progress_.iterations / n != before / n;
  };
  if (usesTempering()) {
    for (int s = 0; s < steps; ++s) swapChains(); // as many attempts as in lock step
    if (due(opt_.adaptInterval)) adaptTemperatures();
  }

  const bool lastStage = stageIndex_ >= stageOrder_.size();
  if (lastStage && opt_.planInterval > 0 && due(opt_.planInterval)) {
    applyPlan(); // the one launched at the previous plan point
    const int b = bestChain();
    if (!chains_[size_t(b)]->valid) launchPlan(b, runner);
  }

  uint64_t evals = 0;
  double best = kInf;
  for (const auto& ch : chains_) {
    evals += ch->cache.evaluations();
    best = std::min(best, ch->cache.total());
  }
  progress_.evaluations = evaluationsBefore_ + evals;
  progress_.bestCost = best;
  if (best < stageBest_ * (1 - 0.01) - 1e-9) {
    stageBest_ = best;
    stageImproved_ = stageIterations_;
  }

  int v = -1;
  for (size_t k = 0; k < chains_.size(); ++k) {
    if (!chains_[k]->valid) continue;
    if (!lastStage) {
      v = int(k);
      break;
    }
    // The cost model's verdict is confirmed by the checker before we call the design valid.
    const double check0 = opt_.timings ? threadCpuSeconds() : 0.0;
    Design d = realizeDesign(device_, chains_[k]->state, opt_.cost.mount, opt_.cost.path);
    const bool checked = checkDesign(device_, d).valid();
    if (opt_.timings) timings_.checkCpu += threadCpuSeconds() - check0;
    if (checked) {
      dropPlan();
      converged_ = true;
      progress_.converged = true;
      std::swap(chains_[0], chains_[k]); // bestState() reads the valid chain
      return true;
    }
    chains_[k]->valid = false;
  }
  if (v < 0) {
    // With back-offs a stage stalls when its best J has not improved by 1% for the budget's
    // iterations (a stage that is still making way goes on); full restarts alone count from its start.
    const uint64_t since = opt_.backtrackStages > 0 ? stageIterations_ - stageImproved_ : stageIterations_;
    if (restartBudget_ > 0 && since >= restartBudget_) stalled(runner);
    return false;
  }
  stageBase_ = chains_[size_t(v)]->state;
  ++stageIndex_;
  active_[size_t(stageOrder_[stageIndex_ - 1])] = 1;
  ++progress_.stage;
  history_.push_back(StageRecord{stageIndex_, progress_.stage, stageBase_, active_});
  startStage(stageBase_, runner);
  return false;
}

DesignState Optimizer::bestState() const {
  if (chains_.empty()) return stageBase_;
  const Chain& b = *chains_[converged_ ? 0 : size_t(bestChain())];
  DesignState s = b.state;
  // Parts of later stages: their best sampled placement in the design so far.
  std::vector<uint8_t> active = active_;
  Rng rng(opt_.seed, 0xC0FFEE);
  PlacedComponent scratch;
  for (int c : stageOrder_) {
    if (active[size_t(c)]) continue;
    CostCache cache;
    cache.reset(model_, s, active);
    const Component& comp = device_.components[size_t(c)];
    ComponentState best = s.components[size_t(c)];
    double bestCost = kInf;
    for (int k = 0; k < std::max(1, opt_.initSamples); ++k) {
      ComponentState cs = s.components[size_t(c)];
      const auto& rots = comp.rotationChoices();
      cs.rotation = rots[size_t(rng.below(int(rots.size())))];
      cs.mountChoice.clear();
      approachAngles(sampleApproach(rng), cs.alpha, cs.beta);
      samplePosition(cs, c, rng, cs.position);
      if (comp.hasAccess() && rng.chance(0.5)) proposeAccessPose(device_, c, cs, rng, innerBox_);
      applyLocks(device_, c, cs);
      double cost = cache.trialComponentCost(c, cs, scratch);
      if (cost < bestCost) {
        bestCost = cost;
        best = cs;
      }
    }
    s.components[size_t(c)] = best;
    active[size_t(c)] = 1;
    s.order.erase(std::remove(s.order.begin(), s.order.end(), c), s.order.end());
    s.order.push_back(c);
  }
  return s;
}

std::vector<int> Optimizer::costliestComponents(size_t count) const {
  std::vector<int> r;
  if (chains_.empty()) return r;
  const Chain& b = *chains_[size_t(bestChain())];
  std::vector<std::pair<double, int>> costs;
  for (size_t c = 0; c < device_.components.size(); ++c)
    if (active_[c]) {
      double v = b.cache.componentCost(int(c));
      if (v > 0) costs.emplace_back(-v, int(c));
    }
  std::sort(costs.begin(), costs.end());
  for (size_t i = 0; i < costs.size() && i < count; ++i) r.push_back(costs[i].second);
  return r;
}

void Optimizer::restartFrom(const DesignState& edited, bool keepRestarts) {
  if (!keepRestarts) restartBudget_ = 0;
  for (auto& ch : chains_) {
    ch->state = edited;
    for (size_t c = 0; c < device_.components.size(); ++c)
      applyLocks(device_, int(c), ch->state.components[c]);
    ch->cache.reset(model_, ch->state, active_);
    ch->valid = ch->cache.valid(opt_.validTolerance);
    ch->bfgsVars.clear();
  }
  converged_ = false;
  progress_.converged = false;
  dropPlan();           // planned from the state before the edit
  stageIterations_ = 0; // short blocks again: the edited state may be valid already
  stageImproved_ = 0;
}

} // namespace mw
