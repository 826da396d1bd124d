// Automatic design mode: the optimizer (DesignJob) on its worker thread, seen from the UI thread.
// The UI never waits on it: poll() runs once a frame, takes the lock-free best-so-far snapshot and
// drains the event queue. Pure logic (no GL).
#pragma once

#include "core/optim/design_job.h"
#include "ui/state/document.h"

#include <memory>
#include <string>
#include <vector>

namespace mw::ui {

struct AutoStatus {
  bool active = false; // a job exists (running, paused or just finished)
  bool paused = false;
  JobState jobState = JobState::Idle;
  int stage = 0, stages = 0;
  double bestCost = 0.0;
  double elapsed = 0.0;
  uint64_t iterations = 0;
  std::string notice;       // the stall notice, or how the job ended
  std::vector<int> stalled; // costliest components of the last stall, most first
};

class AutoRunner {
public:
  AutoRunner() = default;
  ~AutoRunner(); // shutdown: cancels and joins every job, the stopped ones too
  AutoRunner(const AutoRunner&) = delete;
  AutoRunner& operator=(const AutoRunner&) = delete;

  DesignJobOptions options; // threads, stall seconds; the time limit stays 0 (the user stops it)

  // Starts from the document's state (locks applied by the job).
  Status start(const Document& doc);
  void pause();
  // Hands the (possibly edited) document state to the job, then resumes.
  void resume(const Document& doc);
  // Cancels without waiting: the job is retired and destroyed (joined) once it has finished, at
  // a later start() or poll(). The document keeps whatever was adopted.
  void stop();

  struct Poll {
    bool newSnapshot = false; // `preview` changed
    bool finished = false;    // the job ended this frame (status().jobState says how)
  };
  // Once a frame on the UI thread.
  Poll poll();

  bool active() const { return job_ != nullptr; }
  bool running() const { return job_ && !status_.paused && !job_->finished(); }
  const AutoStatus& status() const { return status_; }
  // The best design so far (valid while active and a snapshot has arrived).
  const DesignState* preview() const { return snapshot_ ? &snapshot_->state : nullptr; }
  size_t retiredCount() const { return retired_.size(); } // for tests
  // The final state after the job ended (Converged: valid).
  DesignState result() const { return job_ ? job_->result() : DesignState{}; }

private:
  void collectRetired(); // destroys the retired jobs that have finished (their join is immediate)

  std::unique_ptr<DesignJob> job_;
  std::vector<std::unique_ptr<DesignJob>> retired_; // cancelled, maybe still finishing an iteration
  std::shared_ptr<const JobSnapshot> snapshot_;
  AutoStatus status_;
};

} // namespace mw::ui
