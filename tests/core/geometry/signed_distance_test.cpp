#include "core/base/rng.h"
#include "core/geometry/polytope.h"
#include "core/geometry/signed_distance.h"
#include "exact_reference.h"
#include "random_shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

using namespace mw;
using mw::test::Kind;

namespace {

const double kTol = 1e-9;    // hand-computed cases: exact up to rounding
const double kRefTol = 1e-6; // vs the brute-force reference at 100 mm scale (its own rounding is ~1e-9)

Aabb box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Aabb(Vec3(x0, y0, z0), Vec3(x1, y1, z1));
}

// Both argument orders; delta is symmetric.
double sd(const Shape& a, const Shape& b) {
  const double ab = signedDistance(a, b), ba = signedDistance(b, a);
  CHECK(ab == Approx(ba).margin(1e-9));
  return ab;
}

const char* kindName(Kind k) {
  switch (k) {
  case Kind::Box:
    return "box";
  case Kind::SweptBox:
    return "swept";
  case Kind::Capsule:
    return "capsule";
  case Kind::Polytope:
    return "polytope";
  case Kind::OrientedBox:
    return "oriented box";
  }
  return "?";
}

std::string describe(const Shape& s) {
  std::ostringstream o;
  o.precision(17);
  auto v = [&](const Vec3& x) { o << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")"; };
  switch (s.kind) {
  case ShapeKind::Box:
    o << "box ", v(s.box.lo), o << " ", v(s.box.hi);
    break;
  case ShapeKind::SweptBox:
    o << "swept ", v(s.box.lo), o << " ", v(s.box.hi), o << " + ", v(s.sweep);
    break;
  case ShapeKind::Capsule:
    o << "capsule ", v(s.a), o << " ", v(s.b), o << " r " << s.radius;
    break;
  case ShapeKind::Polytope:
    o << "polytope {";
    for (const Vec3& x : s.poly->vertices) v(x), o << " ";
    o << "}";
    break;
  }
  return o.str();
}

const Kind kKinds[] = {Kind::Box, Kind::SweptBox, Kind::Capsule, Kind::Polytope, Kind::OrientedBox};

} // namespace

// ------------------------------------------------------------------------------ hand-computed

TEST_CASE("box-box signed distance: touching, coplanar, deep, diagonal", "[geometry][sd]") {
  const Shape unit = Shape::makeBox(box(0, 0, 0, 1, 1, 1));
  // Face contact, and contact along a shared face plane with partial overlap of the faces.
  CHECK(sd(unit, Shape::makeBox(box(1, 0, 0, 2, 1, 1))) == Approx(0).margin(kTol));
  CHECK(sd(unit, Shape::makeBox(box(0.5, 0.5, 1, 1.5, 1.5, 2))) == Approx(0).margin(kTol));
  // Edge and corner contact.
  CHECK(sd(unit, Shape::makeBox(box(1, 1, 0, 2, 2, 1))) == Approx(0).margin(kTol));
  CHECK(sd(unit, Shape::makeBox(box(1, 1, 1, 2, 2, 2))) == Approx(0).margin(kTol));
  // Coplanar faces (same z range), apart along x.
  CHECK(sd(unit, Shape::makeBox(box(1.25, 0, 0, 3, 1, 1))) == Approx(0.25).epsilon(kTol));
  // Coplanar faces, overlapping: the shallowest axis wins (0.25 along x, not 1 along y or z).
  CHECK(sd(unit, Shape::makeBox(box(0.75, 0, 0, 3, 1, 1))) == Approx(-0.25).epsilon(kTol));
  // Deep overlap: a small box in the middle of a big one leaves along its shortest way out.
  CHECK(sd(Shape::makeBox(box(0, 0, 0, 10, 10, 10)), Shape::makeBox(box(4, 3, 4, 6, 5, 6))) ==
        Approx(-5).epsilon(kTol));
  CHECK(sd(unit, unit) == Approx(-1).epsilon(kTol));
  // Diagonal offsets: distance between the nearest edges / corners.
  CHECK(sd(unit, Shape::makeBox(box(2, 2, 0, 3, 3, 1))) == Approx(std::sqrt(2.0)).epsilon(kTol));
  CHECK(sd(unit, Shape::makeBox(box(2, 3, 3, 3, 4, 4))) == Approx(std::sqrt(1 + 4 + 4.0)).epsilon(kTol));
  CHECK(sd(unit, Shape::makeBox(box(-3, -3, 0.5, -1, -2, 5))) == Approx(std::sqrt(1 + 4.0)).epsilon(kTol));
  // An overlap along a diagonal offset: the depth is the smallest overlap per axis.
  CHECK(sd(unit, Shape::makeBox(box(0.9, 0.8, 0.7, 2, 2, 2))) == Approx(-0.1).epsilon(kTol));
}

TEST_CASE("capsule signed distance: box edge, face, inside; capsule pairs", "[geometry][sd]") {
  const Shape unit = Shape::makeBox(box(0, 0, 0, 1, 1, 1));
  // A vertical capsule beside the box's vertical edge x = y = 1.
  const double s2 = std::sqrt(2.0);
  CHECK(sd(unit, Shape::makeCapsule(Vec3(2, 2, -1), Vec3(2, 2, 2), 0.5)) == Approx(s2 - 0.5).epsilon(kTol));
  // The same edge, the core 0.1 * sqrt(2) from it: overlap by r - that.
  CHECK(sd(unit, Shape::makeCapsule(Vec3(1.1, 1.1, -1), Vec3(1.1, 1.1, 2), 0.5)) ==
        Approx(0.1 * s2 - 0.5).epsilon(kTol));
  // Crossing the edge at right angles (segment along x - y): nearest at the segment's middle.
  CHECK(sd(unit, Shape::makeCapsule(Vec3(3, 1, 0.5), Vec3(1, 3, 0.5), 0.25)) ==
        Approx(s2 - 0.25).epsilon(kTol)); // |(2, 2) - (1, 1)|
  // Touching a face, and a capsule end cap touching a corner.
  CHECK(sd(unit, Shape::makeCapsule(Vec3(0.5, 0.5, 1.5), Vec3(0.5, 0.5, 3), 0.5)) == Approx(0).margin(kTol));
  const Vec3 dir = Vec3(1, 1, 1).normalized();
  CHECK(sd(unit, Shape::makeCapsule(Vec3(1, 1, 1) + 2 * dir, Vec3(1, 1, 1) + 5 * dir, 0.5)) ==
        Approx(1.5).epsilon(kTol));
  // Fully inside: the core leaves by 0.5 (along x or y), then the radius.
  CHECK(sd(unit, Shape::makeCapsule(Vec3(0.5, 0.5, 0.2), Vec3(0.5, 0.5, 0.8), 0.1)) ==
        Approx(-0.6).epsilon(kTol));
  // Capsule pairs: skew, parallel, crossing.
  CHECK(sd(Shape::makeCapsule(Vec3(0, 0, 0), Vec3(4, 0, 0), 0.5),
           Shape::makeCapsule(Vec3(2, -3, 2), Vec3(2, 3, 2), 0.5)) == Approx(1).epsilon(kTol));
  CHECK(sd(Shape::makeCapsule(Vec3(0, 0, 0), Vec3(4, 0, 0), 1),
           Shape::makeCapsule(Vec3(1, 1, 0), Vec3(6, 1, 0), 1)) == Approx(-1).epsilon(kTol));
  CHECK(sd(Shape::makeCapsule(Vec3(0, 0, 0), Vec3(4, 0, 0), 1),
           Shape::makeCapsule(Vec3(2, -3, 0), Vec3(2, 3, 0), 2)) == Approx(-3).epsilon(kTol));
  // Collinear: the cores overlap along x, the depth is the radii (a push sideways). The brute-force
  // reference gets this wrong (see exact_reference.h), so it is checked here by hand.
  CHECK(sd(Shape::makeCapsule(Vec3(0, 0, 0), Vec3(4, 0, 0), 1),
           Shape::makeCapsule(Vec3(2, 0, 0), Vec3(6, 0, 0), 0.5)) == Approx(-1.5).epsilon(kTol));
  // Point capsules are spheres.
  CHECK(sd(Shape::makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 0), 1),
           Shape::makeCapsule(Vec3(3, 4, 0), Vec3(3, 4, 0), 1)) == Approx(3).epsilon(kTol));
  CHECK(sd(Shape::makeCapsule(Vec3(0.5, 0.5, 3), Vec3(0.5, 0.5, 3), 1), unit) == Approx(1).epsilon(kTol));
}

TEST_CASE("swept box signed distance: passing through, beside, axis sweeps", "[geometry][sd]") {
  const Shape unit = Shape::makeBox(box(0, 0, 0, 1, 1, 1));
  // An axis-aligned sweep is a longer box.
  const Shape through = Shape::makeSweptBox(box(-5, 0.2, 0.3, -4, 0.8, 0.6), Vec3(10, 0, 0));
  CHECK(sd(unit, through) == Approx(-0.6).epsilon(kTol));
  CHECK(sd(Shape::makeBox(through.bounds()), unit) == Approx(-0.6).epsilon(kTol));
  // Stopping short of the box.
  CHECK(sd(unit, Shape::makeSweptBox(box(-5, 0.2, 0.3, -4, 0.8, 0.6), Vec3(2.5, 0, 0))) ==
        Approx(1.5).epsilon(kTol));
  // A diagonal sweep (direction (-1, 1, 0)) beside the box: the facet with normal e_z x g, which no
  // box axis sees, is nearest (to the corner x = y = 1).
  const Shape beside = Shape::makeSweptBox(box(4.5, -1.5, 0, 5.5, -0.5, 1), Vec3(-6, 6, 0));
  CHECK(sd(unit, beside) == Approx(1 / std::sqrt(2.0)).epsilon(kTol));
  // The same sweep passing through a tall box: its depth is along (1, 1, 0), not any axis.
  const Shape tall = Shape::makeBox(box(0, 0, 0, 1, 1, 10));
  const Shape diag = Shape::makeSweptBox(box(2.5, -2.5, 4.5, 3.5, -1.5, 5.5), Vec3(-5, 5, 0));
  CHECK(sd(tall, diag) == Approx(-std::sqrt(2.0)).epsilon(kTol));
  // Two swept boxes crossing.
  const Shape diag2 = Shape::makeSweptBox(box(-2.5, -2.5, 4.5, -1.5, -1.5, 5.5), Vec3(5, 5, 0));
  CHECK(sd(diag, diag2) == Approx(ref::signedDistance(diag, diag2)).epsilon(1e-9));
  // A zero sweep is the box.
  CHECK(sd(unit, Shape::makeSweptBox(box(2, 2, 0, 3, 3, 1), Vec3::Zero())) ==
        Approx(std::sqrt(2.0)).epsilon(kTol));
  // A capsule fastener sweep through a swept component.
  CHECK(sd(through, Shape::makeCapsule(Vec3(0, 0.5, 0.45), Vec3(0, 0.5, 5), 0.1)) ==
        Approx(-0.25).epsilon(kTol)); // leaves along +-y by 0.3 + r or along z by 0.15 + r
}

TEST_CASE("polytope signed distance: tetrahedron, rotated box, AABB polytope", "[geometry][sd]") {
  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  REQUIRE(tet);
  REQUIRE(!tet->isAabb);
  const Shape t = Shape::makePolytope(tet.value());
  REQUIRE(t.kind == ShapeKind::Polytope);
  const double s3 = std::sqrt(3.0);
  // The slanted face x + y + z = 1 against a box corner (1, 1, 1) and (0.2, 0.2, 0.2).
  CHECK(sd(t, Shape::makeBox(box(1, 1, 1, 2, 2, 2))) == Approx(2 / s3).epsilon(kTol));
  CHECK(sd(t, Shape::makeBox(box(0.2, 0.2, 0.2, 1, 1, 1))) == Approx(-0.4 / s3).epsilon(kTol));
  // Touching the slanted face at a box corner, and a coplanar face z = 0 with a box below.
  CHECK(sd(t, Shape::makeBox(box(1 / 3., 1 / 3., 1 / 3., 2, 2, 2))) == Approx(0).margin(kTol));
  CHECK(sd(t, Shape::makeBox(box(0, 0, -1, 1, 1, 0))) == Approx(0).margin(kTol));
  CHECK(sd(t, Shape::makeBox(box(0, 0, -1, 1, 1, 0.1))) == Approx(-0.1).epsilon(kTol));
  // A box rotated 45 degrees about z, its corner pointing at a box face / into it.
  const double h = std::sqrt(0.5);
  std::vector<Vec3> diamond;
  for (double z : {0.0, 1.0})
    for (const Vec3& c : {Vec3(h, 0, 0), Vec3(0, h, 0), Vec3(-h, 0, 0), Vec3(0, -h, 0)})
      diamond.push_back(c + Vec3(0, 0, z));
  auto rot = Polytope::fromPoints(diamond);
  REQUIRE(rot);
  REQUIRE(!rot->isAabb);
  const Shape r = Shape::makePolytope(rot.value());
  CHECK(sd(r, Shape::makeBox(box(1, -1, 0, 2, 1, 1))) == Approx(1 - h).epsilon(kTol));
  CHECK(sd(r, Shape::makeBox(box(0.5, -1, 0, 2, 1, 1))) == Approx(0.5 - h).epsilon(kTol));
  // Its slanted face x + y = h against the corner (1, 1) of a box: distance (2 - h) / sqrt 2.
  CHECK(sd(r, Shape::makeBox(box(1, 1, 0.2, 2, 2, 0.8))) == Approx((2 - h) / std::sqrt(2.0)).epsilon(kTol));
  // Capsule along z through the diamond's centre: leaves along a slanted face normal, h / sqrt 2 + r.
  CHECK(sd(r, Shape::makeCapsule(Vec3(0, 0, -1), Vec3(0, 0, 2), 0.1)) == Approx(-0.5 - 0.1).epsilon(kTol));
  // A polytope that is an AABB takes the box path and gives the same value as the general path.
  test::ShapePool pool;
  const Aabb b(Vec3(0, 0, 0), Vec3(2, 3, 4));
  const Polytope p = Polytope::fromAabb(b);
  const Shape general = pool.polytope(p);
  const Shape other = Shape::makeBox(box(1.5, 1, 1, 5, 5, 5));
  CHECK(Shape::makePolytope(p).kind == ShapeKind::Box);
  CHECK(sd(general, other) == Approx(-0.5).epsilon(kTol));
  // The tetrahedron inside it leaves along its slanted face's normal (1/sqrt 3), not an axis (1).
  CHECK(sd(t, general) == Approx(-1 / s3).epsilon(kTol));
}

// ------------------------------------------------------------------------------ random vs exact

TEST_CASE("signed distance matches the exact reference on random pairs", "[geometry][sd][random]") {
  Rng rng(20240607);
  test::ShapePool pool;
  int total = 0, overlapping = 0;
  for (Kind ka : kKinds)
    for (Kind kb : kKinds) {
      if (int(kb) < int(ka)) continue;
      const int n = (ka == Kind::Polytope || kb == Kind::Polytope) ? 300 : 400;
      double worst = 0;
      std::string worstCase;
      for (int i = 0; i < n; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        const double exact = ref::signedDistance(a, b);
        const double fast = signedDistance(a, b);
        const double fastBa = signedDistance(b, a);
        const double err = std::max(std::abs(fast - exact), std::abs(fastBa - exact));
        if (err > worst) {
          worst = err;
          std::ostringstream o;
          o.precision(17);
          o << describe(a) << " vs " << describe(b) << ": fast " << fast << " / " << fastBa << ", exact "
            << exact;
          worstCase = o.str();
        }
        ++total;
        overlapping += exact < 0;
      }
      INFO(kindName(ka) << " vs " << kindName(kb) << ", worst: " << worstCase);
      CHECK(worst <= kRefTol);
    }
  // The generator is meant to give mostly overlaps and some near misses: both must be covered.
  CHECK(overlapping > total / 3);
  CHECK(overlapping < total * 9 / 10);
}

TEST_CASE("signedDistanceBelow is exact below the cap and >= cap above it", "[geometry][sd][random]") {
  Rng rng(77);
  test::ShapePool pool;
  const double caps[] = {-5.0, -1.0, -0.05, 0.0, 0.5, 2.0, 10.0, kInf};
  int below = 0, above = 0;
  for (Kind ka : kKinds)
    for (Kind kb : kKinds)
      for (int i = 0; i < 40; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        const double exact = ref::signedDistance(a, b);
        for (double cap : caps) {
          const double v = signedDistanceBelow(a, b, cap);
          INFO(describe(a) << " vs " << describe(b) << " cap " << cap << " exact " << exact << " got " << v);
          if (exact < cap - kRefTol) {
            ++below;
            CHECK(v == Approx(exact).margin(kRefTol));
          } else if (exact >= cap + kRefTol) {
            ++above;
            CHECK(v >= cap - 1e-12);
            CHECK(v <= exact + kRefTol); // what it returns there is a proven lower bound
          }
          // overlapsBeyond: penetration deeper than tol.
          if (cap < 0 && std::abs(exact + -cap) > kRefTol) CHECK(overlapsBeyond(a, b, -cap) == (exact < cap));
        }
      }
  CHECK(below > 1000);
  CHECK(above > 1000);
}

TEST_CASE("signed distance of a point to a shape", "[geometry][sd]") {
  const Shape unit = Shape::makeBox(box(0, 0, 0, 1, 1, 1));
  CHECK(signedDistance(Vec3(0.5, 0.5, 0.5), unit) == Approx(-0.5).epsilon(kTol));
  CHECK(signedDistance(Vec3(0.9, 0.5, 0.2), unit) == Approx(-0.1).epsilon(kTol));
  CHECK(signedDistance(Vec3(1, 0.5, 0.5), unit) == Approx(0).margin(kTol));
  CHECK(signedDistance(Vec3(2, 2, 0.5), unit) == Approx(std::sqrt(2.0)).epsilon(kTol));
  CHECK(signedDistance(Vec3(0, 0, 5), Shape::makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 2), 1)) ==
        Approx(2).epsilon(kTol));
  CHECK(signedDistance(Vec3(0.5, 0, 1), Shape::makeCapsule(Vec3(0, 0, 0), Vec3(0, 0, 2), 1)) ==
        Approx(-0.5).epsilon(kTol));
  CHECK(signedDistance(Vec3(0, 0, 0.5), Shape::makeSweptBox(box(0, 0, 0, 1, 1, 1), Vec3(-2, 0, 0))) ==
        Approx(0).margin(kTol));
  CHECK(signedDistance(Vec3(-1, 0.5, 0.5), Shape::makeSweptBox(box(0, 0, 0, 1, 1, 1), Vec3(-2, 0, 0))) ==
        Approx(-0.5).epsilon(kTol));

  Rng rng(5);
  test::ShapePool pool;
  for (Kind k : kKinds) {
    double worst = 0;
    for (int i = 0; i < 300; ++i) {
      const Shape s = test::randomShape(rng, k, Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0), pool);
      const Aabb bb = s.bounds().inflated(5);
      const Vec3 p(rng.uniform(bb.lo.x(), bb.hi.x()), rng.uniform(bb.lo.y(), bb.hi.y()),
                   rng.uniform(bb.lo.z(), bb.hi.z()));
      const double exact = ref::signedDistance(ref::Convex({p}, 0.0), ref::convexOf(s));
      const double got = signedDistance(p, s);
      INFO(kindName(k) << ": " << describe(s) << " p " << p.transpose() << " exact " << exact << " got "
                       << got);
      CHECK(got == Approx(exact).margin(kRefTol));
      worst = std::max(worst, std::abs(got - exact));
    }
    INFO(kindName(k) << " worst " << worst);
    CHECK(worst <= kRefTol);
  }
}

TEST_CASE("gjkDistance is the Euclidean distance, 0 on overlap", "[geometry][sd][random]") {
  const Shape unit = Shape::makeBox(box(0, 0, 0, 1, 1, 1));
  CHECK(gjkDistance(unit, Shape::makeBox(box(2, 2, 2, 3, 3, 3))) == Approx(std::sqrt(3.0)).epsilon(1e-12));
  CHECK(gjkDistance(unit, Shape::makeBox(box(0.5, 0.5, 0.5, 3, 3, 3))) == 0.0);
  CHECK(gjkDistance(unit, Shape::makeCapsule(Vec3(2, 2, -1), Vec3(2, 2, 2), 0.5)) ==
        Approx(std::sqrt(2.0) - 0.5).epsilon(1e-12));
  Rng rng(99);
  test::ShapePool pool;
  for (Kind ka : kKinds)
    for (Kind kb : kKinds) {
      double worst = 0;
      std::string worstCase;
      for (int i = 0; i < 150; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        const double exact = std::max(0.0, ref::signedDistance(a, b));
        const double g = gjkDistance(a, b);
        // GJK can only report "touching" within rounding of a real overlap.
        const double err = std::abs(g - exact);
        if (err > worst) {
          worst = err;
          worstCase = describe(a) + " vs " + describe(b) + ": gjk " + std::to_string(g) + " exact " +
                      std::to_string(exact);
        }
      }
      INFO(kindName(ka) << " vs " << kindName(kb) << ", worst: " << worstCase);
      CHECK(worst <= kRefTol);
    }
}

TEST_CASE("polytope caches: translated, hand-assembled and chamfered polytopes", "[geometry][sd][random]") {
  Rng rng(31);
  test::ShapePool pool;
  for (int i = 0; i < 200; ++i) {
    // randomPair translates the second polytope after it was built: its caches must follow.
    const auto [a, b] = test::randomPair(rng, i % 2 ? Kind::Box : Kind::SweptBox, Kind::Polytope, pool);
    // The same polytope without edges or box axes, as a caller could assemble it: the kernels fall
    // back to testing every edge pair, with the same result.
    Polytope bare;
    bare.vertices = b.poly->vertices;
    bare.faceNormals = b.poly->faceNormals;
    bare.faceOffsets = b.poly->faceOffsets;
    bare.edgeDirs = b.poly->edgeDirs;
    bare.bounds = b.poly->bounds;
    const Shape sb = pool.polytope(bare);
    auto rebuilt = Polytope::fromPoints(b.poly->vertices);
    REQUIRE(rebuilt);
    const Shape sr = pool.polytope(rebuilt.value());
    const double exact = ref::signedDistance(a, b);
    INFO(describe(a) << " vs " << describe(b));
    CHECK(signedDistance(a, b) == Approx(exact).margin(kRefTol));
    CHECK(signedDistance(a, sb) == Approx(exact).margin(kRefTol));
    CHECK(signedDistance(sb, sr) == Approx(signedDistance(sr, b)).margin(kRefTol));
    // Below the cap both are exact; above it each path returns its own bound >= cap.
    if (exact < -kRefTol) CHECK(signedDistanceBelow(a, sb, 0.0) == Approx(exact).margin(kRefTol));
    if (exact > kRefTol) CHECK(signedDistanceBelow(a, sb, 0.0) >= 0.0);
  }
  // A unit cube with the corner (1, 1, 1) cut at 0.5 along each edge: the slanted face
  // x + y + z = 2.5 against a box corner beyond it, and the axis faces against a touching box.
  std::vector<Vec3> pts;
  for (int i = 0; i < 7; ++i) pts.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  for (const Vec3& v : {Vec3(0.5, 1, 1), Vec3(1, 0.5, 1), Vec3(1, 1, 0.5)}) pts.push_back(v);
  auto cut = Polytope::fromPoints(pts);
  REQUIRE(cut);
  const Shape c = pool.polytope(cut.value());
  CHECK(sd(c, Shape::makeBox(box(1, 1, 1, 2, 2, 2))) == Approx(0.5 / std::sqrt(3.0)).epsilon(kTol));
  CHECK(sd(c, Shape::makeBox(box(1, 0, 0, 2, 0.5, 0.5))) == Approx(0).margin(kTol));
  CHECK(sd(c, Shape::makeBox(box(1.5, 0, 0, 2, 0.5, 0.5))) == Approx(0.5).epsilon(kTol));
  // Beyond the cut but not beyond the faces x, y, z = 1: apart along the slanted normal...
  CHECK(sd(c, Shape::makeBox(box(0.9, 0.9, 0.9, 2, 2, 2))) == Approx(0.2 / std::sqrt(3.0)).epsilon(kTol));
  // ...and into it: its depth is along that normal (0.4 / sqrt 3 < 0.3 along an axis).
  CHECK(sd(c, Shape::makeBox(box(0.7, 0.7, 0.7, 2, 2, 2))) == Approx(-0.4 / std::sqrt(3.0)).epsilon(kTol));
  CHECK(sd(c, Shape::makeCapsule(Vec3(2, 2, 2), Vec3(3, 3, 3), 0.25)) ==
        Approx((6 - 2.5) / std::sqrt(3.0) - 0.25).epsilon(kTol));
}

// ------------------------------------------------------------------------------ oriented boxes

namespace {

// A pillar whose frame has one world axis exactly (screws in a coordinate plane, like the builder's
// screwFrame), or a random frame.
Polytope pillar(Rng& rng, const Vec3& centre, bool planarScrew) {
  if (!planarScrew) return test::randomOrientedBox(rng, centre);
  const double a = rng.uniform(0.1, kPi - 0.1);
  Mat3 r = Mat3::Identity();
  const int k = rng.below(3), i = (k + 1) % 3, j = (k + 2) % 3;
  r(i, i) = std::cos(a), r(i, j) = -std::sin(a), r(j, i) = std::sin(a), r(j, j) = std::cos(a);
  const Vec3 h(0.5 * rng.uniform(3.5, 6.0), 0.5 * rng.uniform(3.5, 6.0), 0.5 * rng.uniform(5, 30));
  std::vector<Vec3> pts;
  for (int c = 0; c < 8; ++c)
    pts.push_back(centre + r * Vec3(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z()));
  return Polytope::fromPoints(pts).value();
}

// Translates p to where its bounds and `to` meet, at random (overlaps and near misses).
void moveNear(Rng& rng, Polytope& p, const Aabb& to) {
  const Vec3 reach = 0.5 * (to.size() + p.bounds.size()) + Vec3::Constant(3.0);
  Vec3 t = to.center() - p.bounds.center();
  for (int k = 0; k < 3; ++k) t[k] += rng.uniform(-1, 1) * reach[k];
  for (Vec3& v : p.vertices) v += t;
  for (size_t k = 0; k < p.faceNormals.size(); ++k) p.faceOffsets[k] += p.faceNormals[k].dot(t);
  p.bounds = p.bounds.translated(t);
}

} // namespace

TEST_CASE("oriented boxes: detected when built, not for other hulls", "[geometry][sd][obox]") {
  Rng rng(1616);
  for (int i = 0; i < 50; ++i) {
    const Polytope p = pillar(rng, Vec3(rng.uniform(-100, 100), 0, 50), i % 2);
    CHECK(p.isOrientedBox);
    CHECK_FALSE(test::randomPolytope(rng, Vec3::Zero()).isOrientedBox);
  }
  CHECK_FALSE(Polytope::fromAabb(box(0, 0, 0, 1, 2, 3)).isOrientedBox);
  CHECK_FALSE(
      Polytope::fromPoints(Polytope::fromAabb(box(0, 0, 0, 1, 2, 3)).vertices)->isOrientedBox); // an AABB
  // A parallelepiped sheared by 1e-6: a box to the eye, not to the kernels.
  const Polytope b = pillar(rng, Vec3::Zero(), false);
  std::vector<Vec3> sheared = b.vertices;
  for (Vec3& v : sheared) v += 1e-6 * v.z() * Vec3(1, 0, 0);
  CHECK_FALSE(Polytope::fromPoints(sheared)->isOrientedBox);
}

// The closed forms for a capsule or swept box against an oriented box against the general polytope
// path (the same polytope with isOrientedBox cleared), δ and the capped query, both orders.
TEST_CASE("oriented-box kernels agree with the general path", "[geometry][sd][obox][random]") {
  Rng rng(1617);
  test::ShapePool pool;
  double worst = 0, worstRef = 0;
  int overlaps = 0, n = 0;
  for (int i = 0; i < 1200; ++i) {
    const Kind ka = i % 2 ? Kind::Capsule : Kind::SweptBox;
    Shape a = test::randomShape(rng, ka, Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0), pool);
    if (i % 7 == 3 && ka == Kind::Capsule) a.b = a.a;               // a point
    if (i % 7 == 5 && ka == Kind::SweptBox) a.sweep = Vec3::Zero(); // no sweep
    const Polytope& p = pool.polys.emplace_back(pillar(rng, Vec3::Zero(), i % 3 == 0));
    REQUIRE(p.isOrientedBox);
    // Place the pillar where the bounding boxes meet (overlaps and near misses).
    const Aabb ba = a.bounds();
    Polytope& moved = pool.polys.back();
    moveNear(rng, moved, ba);
    Polytope general = moved;
    general.isOrientedBox = false;
    Shape b, g;
    b.kind = g.kind = ShapeKind::Polytope;
    b.poly = &moved, g.poly = &general;
    const double v = signedDistance(a, b), vg = signedDistance(g, a);
    INFO(describe(a) << " vs " << describe(b) << ": " << v << " general " << vg);
    CHECK(signedDistance(b, a) == v);
    worst = std::max(worst, std::abs(v - vg));
    if (i < 300) worstRef = std::max(worstRef, std::abs(v - ref::signedDistance(a, b)));
    for (double cap : {-1.0, -1e-6, 0.0, 0.5, 2.0}) {
      const double c = signedDistanceBelow(a, b, cap);
      if (vg < cap - 1e-9) CHECK(c == Approx(vg).margin(1e-9));
      if (vg > cap + 1e-9) CHECK(c >= cap);
      if (cap <= 0 && std::abs(vg + -cap) > 1e-9) CHECK(overlapsBeyond(b, a, -cap) == (vg < cap));
    }
    overlaps += v < 0;
    ++n;
  }
  CHECK(worst <= 1e-9);
  CHECK(worstRef <= kRefTol);
  CHECK(overlaps > n / 4);
  CHECK(overlaps < n * 9 / 10);
}

// The swept-box kernel against an oriented box (21 facet axes, facet witness) on the sweeps that
// make its axes degenerate: none, along a box axis, along a pillar axis (exactly and off by 1e-9),
// random; pillars with and without a world axis; both orders, the general path and brute force.
TEST_CASE("swept box vs oriented box: degenerate sweeps", "[geometry][sd][obox][random]") {
  Rng rng(1717);
  test::ShapePool pool;
  double worst = 0, worstRef = 0;
  int overlaps = 0, n = 0;
  for (int i = 0; i < 1500; ++i) {
    const Polytope& p = pool.polys.emplace_back(pillar(rng, Vec3::Zero(), i % 3 == 0));
    REQUIRE(p.isOrientedBox);
    const Vec3 axis = p.obAxes.row(rng.below(3)).transpose();
    const double len = rng.uniform(-40, 40);
    Vec3 sweep;
    switch (i % 5) {
    case 0:
      sweep = Vec3::Zero();
      break;
    case 1:
      sweep = Vec3::Zero(), sweep[rng.below(3)] = len;
      break;
    case 2:
      sweep = len * axis;
      break;
    case 3:
      sweep = len * (axis + 1e-9 * test::randomUnit(rng));
      break;
    default:
      sweep = len * test::randomUnit(rng);
      break;
    }
    const Aabb bx = test::randomBox(rng, Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0), 5, 50);
    const Shape a = Shape::makeSweptBox(bx, sweep);
    const Aabb ba = a.bounds();
    Polytope& moved = pool.polys.back();
    moveNear(rng, moved, ba);
    Polytope general = moved;
    general.isOrientedBox = false;
    Shape b, g;
    b.kind = g.kind = ShapeKind::Polytope;
    b.poly = &moved, g.poly = &general;
    const double v = signedDistance(a, b), vg = signedDistance(g, a);
    INFO(describe(a) << " vs " << describe(b) << ": " << v << " general " << vg);
    CHECK(signedDistance(b, a) == v);
    worst = std::max(worst, std::abs(v - vg));
    if (i % 4 == 0) worstRef = std::max(worstRef, std::abs(v - ref::signedDistance(a, b)));
    for (double cap : {-1.0, -1e-6, 0.0, 0.5, 2.0}) {
      for (const double c : {signedDistanceBelow(a, b, cap), signedDistanceBelow(b, a, cap)}) {
        if (vg < cap - 1e-9) CHECK(c == Approx(vg).margin(1e-9));
        if (vg > cap + 1e-9) CHECK(c >= cap);
      }
      if (cap <= 0 && std::abs(vg + -cap) > 1e-9) {
        CHECK(overlapsBeyond(b, a, -cap) == (vg < cap));
        CHECK(overlapsBeyond(a, b, -cap) == (vg < cap));
      }
    }
    overlaps += v < 0;
    ++n;
  }
  CHECK(worst <= 1e-9);
  CHECK(worstRef <= kRefTol);
  CHECK(overlaps > n / 4);
  CHECK(overlaps < n * 9 / 10);
}

// Capsules and swept boxes against random hulls, both orders, with the degenerate segments (a point,
// no sweep, a sweep of 1e-9 mm) and near-flat hulls (points within 1e-3 mm of a plane). On the flat
// hulls the brute-force reference can miss the closest direction (one such pair: reference 0.63507,
// ours and a quadratic program over the vertices 0.65993; docs/benchmarks.md, session 17), so there
// the values are checked against gjkDistance and themselves only.
TEST_CASE("capsules and swept boxes against random and near-flat hulls", "[geometry][sd][random]") {
  Rng rng(1717);
  test::ShapePool pool;
  double worstRef = 0, worstOrder = 0, worstGjk = 0;
  int overlaps = 0, n = 0, flats = 0;
  for (int i = 0; i < 800; ++i) {
    const Kind ka = i % 2 ? Kind::Capsule : Kind::SweptBox;
    Shape a = test::randomShape(rng, ka, Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0), pool);
    const bool capsule = ka == Kind::Capsule;
    if (i % 9 == 3 && capsule) a.b = a.a;               // a point
    if (i % 9 == 5 && !capsule) a.sweep = Vec3::Zero(); // no sweep
    if (i % 9 == 7) {                                   // a segment of 1e-9 mm
      if (capsule)
        a.b = a.a + Vec3(1e-9, 0, 0);
      else
        a.sweep = Vec3(0, 1e-9, 0);
    }
    Polytope hull = test::randomPolytope(rng, Vec3::Zero());
    const bool flat = i % 5 == 1;
    if (flat) { // squash the points onto a plane, within 1e-3
      std::vector<Vec3> pts = hull.vertices;
      const Vec3 nrm = test::randomUnit(rng);
      for (Vec3& p : pts) p -= (p.dot(nrm) - rng.uniform(0, 1e-3)) * nrm;
      auto squashed = Polytope::fromPoints(pts);
      if (!squashed) continue;
      hull = std::move(squashed).value();
    }
    const Aabb ba = a.bounds();
    const Vec3 reach = 0.5 * (ba.size() + hull.bounds.size()) + Vec3::Constant(3.0);
    Vec3 t = ba.center() - hull.bounds.center();
    for (int k = 0; k < 3; ++k) t[k] += rng.uniform(-1, 1) * reach[k];
    std::vector<Vec3> moved = hull.vertices;
    for (Vec3& v : moved) v += t;
    const Shape b = pool.polytope(Polytope::fromPoints(moved).value());
    const double v = signedDistance(a, b), vb = signedDistance(b, a);
    const double ex = flat ? v : ref::signedDistance(a, b);
    INFO(describe(a) << " vs " << describe(b) << ": " << v << " / " << vb << " exact " << ex);
    if (!flat) worstRef = std::max(worstRef, std::abs(v - ex));
    worstOrder = std::max(worstOrder, std::abs(v - vb));
    if (v > 1e-6) worstGjk = std::max(worstGjk, std::abs(gjkDistance(b, a) - v));
    for (double cap : {-0.2, -1e-6, 0.0, 0.5, 2.0}) {
      if (ex < cap - kRefTol) CHECK(signedDistanceBelow(b, a, cap) == Approx(ex).margin(kRefTol));
      if (ex > cap + kRefTol) CHECK(signedDistanceBelow(a, b, cap) >= cap);
    }
    overlaps += ex < 0;
    flats += flat;
    ++n;
  }
  INFO("worst vs the reference " << worstRef << ", between the orders " << worstOrder << ", vs GJK "
                                 << worstGjk);
  CHECK(worstRef <= kRefTol);
  CHECK(worstOrder <= kTol);
  CHECK(worstGjk <= kTol);
  CHECK(n > 700);
  CHECK(flats > 100);
  CHECK(overlaps > n / 10);
  CHECK(overlaps < n * 9 / 10);
}
