// Printability (issue 14): the support area of a mesh in an orientation, and the choice among
// candidates, on meshes whose answer is known by hand.
#include "core/export/printability.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mw;

namespace {

TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  auto h = convexHull(pts);
  REQUIRE(h.isOk());
  return meshOf(*h);
}

// A 10 x 10 block whose underside leans `deg` from vertical, its lowest edge at z = 0.
TriangleMesh leaningBlock(double deg) {
  const double drop = 10.0 / std::tan(deg * kPi / 180.0); // the underside falls this much over 10 mm
  auto h = convexHull({Vec3(0, 0, drop), Vec3(10, 0, drop), Vec3(0, 10, drop), Vec3(10, 10, drop),
                       Vec3(0, 0, drop + 5), Vec3(10, 0, drop + 5), Vec3(0, 10, drop + 5),
                       Vec3(10, 10, drop + 5), Vec3(0, 0, 0), Vec3(0, 10, 0)});
  REQUIRE(h.isOk());
  return meshOf(*h);
}

} // namespace

TEST_CASE("a box on the bed needs no support in any axis orientation", "[printability]") {
  TriangleMesh cube = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  for (const auto& c : withAxisCandidates({})) {
    INFO(c.label);
    OverhangArea a = overhangArea(cube, c.down);
    CHECK(a.support == Approx(0.0).margin(1e-12));
    CHECK(a.bed == Approx(100.0));
    CHECK(a.height == Approx(10.0));
  }
}

TEST_CASE("a raised block's underside needs support, a block on the bed does not", "[printability]") {
  TriangleMesh m = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  m.append(boxMesh(Vec3(20, 0, 5), Vec3(30, 10, 15))); // its underside 5 mm above the bed
  OverhangArea a = overhangArea(m, Vec3(0, 0, -1));
  CHECK(a.support == Approx(100.0));
  CHECK(a.bed == Approx(100.0));
  CHECK(a.height == Approx(15.0));
}

TEST_CASE("the 45-degree limit: 50 degrees from vertical needs support, 40 does not", "[printability]") {
  const Vec3 down(0, 0, -1);
  TriangleMesh steep = leaningBlock(40.0), flat = leaningBlock(50.0);
  CHECK(overhangArea(steep, down).support == Approx(0.0).margin(1e-12));
  // The underside of the 50-degree block: 10 mm wide, 10 / sin(50 deg) mm long.
  CHECK(overhangArea(flat, down).support == Approx(10.0 * 10.0 / std::sin(50.0 * kPi / 180.0)));
  OverhangOptions strict;
  strict.maxOverhangDeg = 30.0;
  CHECK(overhangArea(steep, down, strict).support > 0.0);
}

TEST_CASE("the orientation with least support wins; ties go to more bed, then the first", "[printability]") {
  // A block with a shelf sticking out at its top: printed upside down, the shelf lies on the bed.
  TriangleMesh m = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  m.append(boxMesh(Vec3(10, 0, 8), Vec3(20, 10, 10)));
  std::vector<PrintOrientation> c = withAxisCandidates({});
  size_t k = chooseOrientation(m, c);
  CHECK(c[k].label == "+z side down");
  CHECK(c[k].area.support == Approx(0.0).margin(1e-12));
  CHECK(c[0].area.support == Approx(100.0)); // -z down: the shelf's underside

  TriangleMesh cube = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  std::vector<PrintOrientation> first = withAxisCandidates({PrintOrientation{Vec3(0, 1, 0), "mine", {}}});
  CHECK(first.size() == 6); // +y is not repeated
  CHECK(first[chooseOrientation(cube, first)].label == "mine");
}

TEST_CASE("the print rotation takes the down direction to -z", "[printability]") {
  for (const auto& c : withAxisCandidates({})) {
    INFO(c.label);
    Mat3 r = printRotation(c.down);
    CHECK((r * c.down - Vec3(0, 0, -1)).norm() < 1e-12);
    CHECK(r.determinant() == Approx(1.0));
    CHECK((r * r.transpose() - Mat3::Identity()).norm() < 1e-12);
  }
}
