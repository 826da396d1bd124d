// An in-process stand-in for `mountwise design` for the method benchmarks (issue 13): the same
// DesignJob, realizeDesign and checker, without the GUI and CGAL the mountwise binary links, so
// that bench/gradient_methods.py can run on a tree where only mw_core is built:
//
//   method_bench design DEVICE -o DESIGN --seed N --time-limit S --threads K --method M
//                [--quiet] [--cpu-clock] [--numeric-gradient] [--s12-gradient] [--restart-iterations N]
//                [--chains N]
//                [--relocate-probability P] [--relocate-samples K] [--backtrack-stages B]
//                [--no-promote] [--polish-steps N] [--log]
//                [--gradient-chains all|coldest|hot] [--gradient-interval K]
//                [--gradient-fixed-step MM] [--gradient-below-penetration MM] [--stats]
//
// It ends with one line on stderr: the stage reached, the best J, iterations and restarts. With
// --stats (OptimizerOptions::collectStats) a line "search-stats {JSON}" comes before it: the
// SearchReport, per temperature slot, and the process's CPU seconds (bench/interleaved_why.py).
//
// Exit 0 when the design is valid by our checker, 3 otherwise, 2 on bad input. No balance
// refiner, no maker-ready stage: the plain search of `mountwise design --no-balance`.
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/optim/design_job.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <thread>

using namespace mw;

int main(int argc, char** argv) {
  std::string device, out;
  DesignJobOptions job;
  bool log = false; // --log: stage changes, back-offs and stall notices on stderr (CPU s)
  job.timeLimit = 120;
  job.balance = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "design") continue;
    if (a == "-o")
      out = next();
    else if (a == "--seed")
      job.optimizer.seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--time-limit")
      job.timeLimit = std::atof(next().c_str());
    else if (a == "--threads")
      job.threads = std::max(1, std::atoi(next().c_str()));
    else if (a == "--method") {
      const std::string m = next();
      if (!parseSearchMethod(m, job.optimizer.method)) {
        std::fprintf(stderr, "--method: unknown '%s'\n", m.c_str());
        return 2;
      }
    } else if (a == "--cpu-clock")
      job.cpuClock = true;
    else if (a == "--restart-iterations")
      job.optimizer.restartIterations = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--relocate-probability")
      job.optimizer.relocateProbability = std::atof(next().c_str());
    else if (a == "--relocate-samples")
      job.optimizer.relocateSamples = std::max(1, std::atoi(next().c_str()));
    else if (a == "--backtrack-stages")
      job.optimizer.backtrackStages = std::max(0, std::atoi(next().c_str()));
    else if (a == "--no-promote")
      job.optimizer.promoteStalled = false;
    else if (a == "--polish-steps")
      job.optimizer.polishSteps = std::max(0, std::atoi(next().c_str()));
    else if (a == "--gradient-chains") {
      const std::string m = next();
      if (m == "all")
        job.optimizer.gradientChains = GradientChains::All;
      else if (m == "coldest")
        job.optimizer.gradientChains = GradientChains::Coldest;
      else if (m == "hot")
        job.optimizer.gradientChains = GradientChains::Hot;
      else {
        std::fprintf(stderr, "--gradient-chains: unknown '%s' (all, coldest, hot)\n", m.c_str());
        return 2;
      }
    } else if (a == "--gradient-interval")
      job.optimizer.gradientInterval = std::max(1, std::atoi(next().c_str()));
    else if (a == "--gradient-fixed-step")
      job.optimizer.gradientFixedStep = std::max(0.0, std::atof(next().c_str()));
    else if (a == "--gradient-below-penetration")
      job.optimizer.gradientBelowPenetration = std::atof(next().c_str());
    else if (a == "--stats")
      job.optimizer.collectStats = true;
    else if (a == "--log")
      log = true;
    else if (a == "--chains")
      job.optimizer.chains = std::max(1, std::atoi(next().c_str()));
    else if (a == "--reproducible" || a == "--no-balance")
      continue;
    else if (a == "--numeric-gradient")
      job.optimizer.analyticGradient = false;
    else if (a == "--s12-gradient") // session 12's: own-mount terms and exit distance by differences
      job.optimizer.gradientMountDifferences = true;
    else if (a == "--quiet")
      continue;
    else if (device.empty() && a[0] != '-')
      device = a;
    else {
      std::fprintf(stderr, "unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (device.empty() || out.empty()) {
    std::fprintf(stderr, "usage: method_bench design DEVICE -o DESIGN [options]\n");
    return 2;
  }
  auto dev = readDeviceFile(device);
  if (!dev) {
    std::fprintf(stderr, "%s\n", dev.message().c_str());
    return 2;
  }
  auto d = std::make_shared<const Device>(std::move(dev).value());
  job.snapshotInterval = 1e300;
  DesignJob runner(d, initialState(*d), job);
  runner.start();
  int backtracks = 0;
  while (!runner.finished()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const JobEvent& e : runner.drainEvents()) {
      if (!log) continue;
      const OptimizerProgress& p = e.progress;
      if (e.kind == JobEventKind::StageDone ||
          (e.kind == JobEventKind::Progress && p.backtracks + p.restarts != backtracks)) {
        backtracks = p.backtracks + p.restarts;
        std::fprintf(
            stderr,
            "%6.1f s  stage %d/%d  J %.4g  iter %llu  restarts %d  backtracks %d  promoted %d (part %d)\n",
            e.elapsed, p.stage, p.stages, p.bestCost, (unsigned long long)p.iterations, p.restarts,
            p.backtracks, p.promotions, p.lastPromoted);
      } else if (e.kind == JobEventKind::Stalled) {
        std::fprintf(stderr, "%6.1f s  stalled at stage %d  J %.4g  costliest parts:", e.elapsed, p.stage,
                     p.bestCost);
        for (int c : e.components) std::fprintf(stderr, " %s", d->components[size_t(c)].id.c_str());
        std::fprintf(stderr, "\n");
      }
    }
  }
  runner.wait();
  const auto snap = runner.snapshot();
  Design design = realizeDesign(*d, runner.result(), job.optimizer.cost.mount, job.optimizer.cost.path);
  const CheckReport report = checkDesign(*d, design);
  design.stats.valid = report.valid();
  design.stats.seconds = std::round(snap->elapsed * 1000) / 1000;
  design.stats.cost = snap->progress.bestCost;
  design.stats.seed = job.optimizer.seed;
  design.stats.evaluations = runner.evaluations();
  design.stats.threads = job.threads;
  design.stats.method = searchMethodName(job.optimizer.method);
  Status w = writeDesignFile(out, design, *d);
  if (!w) {
    std::fprintf(stderr, "%s\n", w.message().c_str());
    return 2;
  }
  if (job.optimizer.collectStats) {
    const SearchReport& r = snap->search;
    auto statsJson = [](const SearchStats& s) {
      char buf[1024];
      std::snprintf(buf, sizeof buf,
                    "{\"block_s\":%.6f,\"gradient_step_s\":%.6f,\"gradient_s\":%.6f,\"iterations\":%llu,"
                    "\"proposals\":%llu,\"proposals_accepted\":%llu,\"proposal_decrease\":%.6g,"
                    "\"proposal_increase\":%.6g,\"gradient_steps\":%llu,\"gradient_accepted\":%llu,"
                    "\"line_search_tries\":%llu,\"gradient_decrease\":%.6g,\"accepted_move\":%.6g,"
                    "\"gradient_flat\":%llu,\"jam_steps\":%llu,\"jam_episodes\":%llu,\"longest_jam\":%llu,"
                    "\"jam_cost\":%.6g,\"bfgs_steps\":%llu,\"bfgs_decrease\":%.6g}",
                    s.blockSeconds, s.gradientStepSeconds, s.gradientSeconds,
                    (unsigned long long)s.iterations, (unsigned long long)s.proposals,
                    (unsigned long long)s.proposalsAccepted, s.proposalDecrease, s.proposalIncrease,
                    (unsigned long long)s.gradientSteps, (unsigned long long)s.gradientAccepted,
                    (unsigned long long)s.lineSearchTries, s.gradientDecrease, s.acceptedMove,
                    (unsigned long long)s.gradientFlat, (unsigned long long)s.jamSteps,
                    (unsigned long long)s.jamEpisodes, (unsigned long long)s.longestJam, s.jamCost,
                    (unsigned long long)s.bfgsSteps, s.bfgsDecrease);
      return std::string(buf);
    };
    auto list = [](const std::vector<double>& v) {
      std::string o = "[";
      for (size_t i = 0; i < v.size(); ++i) o += (i ? "," : "") + std::to_string(v[i]);
      return o + "]";
    };
    std::string slots = "[";
    for (size_t i = 0; i < r.slots.size(); ++i) slots += (i ? "," : "") + statsJson(r.slots[i]);
    slots += "]";
    const double cpu = double(std::clock()) / CLOCKS_PER_SEC;
    std::fprintf(stderr,
                 "search-stats {\"cpu_s\":%.6f,\"total\":%s,\"slots\":%s,\"betas\":%s,\"swap_rates\":%s,"
                 "\"chain_distance\":%.6g,\"distinct_orders\":%.6g,\"bfgs_start_cost\":%.6g}\n",
                 cpu, statsJson(r.total).c_str(), slots.c_str(), list(r.betas).c_str(),
                 list(r.swapRates).c_str(), r.chainDistance, r.distinctOrders, r.bfgsStartCost);
  }
  // The line bench/frontier_bench.py reads (the format of `mountwise design`'s progress lines).
  const OptimizerProgress& p = snap->progress;
  std::fprintf(
      stderr,
      "stage %d/%d  best J %.4g  iterations %llu  restarts %d  backtracks %d  promotions %d  %.1f s\n",
      p.stage, p.stages, p.bestCost, (unsigned long long)p.iterations, p.restarts, p.backtracks, p.promotions,
      snap->elapsed);
  return report.valid() ? 0 : 3;
}
