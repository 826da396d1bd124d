// Gussets under mount pieces (issue 14): the slope, the clearance rules of a mount piece, and the
// printed-wall test, in a plain box and beside a keep-out.
#include "core/export/support_gussets.h"

#include "../model_fixtures.h"
#include "core/export/printability.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mw;
using namespace mw::test;
using namespace mw::exportdetail;

namespace {

ConvexHull boxHull(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  auto h = convexHull(pts);
  REQUIRE(h.isOk());
  return std::move(h).value();
}

// The small 100 x 80 x 50 box with its board placed at `board` and the cell far away.
std::vector<PlacedComponent> placed(const Device& dev, const Vec3& board) {
  std::vector<PlacedComponent> parts(2);
  placeComponent(dev, 0, board, 0, {board}, ComponentMount{}, parts[0]);
  placeComponent(dev, 1, Vec3(80, 60, 2), 0, {Vec3(80, 60, 2)}, ComponentMount{}, parts[1]);
  return parts;
}

} // namespace

TEST_CASE("an arm from a side wall gets a gusset that leans at most 40 degrees", "[gusset]") {
  Device dev = deviceFromJson(kSmallBox);
  auto parts = placed(dev, Vec3(60, 40, 30)); // the board well away from the arm
  PrintedClearance clear(dev, parts);
  const Vec3 down(0, 0, -1);
  ConvexHull arm = boxHull(Vec3(1, 30, 20), Vec3(20, 35, 25)); // bites 1 mm into the x = 0 wall
  std::string why;
  auto g = gussetUnder(arm, down, dev, clear, 0, why);
  REQUIRE(g);
  CHECK(why.empty());
  CHECK(g->volume > arm.volume);
  for (const auto& v : arm.vertices) {
    double excess = -kInf;
    for (size_t k = 0; k < g->planeNormals.size(); ++k)
      excess = std::max(excess, g->planeNormals[k].dot(v) - g->planeOffsets[k]);
    CHECK(excess < 1e-9); // it holds the arm
  }
  // No face of it needs support: the slope leans 40 degrees, the foot stands on the floor.
  TriangleMesh m = meshOf(*g);
  CHECK(overhangArea(m, down).support == Approx(0.0).margin(1e-9));
  bool sloped = false;
  for (const auto& n : g->planeNormals)
    if (n.dot(down) > 0.1 && n.dot(down) < 0.99) {
      sloped = true;
      CHECK(std::asin(n.dot(down)) * 180.0 / kPi == Approx(40.0).epsilon(1e-6));
    }
  CHECK(sloped);
  // Without the gusset the arm's underside (19 x 5 mm) would need support once the body stands on
  // its floor (alone, the arm would lie on the bed).
  TriangleMesh withFloor = meshOf(arm);
  withFloor.append(meshOf(boxHull(Vec3(0, 0, 0), Vec3(100, 80, 2))));
  CHECK(overhangArea(withFloor, down).support == Approx(19.0 * 5.0));
}

TEST_CASE("no gusset where a part, its path or a keep-out is in the way", "[gusset]") {
  Device dev = deviceFromJson(kSmallBox);
  ConvexHull arm = boxHull(Vec3(1, 30, 20), Vec3(20, 35, 25));
  std::string why;
  SECTION("the board sits under the arm") {
    auto parts = placed(dev, Vec3(25, 33, 2));
    PrintedClearance clear(dev, parts);
    CHECK_FALSE(gussetUnder(arm, Vec3(0, 0, -1), dev, clear, -1, why));
    CHECK(why.find("'board'") != std::string::npos);
  }
  SECTION("a piece that touches no wall") {
    auto parts = placed(dev, Vec3(60, 40, 30));
    PrintedClearance clear(dev, parts);
    ConvexHull floating = boxHull(Vec3(10, 30, 20), Vec3(20, 35, 25));
    CHECK_FALSE(gussetUnder(floating, Vec3(0, 0, -1), dev, clear, -1, why));
    CHECK(why.find("no solid wall") != std::string::npos);
  }
  SECTION("a piece hanging from the lid plane touches no vertical wall") {
    auto parts = placed(dev, Vec3(60, 40, 30));
    PrintedClearance clear(dev, parts);
    ConvexHull hanging = boxHull(Vec3(30, 30, 40), Vec3(35, 35, 49)); // from the lid plane downward
    CHECK_FALSE(gussetUnder(hanging, Vec3(0, 0, -1), dev, clear, -1, why));
  }
}

TEST_CASE("printed wall: the hull's solid walls and keep-out walls, not lids or keep-outs", "[gusset]") {
  std::string text = kSmallBox;
  auto at = text.find("\"lids\": [[0,0,1]]");
  REQUIRE(at != std::string::npos);
  text.insert(at + std::string("\"lids\": [[0,0,1]]").size(),
              ", \"keepouts\": [{\"hull\": [[60,50,-5],[110,50,-5],[60,90,-5],[110,90,-5],"
              "[60,50,60],[110,50,60],[60,90,60],[110,90,60]]}]");
  Device dev = deviceFromJson(text);
  auto parts = placed(dev, Vec3(25, 25, 2));
  PrintedClearance clear(dev, parts);
  CHECK(clear.printedWallAt(Vec3(50, 40, 1)));        // the floor
  CHECK(clear.printedWallAt(Vec3(0.5, 40, 20)));      // the x = 0 wall
  CHECK_FALSE(clear.printedWallAt(Vec3(50, 40, 20))); // inside
  CHECK_FALSE(clear.printedWallAt(Vec3(50, 40, 49))); // the lid's slab
  CHECK_FALSE(clear.printedWallAt(Vec3(80, 70, 20))); // in the keep-out
  CHECK(clear.printedWallAt(Vec3(59, 70, 20)));       // its wall K+
  CHECK_FALSE(clear.printedWallAt(Vec3(50, 40, 60))); // outside the hull
  // A piece standing into the keep-out is not clear.
  CHECK_FALSE(clear.clear(boxHull(Vec3(55, 60, 10), Vec3(65, 65, 20)), -1));
  CHECK(clear.clear(boxHull(Vec3(50, 60, 10), Vec3(59, 65, 20)), -1));
}
