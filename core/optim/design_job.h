// The optimizer on a worker thread, as the app and the CLI use it.
//
// Ownership: the caller (the UI thread) owns the DesignJob object and the document; the job owns
// one worker thread (plus the chain threads of its ThreadPool) and works on an immutable Device
// snapshot (shared_ptr<const Device>) and its own copy of the start state. The UI never waits
// on the worker: it reads the best-so-far through snapshot() (an atomic shared_ptr swap) and
// drains events once a frame with drainEvents() (a short mutex-guarded queue). Edits made
// while paused are handed over with applyEdit() and take effect when the worker resumes.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"
#include "core/optim/balance_refiner.h"
#include "core/optim/cancel_token.h"
#include "core/optim/maker_moves.h"
#include "core/optim/optimizer.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace mw {

struct DesignJobOptions {
  OptimizerOptions optimizer;
  int threads = 1;               // chain threads; the design depends on this only through speed
  double timeLimit = 0.0;        // seconds; 0 = no limit (the UI stops it), CLI default 120
  double stallSeconds = 10.0;    // no improvement for this long raises a Stalled event
  size_t stallComponents = 3;    // how many of the costliest parts a stall names
  bool cpuClock = false;         // measure elapsed time (and the limit) in process CPU seconds:
                                 // benchmarks on a shared machine; the UI and CLI use wall time
  double snapshotInterval = 0.1; // seconds between best-so-far snapshots (the design itself
                                 // does not depend on it); a snapshot places the parts of later
                                 // stages too, which costs a few cost-model resets on the worker
  double progressInterval = 0.1; // seconds between Progress events
  // After convergence, when the device has a balance goal: the centre-of-mass refiner. Its cost
  // options, tolerance and seed are the optimizer's; a cancel during it keeps the refined design.
  bool balance = true;
  BalanceRefinerOptions balanceOptions;
  // Maker-ready (core/analysis/maker_ready.h) as the final stage's acceptance test: a valid design
  // that still rattles or has an undrivable screw is not the end; local moves (maker_moves.h) fix
  // what the test names, and the search restarts from them. The budget is counted in rounds, not
  // seconds, so that a converged result stays deterministic.
  bool makerReady = false; // off: the spec's validity ends the search (CLI default; the GUI's
                           // strict setting turns it on)
  int makerRounds = 200;   // acceptance tests that may send the search back (then the
                           // spec-valid design with the fewest problems is the result)
  int makerLocalSteps = 4; // greedy local moves tried per round before the search restarts
  MakerMoveOptions makerMoves;
};

// The acceptance test's outcome (makerReady jobs).
struct MakerOutcome {
  bool tested = false; // a spec-valid design was reached and judged
  bool ready = false;  // the result is maker-ready
  int rounds = 0;      // acceptance tests that failed and sent the search back
  int localMoves = 0;  // local moves that were kept
  int problems = -1;   // loose parts + tool access problems of the result (spec-valid)
  std::string failed;  // "immobilization, tool access" when not ready
};

enum class JobState { Idle, Running, Paused, Converged, TimeLimit, Cancelled, Failed };
const char* jobStateName(JobState s);

// What the UI shows while the job runs.
struct JobSnapshot {
  DesignState state; // best full design so far (inactive parts at sampled places)
  OptimizerProgress progress;
  double elapsed = 0.0; // seconds of work (paused time excluded)
  JobState jobState = JobState::Running;
  bool balancing = false; // the balance refiner is running on a converged design
  SearchReport search;    // OptimizerOptions::collectStats only (else empty)
};

enum class JobEventKind {
  Progress,  // periodic: stage, best cost, time
  StageDone, // a stage reached a collision-free partial design
  Stalled,   // no improvement for stallSeconds; `components` carry the most cost
  Finished,  // the job ended; see jobState
};

struct JobEvent {
  JobEventKind kind = JobEventKind::Progress;
  JobState jobState = JobState::Running;
  OptimizerProgress progress;
  double elapsed = 0.0;
  std::vector<int> components; // Stalled: costliest components, most first
  std::string message;
};

class DesignJob {
public:
  DesignJob(std::shared_ptr<const Device> device, DesignState start, DesignJobOptions options);
  ~DesignJob(); // cancels and joins
  DesignJob(const DesignJob&) = delete;
  DesignJob& operator=(const DesignJob&) = delete;

  void start();
  void pause();
  void resume();
  void cancel();
  // Blocks until the worker ends (the CLI and tests; the UI never calls it).
  void wait();
  // Blocks until the worker ends or `seconds` pass; true when it has ended (the CLI's event loop:
  // a fixed sleep added up to its length to every short run).
  bool waitFor(double seconds);

  JobState state() const { return state_.load(); }
  bool finished() const;

  // Lock-free for the reader: the worker publishes a fresh immutable snapshot. Never null after
  // start() (the first one holds the start state).
  std::shared_ptr<const JobSnapshot> snapshot() const { return std::atomic_load(&snapshot_); }
  std::vector<JobEvent> drainEvents();

  // While paused: the user's edit; chains restart from it at the current stage on resume.
  void applyEdit(DesignState edited);

  // After the end: the final state (valid when state() == Converged).
  DesignState result() const;
  uint64_t evaluations() const;
  // After the end (wait() returned): where the optimizer's time went, when
  // OptimizerOptions::timings was set.
  OptimizerTimings timings() const;
  // After the end: what the balance refiner did, when it ran.
  std::optional<BalanceResult> balanceResult() const;
  MakerOutcome makerOutcome() const;

private:
  void run();
  // At convergence (makerReady jobs): true when the search goes on from a fixed state.
  bool makerStep(double secondsLeft);
  void publish(JobState s, double elapsed, const DesignState* state = nullptr, bool balancing = false);
  void refineBalanceOf(DesignState& state, double& elapsed);
  void post(JobEvent e);

  std::shared_ptr<const Device> device_;
  DesignState start_;
  DesignJobOptions opt_;
  std::unique_ptr<Optimizer> optimizer_;
  CancelToken token_;
  std::thread worker_;
  std::atomic<JobState> state_{JobState::Idle};
  std::shared_ptr<const JobSnapshot> snapshot_;
  mutable std::mutex m_;          // guards events_, edit_, result_
  std::condition_variable ended_; // notified after the final state_ is stored
  std::vector<JobEvent> events_;
  std::optional<DesignState> edit_;
  DesignState result_;
  uint64_t evaluations_ = 0;
  TaskRunner::Sleeps sleeps_; // the runner's, at the end (timings())
  std::optional<BalanceResult> balance_;
  // The maker-ready search (worker only, read after the end under m_).
  MakerOutcome maker_;
  std::optional<DesignState> fallback_; // the spec-valid state with the fewest problems so far
  std::optional<DesignState> ready_;    // a maker-ready state, once found
  Rng makerRng_;
};

} // namespace mw
