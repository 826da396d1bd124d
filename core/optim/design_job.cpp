#include "core/optim/design_job.h"

#include "core/analysis/maker_ready.h"
#include "core/base/assert.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace mw {

const char* jobStateName(JobState s) {
  switch (s) {
  case JobState::Idle:
    return "idle";
  case JobState::Running:
    return "running";
  case JobState::Paused:
    return "paused";
  case JobState::Converged:
    return "converged";
  case JobState::TimeLimit:
    return "time limit";
  case JobState::Cancelled:
    return "cancelled";
  case JobState::Failed:
    return "failed";
  }
  return "?";
}

DesignJob::DesignJob(std::shared_ptr<const Device> device, DesignState start, DesignJobOptions options)
    : device_(std::move(device)), start_(std::move(start)), opt_(std::move(options)) {
  MW_ASSERT(device_, "DesignJob needs a device");
  optimizer_ = std::make_unique<Optimizer>(*device_, opt_.optimizer);
}

DesignJob::~DesignJob() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

void DesignJob::start() {
  MW_ASSERT(!worker_.joinable(), "DesignJob started twice");
  // The UI may read a snapshot right away, before the worker has set up its chains.
  auto first = std::make_shared<JobSnapshot>();
  first->state = start_;
  first->jobState = JobState::Running;
  std::atomic_store(&snapshot_, std::shared_ptr<const JobSnapshot>(std::move(first)));
  state_.store(JobState::Running);
  worker_ = std::thread([this] { run(); });
}

void DesignJob::pause() {
  JobState expected = JobState::Running;
  if (state_.compare_exchange_strong(expected, JobState::Paused)) token_.pause();
}

void DesignJob::resume() {
  JobState expected = JobState::Paused;
  if (state_.compare_exchange_strong(expected, JobState::Running)) token_.resume();
}

void DesignJob::cancel() { token_.cancel(); }

void DesignJob::wait() {
  if (worker_.joinable()) worker_.join();
}

bool DesignJob::waitFor(double seconds) {
  std::unique_lock<std::mutex> lock(m_);
  return ended_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return finished(); });
}

bool DesignJob::finished() const {
  const JobState s = state_.load();
  return s == JobState::Converged || s == JobState::TimeLimit || s == JobState::Cancelled ||
         s == JobState::Failed;
}

std::vector<JobEvent> DesignJob::drainEvents() {
  std::lock_guard<std::mutex> lock(m_);
  std::vector<JobEvent> out;
  out.swap(events_);
  return out;
}

void DesignJob::applyEdit(DesignState edited) {
  std::lock_guard<std::mutex> lock(m_);
  edit_ = std::move(edited);
}

DesignState DesignJob::result() const {
  std::lock_guard<std::mutex> lock(m_);
  return result_;
}

MakerOutcome DesignJob::makerOutcome() const {
  std::lock_guard<std::mutex> lock(m_);
  return maker_;
}

bool DesignJob::makerStep(double secondsLeft) {
  // The search's own clock is advanced by the caller; here a local one keeps the candidates'
  // evaluations within the time that is left (process CPU time when the job counts CPU).
  auto cpuNow = [] {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpuNow();
  auto outOfTime = [&] {
    const double used = opt_.cpuClock
                            ? cpuNow() - cpu0
                            : std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return token_.cancelled() || used >= secondsLeft;
  };
  auto judge = [&](const DesignState& st) {
    return checkMakerReady(*device_,
                           realizeDesign(*device_, st, opt_.optimizer.cost.mount, opt_.optimizer.cost.path));
  };
  auto failedNames = [](const MakerReadyReport& r) {
    std::string s;
    for (MakerRequirement q : r.failed()) s += (s.empty() ? "" : ", ") + std::string(makerRequirementName(q));
    return s;
  };
  auto keep = [&](const DesignState& st, const MakerReadyReport& r) {
    const int n = makerProblemCount(r);
    if (fallback_ && maker_.problems >= 0 && n >= maker_.problems) return;
    fallback_ = st;
    maker_.problems = n;
    maker_.failed = failedNames(r);
  };
  DesignState cur = optimizer_->bestState();
  MakerReadyReport rep = judge(cur);
  if (maker_.rounds == 0 && !maker_.tested) makerRng_.reseed(opt_.optimizer.seed, 0x6d616b6572ull); // "maker"
  maker_.tested = true;
  if (!rep.specValid()) return false; // the optimizer's claim failed: leave it to the caller's check
  auto finishReady = [&](const DesignState& st) {
    ready_ = st;
    maker_.ready = true;
    maker_.problems = 0;
    maker_.failed.clear();
    return false;
  };
  if (rep.makerReady()) return finishReady(cur);
  keep(cur, rep);
  if (!rep.immobilization.available && rep.analysesRun) return false; // nothing can fix a missing LP
  if (maker_.rounds >= opt_.makerRounds) return false;
  maker_.rounds++;

  // Greedy local moves: keep a spec-valid candidate with fewer problems.
  std::vector<MakerCandidate> last;
  for (int step = 0; step < opt_.makerLocalSteps && !outOfTime(); ++step) {
    const Design d = realizeDesign(*device_, cur, opt_.optimizer.cost.mount, opt_.optimizer.cost.path);
    last = makerFixCandidates(*device_, cur, d, rep, makerRng_, opt_.makerMoves);
    bool improved = false;
    for (const auto& cand : last) {
      if (outOfTime()) break;
      MakerReadyReport r = judge(cand.state);
      if (r.makerReady()) {
        maker_.localMoves++;
        return finishReady(cand.state);
      }
      if (r.specValid() && makerProblemCount(r) < makerProblemCount(rep)) {
        cur = cand.state;
        rep = std::move(r);
        improved = true;
        maker_.localMoves++;
        keep(cur, rep);
        break;
      }
    }
    if (!improved) break;
  }
  if (last.empty()) return false; // nothing names a fix: the fallback is the result
  // Send the search back from one of the proposals (the optimizer repairs what it broke).
  optimizer_->restartFrom(last[size_t(makerRng_.below(int(last.size())))].state, true);
  return true;
}

uint64_t DesignJob::evaluations() const {
  std::lock_guard<std::mutex> lock(m_);
  return evaluations_;
}

OptimizerTimings DesignJob::timings() const {
  MW_ASSERT(finished(), "DesignJob::timings before the end");
  OptimizerTimings t = optimizer_->timings();
  std::lock_guard<std::mutex> lock(m_);
  t.sleeps = sleeps_;
  return t;
}

void DesignJob::post(JobEvent e) {
  std::lock_guard<std::mutex> lock(m_);
  // A UI that stops draining must not make the worker grow memory without bound.
  if (events_.size() > 1000) events_.erase(events_.begin(), events_.begin() + 500);
  events_.push_back(std::move(e));
}

std::optional<BalanceResult> DesignJob::balanceResult() const {
  std::lock_guard<std::mutex> lock(m_);
  return balance_;
}

void DesignJob::publish(JobState s, double elapsed, const DesignState* state, bool balancing) {
  auto snap = std::make_shared<JobSnapshot>();
  snap->state = state ? *state : optimizer_->bestState();
  snap->balancing = balancing;
  snap->progress = optimizer_->progress();
  snap->elapsed = elapsed;
  snap->jobState = s;
  if (opt_.optimizer.collectStats) snap->search = optimizer_->searchReport();
  std::atomic_store(&snapshot_, std::shared_ptr<const JobSnapshot>(std::move(snap)));
}

void DesignJob::run() {
  using Clock = std::chrono::steady_clock;
  std::unique_ptr<TaskRunner> runner;
  if (opt_.threads > 1)
    runner = std::make_unique<ThreadPool>(opt_.threads);
  else
    runner = std::make_unique<InlineRunner>();

  double elapsed = 0.0;
  auto cpuNow = [] {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  auto last = Clock::now();
  double lastCpu = cpuNow();
  auto tick = [&] {
    const auto now = Clock::now();
    const double cpu = cpuNow();
    elapsed += opt_.cpuClock ? cpu - lastCpu : std::chrono::duration<double>(now - last).count();
    last = now;
    lastCpu = cpu;
  };

  optimizer_->setTimeBudget(opt_.timeLimit > 0 ? opt_.timeLimit : 1e9);
  optimizer_->begin(start_, runner.get());
  publish(JobState::Running, 0.0);

  double lastSnapshot = 0.0, lastProgress = 0.0, lastImprovement = 0.0;
  int bestStage = optimizer_->progress().stage;
  double bestCost = optimizer_->progress().bestCost;
  bool stallReported = false;
  JobState end = JobState::Running;

  while (true) {
    if (token_.paused()) {
      tick();
      publish(JobState::Paused, elapsed);
      if (!token_.checkpoint()) {
        end = JobState::Cancelled;
        break;
      }
      last = Clock::now(); // paused time does not count
      lastCpu = cpuNow();
      std::optional<DesignState> edit;
      {
        std::lock_guard<std::mutex> lock(m_);
        edit.swap(edit_);
      }
      if (edit) {
        optimizer_->restartFrom(*edit);
        lastImprovement = elapsed;
        stallReported = false;
      }
    }
    if (token_.cancelled()) {
      end = JobState::Cancelled;
      break;
    }
    const int stageBefore = optimizer_->progress().stage;
    optimizer_->setElapsed(elapsed);
    const bool done = optimizer_->iterate(*runner);
    tick();
    const OptimizerProgress& p = optimizer_->progress();
    if (p.stage > stageBefore) {
      JobEvent e;
      e.kind = JobEventKind::StageDone;
      e.progress = p;
      e.elapsed = elapsed;
      post(std::move(e));
    }
    if (p.stage > bestStage || p.bestCost < bestCost * (1 - 1e-6) - 1e-12) {
      bestStage = std::max(bestStage, p.stage);
      bestCost = p.stage > stageBefore ? p.bestCost : std::min(bestCost, p.bestCost);
      lastImprovement = elapsed;
      stallReported = false;
    }
    if (done) {
      if (opt_.makerReady && makerStep(opt_.timeLimit > 0 ? opt_.timeLimit - elapsed : 1e9))
        continue; // not maker-ready yet: the search goes on
      end = JobState::Converged;
      break;
    }
    if (opt_.timeLimit > 0 && elapsed >= opt_.timeLimit) {
      end = JobState::TimeLimit;
      break;
    }
    if (!stallReported && elapsed - lastImprovement >= opt_.stallSeconds) {
      JobEvent e;
      e.kind = JobEventKind::Stalled;
      e.progress = p;
      e.elapsed = elapsed;
      e.components = optimizer_->costliestComponents(opt_.stallComponents);
      e.message = "no improvement for " + std::to_string(int(opt_.stallSeconds)) + " s";
      post(std::move(e));
      stallReported = true;
    }
    if (elapsed - lastSnapshot >= opt_.snapshotInterval) {
      lastSnapshot = elapsed;
      publish(JobState::Running, elapsed);
    }
    if (elapsed - lastProgress >= opt_.progressInterval) {
      lastProgress = elapsed;
      JobEvent e;
      e.kind = JobEventKind::Progress;
      e.progress = p;
      e.elapsed = elapsed;
      post(std::move(e));
    }
  }

  // A maker-ready state wins; else the spec-valid one with the fewest problems (when the search was
  // sent back and did not converge again); else the optimizer's best. The balance refiner keeps spec
  // validity but not maker-readiness, so a maker-ready job skips it.
  DesignState final = ready_ ? *ready_ : fallback_ ? *fallback_ : optimizer_->bestState();
  if (end == JobState::Converged && opt_.balance && device_->balance && !opt_.makerReady)
    refineBalanceOf(final, elapsed);
  {
    std::lock_guard<std::mutex> lock(m_);
    result_ = final;
    evaluations_ = optimizer_->progress().evaluations;
    sleeps_ = runner->sleeps();
  }
  publish(end, elapsed, &final);
  state_.store(end);
  JobEvent e;
  e.kind = JobEventKind::Finished;
  e.jobState = end;
  e.progress = optimizer_->progress();
  e.elapsed = elapsed;
  post(std::move(e)); // takes m_ after state_ was stored: a waitFor() checking it cannot miss this
  ended_.notify_all();
}

// The converged design's centre of mass toward the goal; `state` becomes the refined design.
void DesignJob::refineBalanceOf(DesignState& state, double& elapsed) {
  BalanceRefinerOptions bo = opt_.balanceOptions;
  bo.cost = opt_.optimizer.cost;
  bo.seed = opt_.optimizer.seed;
  bo.validTolerance = opt_.optimizer.validTolerance;
  const double start = elapsed;
  publish(JobState::Running, elapsed, &state, true);
  auto r = refineBalance(*device_, state, *device_->balance, bo, &token_, [&](const BalanceResult& b) {
    publish(JobState::Running, start + b.seconds, &b.state, true);
  });
  JobEvent e;
  e.kind = JobEventKind::Progress;
  e.progress = optimizer_->progress();
  if (!r) {
    e.message = r.message();
  } else {
    state = r->state;
    elapsed = start + r->seconds;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "balance: goal distance %.2f mm, was %.2f mm (%d moves, %d accepted, %.1f s%s)",
                  r->distance, r->startDistance, r->proposals, r->accepted, r->seconds,
                  r->cancelled     ? ", stopped"
                  : r->timeLimited ? ", time budget reached"
                                   : "");
    e.message = buf;
    std::lock_guard<std::mutex> lock(m_);
    balance_ = *r;
  }
  e.elapsed = elapsed;
  post(std::move(e));
}

} // namespace mw
