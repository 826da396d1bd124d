#include "core/optim/design_job.h"

#include "../model_fixtures.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"

#include <algorithm>
#include <chrono>
#include <thread>

using namespace mw;
using namespace mw::test;

namespace {

std::shared_ptr<const Device> smallDevice() {
  return std::make_shared<const Device>(deviceFromJson(kSmallBox));
}

// Runs to convergence from the initial layout; `progress` (if given) gets the final progress
// (restart and back-off counts).
DesignState runOptimizer(const Device& d, const OptimizerOptions& o, TaskRunner& runner,
                         int maxIterations = 20000, OptimizerProgress* progress = nullptr) {
  Optimizer opt(d, o);
  opt.begin(initialState(d));
  for (int i = 0; i < maxIterations && !opt.iterate(runner); ++i) {
  }
  REQUIRE(opt.converged());
  if (progress) *progress = opt.progress();
  return opt.bestState();
}

DesignState runOptimizer(const Device& d, uint64_t seed, TaskRunner& runner, int maxIterations = 20000) {
  OptimizerOptions o;
  o.seed = seed;
  return runOptimizer(d, o, runner, maxIterations);
}

} // namespace

TEST_CASE("the optimizer converges to a design the checker accepts", "[optim]") {
  for (std::string name : {"example-n8.device.json", "crusher.json"}) {
    Device d = assetDevice(name);
    InlineRunner inl;
    DesignState s = runOptimizer(d, 3, inl);
    CheckReport r = checkDesign(d, realizeDesign(d, s));
    for (const auto& i : r.issues) INFO(i.message);
    CHECK(r.valid());
  }
}

TEST_CASE("the same seed gives the same design, whatever the thread count", "[optim]") {
  Device d = assetDevice("example-n8.device.json");
  InlineRunner inl;
  ThreadPool pool(2);
  DesignState a = runOptimizer(d, 11, inl), b = runOptimizer(d, 11, inl), c = runOptimizer(d, 11, pool);
  CHECK(sameState(a, b));
  CHECK(sameState(a, c));
  DesignState other = runOptimizer(d, 12, inl);
  CHECK_FALSE(sameState(a, other));
}

TEST_CASE("every thread schedule gives the same design with any thread count", "[optim][threads]") {
  // Homes: each replica (state and cost cache) runs on its home thread unless the other is idle;
  // shared: any free thread takes the next chain; adaptive: homes from homesFromParts active parts
  // (4 here, so that example-n8 switches in mid-search). Neither which thread ran a chain nor the
  // number of threads changes the design.
  Device d = assetDevice("example-n8.device.json");
  OptimizerOptions o;
  o.seed = 11;
  o.homesFromParts = 4;
  InlineRunner inl;
  const DesignState one = runOptimizer(d, o, inl);
  for (int threads : {1, 2, 3}) {
    for (ThreadSchedule schedule :
         {ThreadSchedule::Homes, ThreadSchedule::Shared, ThreadSchedule::Adaptive}) {
      INFO(threads << " threads, schedule " << int(schedule));
      ThreadPool pool(threads);
      OptimizerOptions oa = o;
      oa.schedule = schedule;
      oa.timings = threads == 2; // the timed batches take the same paths
      oa.timingsTrace = threads == 2;
      CHECK(sameState(one, runOptimizer(d, oa, pool)));
    }
  }
}

TEST_CASE("the adaptive schedule runs small stages on the shared queue and large ones at home",
          "[optim][threads]") {
  Device d = assetDevice("example-n8.device.json");
  OptimizerOptions o;
  o.seed = 11;
  o.homesFromParts = 4;
  o.timings = true;
  o.timingsTrace = true;
  ThreadPool pool(2);
  Optimizer opt(d, o);
  opt.begin(initialState(d));
  for (int i = 0; i < 20000 && !opt.iterate(pool); ++i) {
  }
  REQUIRE(opt.converged());
  const OptimizerTimings& t = opt.timings();
  REQUIRE(!t.trace.empty());
  int homed = 0, shared = 0, wrong = 0;
  for (const auto& b : t.trace) {
    (b.homed ? homed : shared)++;
    wrong += b.homed != (b.parts >= 4);
    CHECK(b.cpu.size() == size_t(o.chains));
  }
  CHECK(homed > 0);
  CHECK(shared > 0);
  CHECK(wrong == 0);
  CHECK(t.homedBatches >= uint64_t(homed));
  CHECK(t.idealCpu > 0);
  CHECK(t.makespanCpu >= t.idealCpu * 0.999);
}

TEST_CASE("a stuck stage restarts the search; the design stays deterministic and valid", "[optim]") {
  // A budget of 16 iterations (one block) forces stalls on crusher's later stages: full restarts
  // only (backtrackStages 0), or back-offs of a few stages first, with the stalled part moved
  // earlier (the default) or in the largest-first order.
  Device d = assetDevice("crusher.json");
  for (auto [backtrack, promote] : {std::pair{0, false}, std::pair{2, false}, std::pair{2, true}}) {
    INFO("backtrackStages " << backtrack << ", promoteStalled " << promote);
    auto run = [&, backtrack = backtrack, promote = promote](TaskRunner& runner, uint64_t budget,
                                                             OptimizerProgress& p) {
      OptimizerOptions o;
      o.seed = 5;
      o.restartIterations = budget;
      o.backtrackStages = backtrack;
      o.promoteStalled = promote;
      return runOptimizer(d, o, runner, 20000, &p);
    };
    InlineRunner inl;
    ThreadPool pool(2);
    OptimizerProgress p1, p2, p0;
    DesignState a = run(inl, 16, p1), b = run(pool, 16, p2), plain = run(inl, 0, p0);
    CHECK(p1.restarts + p1.backtracks > 0);
    CHECK((backtrack == 0 ? p1.backtracks == 0 : p1.backtracks > 0));
    CHECK(p1.restarts == p2.restarts);
    CHECK(p1.backtracks == p2.backtracks);
    CHECK(p1.promotions == p2.promotions);
    CHECK((promote ? p1.promotions > 0 : p1.promotions == 0));
    CHECK(p0.restarts + p0.backtracks == 0);
    CHECK(sameState(a, b));
    CheckReport r = checkDesign(d, realizeDesign(d, a));
    for (const auto& i : r.issues) INFO(i.message);
    CHECK(r.valid());
  }
}

TEST_CASE("an edit while paused turns restarts off: the user's layout is kept", "[optim]") {
  Device d = assetDevice("crusher.json");
  OptimizerOptions o;
  o.seed = 5;
  o.restartIterations = 16;
  Optimizer opt(d, o);
  opt.begin(initialState(d));
  InlineRunner inl;
  opt.iterate(inl);
  const int before = opt.restarts();
  opt.restartFrom(opt.bestState());
  for (int i = 0; i < 20000 && !opt.iterate(inl); ++i) {
  }
  CHECK(opt.restarts() == before);
}

TEST_CASE("the planner move gives a fixed layout its order and paths", "[optim][plan][threads]") {
  // A valid layout with every pose locked, but the order reversed and every part approaching
  // sideways: only the order and the paths are left to find.
  Device d = assetDevice("example-n8.device.json");
  auto valid = readDesignFile(assetPath("devices/example-n8.design.json"), d);
  REQUIRE(valid);
  DesignState start = stateFromDesign(d, valid.value());
  for (size_t c = 0; c < d.components.size(); ++c) {
    auto& cs = start.components[c];
    Lock& l = d.components[c].lock;
    l.x = cs.position.x();
    l.y = cs.position.y();
    l.z = cs.position.z();
    l.rotation = cs.rotation;
    approachAngles(Vec3(1, 0, 0), cs.alpha, cs.beta);
  }
  std::reverse(start.order.begin(), start.order.end());
  REQUIRE_FALSE(checkDesign(d, realizeDesign(d, start)).valid());

  InlineRunner inl;
  OptimizerOptions with;
  with.planInterval = 1;
  Optimizer opt(d, with);
  opt.begin(start);
  // The first iteration launches the plan of the best chain (beside the blocks that follow); the
  // next plan point applies it, and the chain it was made for is assembled.
  CHECK_FALSE(opt.iterate(inl));
  CHECK(opt.progress().planMoves == 0);
  CHECK(opt.iterate(inl));
  CHECK(opt.progress().planMoves == 1);
  CHECK(opt.progress().planMovesFound == 1);
  const DesignState planned = opt.bestState();
  CHECK(checkDesign(d, realizeDesign(d, planned)).valid());
  for (size_t c = 0; c < d.components.size(); ++c)
    CHECK(planned.components[c].position.isApprox(start.components[c].position, 1e-12));

  // On two threads a pool worker plans beside the blocks: the same plan, at the same iteration.
  ThreadPool pool(2);
  Optimizer beside(d, with);
  beside.begin(start, &pool);
  CHECK_FALSE(beside.iterate(pool));
  CHECK(beside.iterate(pool));
  CHECK(beside.progress().planMovesFound == 1);
  const DesignState planned2 = beside.bestState();
  CHECK(planned2.order == planned.order);
  for (size_t c = 0; c < d.components.size(); ++c) {
    CHECK(planned2.components[c].alpha == planned.components[c].alpha);
    CHECK(planned2.components[c].beta == planned.components[c].beta);
  }

  OptimizerOptions without = with;
  without.planInterval = 0;
  Optimizer plain(d, without);
  plain.begin(start);
  CHECK_FALSE(plain.iterate(inl)); // one step of the chains does not reorder eight parts
  CHECK(plain.progress().planMoves == 0);
}

TEST_CASE("temperatures form a geometric ladder from 1 to beta_N and stay ordered", "[optim]") {
  Device d = assetDevice("chirpy.json");
  OptimizerOptions o;
  Optimizer opt(d, o);
  opt.begin(initialState(d));
  auto b0 = opt.betas();
  REQUIRE(b0.size() == 10);
  CHECK(b0.front() == Approx(1.0));
  CHECK(b0.back() == Approx(0.001));
  for (size_t k = 1; k + 1 < b0.size(); ++k) CHECK(b0[k] * b0[k] == Approx(b0[k - 1] * b0[k + 1]));
  InlineRunner inl;
  for (int i = 0; i < 300 && !opt.iterate(inl); ++i) {
  }
  auto b = opt.betas();
  CHECK(b.front() == Approx(1.0));
  for (size_t k = 1; k < b.size(); ++k) CHECK(b[k] < b[k - 1]);
}

TEST_CASE("a design job can be paused, edited, resumed and cancelled, repeatedly", "[optim][job]") {
  auto d = std::make_shared<const Device>(assetDevice("chirpy.json"));
  for (int round = 0; round < 3; ++round) {
    DesignJobOptions o;
    o.threads = 2;
    o.snapshotInterval = 0.0;
    o.optimizer.seed = uint64_t(round + 1);
    DesignJob job(d, initialState(*d), o);
    job.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    job.pause();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    auto snap = job.snapshot();
    REQUIRE(snap);
    if (!job.finished()) {
      CHECK(job.state() == JobState::Paused);
      DesignState edited = snap->state;
      edited.components[0].position += Vec3(1, 0, 0); // the user nudges a part while paused
      job.applyEdit(edited);
      job.resume();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      job.cancel();
    }
    job.wait();
    CHECK(job.finished());
    bool sawFinished = false;
    for (const auto& e : job.drainEvents()) sawFinished |= e.kind == JobEventKind::Finished;
    CHECK(sawFinished);
    CHECK(job.result().components.size() == d->components.size());
  }
}

TEST_CASE("a job converges and reports progress; a hopeless one stalls and names parts", "[optim][job]") {
  auto d = smallDevice();
  DesignJobOptions o;
  DesignJob job(d, initialState(*d), o);
  CHECK_FALSE(job.waitFor(0.0)); // not started: not ended
  job.start();
  int polls = 0;
  while (!job.waitFor(0.05)) ++polls; // the CLI's loop: returns as soon as the worker ends
  CHECK(job.finished());
  CHECK(polls < 600);
  job.wait();
  REQUIRE(job.state() == JobState::Converged);
  CHECK(checkDesign(*d, realizeDesign(*d, job.result())).valid());

  // Two parts that each fill the enclosure's width: they can never both fit.
  Device crowded = deviceFromJson(kSmallBox);
  crowded.components[1].boxes[0].box = Aabb(Vec3(-45, -36, 0), Vec3(45, 36, 30));
  crowded.components[1].rotations = RotationSet::None;
  crowded.components[0].boxes[0].box = Aabb(Vec3(-45, -36, 0), Vec3(45, 36, 30));
  auto cd = std::make_shared<const Device>(std::move(crowded));
  DesignJobOptions so;
  so.stallSeconds = 0.3;
  so.timeLimit = 3.0;
  DesignJob hopeless(cd, initialState(*cd), so);
  hopeless.start();
  hopeless.wait();
  CHECK(hopeless.state() == JobState::TimeLimit);
  bool stalled = false;
  for (const auto& e : hopeless.drainEvents())
    if (e.kind == JobEventKind::Stalled) {
      stalled = true;
      CHECK_FALSE(e.components.empty());
    }
  CHECK(stalled);
}
