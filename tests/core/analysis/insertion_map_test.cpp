#include "core/analysis/insertion_map.h"
#include "core/analysis/tool_access.h"
#include "core/optim/cancel_token.h"

#include "tests/core/plan/plan_fixtures.h"

#include <cmath>

using namespace mw;
using namespace mw::test;

TEST_CASE("the insertion map of the example's first part: down through the lid, not up through the floor",
          "[analysis]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  const int first = g.placements.front().component;
  InsertionMap m = insertionDirectionMap(d, g, first, {});
  REQUIRE(m.rows == 90);
  REQUIRE(m.cols == 180);
  REQUIRE(m.cells.size() == 90u * 180u);
  CHECK(m.stepDeg == Approx(2.0));
  // Near straight down (alpha = -89): free. Any upward direction comes through the floor.
  for (int j = 0; j < m.cols; ++j) CHECK(m.at(0, j).status == DirectionStatus::Free);
  for (int i = m.rows / 2; i < m.rows; ++i)
    for (int j = 0; j < m.cols; j += 17) CHECK(m.at(i, j).status == DirectionStatus::Wall);
  CHECK(m.freeFraction() > 0.0);
  CHECK(m.freeFraction() < 0.5);
  CHECK(m.insertable());
  int best = m.bestCell(d);
  REQUIRE(best >= 0);
  CHECK(m.cells[size_t(best)].status == DirectionStatus::Free);
  CHECK(m.cells[size_t(best)].direction.z() < -0.9); // deep in the cone under the lid
}

TEST_CASE("the insertion map agrees with the sweeps and knows what blocks each direction", "[analysis]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  InsertionWorld w(d, g);
  const int last = g.placements.back().component;
  std::vector<int> before = partsBefore(g, last);
  REQUIRE(before.size() == d.components.size() - 1);
  InsertionMap m = insertionDirectionMap(w, last, before, 6.0);
  REQUIRE(m.rows == 30);
  std::vector<char> present(d.components.size(), 0);
  for (int b : before) present[size_t(b)] = 1;
  int parts = 0;
  for (size_t k = 0; k < m.cells.size(); k += 7) {
    const auto& c = m.cells[k];
    SweepHits h = w.approach(last, c.direction, true);
    CHECK((c.status == DirectionStatus::Free) == h.freeGiven(present));
    if (c.status == DirectionStatus::Part) {
      ++parts;
      CHECK(present[size_t(c.blocker)]);
      CHECK(std::find(h.parts.begin(), h.parts.end(), c.blocker) != h.parts.end());
    }
    if (c.status == DirectionStatus::Wall) CHECK(h.wall);
  }
  CHECK(m.insertable()); // the design is valid: its last part goes in
  // With every part present, fewer directions are free than with none.
  InsertionMap empty = insertionDirectionMap(w, last, {}, 6.0);
  CHECK(empty.freeCount() >= m.freeCount());
  CHECK(m.freeCount() + parts >= 1);
}

TEST_CASE("the insertion map of an interlocked part is empty and names its blocker", "[analysis]") {
  Device d = deviceFromJson(kInterlocked);
  Design g = originLayout(d, {0, 1, 2});
  InsertionMap m = insertionDirectionMap(d, g, 1, {0}, {4.0, {}}); // the block after the hook
  CHECK(m.freeCount() == 0);
  CHECK_FALSE(m.insertable());
  int byHook = 0;
  for (const auto& c : m.cells) byHook += c.status == DirectionStatus::Part && c.blocker == 0;
  CHECK(byHook > 0);
  CHECK(m.bestCell(d) == -1);
  // Before the hook, the block drops straight in.
  InsertionMap alone = insertionDirectionMap(d, g, 1, {}, {4.0, {}});
  CHECK(alone.insertable());
}

TEST_CASE("the insertion map reports screws blocked whatever the direction", "[analysis]") {
  Device d = deviceFromJson(kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12);
  st.components[1].position = Vec3(23, 28, 24); // over screw 1
  st.order = {1, 0};
  Design g = realizeDesign(d, st);
  InsertionMap m = insertionDirectionMap(d, g, 0, {1}, {10.0, {}});
  CHECK(m.fastenerBlockers == std::vector<int>{1});
  CHECK_FALSE(m.fastenersFixedBlocked);
  CHECK_FALSE(m.insertable());
  CHECK(insertionDirectionMap(d, g, 0, {}, {10.0, {}}).insertable()); // without the cell it goes in
}

TEST_CASE("a cancelled insertion map and tool-access check stop early and say so", "[analysis]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  CancelToken token;
  token.cancel();
  InsertionMapOptions opt;
  opt.cancel = &token;
  const InsertionMap m = insertionDirectionMap(d, g, g.placements.back().component, partsBefore(g, 0), opt);
  CHECK(m.cancelled);
  const InsertionMap full = insertionDirectionMap(d, g, g.placements.back().component, {});
  CHECK_FALSE(full.cancelled);
  ToolAccessOptions t;
  t.radius = 20.0; // fat enough to meet something
  CHECK_FALSE(checkToolAccess(d, g, t).empty());
  t.cancel = &token;
  CHECK(checkToolAccess(d, g, t).empty()); // stopped before the first screw
}
