#include "core/base/rng.h"
#include "core/geometry/convex_hull.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <set>

using namespace mw;

namespace {

std::vector<Vec3> cubeCorners(double lo, double hi) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.push_back(Vec3(i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo));
  return p;
}

// Every directed triangle edge is matched by its reverse exactly once (closed, consistently oriented).
bool isClosedManifold(const ConvexHull& h) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : h.triangles)
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : count)
    if (n != 1 || count.count({e.second, e.first}) == 0 || count[{e.second, e.first}] != 1) return false;
  return true;
}

// Triangles face outward: their normal agrees with their plane's, and every vertex is beneath them.
bool isOutwardAndConvex(const ConvexHull& h, double tol) {
  for (size_t t = 0; t < h.triangles.size(); ++t) {
    const auto& tr = h.triangles[t];
    const Vec3 n = (h.vertices[tr[1]] - h.vertices[tr[0]]).cross(h.vertices[tr[2]] - h.vertices[tr[0]]);
    if (n.dot(h.planeNormals[h.trianglePlane[t]]) <= 0) return false;
  }
  for (size_t k = 0; k < h.planeNormals.size(); ++k)
    for (const Vec3& v : h.vertices)
      if (h.planeNormals[k].dot(v) > h.planeOffsets[k] + tol) return false;
  return true;
}

double maxExcess(const ConvexHull& h, const Vec3& p) {
  double w = -kInf;
  for (size_t k = 0; k < h.planeNormals.size(); ++k)
    w = std::max(w, h.planeNormals[k].dot(p) - h.planeOffsets[k]);
  return w;
}

} // namespace

TEST_CASE("hull of a cube with face, edge, interior and duplicate points", "[hull]") {
  std::vector<Vec3> pts;
  Rng rng(7);
  for (int i = 0; i < 300; ++i) { // points on the faces first, so they are seen before the corners
    Vec3 p(rng.uniform(0, 2), rng.uniform(0, 2), rng.uniform(0, 2));
    p[rng.below(3)] = rng.chance(0.5) ? 0.0 : 2.0;
    pts.push_back(p);
  }
  for (int i = 0; i < 50; ++i)
    pts.push_back(Vec3(rng.uniform(0.1, 1.9), rng.uniform(0.1, 1.9), rng.uniform(0.1, 1.9)));
  for (int i = 0; i < 12; ++i) pts.push_back(Vec3(2, 2 * i / 11.0, 0)); // on an edge
  for (const Vec3& c : cubeCorners(0, 2)) {
    pts.push_back(c);
    pts.push_back(c); // duplicates
  }
  auto h = convexHull(pts);
  REQUIRE(h);
  CHECK(h->vertices.size() == 8);
  CHECK(h->triangles.size() == 12);
  CHECK(h->planeNormals.size() == 6);
  CHECK(h->trianglePlane.size() == 12);
  CHECK(h->volume == Approx(8.0).epsilon(1e-12));
  for (size_t k = 0; k < h->planeNormals.size(); ++k) {
    CHECK(h->planeNormals[k].cwiseAbs().maxCoeff() == Approx(1.0).epsilon(1e-12));
    CHECK(
        (h->planeOffsets[k] == Approx(2.0).margin(1e-12) || h->planeOffsets[k] == Approx(0.0).margin(1e-12)));
  }
  CHECK(isClosedManifold(h.value()));
  CHECK(isOutwardAndConvex(h.value(), 1e-12));
  for (const Vec3& p : pts) CHECK(maxExcess(h.value(), p) <= 1e-12);
}

TEST_CASE("hull of random points matches brute-force facets", "[hull]") {
  Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec3> pts;
    const int n = 40 + 10 * trial;
    for (int i = 0; i < n; ++i) pts.push_back(Vec3(rng.gauss(), rng.gauss(), rng.gauss()) * 10.0);
    auto h = convexHull(pts);
    REQUIRE(h);
    // Brute force: a triple is a facet when every other point lies strictly on one side.
    std::set<std::array<int, 3>> facets;
    std::set<int> extreme;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) {
          const Vec3 nr = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
          int pos = 0, neg = 0;
          for (int m = 0; m < n; ++m) {
            const double s = nr.dot(pts[m] - pts[i]);
            pos += s > 1e-9;
            neg += s < -1e-9;
          }
          if (pos == 0 || neg == 0) {
            facets.insert({i, j, k});
            extreme.insert(i), extreme.insert(j), extreme.insert(k);
          }
        }
    CHECK(h->triangles.size() == facets.size());
    CHECK(h->planeNormals.size() == facets.size()); // general position: every facet is a triangle
    CHECK(h->vertices.size() == extreme.size());
    // Same triangles, as sets of input points.
    std::set<std::array<int, 3>> got;
    for (const auto& t : h->triangles) {
      std::array<int, 3> ids;
      for (int k = 0; k < 3; ++k) {
        ids[k] = -1;
        for (int m = 0; m < n; ++m)
          if (pts[m] == h->vertices[t[k]]) ids[k] = m;
      }
      std::sort(ids.begin(), ids.end());
      got.insert(ids);
    }
    CHECK(got == facets);
    CHECK(isClosedManifold(h.value()));
    CHECK(isOutwardAndConvex(h.value(), 1e-9));
    // Volume from the brute-force facets.
    double vol = 0;
    const Vec3 o = pts[0];
    for (const auto& t : h->triangles)
      vol += (h->vertices[t[0]] - o).dot((h->vertices[t[1]] - o).cross(h->vertices[t[2]] - o)) / 6;
    CHECK(h->volume == Approx(vol).epsilon(1e-10));
  }
}

TEST_CASE("hull of 10k points, sphere and box surface", "[hull]") {
  Rng rng(3);
  std::vector<Vec3> sphere;
  for (int i = 0; i < 10000; ++i) {
    Vec3 v(rng.gauss(), rng.gauss(), rng.gauss());
    sphere.push_back(v.normalized() * (i % 3 == 0 ? 50.0 * rng.uniform() : 50.0));
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto h = convexHull(sphere);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(h);
  CHECK(secs < 5.0); // O(n h) would be ~1e8 plane tests; the conflict lists keep it well under a second
  CHECK(isClosedManifold(h.value()));
  const size_t V = h->vertices.size(), T = h->triangles.size();
  CHECK(V > 6000);               // the points with radius exactly 50 (two thirds) are all extreme
  CHECK(V + T - 3 * T / 2 == 2); // Euler
  CHECK(h->volume == Approx(4.0 / 3.0 * kPi * 50 * 50 * 50).epsilon(0.01));
  double worst = -kInf;
  for (const Vec3& p : sphere) worst = std::max(worst, maxExcess(h.value(), p));
  CHECK(worst <= 1e-9);

  // An STL-like box: a 40x40 grid on every face of a 100 x 60 x 30 box, 9600 points, all coplanar in sixes.
  std::vector<Vec3> grid;
  const Vec3 size(100, 60, 30);
  for (int f = 0; f < 6; ++f)
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) {
        const int k = f / 2, a = (k + 1) % 3, b = (k + 2) % 3;
        Vec3 p;
        p[k] = f % 2 ? size[k] : 0;
        p[a] = size[a] * i / 39.0;
        p[b] = size[b] * j / 39.0;
        grid.push_back(p);
      }
  auto g = convexHull(grid);
  REQUIRE(g);
  CHECK(g->vertices.size() == 8);
  CHECK(g->planeNormals.size() == 6);
  CHECK(g->triangles.size() == 12);
  CHECK(g->volume == Approx(100 * 60 * 30).epsilon(1e-12));
}

TEST_CASE("hull is deterministic", "[hull]") {
  Rng rng(5);
  std::vector<Vec3> pts;
  for (int i = 0; i < 500; ++i) pts.push_back(Vec3(rng.uniform(), rng.uniform(), rng.uniform()));
  auto a = convexHull(pts), b = convexHull(pts);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->vertices == b->vertices);
  CHECK(a->triangles == b->triangles);
  CHECK(a->planeOffsets == b->planeOffsets);
}

TEST_CASE("hull rejects degenerate input with a clear message", "[hull]") {
  using Catch::Matchers::Contains;
  auto few = convexHull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  REQUIRE_FALSE(few);
  CHECK_THAT(few.message(), Contains("at least 4 points"));
  CHECK(few.status().kind() == ErrorKind::BadInput);

  std::vector<Vec3> line;
  for (int i = 0; i < 10; ++i) line.push_back(Vec3(i, 2 * i, -i));
  auto l = convexHull(line);
  REQUIRE_FALSE(l);
  CHECK_THAT(l.message(), Contains("collinear"));

  std::vector<Vec3> plane;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) plane.push_back(Vec3(i, j, 0.5 * i + 0.25 * j));
  auto p = convexHull(plane);
  REQUIRE_FALSE(p);
  CHECK_THAT(p.message(), Contains("coplanar"));

  auto same = convexHull(std::vector<Vec3>(6, Vec3(1, 2, 3)));
  REQUIRE_FALSE(same);
  CHECK_THAT(same.message(), Contains("coincide"));

  std::vector<Vec3> nan = cubeCorners(0, 1);
  nan[5].y() = std::nan("");
  auto n = convexHull(nan);
  REQUIRE_FALSE(n);
  CHECK_THAT(n.message(), Contains("point 5 is not finite"));

  // Flat within the relative tolerance counts as flat; just above it is a (thin) solid.
  std::vector<Vec3> thin = cubeCorners(0, 100);
  for (Vec3& v : thin) v.z() *= 1e-12;
  CHECK_FALSE(convexHull(thin));
  for (Vec3& v : thin) v.z() *= 1e6; // 1e-4 mm thick
  auto t = convexHull(thin);
  REQUIRE(t);
  CHECK(t->vertices.size() == 8);
  CHECK(t->volume == Approx(100 * 100 * 1e-4).epsilon(1e-6));
}

// ---------------------------------------------------------------- half-spaces

namespace {
std::vector<Vec3> axisNormals() {
  return {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
}
} // namespace

TEST_CASE("half-space intersection of a box with redundant planes", "[hull][halfspace]") {
  std::vector<Vec3> n = axisNormals();
  std::vector<double> d = {3, -1, 2, 0, 5, 1}; // x in [1,3], y in [0,2], z in [-1,5]
  n.push_back(Vec3(1, 1, 1).normalized());     // redundant
  d.push_back(100);
  n.push_back(Vec3(2, 0, 0)); // redundant, unnormalised duplicate of x <= 3
  d.push_back(6);
  n.push_back(Vec3(1, 0, 0)); // exact duplicate
  d.push_back(3);
  auto h = intersectHalfspaces(n, d);
  REQUIRE(h);
  CHECK(h->vertices.size() == 8);
  CHECK(h->planeNormals.size() == 6);
  CHECK(h->volume == Approx(2 * 2 * 6).epsilon(1e-12));
  for (const Vec3& v : h->vertices) {
    CHECK((std::abs(v.x() - 1) < 1e-12 || std::abs(v.x() - 3) < 1e-12));
    CHECK((std::abs(v.y() - 0) < 1e-12 || std::abs(v.y() - 2) < 1e-12));
    CHECK((std::abs(v.z() + 1) < 1e-12 || std::abs(v.z() - 5) < 1e-12));
  }
  // With a hint inside, and with one outside (ignored), the answer is the same.
  const Vec3 inside(2, 1, 0), outside(10, 10, 10);
  auto hi = intersectHalfspaces(n, d, &inside);
  auto ho = intersectHalfspaces(n, d, &outside);
  REQUIRE(hi);
  REQUIRE(ho);
  CHECK(hi->volume == Approx(24).epsilon(1e-12));
  CHECK(ho->volume == Approx(24).epsilon(1e-12));
}

TEST_CASE("inner volume of a trapezoidal prism", "[hull][halfspace]") {
  // Trapezoid in xz: bottom width 100 (z = 0), top width 60 (z = 40), depth 50 along y.
  std::vector<Vec3> pts = {Vec3(0, 0, 0),  Vec3(100, 0, 0),  Vec3(80, 0, 40),  Vec3(20, 0, 40),
                           Vec3(0, 50, 0), Vec3(100, 50, 0), Vec3(80, 50, 40), Vec3(20, 50, 40)};
  auto hull = convexHull(pts);
  REQUIRE(hull);
  REQUIRE(hull->planeNormals.size() == 6);
  CHECK(hull->volume == Approx(0.5 * (100 + 60) * 40 * 50).epsilon(1e-12));
  const double t = 2.0;
  std::vector<double> inner = hull->planeOffsets;
  for (double& o : inner) o -= t;
  auto in = intersectHalfspaces(hull->planeNormals, inner);
  REQUIRE(in);
  // Inward offset by t: height 40 - 2t, depth 50 - 2t; the slanted sides (slope 2:1 in x per z) move
  // horizontally by t * sqrt(5) / 2... computed exactly: a side with unit normal n = (2, 0, 1)/sqrt(5)
  // shifts by t along n, i.e. by t * sqrt(5) / 2 along x at fixed z.
  const double dx = t * std::sqrt(5.0) / 2.0;
  // bottom z = t: the side x = z / 2 moved right by dx -> x = t / 2 + dx; top z = 40 - t.
  const double h = 40 - 2 * t;
  const double bottomW = 100 - 2 * (t / 2 + dx);
  const double topW = bottomW - 2 * (h / 2);
  CHECK(in->volume == Approx(0.5 * (bottomW + topW) * h * (50 - 2 * t)).epsilon(1e-10));
  CHECK(in->vertices.size() == 8);
}

TEST_CASE("half-space intersection of many tangent planes (LP centre)", "[hull][halfspace]") {
  Rng rng(9);
  std::vector<Vec3> n;
  std::vector<double> d;
  for (int i = 0; i < 400; ++i) {
    n.push_back(Vec3(rng.gauss(), rng.gauss(), rng.gauss()).normalized());
    d.push_back(10.0 + n.back().dot(Vec3(100, -50, 20))); // a polytope around a sphere at (100,-50,20)
  }
  auto h = intersectHalfspaces(n, d);
  REQUIRE(h);
  CHECK(h->volume > 4.0 / 3.0 * kPi * 1000);
  CHECK(h->volume < 1.3 * 4.0 / 3.0 * kPi * 1000);
  for (const Vec3& v : h->vertices)
    for (size_t i = 0; i < n.size(); ++i) REQUIRE(n[i].dot(v) <= d[i] + 1e-9);
  // Every vertex lies on at least three of the planes.
  for (const Vec3& v : h->vertices) {
    int on = 0;
    for (size_t i = 0; i < n.size(); ++i) on += std::abs(n[i].dot(v) - d[i]) < 1e-7;
    CHECK(on >= 3);
  }
}

TEST_CASE("half-space intersection errors", "[hull][halfspace]") {
  using Catch::Matchers::Contains;
  std::vector<Vec3> n = axisNormals();
  std::vector<double> empty = {1, 1, 1, 1, 1, -2}; // z <= 1 and z >= 2
  auto e = intersectHalfspaces(n, empty);
  REQUIRE_FALSE(e);
  CHECK_THAT(e.message(), Contains("empty"));

  std::vector<double> flat = {1, 1, 1, 1, 0, 0}; // z = 0
  auto f = intersectHalfspaces(n, flat);
  REQUIRE_FALSE(f);
  CHECK_THAT(f.message(), Contains("flat"));

  std::vector<Vec3> open = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
  auto u = intersectHalfspaces(open, {1, 1, 1, 1, 1});
  REQUIRE_FALSE(u);
  CHECK_THAT(u.message(), Contains("unbounded"));

  std::vector<Vec3> cone = {Vec3(1, 0, 1), Vec3(-1, 0, 1), Vec3(0, 1, 1), Vec3(0, -1, 1)};
  auto c = intersectHalfspaces(cone, {0, 0, 0, 0});
  REQUIRE_FALSE(c);
  CHECK_THAT(c.message(), Contains("unbounded"));

  auto few = intersectHalfspaces({Vec3(1, 0, 0)}, {1});
  REQUIRE_FALSE(few);
  CHECK_THAT(few.message(), Contains("fewer than 4"));

  auto mismatch = intersectHalfspaces(n, {1, 2});
  REQUIRE_FALSE(mismatch);

  std::vector<Vec3> zero = axisNormals();
  zero[2] = Vec3::Zero();
  auto z = intersectHalfspaces(zero, {1, 1, 1, 1, 1, 1});
  REQUIRE_FALSE(z);
  CHECK_THAT(z.message(), Contains("half-space 2"));
}

namespace {
// The face planes of a UV sphere (radius r, seg x rings), moved inward by t.
void uvSpherePlanes(double r, int seg, int rings, double t, std::vector<Vec3>& n, std::vector<double>& d) {
  std::vector<Vec3> p = {Vec3(0, 0, r), Vec3(0, 0, -r)};
  for (int j = 1; j < rings; ++j)
    for (int i = 0; i < seg; ++i) {
      const double th = kPi * j / rings, ph = 2 * kPi * i / seg;
      p.push_back(r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  auto h = convexHull(p);
  REQUIRE(h);
  REQUIRE(h->planeNormals.size() == size_t(seg * rings)); // planar quads merged, triangles at the poles
  n = h->planeNormals;
  d = h->planeOffsets;
  for (double& o : d) o -= t;
}
} // namespace

TEST_CASE("half-space intersection with near-duplicate planes", "[hull][halfspace]") {
  // A cube whose top plane is given twice, the second tilted and shifted by 1e-9.
  std::vector<Vec3> n = axisNormals();
  std::vector<double> d = {1, 1, 1, 1, 1, 1};
  n.push_back(Vec3(1e-9, 0, 1));
  d.push_back(1 + 1e-9);
  auto h = intersectHalfspaces(n, d);
  REQUIRE(h);
  CHECK(h->vertices.size() == 8);
  CHECK(h->planeNormals.size() == 6);
  CHECK(h->volume == Approx(8).epsilon(1e-8));
  for (const Vec3& v : h->vertices) CHECK(v.cwiseAbs().maxCoeff() == Approx(1).epsilon(1e-8));

  // The inner planes of dense UV spheres (40 x 25 and 80 x 50, radius 50, wall 2), each given a
  // second time, tilted and shifted by 1e-7 (as hulls of float meshes give them): the polytope is
  // that of the planes given once.
  for (int seg : {40, 80}) {
    INFO(seg << " segments");
    std::vector<Vec3> sn;
    std::vector<double> sd;
    uvSpherePlanes(50, seg, seg * 5 / 8, 2, sn, sd);
    auto ref = intersectHalfspaces(sn, sd);
    REQUIRE(ref);
    const size_t P = sn.size();
    for (size_t k = 0; k < P; ++k) {
      const double a = double(k);
      sn.push_back((sn[k] + 1e-7 * Vec3(std::sin(a), std::cos(1.7 * a), std::sin(2.3 * a))).normalized());
      sd.push_back(sd[k] + 1e-7);
    }
    auto dup = intersectHalfspaces(sn, sd);
    INFO(dup.message());
    REQUIRE(dup);
    CHECK(dup->planeNormals.size() == P);
    CHECK(dup->vertices.size() == ref->vertices.size());
    CHECK(dup->volume == Approx(ref->volume).epsilon(1e-8));
    for (const Vec3& v : dup->vertices) {
      double worst = -kInf;
      for (size_t k = 0; k < sn.size(); ++k) worst = std::max(worst, sn[k].dot(v) - sd[k]);
      REQUIRE(worst == Approx(0).margin(1e-5)); // on the boundary: inside every plane, to the merge radius
    }
  }
}
