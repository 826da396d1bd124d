#include "core/analysis/immobilization.h"
#include "core/base/lp_solver.h"
#include "core/optim/cancel_token.h"

#include "tests/core/plan/plan_fixtures.h"

using namespace mw;
using namespace mw::test;

namespace {

// A 100 x 80 x 50 box with a top lid (inner volume [2, 98] x [2, 78] x [2, 48]) and the given parts,
// each a single box in world coordinates, without mounts.
Device boxes(const std::vector<std::pair<Vec3, Vec3>>& parts) {
  std::string comps;
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto& [lo, hi] = parts[i];
    char buf[300];
    std::snprintf(
        buf, sizeof buf,
        R"(%s{"id": "p%zu", "boxes": [{"min": [%g,%g,%g], "max": [%g,%g,%g]}], "mount": false, "rotations": "none"})",
        i ? "," : "", i, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
    comps += buf;
  }
  return deviceFromJson(std::string(R"({"format": "device/1", "name": "boxes",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1, "components": [)") +
                        comps + "]}");
}

std::vector<int> all(const Device& d) {
  std::vector<int> o;
  for (size_t i = 0; i < d.components.size(); ++i) o.push_back(int(i));
  return o;
}

} // namespace

TEST_CASE("the LP interface solves a small program and reuses it for several objectives", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  LinearProgram lp;
  int x = lp.addVariable(0, kLpInf), y = lp.addVariable(0, kLpInf);
  lp.addRow({{x, 1}, {y, 2}}, -kLpInf, 4);
  lp.addRow({{x, 3}, {y, 1}}, -kLpInf, 6);
  auto s = createLpSolver(lp);
  REQUIRE(s);
  LpSolution a = s->maximize({1, 1});
  REQUIRE(a.status == LpStatus::Optimal);
  CHECK(a.objective == Approx(2.8));
  CHECK(a.x[0] == Approx(1.6));
  CHECK(a.x[1] == Approx(1.2));
  LpSolution b = s->maximize({0, 1});
  REQUIRE(b.status == LpStatus::Optimal);
  CHECK(b.objective == Approx(2.0));
  LinearProgram open;
  open.addVariable(0, kLpInf);
  CHECK(createLpSolver(open)->maximize({1}).status == LpStatus::Unbounded);
}

TEST_CASE("a box on the floor has four contact points pushing up", "[analysis]") {
  Device d = boxes({{Vec3(10, 10, 2), Vec3(30, 30, 20)}});
  auto c = sampleContacts(d, originLayout(d, {0}));
  REQUIRE(c.size() == 4);
  for (const auto& k : c) {
    CHECK(k.a == -1);
    CHECK(k.b == 0);
    CHECK((k.normal - Vec3(0, 0, 1)).norm() < 1e-12);
    CHECK(k.point.z() == Approx(2.0));
  }
}

TEST_CASE("a box held by the walls and the lid is immobilized", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  // Fills the inner volume: floor, lid and four walls touch it.
  Device d = boxes({{Vec3(2, 2, 2), Vec3(98, 78, 48)}});
  ImmobilizationReport r = analyzeImmobilization(d, originLayout(d, {0}));
  REQUIRE(r.available);
  CHECK(r.contacts.size() == 24);
  CHECK(r.immobilized());
  REQUIRE(r.parts.size() == 1);
  CHECK_FALSE(r.parts[0].movable);
  CHECK(r.lpSolves == 1); // the global test (separation LP + rank) settles it

  // Two boxes side by side, each against three walls, the floor, the lid and the other.
  Device two = boxes({{Vec3(2, 2, 2), Vec3(50, 78, 48)}, {Vec3(50, 2, 2), Vec3(98, 78, 48)}});
  ImmobilizationReport r2 = analyzeImmobilization(two, originLayout(two, all(two)));
  CHECK(r2.immobilized());
}

TEST_CASE("in a row of boxes only the one with room above rattles", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  // Three boxes wall to wall along x, floor to lid, except the middle one, 10 mm short of the lid.
  Device d = boxes({{Vec3(2, 2, 2), Vec3(34, 78, 48)},
                    {Vec3(34, 2, 2), Vec3(66, 78, 38)},
                    {Vec3(66, 2, 2), Vec3(98, 78, 48)}});
  ImmobilizationReport r = analyzeImmobilization(d, originLayout(d, all(d)));
  REQUIRE(r.available);
  CHECK(r.movableParts() == std::vector<int>{1});
  REQUIRE(r.parts.size() == 3);
  CHECK(r.parts[1].translation.z() > 0);
  CHECK_FALSE(r.parts[1].canDrop);
  CHECK(r.lpSolves > 1);
}

TEST_CASE("a box with room to slide is not immobilized", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  // Floor to lid but 40 mm short in x: it slides along x (and rotates), it does not drop.
  Device d = boxes({{Vec3(2, 2, 2), Vec3(58, 78, 48)}});
  ImmobilizationReport r = analyzeImmobilization(d, originLayout(d, {0}));
  REQUIRE(r.available);
  CHECK_FALSE(r.immobilized());
  REQUIRE(r.parts.size() == 1);
  CHECK(r.parts[0].movable);
  CHECK_FALSE(r.parts[0].canDrop);
  CHECK(r.movableParts() == std::vector<int>{0});

  // A box resting on the floor with room above rattles; one hanging in the air can drop.
  Device two = boxes({{Vec3(10, 10, 2), Vec3(30, 30, 20)}, {Vec3(50, 10, 20), Vec3(70, 30, 30)}});
  ImmobilizationReport r2 = analyzeImmobilization(two, originLayout(two, all(two)));
  REQUIRE(r2.parts.size() == 2);
  CHECK(r2.parts[0].movable);
  CHECK_FALSE(r2.parts[0].canDrop);
  CHECK(r2.parts[1].movable);
  CHECK(r2.parts[1].canDrop);
  CHECK(r2.parts[1].contacts == 0);

  // Wedged between the walls in x and y but with room above: it lifts.
  Device tall = boxes({{Vec3(2, 2, 2), Vec3(98, 78, 30)}});
  ImmobilizationReport r3 = analyzeImmobilization(tall, originLayout(tall, {0}));
  REQUIRE(r3.parts.size() == 1);
  CHECK(r3.parts[0].movable);
  CHECK(r3.parts[0].translation.z() > 0);
}

TEST_CASE("a part screwed to its mount is immobilized, a loose one is not", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  Device d = deviceFromJson(kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12);
  st.components[1].position = Vec3(75, 40, 2); // the cell stands loose on the floor
  st.order = {0, 1};
  Design g = realizeDesign(d, st);
  {
    CheckReport rep = checkDesign(d, g);
    for (const auto& i : rep.issues) UNSCOPED_INFO(i.message);
    REQUIRE(rep.valid());
  }
  ImmobilizationReport r = analyzeImmobilization(d, g);
  REQUIRE(r.available);
  REQUIRE(r.parts.size() == 2);
  CHECK(r.parts[0].bindingFasteners == 2);
  CHECK_FALSE(r.parts[0].movable);
  CHECK(r.parts[1].movable);
  CHECK(r.movableParts() == std::vector<int>{1});
  CHECK_FALSE(r.immobilized());

  // Two screws hold it even without the clamping friction of each.
  ImmobilizationOptions frictionless;
  frictionless.screwClampsRotation = false;
  CHECK_FALSE(analyzeImmobilization(d, g, frictionless).parts[0].movable);

  // The example design: every part is screwed down.
  Device ex = assetDevice("example-n8.device.json");
  ImmobilizationReport re = analyzeImmobilization(ex, assetDesign("example-n8.design.json", ex));
  CHECK(re.immobilized());
}

TEST_CASE("one screw without clamping leaves the rotation about its axis", "[analysis]") {
  REQUIRE(lpAvailable()); // Clp is required by the build
  Device d = deviceFromJson(R"({"format": "device/1", "name": "one",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1,
    "components": [{"id": "plate", "boxes": [{"min": [-20,-15,0], "max": [20,15,4]}],
                    "fasteners": [{"head": [0,0,4], "dir": [0,0,-1], "length": 8, "radius": 1.5}],
                    "mount": true, "rotations": "none"}]})");
  DesignState st = initialState(d);
  st.components[0].position = Vec3(50, 40, 10);
  st.order = {0};
  Design g = realizeDesign(d, st);
  {
    CheckReport rep = checkDesign(d, g);
    for (const auto& i : rep.issues) UNSCOPED_INFO(i.message);
    REQUIRE(rep.valid());
  }
  ImmobilizationOptions frictionless;
  frictionless.screwClampsRotation = false;
  ImmobilizationReport loose = analyzeImmobilization(d, g, frictionless);
  REQUIRE(loose.parts.size() == 1);
  CHECK(loose.parts[0].movable);
  CHECK(std::abs(loose.parts[0].rotation.normalized().z()) == Approx(1.0));
  CHECK(loose.parts[0].translation.norm() < 1e-6);
  CHECK_FALSE(analyzeImmobilization(d, g).parts[0].movable);
}

TEST_CASE("a cancelled immobilization test stops before its programs and says so", "[analysis]") {
  REQUIRE(lpAvailable());
  Device d = boxes({{Vec3(2, 2, 2), Vec3(30, 30, 20)}, {Vec3(40, 2, 2), Vec3(70, 30, 20)}});
  Design g = originLayout(d, all(d));
  CancelToken token;
  token.cancel();
  ImmobilizationOptions opt;
  opt.cancel = &token;
  const ImmobilizationReport r = analyzeImmobilization(d, g, opt);
  CHECK(r.cancelled);
  CHECK(r.lpSolves == 0);
  CHECK(r.parts.empty());
  const ImmobilizationReport full = analyzeImmobilization(d, g);
  CHECK_FALSE(full.cancelled);
  CHECK(full.parts.size() == 2);
}

TEST_CASE("a keep-out wall K+ is a contact surface like the walls", "[analysis][keepout]") {
  // keepout-l's b moved against K+ (its side at y = 8): the contacts there push it away in -y.
  Device d = assetDevice("keepout-l.device.json");
  Design g = assetDesign("keepout-l.design.json", d);
  for (auto& p : g.placements)
    if (p.component == d.indexOf("b")) {
      p.position.y() = -2; // body y -12..8
      for (auto& q : p.path) q.y() = -2;
    }
  int onKeepout = 0;
  for (const auto& k : sampleContacts(d, g))
    if (k.what.rfind("keep-out 0's wall", 0) == 0) {
      ++onKeepout;
      CHECK(k.a == -1);
      CHECK(k.b == d.indexOf("b"));
      CHECK((k.normal - Vec3(0, -1, 0)).norm() < 1e-9);
      CHECK(k.point.y() == Approx(8.0));
    }
  CHECK(onKeepout >= 4);
}
