#include "core/model/rotation.h"

#include <catch2/catch.hpp>
#include <set>

using namespace mw;

TEST_CASE("the 24 axis rotations are distinct proper rotations", "[rotation]") {
  const auto& t = axisRotations();
  std::set<std::vector<double>> seen;
  for (const auto& r : t) {
    Mat3 m = r.matrix();
    REQUIRE(m.determinant() == Approx(1.0));
    REQUIRE((m * m.transpose() - Mat3::Identity()).norm() < 1e-12);
    seen.insert(std::vector<double>(m.data(), m.data() + 9));
    Vec3 v(1.5, -2.0, 7.25);
    REQUIRE((r.apply(v) - m * v).norm() < 1e-12);
    REQUIRE((r.applyInverse(r.apply(v)) - v).norm() < 1e-12);
    // A rotated box equals the bounds of its rotated corners.
    Aabb b(Vec3(-1, 2, 3), Vec3(4, 5, 9));
    Aabb want;
    for (int i = 0; i < 8; ++i)
      want.extend(
          m * Vec3(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z()));
    Aabb got = r.apply(b);
    REQUIRE((got.lo - want.lo).norm() < 1e-12);
    REQUIRE((got.hi - want.hi).norm() < 1e-12);
  }
  REQUIRE(seen.size() == 24);
  REQUIRE(axisRotationIndex(Mat3::Identity()) == 0);
  REQUIRE(axisRotationIndex(-Mat3::Identity()) == -1); // improper
  Mat3 tilted = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  REQUIRE(axisRotationIndex(tilted) == -1);
}

TEST_CASE("rotation sets", "[rotation]") {
  REQUIRE(allowedRotations(RotationSet::Axis24).size() == 24);
  REQUIRE(allowedRotations(RotationSet::Z4).size() == 4);
  REQUIRE(allowedRotations(RotationSet::None) == std::vector<int>{0});
  for (int i : allowedRotations(RotationSet::Z4)) REQUIRE(axisRotation(i).matrix()(2, 2) == 1.0);
  RotationSet s;
  REQUIRE(parseRotationSet("z4", s));
  REQUIRE(s == RotationSet::Z4);
  REQUIRE(!parseRotationSet("xyz", s));
}
