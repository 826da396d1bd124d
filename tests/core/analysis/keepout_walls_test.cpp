// Issue 12 "Mounts": on the U-shaped ushape-n8 (assets/devices, a copy of ../shared/devices) the
// keep-out wall K+ is a wall for the mount builder, the checker, the planner, the insertion map, tool
// access and immobilization alike. ushape-n8.design.json is `mountwise design` seed 1 of it.
#include "core/analysis/immobilization.h"
#include "core/analysis/insertion_map.h"
#include "core/analysis/tool_access.h"
#include "core/plan/planner.h"

#include "tests/core/plan/plan_fixtures.h"

#include <string>

using namespace mw;
using namespace mw::test;

namespace {

std::string issues(const CheckReport& r) {
  std::string s;
  for (const auto& i : r.issues) s += i.message + "\n";
  return s;
}

// ushape-n8's K is |x| <= 21.84, y >= 5.86; K+ is |x| <= 23.84, y >= 3.86 (wall thickness 2), full
// height. part01 (turned a quarter: 21.1 wide in x, 34.8 deep in y, 13.8 high) is moved into the +x
// arm beside K+, 0.5 mm off it, high above the floor: its screw tips end 3.5 and 18.6 mm from K+ and
// 37 mm above the floor, so the shortest pillar for each is a sideways arm into K+.
constexpr double kKeepoutWallX = 23.8437;
Design besideKeepoutWall(const Device& d, const Design& g, double gap) {
  DesignState s = stateFromDesign(d, g);
  auto& c = s.components[size_t(d.indexOf("part01"))];
  c.position = Vec3(kKeepoutWallX + 10.536 + gap, 30, 45);
  c.alpha = -kPi / 2; // straight down through the lid
  c.beta = 0;
  c.mountChoice.clear();
  return realizeDesign(d, s);
}

// `id` alone in the enclosure, as placed and mounted in `h`: what the U's walls, K+ included, do
// to it, apart from the other parts (whose layout is the optimizer's and changes with it).
std::pair<Device, Design> alone(const Device& d, const Design& h, const std::string& id) {
  const int c = d.indexOf(id);
  Device d1 = d;
  d1.components = {d.components[size_t(c)]};
  Design h1;
  h1.device = h.device;
  Placement p = *h.placementOf(c);
  p.component = 0;
  h1.placements = {p};
  h1.mounts = {h.mounts[size_t(c)]};
  return {d1, h1};
}

int keepoutWallIndex(const Device& d) {
  const auto& w = d.enclosure.walls();
  for (size_t i = 0; i < w.size(); ++i)
    if (w[i].keepout == 0) return int(i);
  return -1;
}

} // namespace

TEST_CASE("ushape-n8: a mount attaches to the keep-out wall K+ and the design stays valid and held",
          "[analysis][keepout]") {
  Device d = assetDevice("ushape-n8.json");
  const Design g = assetDesign("ushape-n8.design.json", d);
  REQUIRE(d.enclosure.keepouts().size() == 1u);
  INFO(issues(checkDesign(d, g)));
  REQUIRE(checkDesign(d, g).valid());

  const Design h = besideKeepoutWall(d, g, 0.5);
  const int c = d.indexOf("part01");
  const ComponentMount& m = h.mounts[size_t(c)];
  REQUIRE(m.ok());
  int onKeepout = 0;
  for (const auto& p : m.pieces) {
    if (p.wallKeepout != 0) continue;
    ++onKeepout;
    CHECK(p.wallFace == -1);
    // It reaches into K+ (x <= 23.84) and never into K (x <= 21.84).
    CHECK(p.solid.bounds.lo.x() < kKeepoutWallX);
    CHECK(p.solid.bounds.lo.x() >= 21.8436 - 1e-6);
  }
  CHECK(onKeepout == 2); // both screws: K+ is nearer than the floor and the arm's walls

  const auto [d1, h1] = alone(d, h, "part01");
  INFO(issues(checkDesign(d1, h1)));
  CHECK(checkDesign(d1, h1).valid());
  // The planner finds a plan with the piece on K+ in place.
  auto plan = planAssembly(d1, h1);
  REQUIRE(plan.isOk());
  INFO(plan->explanation);
  CHECK(plan->found);
  // The piece on K+ holds its screw: part01 is immobilized.
  const ImmobilizationReport imm = analyzeImmobilization(d1, h1);
  if (imm.available) {
    INFO(imm.message);
    REQUIRE(!imm.parts.empty());
    CHECK_FALSE(imm.parts[0].movable);
    int onWall = 0;
    for (const auto& k : imm.contacts) onWall += k.what.rfind("keep-out 0's wall", 0) == 0;
    CHECK(onWall == 0); // 0.5 mm off the wall: held by its mount, not by touching K+
  }
}

TEST_CASE("ushape-n8: a part touching K+ gets contacts from it", "[analysis][keepout]") {
  Device d = assetDevice("ushape-n8.json");
  const Design h = besideKeepoutWall(d, assetDesign("ushape-n8.design.json", d), 0.0);
  const int c = d.indexOf("part01");
  int onWall = 0;
  for (const auto& k : sampleContacts(d, h))
    if (k.what.rfind("keep-out 0's wall", 0) == 0) {
      ++onWall;
      CHECK(k.b == c);
      CHECK((k.normal - Vec3(1, 0, 0)).norm() < 1e-9); // K+ pushes it towards +x
      CHECK(k.point.x() == Approx(kKeepoutWallX).margin(1e-3));
    }
  CHECK(onWall >= 4);
}

TEST_CASE("ushape-n8: the insertion map of a part in the U's arm names K+ where it blocks",
          "[analysis][keepout]") {
  Device full = assetDevice("ushape-n8.json");
  const auto [d, h] =
      alone(full, besideKeepoutWall(full, assetDesign("ushape-n8.design.json", full), 0.5), "part01");
  const int c = 0;
  const int kWall = keepoutWallIndex(d);
  REQUIRE(kWall >= 0);
  const InsertionMap m = insertionDirectionMap(d, h, c, {});
  // Straight down is free; coming down at 45 degrees from over the notch (travelling +x, -z), the
  // part's sweep crosses K+, and the map says so.
  const DirectionCell& down = m.at(0, 0);
  CHECK(down.status == DirectionStatus::Free);
  int viaKeepout = 0, viaHull = 0;
  for (const auto& cell : m.cells) {
    if (cell.status != DirectionStatus::Wall) {
      CHECK(cell.wall == -1);
      continue;
    }
    REQUIRE(cell.wall >= 0);
    REQUIRE(cell.wall < int(d.enclosure.walls().size()));
    (cell.wall == kWall ? viaKeepout : viaHull)++;
  }
  CHECK(viaKeepout > 0);
  CHECK(viaHull > 0);
  const Vec3 slanted = Vec3(1, 0, -1).normalized();
  InsertionWorld w(d, h);
  const SweepHits hit = w.approach(c, slanted, true);
  CHECK(hit.wall);
  CHECK(hit.wallIndex == kWall);
  CHECK(hit.wallFace == -1);
  CHECK(wallName(d.enclosure, hit.wallIndex) == "keep-out 0's wall");
}

TEST_CASE("ushape-n8: a screwdriver over the keep-out wall K+ hits it", "[analysis][keepout]") {
  Device d = assetDevice("ushape-n8.json");
  const Design g = assetDesign("ushape-n8.design.json", d);
  ToolAccessOptions opt; // 2.5 mm shaft
  for (const auto& i : checkToolAccess(d, g, opt)) CHECK(i.message.find("keep-out") == std::string::npos);
  // part01's nearer screw head (3 mm inside its edge) 1.5 mm from K+: the 2.5 mm shaft grazes K+ by
  // about 1 mm. The part itself is then 1.5 mm into K+ and the checker says so; tool access judges
  // the tool alone.
  const Design h = besideKeepoutWall(d, g, -1.5);
  const int c = d.indexOf("part01");
  int hits = 0;
  for (const auto& i : checkToolAccess(d, h, opt))
    if (i.component == c && i.kind == ToolAccessKind::Wall) {
      ++hits;
      CHECK(i.message.find("keep-out 0's wall") != std::string::npos);
      CHECK(i.amount > 0.5);
      CHECK(i.amount < 1.5);
    }
  CHECK(hits == 1);
  CHECK_FALSE(checkDesign(d, h).valid());
}
