#include "core/geometry/hull_simplification.h"

#include "core/base/rng.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace mw;

namespace {
// Points on an ellipsoid with semi-axes 60, 40, 25: every one is a hull vertex.
ConvexHull ellipsoidHull(int n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> p;
  while (int(p.size()) < n) {
    Vec3 d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (d.norm() > 1 || d.norm() < 1e-3) continue;
    d.normalize();
    p.emplace_back(60 * d.x(), 40 * d.y(), 25 * d.z());
  }
  auto h = convexHull(p);
  REQUIRE(h.isOk());
  return h.value();
}
bool contains(const std::vector<Vec3>& all, const Vec3& v) {
  return std::find(all.begin(), all.end(), v) != all.end();
}
} // namespace

TEST_CASE("a hull within the budget comes back unchanged", "[hull][simplify]") {
  const ConvexHull h = ellipsoidHull(300, 3);
  HullSimplificationOptions opt;
  opt.maxVertices = 300;
  auto s = simplifyHull(h, opt);
  REQUIRE(s.isOk());
  CHECK(s->vertices == h.vertices);
  CHECK(s->volume == h.volume);
}

TEST_CASE("a dense hull is decimated to the budget, inside the original", "[hull][simplify]") {
  const ConvexHull h = ellipsoidHull(3000, 5);
  REQUIRE(h.vertices.size() == 3000);
  const double ellipsoid = 4.0 / 3 * kPi * 60 * 40 * 25;
  for (size_t budget : {size_t(1000), size_t(300), size_t(60)}) {
    INFO("budget " << budget);
    HullSimplificationOptions opt;
    opt.maxVertices = budget;
    auto s = simplifyHull(h, opt);
    REQUIRE(s.isOk());
    CHECK(s->vertices.size() <= budget);
    CHECK(s->vertices.size() >= budget * 9 / 10);
    // Only original vertices are kept, so the result lies inside the original hull.
    for (const Vec3& v : s->vertices) CHECK(contains(h.vertices, v));
    CHECK(s->volume <= h.volume);
    CHECK(s->volume > 0.85 * h.volume);
    CHECK(h.volume == Approx(ellipsoid).epsilon(0.01));
  }
  // More budget, less loss.
  HullSimplificationOptions a, b;
  a.maxVertices = 1000;
  b.maxVertices = 100;
  CHECK(simplifyHull(h, a)->volume > simplifyHull(h, b)->volume);
}

TEST_CASE("the decimation is deterministic", "[hull][simplify]") {
  const ConvexHull h = ellipsoidHull(1500, 9);
  HullSimplificationOptions opt;
  opt.maxVertices = 200;
  auto a = simplifyHull(h, opt);
  auto b = simplifyHull(h, opt);
  REQUIRE(a.isOk());
  REQUIRE(b.isOk());
  CHECK(a->vertices == b->vertices);
}

TEST_CASE("the smallest budget still gives a solid", "[hull][simplify]") {
  const ConvexHull h = ellipsoidHull(500, 11);
  HullSimplificationOptions opt;
  opt.maxVertices = 4;
  auto s = simplifyHull(h, opt);
  REQUIRE(s.isOk());
  CHECK(s->vertices.size() == 4);
  CHECK(s->volume > 0);
}
