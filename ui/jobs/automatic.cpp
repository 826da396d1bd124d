#include "ui/jobs/automatic.h"

#include <cstdio>

namespace mw::ui {

Status AutoRunner::start(const Document& doc) {
  if (!doc.device) return Status::badInput("Add an enclosure first");
  if (doc.device->components.empty())
    return Status::badInput("Add components first: there is nothing to place");
  stop();
  status_ = AutoStatus{};
  status_.active = true;
  DesignState start = doc.state;
  if (start.components.size() != doc.device->components.size()) start = initialState(*doc.device);
  DesignJobOptions opt = options;
  opt.makerReady = doc.strict; // the maker-ready acceptance test in the final stage
  job_ = std::make_unique<DesignJob>(doc.device, std::move(start), opt);
  job_->start();
  status_.jobState = JobState::Running;
  return Status::ok();
}

void AutoRunner::pause() {
  if (!job_ || job_->finished()) return;
  job_->pause();
  status_.paused = true;
}

void AutoRunner::resume(const Document& doc) {
  if (!job_ || job_->finished()) return;
  if (doc.device && doc.state.components.size() == doc.device->components.size()) job_->applyEdit(doc.state);
  job_->resume();
  status_.paused = false;
  status_.notice.clear();
}

AutoRunner::~AutoRunner() {
  stop();
  retired_.clear(); // joins: the jobs are cancelled and check the token between iterations
}

void AutoRunner::collectRetired() {
  for (size_t i = 0; i < retired_.size();) {
    if (retired_[i]->finished())
      retired_.erase(retired_.begin() + long(i));
    else
      ++i;
  }
}

void AutoRunner::stop() {
  collectRetired();
  if (!job_) return;
  job_->cancel();
  retired_.push_back(std::move(job_)); // the UI never waits for the worker to see the cancel
  snapshot_.reset();
  status_.active = false;
  status_.paused = false;
}

AutoRunner::Poll AutoRunner::poll() {
  collectRetired();
  Poll out;
  if (!job_) return out;
  if (auto snap = job_->snapshot(); snap && snap != snapshot_) {
    snapshot_ = std::move(snap);
    out.newSnapshot = true;
    status_.stage = snapshot_->progress.stage;
    status_.stages = snapshot_->progress.stages;
    status_.bestCost = snapshot_->progress.bestCost;
    status_.iterations = snapshot_->progress.iterations;
    status_.elapsed = snapshot_->elapsed;
  }
  for (const JobEvent& e : job_->drainEvents()) {
    status_.stage = e.progress.stage;
    status_.stages = e.progress.stages;
    status_.bestCost = e.progress.bestCost;
    status_.elapsed = e.elapsed;
    switch (e.kind) {
    case JobEventKind::Stalled: {
      status_.stalled = e.components;
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          "No improvement for a while at stage %d of %d: the highlighted parts carry the most cost. "
          "Pause and move them, then resume.",
          e.progress.stage, e.progress.stages);
      status_.notice = e.message.empty() ? buf : e.message;
      break;
    }
    case JobEventKind::StageDone:
      status_.stalled.clear();
      break;
    case JobEventKind::Finished:
      status_.jobState = e.jobState;
      out.finished = true;
      status_.stalled.clear();
      status_.notice = e.jobState == JobState::Converged
                           ? "Found a valid design"
                           : std::string("Optimizer stopped: ") + jobStateName(e.jobState);
      break;
    case JobEventKind::Progress:
      break;
    }
  }
  if (!out.finished && job_->finished() && status_.jobState == JobState::Running) {
    status_.jobState = job_->state();
    out.finished = true;
  }
  if (!out.finished) status_.jobState = job_->state();
  return out;
}

} // namespace mw::ui
