#include "core/cost/cost_model.h"

#include "../model_fixtures.h"
#include "core/base/rng.h"
#include "core/check/checker.h"

using namespace mw;
using namespace mw::test;

namespace {

DesignState randomState(const Device& d, Rng& rng) {
  DesignState s = initialState(d);
  Aabb in;
  for (const auto& v : d.enclosure.inner().vertices) in.extend(v);
  for (size_t c = 0; c < d.components.size(); ++c) {
    auto& cs = s.components[c];
    for (int a = 0; a < 3; ++a) cs.position[a] = rng.uniform(in.lo[a], in.hi[a]);
    const auto& rots = d.components[c].rotationChoices();
    cs.rotation = rots[size_t(rng.below(int(rots.size())))];
    cs.alpha = -kPi / 2 + rng.uniform(-0.3, 0.3);
    cs.beta = rng.uniform(-kPi, kPi);
    applyLocks(d, int(c), cs);
  }
  for (size_t i = s.order.size(); i > 1; --i) std::swap(s.order[i - 1], s.order[size_t(rng.below(int(i)))]);
  return s;
}

} // namespace

TEST_CASE("a clear design costs nothing and is valid in both judgements", "[cost]") {
  Device d = deviceFromJson(kSmallBox);
  CostModel model(d);
  DesignState s = initialState(d);
  s.components[0].position = Vec3(40, 40, 12);
  s.components[1].position = Vec3(40, 40, 24);
  s.order = {0, 1};
  CostCache cache;
  cache.reset(model, s, std::vector<uint8_t>(2, 1));
  REQUIRE(cache.total() == Approx(0.0).margin(1e-12));
  REQUIRE(cache.valid());
  REQUIRE(checkDesign(d, realizeDesign(d, s)).valid());
  // Reverse the order: the board's sweep now hits the cell.
  s.order = {1, 0};
  cache.update(s, {}, true);
  REQUIRE(cache.total() > 0);
  REQUIRE(!cache.valid());
  REQUIRE(!checkDesign(d, realizeDesign(d, s)).valid());
}

TEST_CASE("cost validity implies the checker's on random designs, and the checker's invalidity implies "
          "positive cost",
          "[cost]") {
  for (const char* name : {"crusher.json", "example-n8.device.json"}) {
    Device d = assetDevice(name);
    CostModel model(d);
    Rng rng(5);
    int agreeInvalid = 0;
    for (int trial = 0; trial < 40; ++trial) {
      DesignState s = randomState(d, rng);
      CostCache cache;
      cache.reset(model, s, std::vector<uint8_t>(d.components.size(), 1));
      CheckReport r = checkDesign(d, realizeDesign(d, s, model.options().mount, model.options().path));
      if (cache.valid()) REQUIRE(r.valid());
      if (!r.valid()) {
        REQUIRE(cache.total() > 0);
        ++agreeInvalid;
      }
    }
    REQUIRE(agreeInvalid > 0); // random designs are (almost always) invalid
  }
}

TEST_CASE("incremental updates equal a fresh evaluation, and roll back exactly", "[cost]") {
  Device d = assetDevice("crusher.json");
  CostModel model(d);
  Rng rng(9);
  DesignState s = randomState(d, rng);
  std::vector<uint8_t> active(d.components.size(), 1);
  active[2] = 0; // an inactive component (incremental stages) is left out of every term
  CostCache cache;
  cache.reset(model, s, active);
  for (int step = 0; step < 60; ++step) {
    DesignState before = s;
    double totalBefore = cache.total();
    std::vector<int> changed;
    bool orderChanged = false;
    int c = rng.below(int(d.components.size()));
    if (rng.chance(0.3)) {
      std::swap(s.order[size_t(rng.below(int(s.order.size())))],
                s.order[size_t(rng.below(int(s.order.size())))]);
      orderChanged = true;
    } else {
      s.components[size_t(c)].position += Vec3(rng.gauss(), rng.gauss(), rng.gauss()) * 5.0;
      applyLocks(d, c, s.components[size_t(c)]);
      changed.push_back(c);
    }
    double t = cache.update(s, changed, orderChanged);
    CostCache fresh;
    fresh.reset(model, s, active);
    REQUIRE(t == Approx(fresh.total()).epsilon(1e-9).margin(1e-9));
    REQUIRE(cache.valid() == fresh.valid());
    for (int k = 0; k < int(d.components.size()); ++k)
      REQUIRE(cache.componentCost(k) == Approx(fresh.componentCost(k)).epsilon(1e-9).margin(1e-9));
    if (rng.chance(0.5)) {
      cache.rollback();
      s = before;
      REQUIRE(cache.total() == totalBefore);
    } else {
      cache.commit();
    }
  }
  PlacedComponent scratch;
  for (int k = 0; k < int(d.components.size()); ++k)
    REQUIRE(cache.trialComponentCost(k, s.components[size_t(k)], scratch) ==
            Approx(cache.componentCost(k)).epsilon(1e-9).margin(1e-9));
}
