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
#include "core/optim/optimizer.h"

#include <atomic>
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
  // After the end: what the balance refiner did, when it ran.
  std::optional<BalanceResult> balanceResult() const;

private:
  void run();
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
  mutable std::mutex m_; // guards events_, edit_, result_
  std::vector<JobEvent> events_;
  std::optional<DesignState> edit_;
  DesignState result_;
  uint64_t evaluations_ = 0;
  std::optional<BalanceResult> balance_;
};

} // namespace mw
