// After feasibility: moves a valid design's centre of mass toward the device's balance goal while
// the design stays valid (the seed paper's future work; issue 13).
//
// A local search over valid states only. It minimises F = weight * d^2 + J, where d is the goal's
// weighted distance (core/model/balance_goal.h) and J the optimizer's cost (core/cost/cost_model.h:
// zero with every clearance kept, rising inside the margin band), so clearance is given up only
// where it buys balance. Moves: a translation of one part (toward the goal, or along one random
// axis), a rotation from the part's allowed set about its centroid, an exchange of two parts'
// centroids, each followed, when the cost model rejects it, by a new assembly plan (planState:
// order and straight paths). A move is accepted only when CostCache says the whole design is valid
// and F drops; every new best is confirmed by checkDesign before it can be returned. The result
// never has a larger d than the start (it is the start when nothing better was confirmed).
//
// It uses only the public APIs of the cost model, the planner and the checker, so it does not
// depend on the optimizer's internals. Deterministic for a seed and maxProposals: the clock only
// stops it early (timeBudget), as in the optimizer.
#pragma once

#include "core/analysis/center_of_mass.h"
#include "core/base/result.h"
#include "core/check/checker.h"
#include "core/cost/cost_model.h"
#include "core/model/balance_goal.h"
#include "core/optim/cancel_token.h"
#include "core/optim/optimizer.h"

#include <cstdint>
#include <functional>

namespace mw {

struct BalanceRefinerOptions {
  // First, re-solves: a free part (heaviest first) pinned farther along the goal's pull, the
  // optimizer placing the others (bisection along that line, two passes).
  int maxResolves = 16;         // optimizer runs in all
  int resolveSteps = 5;         // line-search probes per part and pass
  int resolveIterations = 2000; // optimizer iterations per run (clumsy converges in ~700)
  OptimizerOptions optimizer;   // for those runs (its seed, cost and tolerance are set from these)
  // Then local moves.
  int maxProposals = 1500;        // moves tried: the budget the result depends on
  double timeBudget = 30.0;       // seconds of work (pauses excluded): a safety stop; 0 = none
  double initialStep = 8.0;       // mm: each part's first translation step
  double minStep = 0.1;           // mm: steps shrink (x0.6) on a rejected move, down to this
  double maxStep = 40.0;          // mm: and grow (x1.5) on an accepted one, up to this
  double directedShare = 0.6;     // share of translations that head for the goal (the rest: one axis)
  double relocateShare = 0.25;    // share of moves that are large: an exchange of two free parts'
                                  // centroids, a rotation, a jump toward the goal; then a repair
  double repairStep = 4.0;        // mm: first step of the repair's pattern search
  int repairRounds = 12;          // rounds of the repair (each: six axis steps per part in conflict)
  double replanProbability = 0.1; // a rejected small move gets a new assembly plan this often
                                  // (a failed large move always does): a plan costs ~1 ms
  double validTolerance = 0.02;   // mm of penetration the cost model may show (OptimizerOptions')
  uint64_t seed = 1;
  CostOptions cost; // the same mounts and paths as the optimizer that found the start
  MassOptions mass;
  CheckOptions check;
};

struct BalanceResult {
  DesignState state; // valid (confirmed by checkDesign); the start when nothing better was found
  Vec3 startCenter = Vec3::Zero(), center = Vec3::Zero(); // centre of mass, world mm
  double startDistance = 0.0, distance = 0.0;             // the goal's weighted distance, mm
  double startObjective = 0.0, objective = 0.0;           // weight * d^2 + J
  double mass = 0.0;                                      // g (MassOptions' model)
  int proposals = 0, accepted = 0, improvements = 0;
  int plans = 0, plansFound = 0;           // assembly plans tried / found
  int resolves = 0, resolvesConverged = 0; // optimizer runs with a part pinned / that converged
  int checkerRejected = 0;                 // cost-model-valid bests the checker refused (then discarded)
  double seconds = 0.0;
  bool cancelled = false, timeLimited = false;
};

// Called on the refining thread after each confirmed improvement (the DesignJob publishes it).
using BalanceCallback = std::function<void(const BalanceResult& soFar)>;

// Fails (BadInput) when `start` is not a complete valid design: not every component in the order,
// or rejected by the cost model at opt.validTolerance or by checkDesign.
Result<BalanceResult> refineBalance(const Device& device, const DesignState& start, const BalanceGoal& goal,
                                    const BalanceRefinerOptions& opt = {}, CancelToken* token = nullptr,
                                    const BalanceCallback& onImprove = {});

} // namespace mw
