// The optimizer's search statistics and the gradient-step options measured in docs/benchmarks.md
// (session 16): collectStats never changes the design, the ablations touch only the chains they
// name, and the coldest chain's gradient polish (polishSteps) runs, is deterministic and ends valid.
#include "core/optim/optimizer.h"

#include "../model_fixtures.h"
#include "core/check/checker.h"

using namespace mw;
using namespace mw::test;

namespace {

struct Run {
  DesignState state;
  SearchReport report;
};

Run runToConvergence(const Device& d, const OptimizerOptions& o, int maxBlocks = 20000) {
  Optimizer opt(d, o);
  InlineRunner inl;
  opt.begin(initialState(d));
  for (int i = 0; i < maxBlocks && !opt.iterate(inl); ++i) {
  }
  REQUIRE(opt.converged());
  return {opt.bestState(), opt.searchReport()};
}

void requireValid(const Device& d, const DesignState& s) {
  CheckReport r = checkDesign(d, realizeDesign(d, s));
  for (const auto& i : r.issues) INFO(i.message);
  CHECK(r.valid());
}

} // namespace

TEST_CASE("search statistics never change the design", "[optim][stats]") {
  Device d = assetDevice("crusher.json");
  for (SearchMethod m : {SearchMethod::PtOnly, SearchMethod::Interleaved}) {
    OptimizerOptions o;
    o.method = m;
    o.seed = 2;
    Run off = runToConvergence(d, o);
    o.collectStats = true;
    Run on = runToConvergence(d, o);
    CHECK(sameState(off.state, on.state));
    CHECK(off.report.slots.empty());
    REQUIRE(on.report.slots.size() == size_t(o.chains));
    const SearchStats& t = on.report.total;
    CHECK(t.iterations > 0);
    CHECK(t.proposals == t.iterations);
    CHECK(t.proposalsAccepted <= t.proposals);
    CHECK(t.blockSeconds >= t.gradientStepSeconds);
    CHECK(t.gradientStepSeconds >= t.gradientSeconds);
    CHECK(t.gradientAccepted <= t.gradientSteps);
    if (m == SearchMethod::PtOnly) CHECK(t.gradientSteps == 0);
    if (m == SearchMethod::Interleaved) CHECK(t.gradientSteps > 0);
  }
}

TEST_CASE("the gradient-step ablations touch only the chains they name", "[optim][stats]") {
  Device d = assetDevice("crusher.json");
  OptimizerOptions o;
  o.method = SearchMethod::Interleaved;
  o.collectStats = true;
  o.seed = 1;
  o.gradientChains = GradientChains::Coldest;
  Run cold = runToConvergence(d, o);
  requireValid(d, cold.state);
  for (size_t k = 1; k < cold.report.slots.size(); ++k) CHECK(cold.report.slots[k].gradientSteps == 0);
  o.gradientChains = GradientChains::Hot;
  Run hot = runToConvergence(d, o);
  requireValid(d, hot.state);
  for (size_t k = 0; k < hot.report.slots.size() / 2; ++k) CHECK(hot.report.slots[k].gradientSteps == 0);
  CHECK(hot.report.total.gradientSteps > 0);
  o.gradientChains = GradientChains::All;
  o.gradientFixedStep = 0.05;
  Run fixed = runToConvergence(d, o);
  requireValid(d, fixed.state);
  CHECK(fixed.report.total.gradientAccepted ==
        fixed.report.total.gradientSteps - fixed.report.total.gradientFlat);
  o.gradientFixedStep = 0.0;
  o.gradientBelowPenetration = 0.0; // never: the search is PT's, with a gradient nowhere
  Run never = runToConvergence(d, o);
  CHECK(never.report.total.gradientSteps == 0);
}

TEST_CASE("the coldest chain's gradient polish runs, is deterministic and ends valid", "[optim][stats]") {
  for (std::string name : {"crusher.json", "example-n8.device.json"}) {
    Device d = assetDevice(name);
    OptimizerOptions o;
    o.polishSteps = 8;
    o.collectStats = true;
    o.seed = 3;
    Run a = runToConvergence(d, o), b = runToConvergence(d, o);
    CHECK(sameState(a.state, b.state));
    requireValid(d, a.state);
    // Only the coldest chain polishes, and it did.
    CHECK(a.report.slots[0].gradientSteps > 0);
    for (size_t k = 1; k < a.report.slots.size(); ++k) CHECK(a.report.slots[k].gradientSteps == 0);
  }
}
