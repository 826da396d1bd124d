#include "core/cost/cost_gradient.h"

#include "../model_fixtures.h"
#include "core/base/rng.h"
#include "core/optim/optimizer.h"
#include "random_state.h"

#include <algorithm>
#include <cmath>

using namespace mw;
using namespace mw::test;

namespace {

std::vector<StateVar> allVars(const Device& d) {
  std::vector<StateVar> vars;
  for (int c = 0; c < int(d.components.size()); ++c)
    for (int w = 0; w < 5; ++w)
      if (w >= 3 || !d.components[size_t(c)].lock.locksPosition(w)) vars.push_back({c, w});
  return vars;
}

struct Agreement {
  int compared = 0, kinked = 0, nonzero = 0;
  double worst = 0.0; // largest relative error among the compared variables
};

// Compares the analytic gradient with central differences, Richardson-extrapolated from steps h and
// 2h (error O(h^4)). A variable whose two central differences disagree by far more than smooth
// curvature allows (a kink within the step: J is not C^1 there), or whose component the gradient
// reports as tied, is counted, not compared. The relative error of a variable is taken against
// max(|g|, 1e-3 |g|_inf, 1, 1e6 x the reference's rounding error): the differences of component
// terms of 1e5 over an angle step of 1e-6 carry ~1e-5 of rounding.
void compare(const Device& d, const CostModel& model, const DesignState& s, Agreement& out) {
  CostCache cache;
  cache.reset(model, s, std::vector<uint8_t>(d.components.size(), 1));
  const auto vars = allVars(d);
  GradientReport report;
  const Eigen::VectorXd ga = costGradient(cache, s, vars, {}, &report);
  const Eigen::VectorXd g1 = numericCostGradient(cache, s, vars, 1e-4, 1e-6);
  const Eigen::VectorXd g2 = numericCostGradient(cache, s, vars, 2e-4, 2e-6);
  const Eigen::VectorXd ref = (4.0 * g1 - g2) / 3.0;
  const double norm = ref.size() ? ref.cwiseAbs().maxCoeff() : 0.0;
  for (size_t i = 0; i < vars.size(); ++i) {
    const Eigen::Index k = Eigen::Index(i);
    // Below this the reference is rounding: ~4 ulp of the component's terms over the step.
    const double h = vars[i].which < 3 ? 1e-4 : 1e-6;
    const double rounding = 1e6 * 4 * 2.2e-16 * std::abs(cache.componentCost(vars[i].comp)) / h;
    const double scale = std::max({std::abs(ref[k]), 1e-3 * norm, 1.0, rounding});
    const bool tied = std::count(report.nonSmooth.begin(), report.nonSmooth.end(), vars[i].comp) > 0;
    if (tied || std::abs(g1[k] - g2[k]) > 1e-5 * scale) {
      ++out.kinked;
      continue;
    }
    ++out.compared;
    if (std::abs(ref[k]) > 1e-9) ++out.nonzero;
    const double rel = std::abs(ga[k] - ref[k]) / scale;
    if (rel > 1e-6) {
      INFO("component " << vars[i].comp << " variable " << vars[i].which << ": analytic " << ga[k]
                        << ", numeric " << ref[k] << " (h: " << g1[k] << ", 2h: " << g2[k] << ")");
      CHECK(rel <= 1e-6);
    }
    out.worst = std::max(out.worst, rel);
  }
}

} // namespace

TEST_CASE("the analytic gradient of J equals central differences on random states where J is C1",
          "[cost][gradient]") {
  // Mounts, slides, access ports and keep-outs: every ShapeRole and slack kind of cost_terms.h.
  for (const char* name : {"example-n8.device.json", "crusher-access.json", "keepout-l.device.json",
                           "access-port.device.json", "ushape-n8.json"}) {
    INFO(name);
    Device d = assetDevice(name);
    CostModel model(d);
    Rng rng(17);
    Agreement agree;
    for (int trial = 0; trial < 6; ++trial) compare(d, model, randomState(d, rng), agree);
    WARN(name << ": " << agree.compared << " variables compared (" << agree.nonzero << " with a slope), "
              << agree.kinked << " at a kink; worst relative error " << agree.worst);
    // Random states overlap a lot: most variables have a slope, and most are at no kink.
    CHECK(agree.nonzero > agree.compared / 3);
    CHECK(agree.compared >= 4 * agree.kinked);
    CHECK(agree.worst <= 1e-6);
  }
}

TEST_CASE("the gradient of J also holds near contact, inside the margin band", "[cost][gradient]") {
  // A valid design nudged: terms sit in the cubic band [0, eps) and in shallow overlaps.
  for (const char* dev : {"access-port.device.json", "keepout-l.device.json"}) {
    const std::string design = std::string(dev).replace(std::string(dev).find(".device"), 7, ".design");
    Device d = assetDevice(dev);
    CostModel model(d);
    DesignState base = stateFromDesign(d, assetDesign(design, d));
    Rng rng(3);
    Agreement agree;
    for (int trial = 0; trial < 10; ++trial) {
      DesignState s = base;
      for (size_t c = 0; c < d.components.size(); ++c) {
        s.components[c].position += Vec3(rng.gauss(), rng.gauss(), rng.gauss()) * 1.5;
        s.components[c].alpha += 0.05 * rng.gauss();
        applyLocks(d, int(c), s.components[c]);
      }
      compare(d, model, s, agree);
    }
    WARN(dev << ": " << agree.compared << " compared, " << agree.nonzero << " with a slope, " << agree.kinked
             << " at a kink; worst relative error " << agree.worst);
    CHECK(agree.nonzero > 0);
    CHECK(agree.worst <= 1e-6);
  }
}

TEST_CASE("a gradient only of the asked-for variables, zero where nothing is within the margin",
          "[cost][gradient]") {
  Device d = deviceFromJson(kSmallBox);
  CostModel model(d);
  DesignState s = initialState(d);
  s.components[0].position = Vec3(40, 40, 12);
  s.components[1].position = Vec3(40, 40, 24);
  s.order = {0, 1};
  CostCache cache;
  cache.reset(model, s, std::vector<uint8_t>(2, 1));
  REQUIRE(cache.total() == Approx(0.0).margin(1e-12));
  GradientReport report;
  Eigen::VectorXd g = costGradient(cache, s, {{1, 2}, {1, 3}, {0, 0}}, {}, &report);
  REQUIRE(g.size() == 3);
  CHECK(g.cwiseAbs().maxCoeff() == 0.0);
  CHECK(report.witnesses == 0);
  // Reverse the order: the board's vertical sweep hits the cell. The penetration is across the
  // sweep, so the slope is in x and y, not z.
  s.order = {1, 0};
  cache.update(s, {}, true);
  REQUIRE(cache.total() > 0);
  g = costGradient(cache, s, {{0, 0}, {0, 1}, {1, 0}, {1, 1}}, {}, &report);
  CHECK(report.witnesses > 0);
  CHECK(g.cwiseAbs().maxCoeff() > 0.0);
}

TEST_CASE("interleaved search with the analytic gradient is deterministic and reaches a valid design",
          "[cost][gradient][optim]") {
  Device d = assetDevice("example-n8.device.json");
  auto run = [&](uint64_t seed) {
    OptimizerOptions o;
    o.seed = seed;
    o.method = SearchMethod::Interleaved;
    Optimizer opt(d, o);
    opt.begin(initialState(d));
    InlineRunner inl;
    for (int i = 0; i < 5000 && !opt.iterate(inl); ++i) {
    }
    REQUIRE(opt.converged());
    return opt.bestState();
  };
  DesignState a = run(4), b = run(4);
  REQUIRE(a.order == b.order);
  for (size_t c = 0; c < a.components.size(); ++c) {
    CHECK(a.components[c].position == b.components[c].position);
    CHECK(a.components[c].alpha == b.components[c].alpha);
    CHECK(a.components[c].rotation == b.components[c].rotation);
  }
}
