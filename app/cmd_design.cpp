// `mountwise design DEVICE -o DESIGN [--seed N] [--time-limit S] [--threads K] [--method M] ...`
// Exit 0: a valid design was written; 3: the time limit (or Ctrl-C) ended the search and the best
// design so far was written with "valid": false; 2: bad input (or an impossible device), nothing
// written. With --strict the search goes on past validity until the design is maker-ready
// (core/analysis/maker_ready.h) or its budget ends; the file's stats say "maker_ready" and what failed.
#include "app/cli_args.h"
#include "core/analysis/center_of_mass.h"
#include "core/analysis/maker_ready.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/model/fit_check.h"
#include "core/optim/design_job.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <time.h>
#include <unistd.h>

namespace mw::app {
namespace {

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

bool parseCount(const std::string& s, long lo, long hi, long& out) {
  double v = 0;
  if (!parseNumber(s, v) || v != double(long(v)) || v < lo || v > hi) return false;
  out = long(v);
  return true;
}

double processCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

} // namespace

int cmdDesign(int argc, char** argv, int first) {
  Args a(argc, argv, first,
         {"-o", "--seed", "--time-limit", "--threads", "--method", "--chains", "--stall", "--from",
          "--plan-interval", "--block-iterations", "--restart-iterations", "--balance-moves",
          "--balance-time", "--schedule", "--homes-from", "--timings-trace"},
         {"--no-incremental", "--quiet", "--reproducible", "--cpu-clock", "--no-balance", "--strict",
          "--numeric-gradient", "--timings", "--no-affinity"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 1) return badInput("design needs one DEVICE\n" + std::string(kUsage));
  const std::string* out = a.get("-o");
  if (!out) return badInput("design needs -o DESIGN (the output file)");

  DesignJobOptions job;
  job.timeLimit = 120;
  long n = 0;
  double x = 0;
  if (const auto* s = a.get("--seed")) {
    if (!parseCount(*s, 0, (1L << 53), n)) return badInput("--seed: expected a non-negative integer");
    job.optimizer.seed = uint64_t(n);
  }
  if (const auto* s = a.get("--time-limit")) {
    if (!parseNumber(*s, x) || !(x > 0))
      return badInput("--time-limit: expected a positive number of seconds");
    job.timeLimit = x;
  }
  if (const auto* s = a.get("--threads")) {
    if (!parseCount(*s, 1, 256, n)) return badInput("--threads: expected an integer from 1 to 256");
    job.threads = int(n);
  }
  if (const auto* s = a.get("--chains")) {
    if (!parseCount(*s, 2, 64, n)) return badInput("--chains: expected an integer from 2 to 64");
    job.optimizer.chains = int(n);
  }
  if (const auto* s = a.get("--stall")) {
    if (!parseNumber(*s, x) || !(x > 0)) return badInput("--stall: expected a positive number of seconds");
    job.stallSeconds = x;
  }
  if (const auto* s = a.get("--method")) {
    if (!parseSearchMethod(*s, job.optimizer.method))
      return badInput("--method: expected interleaved, pt, pt-bfgs or bfgs, not '" + *s + "'");
  }
  if (const auto* s = a.get("--plan-interval")) {
    if (!parseCount(*s, 0, 1000000, n))
      return badInput("--plan-interval: expected an integer from 0 (off) to 1000000");
    job.optimizer.planInterval = int(n);
  }
  if (const auto* s = a.get("--block-iterations")) {
    if (!parseCount(*s, 1, 4096, n))
      return badInput("--block-iterations: expected an integer from 1 to 4096");
    job.optimizer.blockIterations = int(n);
  }
  if (const auto* s = a.get("--restart-iterations")) {
    if (!parseCount(*s, 0, 1000000000, n))
      return badInput("--restart-iterations: expected an integer from 0 (never) to 1000000000");
    job.optimizer.restartIterations = uint64_t(n);
  }
  // The balance refiner runs after convergence when the device has a "balance" goal.
  if (const auto* s = a.get("--balance-moves")) {
    if (!parseCount(*s, 0, 100000000, n))
      return badInput("--balance-moves: expected an integer from 0 (off) to 100000000");
    job.balanceOptions.maxProposals = int(n);
  }
  if (const auto* s = a.get("--balance-time")) {
    if (!parseNumber(*s, x) || !(x > 0))
      return badInput("--balance-time: expected a positive number of seconds");
    job.balanceOptions.timeBudget = x;
  }
  if (a.has("--no-balance") || job.balanceOptions.maxProposals == 0) job.balance = false;
  if (a.has("--no-incremental")) job.optimizer.incremental = false;
  if (a.has("--numeric-gradient")) job.optimizer.analyticGradient = false;     // the benchmarks' baseline
  if (a.has("--no-affinity")) job.optimizer.schedule = ThreadSchedule::Shared; // the benchmarks' baseline
  if (const auto* s = a.get("--schedule")) { // benchmarks: compare the schedules in one binary
    if (*s == "homes")
      job.optimizer.schedule = ThreadSchedule::Homes;
    else if (*s == "shared")
      job.optimizer.schedule = ThreadSchedule::Shared;
    else if (*s == "adaptive")
      job.optimizer.schedule = ThreadSchedule::Adaptive;
    else
      return badInput("--schedule: expected homes, shared or adaptive, not '" + *s + "'");
    if (a.has("--no-affinity") && *s != "shared") return badInput("--no-affinity is --schedule shared");
  }
  if (const auto* s = a.get("--homes-from")) {
    if (!parseCount(*s, 0, 100000, n)) return badInput("--homes-from: expected a non-negative integer");
    job.optimizer.homesFromParts = int(n);
  }
  // --strict: maker-ready (nothing rattles or falls, every screw drivable) is the final stage's
  // acceptance test; the exit code still follows the spec's validity (0: a valid design).
  const bool strict = a.has("--strict");
  job.makerReady = strict;
  job.cpuClock = a.has("--cpu-clock"); // benchmarks: seconds of CPU, not of a shared machine's wall
  const bool quiet = a.has("--quiet");
  const bool reproducible = a.has("--reproducible");

  // --timings (benchmarks): where the process's time went, on stderr (docs/benchmarks.md).
  const std::string* tracePath = a.get("--timings-trace"); // one line per batch of blocks
  const bool timings = a.has("--timings") || tracePath;
  job.optimizer.timings = timings;
  job.optimizer.timingsTrace = tracePath != nullptr;
  const double cpuStart = processCpuSeconds();
  const auto wallStart = std::chrono::steady_clock::now();
  auto dev = loadDeviceForCommand(a.positional[0]);
  if (!dev) return badInput(dev.message());
  auto device = std::make_shared<const Device>(std::move(dev).value());

  DesignState start = initialState(*device);
  if (const auto* from = a.get("--from")) {
    auto prior = readDesignFile(*from, *device);
    if (!prior) return badInput("--from: " + prior.message());
    start = stateFromDesign(*device, *prior);
  }

  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  // Only the final snapshot is read here: live ones would cost the worker time for nothing.
  job.snapshotInterval = kInf;
  DesignJob runner(device, start, job);
  const double cpuJob = processCpuSeconds();
  const auto wallJob = std::chrono::steady_clock::now();
  runner.start();
  const bool tty = ::isatty(2);
  double lastLine = -1;
  while (!runner.finished()) {
    runner.waitFor(0.05);
    if (gInterrupted.load()) runner.cancel();
    for (const JobEvent& e : runner.drainEvents()) {
      if (quiet) continue;
      if (e.kind == JobEventKind::Stalled) {
        std::string names;
        for (int c : e.components) names += (names.empty() ? "" : ", ") + device->components[size_t(c)].id;
        std::fprintf(stderr, "%sstalled: %s; most cost in %s\n", tty ? "\n" : "", e.message.c_str(),
                     names.c_str());
      } else if (e.kind == JobEventKind::Progress && !e.message.empty()) {
        std::fprintf(stderr, "%s%s\n", tty ? "\n" : "", e.message.c_str());
      } else if (e.kind == JobEventKind::Progress && e.elapsed - lastLine >= (tty ? 0.1 : 1.0)) {
        lastLine = e.elapsed;
        const std::string restarts =
            e.progress.restarts > 0 ? "  restarts " + std::to_string(e.progress.restarts) : std::string();
        std::fprintf(stderr, "%sstage %d/%d  best J %.4g  iterations %llu%s  %.1f s%s", tty ? "\r" : "",
                     e.progress.stage, e.progress.stages, e.progress.bestCost,
                     (unsigned long long)e.progress.iterations, restarts.c_str(), e.elapsed,
                     tty ? "   " : "\n");
      }
    }
  }
  runner.wait();
  for (const JobEvent& e : runner.drainEvents()) // the balance refiner's last word, if not seen yet
    if (!quiet && e.kind == JobEventKind::Progress && !e.message.empty())
      std::fprintf(stderr, "%s%s\n", tty ? "\n" : "", e.message.c_str());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const double cpuJobEnd = processCpuSeconds();
  const auto wallJobEnd = std::chrono::steady_clock::now();
  const auto snap = runner.snapshot();
  Design design = realizeDesign(*device, runner.result(), job.optimizer.cost.mount, job.optimizer.cost.path);
  CheckReport report = checkDesign(*device, design);
  design.stats.valid = report.valid();
  std::vector<std::string> makerProblems;
  if (strict && report.valid()) {
    const MakerReadyReport maker = checkMakerReady(*device, design);
    makerProblems = maker.warnings(*device);
    design.stats.makerReady = maker.makerReady();
    for (const auto& m : makerProblems)
      design.stats.makerFailed += (design.stats.makerFailed.empty() ? "" : "; ") + m;
  } else if (strict) {
    design.stats.makerReady = false;
    design.stats.makerFailed = "spec: the design is not valid";
  }
  design.stats.seconds = reproducible ? 0.0 : std::round(snap->elapsed * 1000) / 1000; // ms is plenty
  design.stats.cost = snap->progress.bestCost;
  design.stats.seed = job.optimizer.seed;
  design.stats.evaluations = runner.evaluations();
  // The design does not depend on the thread count (tests/cli): a reproducible file omits it.
  design.stats.threads = reproducible ? 0 : job.threads;
  design.stats.method = searchMethodName(job.optimizer.method);
  const MassProperties mass = centerOfMass(*device, design);
  design.stats.centerOfMass = mass.center;
  design.stats.massGrams = mass.mass;
  design.stats.balanceDistance = mass.balanceDistance;
  Status w = writeDesignFile(*out, design, *device);
  if (!w) return badInput(w.message());
  if (timings) {
    auto secs = [](std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    const OptimizerTimings t = runner.timings();
    const double cpuEnd = processCpuSeconds();
    const double jobCpu = cpuJobEnd - cpuJob;
    std::fprintf(
        stderr,
        "timings (CPU s, wall s in brackets): before the job %.4f [%.4f], job %.4f [%.4f], after %.4f "
        "[%.4f]\n  job: chain blocks %.4f, chain set-up %.4f, plans %.4f, serial %.4f (check %.4f), "
        "rest %.4f (waits, spin, threads)\n  batches %llu [%.4f], caller CPU in batches %.4f "
        "(its tasks %.4f, its wait %.4f); blocks %llu, tasks %llu, %llu away from home\n",
        cpuJob - cpuStart, secs(wallStart, wallJob), jobCpu, secs(wallJob, wallJobEnd), cpuEnd - cpuJobEnd,
        secs(wallJobEnd, std::chrono::steady_clock::now()), t.blockCpu, t.setupCpu, t.planCpu, t.serialCpu,
        t.checkCpu, jobCpu - t.blockCpu - t.setupCpu - t.planCpu - t.serialCpu, (unsigned long long)t.batches,
        t.batchWall, t.callerBatchCpu, t.callerTaskCpu, t.callerBatchCpu - t.callerTaskCpu,
        (unsigned long long)t.blocks, (unsigned long long)t.tasks, (unsigned long long)t.awayTasks);
    // Balance from thread CPU: the busiest thread's tasks per batch of blocks against the ideal.
    std::fprintf(
        stderr,
        "  balance (CPU s): block batches' makespan %.4f, ideal %.4f (+%.1f%%); "
        "short blocks %llu: makespan %.4f, ideal %.4f, tasks %.4f; %llu homed batches\n"
        "  sleeps instead of polling: workers between batches %llu, the caller at a batch's end %llu\n",
        t.makespanCpu, t.idealCpu, t.idealCpu > 0 ? 100.0 * (t.makespanCpu / t.idealCpu - 1) : 0.0,
        (unsigned long long)t.shortBatches, t.shortMakespanCpu, t.shortIdealCpu, t.shortBlockCpu,
        (unsigned long long)t.homedBatches, (unsigned long long)t.sleeps.worker,
        (unsigned long long)t.sleeps.caller);
    if (tracePath) {
      std::string text = "# steps parts homed | cpu_us:thread:home:slot:replica ...\n";
      char buf[64];
      for (const auto& b : t.trace) {
        std::snprintf(buf, sizeof buf, "%d %d %d |", b.steps, b.parts, b.homed ? 1 : 0);
        text += buf;
        for (size_t i = 0; i < b.cpu.size(); ++i) {
          std::snprintf(buf, sizeof buf, " %.1f:%d:%d:%d:%d", 1e6 * double(b.cpu[i]), int(b.thread[i]),
                        int(b.home[i]), int(b.slot[i]), int(b.replica[i]));
          text += buf;
        }
        text += '\n';
      }
      Status ts = writeFileAtomic(*tracePath, text);
      if (!ts) return badInput(ts.message());
    }
  }
  if (!quiet) {
    std::fprintf(stderr, "%s%s after %.1f s, %llu evaluations, %d of %d planner moves found a plan: %s\n",
                 tty ? "\n" : "", report.valid() ? "valid design" : "no valid design", snap->elapsed,
                 (unsigned long long)design.stats.evaluations, snap->progress.planMovesFound,
                 snap->progress.planMoves, out->c_str());
    std::fprintf(stderr, "%s\n", massSummary(*device, mass).c_str());
    if (!report.valid()) {
      // Every buried or blocked access port is named (rule 6: a design that is not usable), then
      // the first few other issues.
      int others = 0;
      for (const auto& i : report.issues)
        if (i.kind == IssueKind::Access) std::fprintf(stderr, "  %s\n", i.message.c_str());
      for (const auto& i : report.issues)
        if (i.kind != IssueKind::Access && others++ < 5) std::fprintf(stderr, "  %s\n", i.message.c_str());
    }
    if (strict && report.valid()) {
      const MakerOutcome mo = runner.makerOutcome();
      if (*design.stats.makerReady)
        std::fprintf(stderr, "maker-ready design (%d acceptance round(s), %d local move(s))\n", mo.rounds,
                     mo.localMoves);
      else
        std::fprintf(stderr, "spec-valid but NOT maker-ready after %d acceptance round(s):\n", mo.rounds);
      for (size_t i = 0; i < makerProblems.size() && i < 8; ++i)
        std::fprintf(stderr, "  %s\n", makerProblems[i].c_str());
    }
  }
  if (report.valid()) return kExitValid;
  return kExitTimeLimit;
}

} // namespace mw::app
