#include "core/plan/planner.h"

#include "tests/core/plan/plan_fixtures.h"

#include <algorithm>
#include <random>

using namespace mw;
using namespace mw::test;

namespace {

// Shuffles the order and replaces paths: missing ([pos, pos]), from a random point, or in from the
// side through a wall.
Design scramble(const Design& g, unsigned seed) {
  Design s = g;
  std::mt19937 rng(seed);
  std::shuffle(s.placements.begin(), s.placements.end(), rng);
  std::uniform_real_distribution<double> u(-300, 300);
  for (auto& p : s.placements) {
    switch (rng() % 3) {
    case 0:
      p.path = {p.position, p.position};
      break;
    case 1:
      p.path = {p.position + Vec3(u(rng), u(rng), u(rng)), p.position};
      break;
    default:
      p.path = {p.position + Vec3(300, 0, 0), p.position};
      break;
    }
  }
  return s;
}

std::vector<int> orderOf(const Design& g) {
  std::vector<int> o;
  for (const auto& p : g.placements) o.push_back(p.component);
  return o;
}

std::string issues(const CheckReport& r) {
  std::string s;
  for (const auto& i : r.issues) s += i.message + "\n";
  return s;
}

} // namespace

TEST_CASE("plan keeps a valid design's order and directions", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  REQUIRE(checkDesign(d, g).valid());
  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  CHECK(r->check.valid());
  CHECK(orderOf(r->design) == orderOf(g));
  for (const auto& s : r->steps) CHECK(s.source == "input");
}

TEST_CASE("plan turns scrambled orders and paths of the example into valid designs", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    Design s = scramble(g, seed);
    INFO("seed " << seed);
    REQUIRE_FALSE(checkDesign(d, s).valid());
    auto r = planAssembly(d, s);
    REQUIRE(r.isOk());
    REQUIRE(r->found);
    INFO(issues(r->check));
    REQUIRE(r->check.valid());
    REQUIRE(r->design.stats.valid);
    // The layout is untouched: same poses and mounts.
    for (const auto& p : r->design.placements) {
      const Placement* q = g.placementOf(p.component);
      CHECK((p.position - q->position).norm() == 0.0);
      CHECK(p.rotation == q->rotation);
      CHECK(r->design.mounts[size_t(p.component)].pieces.size() ==
            g.mounts[size_t(p.component)].pieces.size());
    }
    if (seed <= 2) expectSharedValid(d, r->design, "scrambled" + std::to_string(seed));
  }
}

TEST_CASE("plan repairs the shared example design", "[plan]") {
  const std::string dev = sharedPath("spec/examples/random-n8-f20.device.json");
  const std::string des = sharedPath("spec/examples/random-n8-f20.design.json");
  if (!exists(dev) || !exists(des)) MW_SKIP("../shared/spec/examples not found");
  auto d = readDeviceFile(dev);
  REQUIRE(d.isOk());
  auto g = readDesignFile(des, *d);
  REQUIRE(g.isOk());
  Design s = scramble(*g, 11);
  auto r = planAssembly(*d, s);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  INFO(issues(r->check));
  REQUIRE(r->check.valid());
  expectSharedValid(*d, r->design, "shared");
}

TEST_CASE("plan puts a part before the one stacked on it", "[plan]") {
  Device d = deviceFromJson(kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12);
  st.components[1].position = Vec3(40, 40, 23);
  st.order = {1, 0}; // the cell first: the board cannot get under it
  Design g = realizeDesign(d, st);
  REQUIRE_FALSE(checkDesign(d, g).valid());
  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  CHECK(orderOf(r->design) == std::vector<int>{0, 1});
  CHECK(r->check.valid());
  expectSharedValid(d, r->design, "stacked");
}

TEST_CASE("a screw blocked by a part orders the part after the screw", "[plan]") {
  Device d = deviceFromJson(kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12); // screws at (23, 28) and (57, 52), heads at z = 22
  st.components[1].position = Vec3(23, 28, 24); // the cell over screw 1
  st.order = {1, 0};
  Design g = realizeDesign(d, st);
  InsertionWorld w(d, g);
  CHECK(w.fastener(0, 0).parts == std::vector<int>{1});
  CHECK(w.fastener(0, 1).parts.empty());
  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  CHECK(orderOf(r->design) == std::vector<int>{0, 1});
  CHECK(r->check.valid());
}

TEST_CASE("a slide is the last path segment and its sweep orders the parts", "[plan]") {
  // "slider" comes down, then slides 8 mm along +y into place; "stop" stands where the slide
  // starts, so the slider must come first.
  Device d = deviceFromJson(R"({
    "format": "device/1", "name": "slides",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]},
    "margin": 1,
    "components": [
      {"id": "slider", "boxes": [{"min": [30,30,2], "max": [50,50,20]}], "mount": false, "rotations": "none",
       "slide": {"dir": [0,1,0], "length": 8}},
      {"id": "stop", "boxes": [{"min": [30,10,2], "max": [50,25,20]}], "mount": false, "rotations": "none"}
    ]})");
  Design g = originLayout(d, {1, 0});
  InsertionWorld w(d, g);
  CHECK(w.slide(0).parts == std::vector<int>{1}); // the stop stands where the slide starts
  CHECK(w.approach(0, Vec3(0, 0, -1), true).parts == std::vector<int>{1});
  CHECK(w.approach(1, Vec3(0, 0, -1), true).parts.empty());
  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  CHECK(orderOf(r->design) == std::vector<int>{0, 1});
  const auto& path = r->design.placementOf(0)->path;
  REQUIRE(path.size() == 3);
  CHECK((path[2] - path[1] - Vec3(0, 8, 0)).norm() < 1e-9);
  INFO(issues(r->check));
  CHECK(r->check.valid());
  expectSharedValid(d, r->design, "slide");
}

TEST_CASE("an interlocked layout has no straight plan and the blocked parts are named", "[plan]") {
  Device d = deviceFromJson(kInterlocked);
  Design g = originLayout(d, {0, 1, 2});
  CheckReport layout = checkDesign(d, g);
  for (const auto& i : layout.issues) CHECK(i.kind == IssueKind::Insertion); // only the order is wrong

  // The blocking graph straight down: each blocks the other.
  InsertionWorld w(d, g);
  BlockingGraph down = blockingGraph(w, Vec3(0, 0, -1));
  CHECK(down.blockedBy[0] == std::vector<int>{1});
  CHECK(down.blockedBy[1] == std::vector<int>{0});
  CHECK(down.blockedBy[2].empty());

  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  CHECK_FALSE(r->found);
  REQUIRE(r->stuck.size() == 2);
  CHECK(r->stuck[0].component == 0);
  CHECK(r->stuck[1].component == 1);
  CHECK(r->stuck[0].blockers == std::vector<int>{1});
  CHECK(r->stuck[1].blockers == std::vector<int>{0});
  CHECK_FALSE(r->stuck[0].noOrderHelps);
  INFO(r->explanation);
  CHECK(r->explanation.find("hook") != std::string::npos);
  CHECK(r->explanation.find("block") != std::string::npos);
  CHECK(r->explanation.find("after taking out free") != std::string::npos);
  CHECK(r->fineSweeps > 0); // the whole sphere was searched before giving up
  CHECK_FALSE(r->check.valid());
  CHECK_FALSE(r->design.stats.valid);

  // Without the roof the hook lifts out last: the same search finds a plan.
  Device open = d;
  open.components[0].boxes.pop_back();
  auto r2 = planAssembly(open, originLayout(open, {0, 1, 2}));
  REQUIRE(r2.isOk());
  CHECK(r2->found);
  CHECK(r2->check.valid());
}

TEST_CASE("a plan without explanations gives the same verdict and steps", "[plan]") {
  PlanOptions quiet;
  quiet.explainStuck = false;
  // Stuck: the same parts are left, unexplained.
  Device d = deviceFromJson(kInterlocked);
  Design g = originLayout(d, {0, 1, 2});
  auto full = planAssembly(d, g);
  auto bare = planAssembly(d, g, quiet);
  REQUIRE(full.isOk());
  REQUIRE(bare.isOk());
  CHECK_FALSE(bare->found);
  REQUIRE(bare->stuck.size() == full->stuck.size());
  for (size_t i = 0; i < bare->stuck.size(); ++i) CHECK(bare->stuck[i].component == full->stuck[i].component);
  CHECK(bare->explanation.empty());
  CHECK(bare->check.issues.empty());
  // Found: the same plan, checked.
  Device e = assetDevice("example-n8.device.json");
  Design s = scramble(assetDesign("example-n8.design.json", e), 1);
  auto a = planAssembly(e, s), b = planAssembly(e, s, quiet);
  REQUIRE(a.isOk());
  REQUIRE(b.isOk());
  REQUIRE(b->found);
  CHECK(b->check.valid());
  REQUIRE(a->steps.size() == b->steps.size());
  for (size_t i = 0; i < a->steps.size(); ++i) {
    CHECK(a->steps[i].component == b->steps[i].component);
    CHECK(a->steps[i].direction == b->steps[i].direction);
  }
}

TEST_CASE("the blocked-region arrangement finds a half-degree channel the samples miss", "[plan]") {
  Device d = deviceFromJson(kChannel);
  Design g = originLayout(d, {1, 0});
  PlanOptions sampled;
  sampled.arrangement = false; // candidates and the 3-degree grid only
  auto miss = planAssembly(d, g, sampled);
  REQUIRE(miss.isOk());
  CHECK_FALSE(miss->found);
  REQUIRE(miss->stuck.size() == 2);

  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  REQUIRE(r->found);
  CHECK(orderOf(r->design) == std::vector<int>{0, 1});
  CHECK(r->steps[1].source == "arrangement");
  CHECK(r->arrangementSweeps > 0);
  const Vec3 u = r->steps[1].direction;
  const double tilt = std::atan2(std::hypot(u.x(), u.y()), -u.z()); // from straight down
  CHECK(std::tan(tilt) > 1.49);
  CHECK(std::tan(tilt) < 1.54);
  INFO(issues(r->check));
  CHECK(r->check.valid());
  expectSharedValid(d, r->design, "channel");
}

TEST_CASE("plan refuses a layout that does not place every part", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  g.placements.pop_back();
  auto r = planAssembly(d, g);
  REQUIRE_FALSE(r.isOk());
  CHECK(r.message().find("is not placed") != std::string::npos);
}

TEST_CASE("plan builds the mounts a hand-made layout lacks", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = scramble(assetDesign("example-n8.design.json", d), 3);
  for (auto& m : g.mounts) m.pieces.clear();
  auto r = planAssembly(d, g);
  REQUIRE(r.isOk());
  CHECK(r->notes.size() == d.components.size());
  REQUIRE(r->found);
  INFO(issues(r->check));
  CHECK(r->check.valid());
}

TEST_CASE("planState rewrites a state's order and approach angles and keeps its poses", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  DesignState st = stateFromDesign(d, assetDesign("example-n8.design.json", d));
  std::reverse(st.order.begin(), st.order.end());
  for (auto& c : st.components) approachAngles(Vec3(1, 0.2, 0.1), c.alpha, c.beta); // through a side wall
  const DesignState before = st;
  REQUIRE_FALSE(checkDesign(d, realizeDesign(d, st)).valid());
  PlanResult r;
  REQUIRE(planState(d, st, {}, &r));
  CHECK(r.found);
  for (size_t c = 0; c < st.components.size(); ++c) {
    CHECK(st.components[c].position == before.components[c].position);
    CHECK(st.components[c].rotation == before.components[c].rotation);
  }
  Design g = realizeDesign(d, st);
  INFO(issues(checkDesign(d, g)));
  CHECK(checkDesign(d, g).valid());

  DesignState stuck = initialState(deviceFromJson(kInterlocked));
  Device di = deviceFromJson(kInterlocked);
  for (auto& c : stuck.components) c.position = Vec3::Zero();
  const auto order = stuck.order;
  CHECK_FALSE(planState(di, stuck));
  CHECK(stuck.order == order);
}

TEST_CASE("candidate directions are unit, distinct and start with the lids", "[plan]") {
  Device d = assetDevice("example-n8.device.json");
  auto c = candidateDirections(d);
  REQUIRE(c.size() > 26);
  CHECK((c[0].u - Vec3(0, 0, -1)).norm() < 1e-12);
  bool unit = true, distinct = true;
  for (size_t i = 0; i < c.size(); ++i) {
    unit &= std::abs(c[i].u.norm() - 1) < 1e-12;
    for (size_t j = 0; j < i; ++j) distinct &= c[i].u.dot(c[j].u) < 1 - 1e-9;
  }
  CHECK(unit);
  CHECK(distinct);
  // Every cube direction is in (some coincide with the lid direction or a cone sample).
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (!dx && !dy && !dz) continue;
        Vec3 u = Vec3(dx, dy, dz).normalized();
        bool in = false;
        for (const auto& x : c) in |= x.u.dot(u) > 1 - 1e-9;
        CHECK(in);
      }
  CHECK(sphereGrid(3.0).size() == 60u * 120u);
}

TEST_CASE("the insertion world and the planner treat a keep-out wall as a wall", "[plan][keepout]") {
  Device d = assetDevice("keepout-l.device.json");
  const Design g = assetDesign("keepout-l.design.json", d);
  InsertionWorld w(d, g);
  const int b = d.indexOf("b");
  CHECK(!w.approach(b, Vec3(0, 0, -1), true).wall);
  // Coming down at 45 degrees from +y, b's sweep crosses the keep-out's wall (K+ is x >= 18, y >= 8).
  SweepHits slanted = w.approach(b, Vec3(0, -1, -1).normalized(), true);
  CHECK(slanted.wall);
  CHECK(slanted.wallFace == -1);
  CHECK(slanted.wallIndex == int(d.enclosure.walls().size()) - 1);
  // A path through the keep-out wall is invalid; the plan replaces it with one the checker accepts.
  Design bad = g;
  for (auto& p : bad.placements)
    if (p.component == b) p.path.front() = Vec3(25, 30, 80);
  INFO(issues(checkDesign(d, bad)));
  REQUIRE(!checkDesign(d, bad).valid());
  auto plan = planAssembly(d, bad);
  REQUIRE(plan.isOk());
  REQUIRE(plan->found);
  INFO(issues(plan->check));
  CHECK(plan->check.valid());
  CHECK(checkDesign(d, plan->design).valid());
}
