#include "core/analysis/tool_access.h"

#include "tests/core/plan/plan_fixtures.h"

#include <cmath>

using namespace mw;
using namespace mw::test;

namespace {

// The small box: the cell, a box standing on the floor against the -x wall (x in [2, 22]), inserted
// first (top at z = 22), and the board with its -x edge `gap` mm from the cell; screw 1 is 3 mm
// inside that edge.
Design besideScrew(const Device& d, double gap) {
  DesignState st = initialState(d);
  st.components[0].position = Vec3(22 + gap + 20, 40, 10); // heads at z = 20, below the cell top
  st.components[1].position = Vec3(12, 35, 2);
  st.order = {1, 0};
  return realizeDesign(d, st);
}

// The board in the middle, its screws straight down under the lid; the cell beside it, clear.
Design clearLayout(const Device& d) {
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12);
  st.components[1].position = Vec3(75, 40, 2);
  st.order = {0, 1};
  return realizeDesign(d, st);
}

int count(const std::vector<ToolAccessIssue>& v, ToolAccessKind k) {
  int n = 0;
  for (const auto& i : v) n += i.kind == k;
  return n;
}

} // namespace

TEST_CASE("a screwdriver straight down through the lid has access", "[analysis]") {
  Device d = deviceFromJson(kSmallBox);
  Design g = clearLayout(d);
  {
    CheckReport rep = checkDesign(d, g);
    for (const auto& i : rep.issues) UNSCOPED_INFO(i.message);
    REQUIRE(rep.valid());
  }
  CHECK(checkToolAccess(d, g, {}).empty());
  // The cell after the board does not matter; before it, it is still clear of the screws.
  std::swap(g.placements[0], g.placements[1]);
  CHECK(checkToolAccess(d, g, {}).empty());
}

TEST_CASE("a part beside the screw blocks a fat screwdriver, not a thin one", "[analysis]") {
  Device d = deviceFromJson(kSmallBox);
  Design g = besideScrew(d, 0.2); // 3.2 mm from screw 1's axis
  {
    CheckReport rep = checkDesign(d, g);
    for (const auto& i : rep.issues) UNSCOPED_INFO(i.message);
    REQUIRE(rep.valid());
  } // the screw itself goes in
  ToolAccessOptions thin;
  thin.radius = 3.0;
  CHECK(checkToolAccess(d, g, thin).empty());
  ToolAccessOptions fat;
  fat.radius = 4.0;
  auto v = checkToolAccess(d, g, fat);
  REQUIRE(v.size() == 1);
  CHECK(v[0].kind == ToolAccessKind::Part);
  CHECK(v[0].component == 0);
  CHECK(v[0].fastener == 0);
  CHECK(v[0].other == 1);
  CHECK(v[0].amount > 0.7);
  CHECK(v[0].amount < 1.0);
  CHECK(v[0].message.find("board screw 1 hits cell") != std::string::npos);
  // Inserted after the board, the cell is not there yet when the screw goes in.
  std::swap(g.placements[0], g.placements[1]);
  CHECK(checkToolAccess(d, g, fat).empty());
}

TEST_CASE("a short screwdriver does not reach out and a sideways one hits the wall", "[analysis]") {
  Device d = deviceFromJson(kSmallBox);
  Design g = clearLayout(d);
  ToolAccessOptions shorty;
  shorty.length = 20; // the heads are 28 mm below the top of the hull
  auto v = checkToolAccess(d, g, shorty);
  CHECK(count(v, ToolAccessKind::Reach) == 2);
  CHECK(v.size() == 2);

  Device side = deviceFromJson(R"({"format": "device/1", "name": "side",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1,
    "components": [{"id": "bracket", "boxes": [{"min": [0,-10,0], "max": [10,10,20]}],
                    "fasteners": [{"head": [0,0,10], "dir": [1,0,0], "length": 8, "radius": 1.5}],
                    "mount": false, "rotations": "none"}]})");
  DesignState s2 = initialState(side);
  s2.components[0].position = Vec3(8, 40, 2); // its screw head 6 mm from the -x wall, pointing +x
  s2.order = {0};
  auto w = checkToolAccess(side, realizeDesign(side, s2), {});
  REQUIRE(count(w, ToolAccessKind::Wall) == 1);
  CHECK(w[0].other == -1);
  auto solid = screwdriverSolid(Vec3(0, 0, 0), Vec3(1, 0, 0), 2.5, {});
  CHECK(solid.bounds.lo.x() == Approx(-120.0));
  CHECK(solid.bounds.hi.x() == Approx(0.0));
  CHECK(solid.bounds.hi.y() >= 2.5 - 1e-9); // circumscribes the 2.5 mm radius
  CHECK(solid.bounds.hi.y() <= 2.5 / std::cos(kPi / 16) + 1e-9);
}

TEST_CASE("a screw through its own part's envelope box has access; an overhang of its own part blocks it",
          "[analysis]") {
  auto withBoard = [](const std::string& boxes) {
    std::string json = kSmallBox;
    const std::string pcb = R"({"min": [-20,-15,0], "max": [20,15,10]})";
    json.replace(json.find(pcb), pcb.size(), boxes);
    return deviceFromJson(json.c_str());
  };
  auto toolIssues = [](const Device& d) { return checkToolAccess(d, clearLayout(d), {}); };
  // The board's box includes its 4 mm headers: the screw heads (z = 10) are inside it.
  CHECK(toolIssues(withBoard(R"({"min": [-20,-15,0], "max": [20,15,14]})")).empty());
  // A shelf of the board 2 mm above screw 1's head (a box that does not contain the head).
  auto v = toolIssues(
      withBoard(R"({"min": [-20,-15,0], "max": [20,15,10]}, {"min": [-20,-15,12], "max": [0,0,18]})"));
  REQUIRE(v.size() == 1);
  CHECK(v[0].kind == ToolAccessKind::Part);
  CHECK(v[0].fastener == 0);
  CHECK(v[0].other == 0);
  CHECK(v[0].message.find("hits its own part") != std::string::npos);
}

TEST_CASE("the default screwdriver fits the screw: an M1.6 beside a part has room, a 5 mm shaft does not",
          "[analysis]") {
  // ISO 7045 recess sizes: PH0 up to M2, PH1 for M2.5-M3, PH2 for M3.5-M5, PH3 above.
  CHECK(screwdriverRadius(0.8) == 1.5);
  CHECK(screwdriverRadius(1.0) == 1.5);
  CHECK(screwdriverRadius(1.25) == 2.25);
  CHECK(screwdriverRadius(1.5) == 2.25);
  CHECK(screwdriverRadius(2.0) == 3.0);
  CHECK(screwdriverRadius(3.0) == 4.0);
  ToolAccessOptions given;
  given.radius = 4.0;
  CHECK(toolRadius(given, 0.8) == 4.0);
  CHECK(toolRadius(ToolAccessOptions{}, 0.8) == 1.5);

  // The board's screw 1 becomes an M1.6, 1.5 mm inside the edge that faces the cell: 1.8 mm of room.
  std::string json = kSmallBox;
  const std::string screw = R"("head": [-17,-12,10], "dir": [0,0,-1], "length": 16, "radius": 1.5)";
  REQUIRE(json.find(screw) != std::string::npos);
  json.replace(json.find(screw), screw.size(),
               R"("head": [-18.5,-12,10], "dir": [0,0,-1], "length": 16, "radius": 0.8)");
  Device d = deviceFromJson(json.c_str());
  Design g = besideScrew(d, 0.3);
  {
    CheckReport rep = checkDesign(d, g);
    for (const auto& i : rep.issues) UNSCOPED_INFO(i.message);
    REQUIRE(rep.valid());
  }
  CHECK(checkToolAccess(d, g, {}).empty()); // a PH0 driver, 1.5 mm
  ToolAccessOptions ph1;
  ph1.radius = 2.5;
  auto v = checkToolAccess(d, g, ph1);
  REQUIRE(v.size() == 1);
  CHECK(v[0].fastener == 0);
  CHECK(v[0].other == 1);
  CHECK(v[0].amount > 0.5);
}
