#include "core/geometry/polytope.h"
#include "core/geometry/shape.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>

using namespace mw;

namespace {

bool hasDirection(const std::vector<Vec3>& dirs, const Vec3& d, bool signedDir) {
  for (const Vec3& u : dirs) {
    const double c = u.dot(d.normalized());
    if (c > 1 - 1e-12 || (!signedDir && c < -1 + 1e-12)) return true;
  }
  return false;
}

std::vector<Vec3> boxPoints(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back(Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()));
  return p;
}

} // namespace

TEST_CASE("polytope of a box from points is detected as an AABB", "[polytope]") {
  auto pts = boxPoints(Vec3(-1, 2, 3), Vec3(4, 5, 10));
  pts.push_back(Vec3(0, 3, 5)); // interior
  pts.push_back(Vec3(4, 3, 5)); // on a face
  auto p = Polytope::fromPoints(pts);
  REQUIRE(p);
  CHECK(p->isAabb);
  CHECK(p->vertices.size() == 8);
  CHECK(p->faceNormals.size() == 6);
  CHECK(p->faceOffsets.size() == 6);
  CHECK(p->edgeDirs.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(hasDirection(p->edgeDirs, Vec3::Unit(k), false));
    CHECK(hasDirection(p->faceNormals, Vec3::Unit(k), true));
    CHECK(hasDirection(p->faceNormals, -Vec3::Unit(k), true));
  }
  CHECK(p->bounds.lo == Vec3(-1, 2, 3));
  CHECK(p->bounds.hi == Vec3(4, 5, 10));
  CHECK(p->volume() == Approx(5 * 3 * 7));
  CHECK(p->planeExcess(Vec3(0, 3, 5)) == Approx(-1.0)); // 1 from x = -1
  CHECK(p->planeExcess(Vec3(6, 3, 5)) == Approx(2.0));
  // The shape of an AABB polytope is the Box fast path.
  const Shape s = Shape::makePolytope(p.value());
  CHECK(s.kind == ShapeKind::Box);
  CHECK(s.box.lo == p->bounds.lo);

  // Within 1e-9 relative it is still a box; a visible tilt is not.
  auto almost = boxPoints(Vec3(0, 0, 0), Vec3(100, 100, 100));
  almost[7].x() += 1e-8;
  auto a = Polytope::fromPoints(almost);
  REQUIRE(a);
  CHECK(a->isAabb);
  auto tilted = boxPoints(Vec3(0, 0, 0), Vec3(100, 100, 100));
  tilted[7].x() += 1e-3;
  auto t = Polytope::fromPoints(tilted);
  REQUIRE(t);
  CHECK_FALSE(t->isAabb);
  CHECK(Shape::makePolytope(t.value()).kind == ShapeKind::Polytope);
}

TEST_CASE("fromAabb matches fromPoints", "[polytope]") {
  const Aabb b(Vec3(1, 2, 3), Vec3(2, 4, 8));
  const Polytope p = Polytope::fromAabb(b);
  CHECK(p.isAabb);
  CHECK(p.vertices.size() == 8);
  CHECK(p.faceNormals.size() == 6);
  CHECK(p.edgeDirs.size() == 3);
  CHECK(p.volume() == Approx(1 * 2 * 5));
  for (size_t k = 0; k < p.faceNormals.size(); ++k) {
    double mx = -kInf;
    for (const Vec3& v : p.vertices) mx = std::max(mx, p.faceNormals[k].dot(v));
    CHECK(mx == Approx(p.faceOffsets[k]));
  }
}

TEST_CASE("features of a rotated cube, a tetrahedron and a prism", "[polytope]") {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> cube;
  for (const Vec3& v : boxPoints(Vec3(-1, -1, -1), Vec3(1, 1, 1))) cube.push_back(R * v + Vec3(5, 0, 0));
  auto c = Polytope::fromPoints(cube);
  REQUIRE(c);
  CHECK_FALSE(c->isAabb);
  CHECK(c->faceNormals.size() == 6);
  CHECK(c->edgeDirs.size() == 3);
  CHECK(c->volume() == Approx(8.0));
  for (int k = 0; k < 3; ++k) {
    CHECK(hasDirection(c->edgeDirs, R.col(k), false));
    CHECK(hasDirection(c->faceNormals, R.col(k), true));
    CHECK(hasDirection(c->faceNormals, -R.col(k), true));
  }
  for (size_t k = 0; k < c->faceNormals.size(); ++k)
    CHECK(c->faceOffsets[k] == Approx(1 + c->faceNormals[k].x() * 5));

  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  REQUIRE(tet);
  CHECK(tet->faceNormals.size() == 4);
  CHECK(tet->edgeDirs.size() == 6);
  CHECK(tet->volume() == Approx(1.0 / 6));
  CHECK(hasDirection(tet->faceNormals, Vec3(1, 1, 1), true));
  CHECK(tet->planeExcess(Vec3(0.1, 0.1, 0.1)) == Approx(-0.1));

  // Triangular prism: 5 faces; edge lines: 3 of the triangle plus one shared by the three sides.
  auto prism = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 3, 0), Vec3(0, 0, 10),
                                     Vec3(4, 0, 10), Vec3(0, 3, 10), Vec3(1, 1, 5), Vec3(2, 0, 5)});
  REQUIRE(prism);
  CHECK(prism->vertices.size() == 6);
  CHECK(prism->faceNormals.size() == 5);
  CHECK(prism->edgeDirs.size() == 4);
  CHECK(prism->volume() == Approx(6.0 * 10));
  CHECK(hasDirection(prism->faceNormals, Vec3(3, 4, 0), true));

  CHECK_FALSE(Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}));
}

TEST_CASE("shape bounds and support for every kind", "[shape]") {
  const Aabb b(Vec3(0, 0, 0), Vec3(1, 2, 3));
  const Shape box = Shape::makeBox(b);
  CHECK(box.bounds().lo == b.lo);
  CHECK(box.support(Vec3(1, -1, 1)) == Vec3(1, 0, 3));

  const Shape sw = Shape::makeSweptBox(b, Vec3(10, -5, 0));
  CHECK(sw.bounds().lo == Vec3(0, -5, 0));
  CHECK(sw.bounds().hi == Vec3(11, 2, 3));
  CHECK(sw.support(Vec3(1, 0, 0)) == Vec3(11, -5 + 2, 3)); // ties (0 components) take hi
  CHECK(sw.support(Vec3(-1, 0, 0)).x() == 0);
  CHECK(sw.support(Vec3(0, -1, 0)) == Vec3(11, -5, 3));

  const Shape cap = Shape::makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 10), 2);
  CHECK(cap.bounds().lo == Vec3(-2, -2, -2));
  CHECK(cap.bounds().hi == Vec3(2, 2, 12));
  CHECK((cap.support(Vec3(0, 3, 4)) - Vec3(0, 1.2, 11.6)).norm() < 1e-12);
  CHECK((cap.support(Vec3(0, 0, -1)) - Vec3(0, 0, -2)).norm() < 1e-12);

  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  REQUIRE(tet);
  const Shape pt = Shape::makePolytope(tet.value());
  CHECK(pt.kind == ShapeKind::Polytope);
  CHECK(pt.bounds().hi == Vec3(1, 1, 1));
  CHECK(pt.support(Vec3(-1, 2, 1)) == Vec3(0, 1, 0));
}

TEST_CASE("polytope edges join two faces and name their direction", "[polytope]") {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> cube;
  for (const Vec3& v : boxPoints(Vec3(-1, -2, -3), Vec3(1, 2, 3))) cube.push_back(R * v);
  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  auto c = Polytope::fromPoints(cube);
  REQUIRE(tet);
  REQUIRE(c);
  const Polytope box = Polytope::fromAabb(Aabb(Vec3(0, 0, 0), Vec3(1, 2, 3)));
  const Polytope* all[] = {&tet.value(), &c.value(), &box};
  for (const Polytope* p : all) {
    CHECK(p->edges.size() == (p == &tet.value() ? 6u : 12u));
    std::vector<int> perDir(p->edgeDirs.size(), 0);
    for (const Polytope::Edge& e : p->edges) {
      REQUIRE(e.dir >= 0);
      REQUIRE(size_t(e.dir) < p->edgeDirs.size());
      ++perDir[size_t(e.dir)];
      const Vec3 d = p->vertices[size_t(e.v1)] - p->vertices[size_t(e.v0)];
      CHECK(std::abs(std::abs(d.normalized().dot(p->edgeDirs[size_t(e.dir)])) - 1) < 1e-12);
      CHECK(e.face0 != e.face1);
      // Both ends lie on both faces; the edge is normal to both face normals.
      for (int f : {e.face0, e.face1}) {
        const Vec3& n = p->faceNormals[size_t(f)];
        CHECK(std::abs(n.dot(p->vertices[size_t(e.v0)]) - p->faceOffsets[size_t(f)]) < 1e-9);
        CHECK(std::abs(n.dot(p->vertices[size_t(e.v1)]) - p->faceOffsets[size_t(f)]) < 1e-9);
      }
    }
    for (int n : perDir) CHECK(n == (p == &tet.value() ? 1 : 4)); // a box has 4 parallel edges per direction
    // fromAabb leaves the box axes out: a box takes the kernels' box path.
    CHECK(p->boxAxesReady == (p != &box));
  }
  CHECK(box.boxAxes.empty());
  CHECK(box.satTable.empty());
  // The kernels' structure-of-arrays table holds the same planes (offsets relative to vertex 0) and
  // box axes.
  for (const Polytope* p : {&tet.value(), &c.value()}) {
    const size_t nf = p->faceNormals.size(), na = p->boxAxes.size();
    REQUIRE(p->satTable.size() == 4 * nf + 5 * na);
    for (size_t f = 0; f < nf; ++f) {
      for (int j = 0; j < 3; ++j) CHECK(p->satTable[size_t(j) * nf + f] == p->faceNormals[f][j]);
      CHECK(p->satTable[3 * nf + f] == Approx(p->faceOffsets[f] - p->faceNormals[f].dot(p->vertices[0])));
    }
    const double* ax = p->satTable.data() + 4 * nf;
    for (size_t i = 0; i < na; ++i) {
      for (int j = 0; j < 3; ++j) CHECK(ax[size_t(j) * na + i] == p->boxAxes[i].u[j]);
      CHECK(ax[3 * na + i] == p->boxAxes[i].centre);
      CHECK(ax[4 * na + i] == p->boxAxes[i].halfWidth);
    }
  }
  // A tetrahedron: each box axis is a unit vector normal to its edge and to e_k, with the extent
  // of the vertices along it.
  for (const Polytope::BoxAxis& a : tet->boxAxes) {
    CHECK(std::abs(a.u.norm() - 1) < 1e-12);
    CHECK(std::abs(a.u.dot(tet->edgeDirs[size_t(a.dir)])) < 1e-12);
    CHECK(std::abs(a.u[a.k]) < 1e-12);
    double mn = kInf, mx = -kInf;
    for (const Vec3& v : tet->vertices) {
      mn = std::min(mn, a.u.dot(v - tet->vertices[0]));
      mx = std::max(mx, a.u.dot(v - tet->vertices[0]));
    }
    CHECK(a.centre == Approx(0.5 * (mn + mx)).margin(1e-12));
    CHECK(a.halfWidth == Approx(0.5 * (mx - mn)).margin(1e-12));
  }
}

TEST_CASE("faceEdgeMask is the face/edge adjacency, and empty beyond 64 edges", "[polytope]") {
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> cube;
  for (const Vec3& v : boxPoints(Vec3(-1, -2, -3), Vec3(1, 2, 3))) cube.push_back(R * v);
  std::vector<Vec3> ball; // 40 points on a sphere: 3 * 40 - 6 = 114 edges
  for (int i = 0; i < 40; ++i) {
    const double z = -1 + (2 * i + 1) / 40.0, r = std::sqrt(1 - z * z), a = 2.39996 * i;
    ball.push_back(Vec3(r * std::cos(a), r * std::sin(a), z));
  }
  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  auto c = Polytope::fromPoints(cube);
  auto b = Polytope::fromPoints(ball);
  REQUIRE(tet);
  REQUIRE(c);
  REQUIRE(b);
  for (const Polytope* p : {&tet.value(), &c.value()}) {
    REQUIRE(p->faceEdgeMask.size() == p->faceNormals.size());
    for (size_t f = 0; f < p->faceNormals.size(); ++f)
      for (size_t i = 0; i < p->edges.size(); ++i) {
        const bool joins = p->edges[i].face0 == int(f) || p->edges[i].face1 == int(f);
        CHECK(((p->faceEdgeMask[f] >> i) & 1) == uint64_t(joins));
      }
  }
  CHECK(b->edges.size() > 64);
  CHECK(b->faceEdgeMask.empty());
  CHECK(b->boxAxesReady); // the kernels still have their tables; they scan the edges instead
}
