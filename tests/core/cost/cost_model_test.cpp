#include "core/cost/cost_model.h"

#include "../model_fixtures.h"
#include "core/base/rng.h"
#include "core/check/checker.h"
#include "random_state.h"

using namespace mw;
using namespace mw::test;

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

TEST_CASE(
    "with access ports and keep-outs, cost validity still implies the checker's, near valid designs too",
    "[cost][access][keepout]") {
  struct Case {
    const char* device;
    const char* design; // a valid design to perturb, or nullptr for random states only
  };
  int costValid = 0, checkerInvalid = 0;
  for (const Case& k :
       {Case{"access-port.device.json", "access-port.design.json"},
        Case{"keepout-l.device.json", "keepout-l.design.json"}, Case{"crusher-access.json", nullptr},
        Case{"clumsy-access.json", nullptr}, Case{"ushape-n8.json", nullptr}}) {
    Device d = assetDevice(k.device);
    CostModel model(d);
    Rng rng(21);
    DesignState base = k.design ? stateFromDesign(d, assetDesign(k.design, d)) : initialState(d);
    for (int trial = 0; trial < 40; ++trial) {
      DesignState s = k.design ? base : randomState(d, rng);
      if (k.design && trial > 0) { // small moves and turns around the valid design
        int c = rng.below(int(d.components.size()));
        auto& cs = s.components[size_t(c)];
        cs.position += Vec3(rng.gauss(), rng.gauss(), 0.3 * rng.gauss()) * rng.uniform(0, 6);
        if (rng.chance(0.3)) {
          const auto& rots = d.components[size_t(c)].rotationChoices();
          cs.rotation = rots[size_t(rng.below(int(rots.size())))];
        }
        applyLocks(d, c, cs);
      }
      CostCache cache;
      cache.reset(model, s, std::vector<uint8_t>(d.components.size(), 1));
      CheckReport r = checkDesign(d, realizeDesign(d, s, model.options().mount, model.options().path));
      std::string why;
      for (const auto& i : r.issues) why += i.message + "\n";
      INFO(k.device << " trial " << trial << "\n" << why);
      if (cache.valid()) {
        ++costValid;
        REQUIRE(r.valid());
      }
      if (!r.valid()) {
        ++checkerInvalid;
        REQUIRE(cache.total() > 0);
      }
    }
    if (k.design) { // the unperturbed design is valid in both judgements
      CostCache cache;
      cache.reset(model, base, std::vector<uint8_t>(d.components.size(), 1));
      CHECK(cache.valid());
    }
  }
  CHECK(costValid > 0);
  CHECK(checkerInvalid > 0);
}

TEST_CASE("the access terms: reach excess in the self term, corridors in the pair terms", "[cost][access]") {
  Device d = assetDevice("access-port.device.json");
  CostModel model(d);
  DesignState s = stateFromDesign(d, assetDesign("access-port.design.json", d));
  const int a = d.indexOf("a"), b = d.indexOf("b");
  PlacedComponent pa, pb;
  model.place(a, s.components[size_t(a)], pa);
  model.place(b, s.components[size_t(b)], pb);
  REQUIRE(pb.access.size() == 1);
  const double selfOk = model.selfTerm(pb).cost;
  // Pulled 10 mm in: the port's face is 12 mm from the outside (reach 4): o(-8) and more.
  ComponentState deep = s.components[size_t(b)];
  deep.position.x() -= 10;
  PlacedComponent pd;
  model.place(b, deep, pd);
  REQUIRE(pd.access[0].excess() == Approx(8.0));
  TermValue t = model.selfTerm(pd);
  REQUIRE(t.cost >= model.overlap()(-8.0) + selfOk - 1e-9);
  REQUIRE(t.worst >= 8.0 - 1e-9);
  // a moved outside the case, into b's corridor beyond the wall: the pair term costs, in either order.
  ComponentState in = s.components[size_t(a)];
  in.position = Vec3(100, 0, 16);
  PlacedComponent pi;
  model.place(a, in, pi);
  REQUIRE(model.pairTerm(pi, pb).cost == Approx(model.pairTerm(pb, pi).cost).epsilon(1e-12));
  REQUIRE(model.pairTerm(pi, pb).worst > 0.05);
  REQUIRE(model.pairTerm(pa, pb).worst == 0.0);
}
