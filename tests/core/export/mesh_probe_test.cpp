// Ray probes (issue 11): crossings along the axes, point-in-solid, and the access rays cast from a
// port face, on meshes whose answer is known.
#include "core/export/mesh_probe.h"

#include "../model_fixtures.h"
#include "core/io/device_io.h"

#include <catch2/catch.hpp>

using namespace mw;
using namespace mw::test;

namespace {

TriangleMesh boxMesh(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  auto h = convexHull(pts);
  REQUIRE(h.isOk());
  return meshOf(*h);
}

} // namespace

TEST_CASE("rays along each axis cross a box's faces", "[probe]") {
  TriangleMesh cube = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  MeshProbe probe({&cube});
  for (int axis = 0; axis < 3; ++axis) {
    // Off the faces' diagonals: a ray through an edge shared by two triangles crosses both.
    Vec3 below(3.3, 4.7, 6.1), centre(3.3, 4.7, 6.1);
    below[axis] = -5.0;
    CHECK(probe.hits(below, axis, 1) == 2);
    CHECK(probe.hits(below, axis, -1) == 0);
    CHECK(probe.hits(centre, axis, 1) == 1);
    CHECK(probe.hits(centre, axis, -1) == 1);
  }
  CHECK(probe.inside(Vec3(3.3, 4.4, 5.5)));
  CHECK_FALSE(probe.inside(Vec3(13.3, 4.4, 5.5)));
  CHECK_FALSE(probe.inside(Vec3(3.3, 4.4, -0.5)));
  TriangleMesh two = cube;
  two.append(boxMesh(Vec3(20, 0, 0), Vec3(30, 10, 10)));
  MeshProbe both({&two});
  CHECK(both.hits(Vec3(-1, 3.3, 4.7), 0, 1) == 4);
  CHECK(both.inside(Vec3(25.1, 3.3, 4.7)));
  CHECK_FALSE(both.inside(Vec3(15.1, 3.3, 4.7)));
}

TEST_CASE("access rays: a closed hull blocks every ray, nothing blocks none", "[probe]") {
  Device dev = assetDevice("access-port.device.json");
  Design des = assetDesign("access-port.design.json", dev);
  TriangleMesh hull = meshOf(dev.enclosure.hull());
  auto closed = castAccessRays(dev, des, {&hull});
  REQUIRE(closed.size() == 1);
  CHECK(closed[0].rays >= 25);
  CHECK(closed[0].blocked == closed[0].rays);
  auto open = castAccessRays(dev, des, {});
  REQUIRE(open.size() == 1);
  CHECK(open[0].rays == closed[0].rays);
  CHECK(open[0].blocked == 0);
}

TEST_CASE("triangles crossing an open box: inside, through, touching, beside", "[probe]") {
  const Aabb box{Vec3(0, 0, 0), Vec3(10, 10, 10)};
  CHECK(triangleCrossesBox(Vec3(2, 2, 2), Vec3(3, 2, 2), Vec3(2, 3, 2), box));          // inside
  CHECK(triangleCrossesBox(Vec3(-5, 5, -5), Vec3(15, 5, -5), Vec3(5, 5, 20), box));     // through it
  CHECK_FALSE(triangleCrossesBox(Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 0, 10), box));  // on a face
  CHECK_FALSE(triangleCrossesBox(Vec3(11, 0, 0), Vec3(12, 5, 0), Vec3(11, 0, 8), box)); // beside
  // Beside an edge, only an edge-cross-product axis separates it.
  CHECK_FALSE(triangleCrossesBox(Vec3(9, -2, 5), Vec3(12.5, 1.5, 5), Vec3(12.5, -2, 5), box));
  CHECK(triangleCrossesBox(Vec3(7, -2, 5), Vec3(10.5, 1.5, 5), Vec3(10.5, -2, 5), box));
  TriangleMesh cube = boxMesh(Vec3(0, 0, 0), Vec3(10, 10, 10));
  CHECK(trianglesCrossing({&cube}, Aabb{Vec3(2, 2, 2), Vec3(8, 8, 8)}) == 0);   // within the solid
  CHECK(trianglesCrossing({&cube}, Aabb{Vec3(2, 2, 8), Vec3(8, 8, 12)}) == 2);  // through the top face
  CHECK(trianglesCrossing({&cube}, Aabb{Vec3(2, 2, 10), Vec3(8, 8, 12)}) == 0); // resting on it
}
