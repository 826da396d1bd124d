#include "core/model/enclosure.h"
#include "core/model/fit_check.h"

#include "../model_fixtures.h"

using namespace mw;
using namespace mw::test;

TEST_CASE("a box enclosure has six faces, five walls and the inner volume", "[enclosure]") {
  Device d = deviceFromJson(kSmallBox);
  const Enclosure& e = d.enclosure;
  REQUIRE(e.faces().size() == 6);
  REQUIRE(e.walls().size() == 5);
  REQUIRE(e.lidFaces().size() == 1);
  REQUIRE(e.faces()[size_t(e.mainLid())].normal.z() == Approx(1.0));
  REQUIRE(e.innerVolume() == Approx(96.0 * 76.0 * 46.0).epsilon(1e-9));
  for (const auto& w : e.walls()) {
    // Every wall is a slab of the box: an axis-aligned box 2 mm thick along its face normal.
    REQUIRE(w.solid.isAabb);
    Vec3 n = e.faces()[size_t(w.face)].normal;
    REQUIRE(std::abs(n.dot(w.solid.bounds.size())) == Approx(2.0));
  }
  REQUIRE(e.innerExcess(Vec3(50, 40, 25)) == Approx(-23.0));
  REQUIRE(e.innerExcess(Vec3(1, 40, 25)) == Approx(1.0));
}

TEST_CASE("a trapezoid's slanted walls and inner volume", "[enclosure]") {
  // Bottom 100 x 60, top 60 x 60, height 40: the x faces lean in.
  std::vector<Vec3> pts = {{0, 0, 0},   {100, 0, 0}, {0, 60, 0},   {100, 60, 0},
                           {20, 0, 40}, {80, 0, 40}, {20, 60, 40}, {80, 60, 40}};
  auto e = Enclosure::build(pts, 2.0, {Vec3(0, 0, 1), Vec3(0, 0, -1)});
  REQUIRE(e.isOk());
  REQUIRE(e->faces().size() == 6);
  REQUIRE(e->walls().size() == 4);
  // Inner volume: a prism with trapezoid cross-section; faces moved in by 2.
  double slant = std::sqrt(20.0 * 20.0 + 40.0 * 40.0);
  double dx = 2.0 * slant / 40.0; // horizontal shift of a slanted face moved 2 mm along its normal
  double h = 36.0, y = 56.0;
  double bottom = 100.0 - 2 * dx - 2 * (2.0 * 20.0 / 40.0); // at z=2 the faces are in by 1 more each
  double top = bottom - 2 * (h * 20.0 / 40.0);
  REQUIRE(e->innerVolume() == Approx(0.5 * (bottom + top) * h * y).epsilon(1e-6));
}

TEST_CASE("a dense UV sphere's hull has an inner volume", "[enclosure]") {
  // 40 x 25 segments, radius 50, the radii off by up to 1e-7 (as float meshes are): the quads split
  // into faces at tiny angles, whose inner planes are near duplicates.
  const int seg = 40, rings = 25;
  const double t = 2.0;
  auto sphere = [&](double wobble) {
    std::vector<Vec3> p = {Vec3(0, 0, 50), Vec3(0, 0, -50)};
    for (int j = 1; j < rings; ++j)
      for (int i = 0; i < seg; ++i) {
        const double th = kPi * j / rings, ph = 2 * kPi * i / seg;
        const double r = 50 + wobble * double((i * 7 + j * 13) % 5 - 2) / 2;
        p.push_back(r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
      }
    return p;
  };
  // Reference: the exact sphere's planes moved in (no near duplicates).
  auto exact = convexHull(sphere(0));
  REQUIRE(exact);
  REQUIRE(exact->planeNormals.size() == size_t(seg * rings));
  std::vector<double> in = exact->planeOffsets;
  for (double& o : in) o -= t;
  auto ref = intersectHalfspaces(exact->planeNormals, in);
  REQUIRE(ref);

  Vec3 lid = exact->planeNormals[0]; // a triangle at the north pole
  for (const Vec3& n : exact->planeNormals)
    if (n.z() > lid.z()) lid = n;
  auto e = Enclosure::build(sphere(1e-7), t, {lid});
  INFO(e.message());
  REQUIRE(e.isOk());
  REQUIRE(e->faces().size() > size_t(seg * rings)); // the split quads
  REQUIRE(e->walls().size() + e->lidFaces().size() == e->faces().size());
  REQUIRE(e->innerVolume() < e->hull().volume);
  REQUIRE(e->innerVolume() == Approx(ref->volume).epsilon(1e-6));
  for (const Vec3& v : e->inner().vertices) {
    // Inside the hull, the wall thickness from its nearest face.
    double worst = -kInf;
    for (const auto& f : e->faces()) worst = std::max(worst, f.normal.dot(v) - f.offset);
    REQUIRE(worst == Approx(-t).margin(1e-5));
    REQUIRE(e->innerExcess(v) <= 1e-5);
  }
}

TEST_CASE("enclosure errors name the field", "[enclosure]") {
  std::vector<Vec3> cube = {{0, 0, 0},  {10, 0, 0},  {0, 10, 0},  {10, 10, 0},
                            {0, 0, 10}, {10, 0, 10}, {0, 10, 10}, {10, 10, 10}};
  auto flat = Enclosure::build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, 1.0, {});
  REQUIRE(!flat.isOk());
  REQUIRE_THAT(flat.message(), Catch::Contains("enclosure.hull"));
  auto few = Enclosure::build({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 1.0, {});
  REQUIRE_THAT(few.message(), Catch::Contains("at least 4"));
  auto lid = Enclosure::build(cube, 1.0, {Vec3(1, 1, 0)});
  REQUIRE_THAT(lid.message(), Catch::Contains("enclosure.lids[0]") && Catch::Contains("no hull face"));
  auto thick = Enclosure::build(cube, 6.0, {Vec3(0, 0, 1)});
  REQUIRE_THAT(thick.message(), Catch::Contains("wall_thickness"));
  auto zero = Enclosure::build(cube, 0.0, {Vec3(0, 0, 1)});
  REQUIRE_THAT(zero.message(), Catch::Contains("wall_thickness"));
  std::vector<Vec3> all = {Vec3(0, 0, 1),  Vec3(0, 0, -1), Vec3(1, 0, 0),
                           Vec3(-1, 0, 0), Vec3(0, 1, 0),  Vec3(0, -1, 0)};
  auto lids = Enclosure::build(cube, 1.0, all);
  REQUIRE_THAT(lids.message(), Catch::Contains("solid wall"));
}

TEST_CASE("fit check refuses parts that cannot fit and accepts tight fits", "[enclosure]") {
  Device d = deviceFromJson(kSmallBox);
  REQUIRE(checkComponentFits(d, 0).isOk());
  REQUIRE(checkComponentFits(d, 1).isOk());
  // 96 x 76 x 46 inner: a 95 x 20 x 20 bar fits, a 97 one does not, in any rotation.
  d.components[1].boxes[0].box = Aabb(Vec3(0, 0, 0), Vec3(95, 20, 20));
  REQUIRE(checkComponentFits(d, 1).isOk());
  d.components[1].boxes[0].box = Aabb(Vec3(0, 0, 0), Vec3(97, 20, 20));
  auto s = checkComponentFits(d, 1);
  REQUIRE(!s.isOk());
  REQUIRE(s.kind() == ErrorKind::Infeasible);
  REQUIRE_THAT(s.message(), Catch::Contains("'cell'") && Catch::Contains("any allowed rotation"));
  // A long bar fits only standing along x: with "none" rotations it must already be along x.
  d.components[1].boxes[0].box = Aabb(Vec3(0, 0, 0), Vec3(20, 90, 20));
  d.components[1].rotations = RotationSet::None;
  REQUIRE(!checkComponentFits(d, 1).isOk());
  d.components[1].rotations = RotationSet::Z4;
  REQUIRE(checkComponentFits(d, 1).isOk());
  // A lock outside the enclosure.
  d.components[0].lock.x = 150.0;
  auto l = checkComponentFits(d, 0);
  REQUIRE(!l.isOk());
  REQUIRE_THAT(l.message(), Catch::Contains("lock") && Catch::Contains("x=150"));
}

TEST_CASE("a keep-out: K, its wall K+ as a solid wall, the usable volume and the exit distance",
          "[enclosure][keepout]") {
  // keepout-l: a 104 x 84 x 44 box with the corner x in [20, 60], y in [10, 50] cut out (an L).
  Device d = assetDevice("keepout-l.device.json");
  const Enclosure& e = d.enclosure;
  REQUIRE(e.keepouts().size() == 1);
  const Keepout& k = e.keepouts()[0];
  REQUIRE(k.solid.isAabb);
  REQUIRE(k.wall.isAabb);
  REQUIRE((k.wall.bounds.lo - (k.solid.bounds.lo - Vec3::Constant(2))).norm() < 1e-9);
  REQUIRE((k.wall.bounds.hi - (k.solid.bounds.hi + Vec3::Constant(2))).norm() < 1e-9);
  // Five solid hull walls (the top is the lid), then K+.
  REQUIRE(e.walls().size() == 6);
  REQUIRE(e.walls().back().face == -1);
  REQUIRE(e.walls().back().keepout == 0);
  for (size_t w = 0; w + 1 < e.walls().size(); ++w) REQUIRE(e.walls()[w].keepout == -1);
  // K+ covers x in [18, 50], y in [8, 40] of the inner volume (x <= 50, y <= 40, z in [2, 42]).
  REQUIRE(k.innerShare == Approx(32.0 * 32 * 40).epsilon(1e-9));
  REQUIRE(e.usableVolume() == Approx(100.0 * 80 * 40 - 32.0 * 32 * 40).epsilon(1e-9));
  // The exit distance: to the hull, or into K, whichever comes first; 0 outside the hull.
  REQUIRE(e.exitDistance(Vec3(0, 0, 20), Vec3(1, 0, 0)) == Approx(52.0));
  REQUIRE(e.exitDistance(Vec3(0, 20, 20), Vec3(1, 0, 0)) == Approx(20.0));
  REQUIRE(e.exitDistance(Vec3(30, 0, 20), Vec3(0, 1, 0)) == Approx(10.0));
  REQUIRE(e.exitDistance(Vec3(30, 20, 20), Vec3(0, 1, 0)) == 0.0); // inside K
  REQUIRE(e.exitDistance(Vec3(0, 0, 50), Vec3(1, 0, 0)) == 0.0);   // above the hull
  REQUIRE(e.exitDistance(Vec3(0, 0, 20), Vec3(0, 0, 1)) == Approx(24.0));
  REQUIRE(e.exitDistance(Vec3(-30, 0, 20), Vec3(1, 1, 0).normalized()) ==
          Approx(std::sqrt(2.0) * 42.0)); // leaves through y = 42 before it reaches K at x = 20
}

// A tilted slab of the given thickness through the cube [0, 100]^3, as 8 corners.
static std::vector<Vec3> tiltedSlab(double thickness) {
  const Vec3 n = Vec3(1, 1, 0.4).normalized();
  const Vec3 a = n.cross(Vec3(0, 0, 1)).normalized(), b = n.cross(a);
  const Vec3 c(80, 80, 50);
  std::vector<Vec3> pts;
  for (double s : {-20.0, 20.0})
    for (double t : {-20.0, 20.0})
      for (double h : {0.0, thickness}) pts.push_back(c + s * a + t * b + h * n);
  return pts;
}

// Near-flat keep-outs are refused: verify_design.py can under-estimate distances to them
// (kMinKeepoutWidth; docs/benchmarks.md, session 17). A thin but printable one is kept.
TEST_CASE("a keep-out thinner than the minimum is refused, naming the field", "[enclosure][keepout]") {
  std::vector<Vec3> cube;
  for (double x : {0.0, 100.0})
    for (double y : {0.0, 100.0})
      for (double z : {0.0, 100.0}) cube.push_back(Vec3(x, y, z));
  for (double thin : {1e-3, 0.01, 0.049}) {
    auto e = Enclosure::build(cube, 2.0, {Vec3(0, 0, 1)}, {tiltedSlab(thin)});
    INFO(thin << " mm: " << e.message());
    REQUIRE(!e.isOk());
    REQUIRE(e.status().kind() == ErrorKind::BadInput);
    REQUIRE_THAT(e.message(), Catch::Contains("enclosure.keepouts[0].hull") && Catch::Contains("thick"));
  }
  for (double ok : {0.051, 0.8}) {
    auto e = Enclosure::build(cube, 2.0, {Vec3(0, 0, 1)}, {tiltedSlab(ok)});
    INFO(ok << " mm: " << e.message());
    REQUIRE(e.isOk());
    REQUIRE(e->keepouts().size() == 1);
  }
  // The second of two keep-outs is named.
  auto two = Enclosure::build(cube, 2.0, {Vec3(0, 0, 1)}, {tiltedSlab(1.0), tiltedSlab(1e-3)});
  REQUIRE_THAT(two.message(), Catch::Contains("enclosure.keepouts[1].hull"));
}
