// Automatic design (seed paper, Algorithm 1 and Appendices C-E): parallel tempering over the
// layout, the assembly order and paths, interleaved with a gradient step per chain, made
// incremental (largest part first).
//
// The Optimizer is a state machine stepped by its owner (a worker thread, the CLI, a test):
// begin() sets up the stages, iterate() runs one PT iteration of every chain. It never touches
// the UI; see design_job.h for the thread that runs it.
#pragma once

#include "core/base/rng.h"
#include "core/cost/cost_model.h"
#include "core/optim/task_runner.h"

#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace mw {

// The ablations of the seed paper's Table 2.
enum class SearchMethod {
  Interleaved, // PT with one gradient step per chain per iteration (ours)
  PtOnly,      // PT, no gradient
  PtThenBfgs,  // PT for a share of the time, then BFGS from the best chain
  BfgsOnly,    // N random starts, heuristic order, BFGS (restarted when stuck)
};
const char* searchMethodName(SearchMethod m);
bool parseSearchMethod(const std::string& s, SearchMethod& out);

// Which temperature slots take the interleaved method's gradient step (an ablation).
enum class GradientChains {
  All,     // every chain (seed paper, Algorithm 1)
  Coldest, // slot 0 (beta = 1) only
  Hot,     // the hotter half (slots N/2 .. N-1) only
};

// Which thread runs which chain in a batch of blocks (OptimizerOptions::schedule).
enum class ThreadSchedule {
  // Each replica (a chain's state and cost cache, which a replica swap hands to the neighbouring
  // temperature) has a home thread and runs there unless the other thread is idle, so that its
  // data stays in one core's cache (session 16).
  Homes,
  // Any free thread takes the next chain, longest last block first (session 15; `--no-affinity`).
  Shared,
  // Homes for stages of at least homesFromParts active parts, the shared queue below.
  Adaptive,
};

struct OptimizerOptions {
  // PT only by default: measured faster on every benchmark device and on the tight generated
  // scenes than interleaved, with the numeric gradient and again with the analytic one
  // (docs/benchmarks.md, issue 13); --method interleaved gives the seed paper's Algorithm 1.
  SearchMethod method = SearchMethod::PtOnly;
  bool incremental = true;            // add components largest first (Algorithm 1)
  int chains = 10;                    // N (Appendix D)
  double betaMin = 0.001;             // beta_N, the hottest chain (Appendix D)
  double targetAcceptance = 0.23;     // sigma_x of each chain is tuned toward this (Appendix C)
  double targetSwapRate = 0.23;       // temperatures are tuned toward this (Appendix E)
  int adaptInterval = 25;             // iterations between temperature updates
  int initSamples = 50;               // placements sampled for the cold chains at each stage
  double orderSwapProbability = 0.15; // an order move swaps two parts with this probability,
                                      // otherwise it applies the heuristic order
  double pathConeDegrees = 20;        // approach directions are drawn within this cone around a lid normal
  double accessMoveProbability = 0.1; // on devices with access ports: share of proposals that turn a
                                      // part so that a port faces a wall or a lid (access_moves.h)
  // A position move on a part in conflict (penetrating) is, with this probability, a jump to the
  // cheapest of relocateSamples random poses instead of a Gaussian step (the frontier scenes of
  // issue 13: at high fill the free room is rarely within a step). 0 turns it off.
  double relocateProbability = 0.1;
  int relocateSamples = 16;
  double ptShare = 0.8; // PtThenBfgs: share of the time spent in PT
  // Interleaved and BFGS steps: the analytic gradient of J (cost_gradient.h); false gives the
  // central differences it replaced (2 evaluations of a component's terms per variable), kept as
  // the baseline of docs/benchmarks.md (`design --numeric-gradient`).
  bool analyticGradient = true;
  // With analyticGradient: the own-mount terms and the exit distance by central differences, as in
  // session 12 (GradientOptions::ownMountDifferences, exitDifferences): the benchmarks' baseline.
  bool gradientMountDifferences = false;
  // Penetration (mm) up to which a chain counts as collision-free. The spec tolerates 0.05 mm;
  // staying well below it leaves room for the checker's exact confirmation, and not demanding ~0
  // matters: gradient steps approach contact asymptotically from inside.
  double validTolerance = 0.02;
  // The planner as a move (issue 6): every planInterval iterations of the final stage, the best
  // chain's layout gets an order and straight paths from assembly by disassembly (planState), kept
  // only when the planner finds a full plan. Cheap next to the iterations it replaces: a plan
  // takes about a millisecond (docs/benchmarks.md). 0 turns it off.
  int planInterval = 200;
  // Each chain runs a block of iterations on its own between the points where the chains meet
  // (swaps, temperature updates, plan moves, stage changes), so that threads do not synchronise
  // every cheap iteration. A stage's blocks grow 1, 1, 2, 4, ... up to this many iterations: a
  // stage solved in its first iterations is not held up. A chain stops its block when it turns
  // valid. The schedule depends on the iteration count only, never on the thread count, so the
  // design does not depend on the threads. 1 gives the lock-step iteration of Algorithm 1.
  int blockIterations = 16;
  // How a batch's chains are dealt to the threads (ThreadSchedule). Timing only: the design is the
  // same with every schedule and thread count.
  ThreadSchedule schedule = ThreadSchedule::Adaptive;
  // Adaptive: a stage with at least this many active parts runs its chains on their replicas' home
  // threads, a smaller one on the shared queue. On the quiet machine (docs/benchmarks.md, session 16)
  // the homes paid at 24-40 parts and cost at 16, whose replicas are small enough to move between
  // the cores' caches cheaply while the balance of their short blocks matters more.
  int homesFromParts = 20;
  // Restarts against heavy-tailed run times: a stage still not valid after this many iterations
  // sends the search back to its first stage, with fresh random streams, from the same start; each
  // restart doubles the budget, so the search stays complete. Counted in iterations, never seconds,
  // so the design depends on neither the machine nor the thread count. An edit made while paused
  // (restartFrom) turns them off: the user's layout is kept. 0: never restart.
  uint64_t restartIterations = 40000;
  // A stalled stage (its best J not 1% lower for restartIterations iterations) first backs off this
  // many stages (to the valid partial design found there) with fresh streams, twice as many at each
  // further stall, and restarts fully (budget doubled) once that would reach the first stage: late
  // stages of large scenes are not redone from scratch. 0: every stall is a full restart, counted
  // from the stage's start.
  int backtrackStages = 2;
  // Squeaky wheel (issue 13's frontier): a back-off also moves the part that carries the most cost
  // in the best chain, among the parts it takes out, to the front of them, so that it is placed
  // first into the emptier design; parts that stall come in earlier at every further stall. Counted
  // in stalls, so the design still depends on neither the machine nor the thread count. A full
  // restart keeps the order so learned. false: the largest-first order throughout.
  bool promoteStalled = true;
  // The coldest chain ends each block with up to this many gradient steps (descent only) when it
  // is not valid: jammed layouts keep shallow overlaps that single-part Gaussian moves rarely clear
  // together. 0: off (PT only, as measured before).
  int polishSteps = 0;
  // Benchmarks only: measure where the time goes (OptimizerTimings; a few clock reads per block).
  // Never changes the search.
  bool timings = false;
  bool timingsTrace = false; // with timings: also OptimizerTimings::trace, one record per batch of blocks
  // Interleaved only: ablations of its gradient step (docs/benchmarks.md, session 16); the defaults
  // are Algorithm 1 as published.
  GradientChains gradientChains = GradientChains::All; // which chains take the step
  int gradientInterval = 1;                            // a chain's step every this many of its own iterations
  double gradientFixedStep = 0.0;         // > 0: one step along -dJ that moves the largest variable this
                                          // far (mm; angles scaled at 100 mm per radian), kept whatever J
                                          // does; 0: the backtracking line search (descent only)
  double gradientBelowPenetration = kInf; // the step only while the chain's deepest penetration (mm)
                                          // is below this (a polish of near-misses); inf: always
  // Fills searchStats(): counters and thread-CPU clocks of where the chains' work goes. It reads
  // no random numbers and no decision reads it, so the design is the same with it on or off.
  bool collectStats = false;
  uint64_t seed = 1;
  CostOptions cost;
};

struct OptimizerProgress {
  int stage = 0; // 1-based stage; stages = number of incremental stages
  int stages = 0;
  uint64_t iterations = 0;
  double bestCost = 0.0;    // lowest J among the chains at this stage
  uint64_t evaluations = 0; // cost-term evaluations so far (self and pair terms)
  bool converged = false;   // the final stage reached a valid design
  int planMoves = 0;        // planner moves tried, and those that found a plan
  int planMovesFound = 0;
  int restarts = 0;      // full restarts (OptimizerOptions::restartIterations)
  int backtracks = 0;    // stalls that backed off a few stages (OptimizerOptions::backtrackStages)
  int promotions = 0;    // back-offs that moved a part earlier (OptimizerOptions::promoteStalled)
  int lastPromoted = -1; // the component the last promotion moved
};

// Where a search's time went, in seconds (OptimizerOptions::timings; `design --timings`). "CPU" is
// the thread CPU time of the thread that did the work, so it does not grow with other processes'
// load the way wall time does.
struct OptimizerTimings {
  double blockCpu = 0.0;  // the chains' blocks (chainBlock), summed over the chains
  double setupCpu = 0.0;  // chain set-up at stage starts (setUpChain), summed over the chains
  double serialCpu = 0.0; // the caller's work outside the batches: swaps, adaptation, stage changes, checks
  double checkCpu = 0.0;  // of which realize + checkDesign of chains the cost model calls valid
  double batchWall = 0.0; // wall time inside the batches (parallelFor of blocks and set-ups)
  double callerBatchCpu = 0.0; // the caller's CPU inside the batches (its tasks and its wait at the end)
  double callerTaskCpu = 0.0;  // of which the tasks it ran itself
  double planCpu = 0.0;        // the plan moves (on whichever thread ran them)
  uint64_t blocks = 0;         // iterate() calls
  uint64_t batches = 0;        // parallelFor calls
  uint64_t tasks = 0;          // tasks in them
  uint64_t awayTasks = 0;      // of which run by a thread not their home (homed batches, 2 threads only)
  uint64_t homedBatches = 0;   // batches run on the replicas' home threads (ThreadSchedule)
  TaskRunner::Sleeps sleeps;   // the pool's threads that slept instead of polling (DesignJob fills it)
  // Balance from the threads' CPU, so that it holds on a loaded machine: per batch, the CPU of the
  // busiest thread's tasks (its makespan had both threads run undisturbed) against the ideal,
  // max(the tasks' CPU / threads, the longest task), summed over the batches; blocks only.
  double makespanCpu = 0.0;
  double idealCpu = 0.0;
  double shortMakespanCpu = 0.0; // of which the blocks below blockIterations (a stage's first ones)
  double shortIdealCpu = 0.0;
  uint64_t shortBatches = 0;
  double shortBlockCpu = 0.0;
  // Per batch of blocks (design --timings-trace): block length, active parts, homed, and per task
  // its CPU (s), the thread that ran it (0 the caller), its home thread, chain slot and replica.
  struct Batch {
    int steps = 0;
    int parts = 0;
    bool homed = false;
    std::vector<float> cpu;
    std::vector<int8_t> thread, home, slot, replica;
  };
  std::vector<Batch> trace; // OptimizerOptions::timingsTrace
};

// What the chains' work goes into and what it buys, per temperature slot (OptimizerOptions::
// collectStats; docs/benchmarks.md, session 16). Summed over restarts. CPU seconds are the
// chains' thread clocks; a block's time less its gradient steps' is its MH proposals'.
struct SearchStats {
  double blockSeconds = 0.0;        // the chains' blocks (proposals, gradient and polish steps)
  double gradientStepSeconds = 0.0; // gradient steps: the gradient and the line search
  double gradientSeconds = 0.0;     // the gradients alone
  uint64_t iterations = 0;          // chain iterations (chainStep calls)
  uint64_t proposals = 0;           // MH proposals (some return before an evaluation)
  uint64_t proposalsAccepted = 0;
  double proposalDecrease = 0.0; // sum of J falls of accepted proposals
  double proposalIncrease = 0.0; // sum of J rises of accepted (uphill) proposals
  uint64_t gradientSteps = 0;    // gradient steps that computed a gradient
  uint64_t gradientAccepted = 0; // ... that moved the chain (line search found descent)
  uint64_t lineSearchTries = 0;  // cache updates of the line searches
  double gradientDecrease = 0.0; // sum of J falls of the moved steps (a fixed step may rise)
  double acceptedMove = 0.0;     // sum over moved steps of the largest variable's move (mm)
  uint64_t gradientFlat = 0;     // not valid, J > 0, but no part in conflict or a zero gradient
  // Jams: consecutive gradient steps of one chain's state (it follows swaps) that make no
  // progress (rejected or flat) while it is not valid.
  uint64_t jamSteps = 0;
  uint64_t jamEpisodes = 0; // runs of such steps (ended or still running)
  uint64_t longestJam = 0;
  double jamCost = 0.0;   // sum of J over the jammed steps (mean J in a jam = jamCost / jamSteps)
  uint64_t bfgsSteps = 0; // PtThenBfgs / BfgsOnly
  double bfgsDecrease = 0.0;
};

// SearchStats with the chains' temperatures and swap rates and their diversity, for benchmarks.
struct SearchReport {
  SearchStats total;
  std::vector<SearchStats> slots; // per temperature slot, coldest first
  std::vector<double> betas, swapRates;
  double chainDistance = 0.0;  // Optimizer::meanChainDistance
  double distinctOrders = 0.0; // Optimizer::meanDistinctOrders
  double bfgsStartCost = -1.0; // Optimizer::bfgsStartCost
};

class Optimizer {
public:
  Optimizer(const Device& device, const OptimizerOptions& opt);
  ~Optimizer();
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;

  // Starts from `start` (locks applied; positions of locked parts kept). With incremental
  // design the locked parts form stage 0's partial design and the free parts come in by size.
  // The chains are set up on `runner` when given (the result does not depend on it).
  void begin(const DesignState& start, TaskRunner* runner = nullptr);
  // One block (see OptimizerOptions::blockIterations): every chain runs the block's iterations (in
  // parallel on `runner`), then as many swap attempts, the temperature update when due, and the
  // stage change or convergence check. Returns true when the design has converged (a valid full
  // design was found).
  bool iterate(TaskRunner& runner);
  // Seconds of wall time this optimizer may still use; PtThenBfgs plans its BFGS phase from it.
  void setTimeBudget(double seconds) { timeBudget_ = seconds; }
  void setElapsed(double seconds) { elapsed_ = seconds; }

  bool converged() const { return converged_; }
  const OptimizerProgress& progress() const { return progress_; }

  // The best full design so far: the best chain's state, with parts of later stages placed at
  // their best sampled positions. Valid only when converged().
  DesignState bestState() const;
  // The active components at the current stage.
  const std::vector<uint8_t>& active() const { return active_; }
  // Components carrying the most cost in the best chain (for the stall notice), most first.
  std::vector<int> costliestComponents(size_t count) const;

  // After the user edited the design while paused: every chain restarts from `edited` at the
  // current stage (the temperatures and step sizes are kept). `keepRestarts` false (an edit by the
  // user) also turns off the restarts of OptimizerOptions::restartIterations; the final stage's own
  // local moves (DesignJob's maker-ready step) keep them.
  void restartFrom(const DesignState& edited, bool keepRestarts = false);
  int restarts() const { return progress_.restarts; }

  // Statistics for tests and benchmarks.
  const OptimizerTimings& timings() const { return timings_; }
  std::vector<double> betas() const;
  std::vector<double> acceptanceRates() const;
  std::vector<double> swapRates() const;
  // OptimizerOptions::collectStats: per temperature slot, coldest first; their sum.
  const std::vector<SearchStats>& slotStats() const { return slotStats_; }
  SearchStats searchStats() const;
  // Chain diversity, sampled at every block end with collectStats: the mean over samples of the
  // mean distance (mm) of a part's position between two chains, and of the number of distinct
  // assembly orders among the chains; and the best J when the BFGS phase began (-1: never).
  double meanChainDistance() const { return diversitySamples_ ? distanceSum_ / diversitySamples_ : 0.0; }
  double meanDistinctOrders() const { return diversitySamples_ ? ordersSum_ / diversitySamples_ : 0.0; }
  double bfgsStartCost() const { return bfgsStartCost_; }
  SearchReport searchReport() const;

private:
  struct Chain;
  void startStage(const DesignState& base, TaskRunner& runner);
  void setUpChain(int k, const DesignState& base, int added);
  int blockLength() const;
  void chainBlock(int k, int steps);
  void chainStep(int k);
  void gradientStep(Chain& ch, SearchStats* st);
  bool takesGradient(int k, const Chain& ch) const;
  double deepestPenetration(const Chain& ch) const;
  void sampleDiversity();
  bool proposeAndAccept(Chain& ch, double beta);
  void relocate(Chain& ch, int c, std::vector<std::pair<int, ComponentState>>& old,
                std::vector<int>& changed);
  void swapChains();
  void adaptTemperatures();
  void randomizeActive(Chain& ch);
  void placeNewComponent(Chain& ch, int c);
  ComponentState bestSampledPose(Chain& ch, int c, const CostCache& cache, int samples);
  void bfgsStep(Chain& ch);
  bool samplePosition(const ComponentState& cs, int c, Rng& rng, Vec3& out) const;
  Vec3 sampleApproach(Rng& rng) const;
  int bestChain() const;
  void launchPlan(int chain, TaskRunner& runner);
  void applyPlan(); // waits for the plan in flight; a found plan becomes its chain's state
  void dropPlan();
  // begin()'s work; `stream` separates the random streams of each restart.
  void startSearch(const DesignState& start, TaskRunner* runner, uint64_t stream);
  void restartSearch(TaskRunner& runner);
  void stalled(TaskRunner& runner);
  void promoteCostliest(size_t front, size_t end);
  bool usesTempering() const;
  // runner.parallelFor(count, task), timed into timings_ when OptimizerOptions::timings is set.
  // Their tasks' CPU time is added to `cpu`.
  void settleHomes(int threads, bool rebalance);
  // homed: on the tasks' home threads (home_); blocks: a batch of chain blocks of `steps` iterations
  // (0: the chains' set-up), for the balance figures of OptimizerTimings.
  void runBatch(TaskRunner& runner, int count, const std::function<void(int)>& task, double& cpu, bool homed,
                int steps);
  bool homedStage() const; // OptimizerOptions::schedule for the current stage

  const Device& device_;
  OptimizerOptions opt_;
  CostModel model_;
  std::vector<std::unique_ptr<Chain>> chains_;
  std::vector<double> logBeta_;                   // per temperature slot
  std::vector<int> swapTried_, swapAccepted_;     // since begin()
  std::vector<int> windowTried_, windowAccepted_; // since the last temperature update
  Rng master_;
  std::vector<int> stageOrder_;   // free components, largest first (then promoted, see promoteStalled)
  std::vector<int> learnedOrder_; // stageOrder_ after the last promotion: what a full restart uses
  size_t stageIndex_ = 0;
  uint64_t stageIterations_ = 0;   // iterations since the current stage started
  DesignState start_;              // what begin() was given: a restart starts from it again
  uint64_t restartBudget_ = 0;     // iterations a stage gets before the next restart (0: none)
  uint64_t evaluationsBefore_ = 0; // cost evaluations of the chains replaced by restarts
  std::vector<int> schedule_;      // chains in the order threads pick them up: longest block first
  std::vector<int> home_;          // per task of a batch: its home thread (Chain::replica)
  std::vector<int> replicaHome_;   // per replica: its home thread (settleHomes)
  // The plan move in flight: planned beside the chains' blocks (TaskRunner::runAside) from the best
  // chain's state at one plan point, applied at the next one, so that the design does not depend
  // on when it ran.
  struct PendingPlan {
    int chain = -1;
    DesignState state; // the snapshot, then the planned state when found
    bool found = false;
    double cpu = 0.0;       // thread CPU seconds of the plan (OptimizerOptions::timings)
    std::thread::id thread; // the thread that ran it (OptimizerOptions::timings)
  };
  std::shared_ptr<PendingPlan> pendingPlan_;
  std::shared_ptr<AsideTask> planTask_;
  std::vector<uint8_t> active_;
  // The start of every stage reached since the last full restart (where a stall backs off to).
  struct StageRecord {
    size_t index;
    int stage;
    DesignState base;
    std::vector<uint8_t> active;
  };
  std::vector<StageRecord> history_;
  size_t backtrack_ = 0;
  uint64_t stageImproved_ = 0; // stageIterations_ when the stage's best J last fell by 1%
  double stageBest_ = 0.0;
  DesignState stageBase_; // the valid design of the previous stage
  OptimizerProgress progress_;
  bool converged_ = false;
  bool bfgsStarted_ = false;
  double timeBudget_ = 1e9, elapsed_ = 0.0;
  Aabb innerBox_;
  bool hasAccess_ = false;             // some component has an access port
  std::vector<SearchStats> slotStats_; // collectStats
  double distanceSum_ = 0.0, ordersSum_ = 0.0;
  uint64_t diversitySamples_ = 0;
  double bfgsStartCost_ = -1.0;
  OptimizerTimings timings_;
  // OptimizerOptions::timings: the threads seen running tasks, the caller first.
  std::vector<std::thread::id> timedThreads_;
};

} // namespace mw
