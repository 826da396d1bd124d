#include "core/optim/balance_refiner.h"

#include "../model_fixtures.h"
#include "core/check/checker.h"
#include "core/optim/design_job.h"
#include "core/optim/optimizer.h"

using namespace mw;
using namespace mw::test;

namespace {

DesignState converged(const Device& d, uint64_t seed) {
  OptimizerOptions o;
  o.seed = seed;
  Optimizer opt(d, o);
  opt.begin(initialState(d));
  InlineRunner inl;
  for (int i = 0; i < 20000 && !opt.iterate(inl); ++i) {
  }
  REQUIRE(opt.converged());
  return opt.bestState();
}

double distanceOf(const Device& d, const DesignState& s) {
  return *centerOfMass(d, realizeDesign(d, s)).balanceDistance;
}

void requireValid(const Device& d, const DesignState& s, const std::string& tag) {
  const Design g = realizeDesign(d, s);
  CheckReport r = checkDesign(d, g);
  for (const auto& i : r.issues) INFO(i.message);
  REQUIRE(r.valid());
  const int shared = sharedVerdict(d, g, tag);
  if (shared >= 0) REQUIRE(shared == 0); // ../shared absent: our checker's verdict stands alone
}

// kSmallBox with a goal in a corner of the floor.
Device smallWithGoal() {
  Device d = deviceFromJson(kSmallBox);
  BalanceGoal g;
  g.target = Vec3(10, 10, 0);
  g.axes = Vec3(1, 1, 2);
  d.balance = g;
  return d;
}

} // namespace

TEST_CASE("the refiner lowers clumsy's goal distance and returns a valid design", "[balance][slow]") {
  Device d = assetDevice("clumsy.json");
  REQUIRE(d.balance);
  for (auto m : {"motor_left", "battery_2x18650", "controller"})
    REQUIRE(d.components[size_t(d.indexOf(m))].massGrams);
  const DesignState start = converged(d, 1);
  BalanceRefinerOptions o;
  o.maxProposals = 600;
  o.timeBudget = 0; // the budget is the proposal count: the same result on any machine
  auto r = refineBalance(d, start, *d.balance, o);
  REQUIRE(r.isOk());
  requireValid(d, r->state, "balance_clumsy");
  REQUIRE(r->startDistance == Approx(distanceOf(d, start)).epsilon(1e-9));
  REQUIRE(r->distance == Approx(distanceOf(d, r->state)).epsilon(1e-9));
  REQUIRE(r->distance < r->startDistance);
  REQUIRE(r->objective < r->startObjective);
  REQUIRE(r->proposals == 600);
  REQUIRE(r->improvements > 0);
  // Locked parts stay where the device puts them.
  for (size_t c = 0; c < d.components.size(); ++c) {
    const Lock& lock = d.components[c].lock;
    for (int a = 0; a < 3; ++a)
      if (lock.locksPosition(a)) REQUIRE(r->state.components[c].position[a] == lock.value(a));
    if (lock.rotation) REQUIRE(r->state.components[c].rotation == *lock.rotation);
  }
}

TEST_CASE("the refiner never returns an invalid design nor a larger distance", "[balance]") {
  Device d = smallWithGoal();
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    INFO("seed " << seed);
    const DesignState start = converged(d, seed);
    BalanceRefinerOptions o;
    o.seed = seed;
    o.maxProposals = 300;
    o.timeBudget = 0;
    int improvements = 0;
    double last = kInf;
    auto r = refineBalance(d, start, *d.balance, o, nullptr, [&](const BalanceResult& b) {
      ++improvements;
      // Every reported improvement is itself a valid design no farther than the start.
      REQUIRE(b.distance <= b.startDistance);
      REQUIRE(checkDesign(d, realizeDesign(d, b.state)).valid());
      REQUIRE(b.objective < last);
      last = b.objective;
    });
    REQUIRE(r.isOk());
    REQUIRE(improvements == r->improvements);
    requireValid(d, r->state, "balance_small_" + std::to_string(seed));
    REQUIRE(r->distance <= r->startDistance);
    REQUIRE(distanceOf(d, r->state) <= distanceOf(d, start) + 1e-9);
  }
}

TEST_CASE("the refiner is deterministic for a seed", "[balance][slow]") {
  Device d = assetDevice("clumsy.json");
  const DesignState start = converged(d, 2);
  BalanceRefinerOptions o;
  o.seed = 5;
  o.maxProposals = 100; // run three times; 100 proposals already include accepted moves
  o.timeBudget = 0;
  auto a = refineBalance(d, start, *d.balance, o);
  auto b = refineBalance(d, start, *d.balance, o);
  REQUIRE(a.isOk());
  REQUIRE(b.isOk());
  REQUIRE(sameState(a->state, b->state));
  REQUIRE(a->distance == b->distance);
  REQUIRE(a->accepted == b->accepted);
  o.seed = 6;
  auto c = refineBalance(d, start, *d.balance, o);
  REQUIRE(c.isOk());
  REQUIRE(c->proposals == a->proposals);
}

TEST_CASE("the refiner refuses an invalid start and stops on cancel", "[balance]") {
  Device d = assetDevice("clumsy.json");
  const DesignState good = converged(d, 1);
  DesignState bad = good;
  // Every free part at the same spot: overlapping.
  for (size_t c = 0; c < d.components.size(); ++c)
    if (!d.components[c].lock.any()) bad.components[c].position = Vec3(0, 0, 60);
  auto r = refineBalance(d, bad, *d.balance);
  REQUIRE(!r.isOk());
  REQUIRE(r.status().kind() == ErrorKind::BadInput);
  REQUIRE_THAT(r.message(), Catch::Contains("the start design is not valid"));

  DesignState partial = good;
  partial.order.pop_back();
  REQUIRE_THAT(refineBalance(d, partial, *d.balance).message(),
               Catch::Contains("does not place every component"));

  CancelToken token;
  token.cancel();
  auto c = refineBalance(d, good, *d.balance, {}, &token);
  REQUIRE(c.isOk());
  REQUIRE(c->cancelled);
  REQUIRE(c->proposals == 0);
  REQUIRE(sameState(c->state, good));
}

TEST_CASE("a design job refines the balance after convergence when the device has a goal",
          "[balance][slow]") {
  auto d = std::make_shared<const Device>(assetDevice("clumsy.json"));
  DesignJobOptions o;
  o.optimizer.seed = 3;
  o.balanceOptions.maxProposals = 200;
  o.balanceOptions.timeBudget = 0;
  DesignJob job(d, initialState(*d), o);
  job.start();
  job.wait();
  REQUIRE(job.state() == JobState::Converged);
  auto b = job.balanceResult();
  REQUIRE(b);
  REQUIRE(b->proposals == 200);
  REQUIRE(sameState(job.result(), b->state));
  REQUIRE(b->distance <= b->startDistance);
  requireValid(*d, job.result(), "balance_job");
  REQUIRE(!job.snapshot()->balancing);
  REQUIRE(sameState(job.snapshot()->state, b->state));

  DesignJobOptions off = o;
  off.balance = false;
  DesignJob plain(d, initialState(*d), off);
  plain.start();
  plain.wait();
  REQUIRE(!plain.balanceResult());
}
