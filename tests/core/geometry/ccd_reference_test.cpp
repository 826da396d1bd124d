// libccd (GJK + EPA) as the reference for delta: how far its depths can be trusted, at its default
// tolerances and at the tight ones of ccd_reference.h, against the brute-force exact values; and
// libccd against the fast path.
#include "core/base/rng.h"
#include "core/geometry/ccd_reference.h"
#include "core/geometry/signed_distance.h"
#include "exact_reference.h"
#include "random_shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace mw;
using mw::test::Kind;

namespace {

CcdOptions libccdDefaults() { // CCD_INIT's values
  CcdOptions o;
  o.epaTolerance = 1e-4;
  o.mprTolerance = 1e-4;
  o.distTolerance = 1e-6;
  return o;
}

struct Tally {
  int overlapping = 0, wrong = 0, over = 0, verdict = 0;
  double maxErr = 0, maxRel = 0;
  std::set<int> wrongIds;
};

// libccd against the exact value on `n` random pairs of the kinds; a depth is wrong when it is off
// by more than 1e-6 relative.
Tally measure(Kind ka, Kind kb, int n, uint64_t seed, const CcdOptions& opt) {
  Rng rng(seed);
  test::ShapePool pool;
  Tally t;
  for (int i = 0; i < n; ++i) {
    const auto [a, b] = test::randomPair(rng, ka, kb, pool);
    const double exact = ref::signedDistance(a, b);
    const CcdResult r = ccdPenetration(a, b, opt);
    if (std::abs(exact) > 1e-6 && r.intersect != (exact < 0)) ++t.verdict;
    if (exact >= -1e-6 || !r.intersect) continue;
    ++t.overlapping;
    const double err = std::abs(r.depth + exact);
    t.maxErr = std::max(t.maxErr, err);
    t.maxRel = std::max(t.maxRel, err / -exact);
    if (err > 1e-6 * -exact) ++t.wrong, t.wrongIds.insert(i);
    if (r.depth > -exact * (1 + 1e-9) + 1e-12) ++t.over;
  }
  return t;
}

} // namespace

TEST_CASE("libccd agrees with the exact delta on simple box cases", "[geometry][ccd]") {
  const Shape unit = Shape::makeBox(Aabb(Vec3(0, 0, 0), Vec3(1, 1, 1)));
  const Shape shifted = Shape::makeBox(Aabb(Vec3(0.75, 0.1, 0.2), Vec3(2, 0.9, 0.8)));
  const CcdResult r = ccdPenetration(unit, shifted);
  REQUIRE(r.intersect);
  CHECK(r.depth == Approx(0.25).epsilon(1e-9));
  CHECK(r.depth == Approx(-signedDistance(unit, shifted)).epsilon(1e-9));
  CHECK_FALSE(ccdPenetration(unit, Shape::makeBox(Aabb(Vec3(2, 2, 2), Vec3(3, 3, 3)))).intersect);
  // A swept box passing through: depth 0.6 along z (see signed_distance_test.cpp).
  const Shape through = Shape::makeSweptBox(Aabb(Vec3(-5, 0.2, 0.3), Vec3(-4, 0.8, 0.6)), Vec3(10, 0, 0));
  const CcdResult s = ccdPenetration(unit, through);
  REQUIRE(s.intersect);
  CHECK(s.depth == Approx(0.6).epsilon(1e-9));
}

// The seed paper's reference is libccd at its defaults. Measured here (2000 pairs each):
// box-box ~0.5% of overlapping pairs have a wrong depth, swept box vs box ~1.3%; and tightening
// the EPA tolerance to 1e-9 does NOT fix those: libccd's EPA replaces only the nearest triangle when
// it expands its polytope, which can leave it non-convex and stop it at an inner face (see
// flexible-collision-library/fcl#305). The wrong depths are always too shallow.
TEST_CASE("libccd EPA depths on random box pairs, default vs tight tolerance",
          "[geometry][ccd][random][slow]") {
  const int n = 2000;
  const struct {
    const char* name;
    Kind a, b;
  } cases[] = {{"box-box", Kind::Box, Kind::Box},
               {"swept-box vs box", Kind::SweptBox, Kind::Box},
               {"swept-box vs swept-box", Kind::SweptBox, Kind::SweptBox}};
  uint64_t seed = 1;
  for (const auto& c : cases) {
    const Tally def = measure(c.a, c.b, n, seed, libccdDefaults());
    const Tally tight = measure(c.a, c.b, n, seed, CcdOptions{});
    ++seed;
    WARN(c.name << ": libccd wrong depth (> 1e-6 rel) on " << def.wrong << " / " << def.overlapping
                << " overlapping pairs at its default tolerance (max error " << def.maxErr << " mm, "
                << 100 * def.maxRel << "%); " << tight.wrong << " / " << tight.overlapping
                << " at epa_tolerance 1e-9 (max " << tight.maxErr << " mm)");
    CHECK(def.overlapping > n / 2);
    CHECK(tight.overlapping == def.overlapping);
    // The default tolerance gives wrong depths on some pairs (if a libccd upgrade fixes its EPA,
    // this is the check to revisit).
    CHECK(def.wrong > 0);
    // The tight tolerance is never worse, and right on the great majority (>= 97%)...
    CHECK(tight.wrong <= def.wrong);
    CHECK(tight.wrong * 100 <= 3 * tight.overlapping);
    // ...but not on all: its failures are among the default's (not a tolerance effect), and they
    // are all too shallow.
    for (int id : tight.wrongIds) CHECK(def.wrongIds.count(id) == 1);
    CHECK(tight.over == 0);
    CHECK(def.over == 0);
    // The overlap verdicts (GJK) agree with the exact sign.
    CHECK(tight.verdict == 0);
    CHECK(def.verdict == 0);
  }
}

TEST_CASE("fast path and libccd agree on random pairs of every kind, up to EPA's failures",
          "[geometry][ccd][random]") {
  const Kind kinds[] = {Kind::Box, Kind::SweptBox, Kind::Capsule, Kind::Polytope, Kind::OrientedBox};
  for (Kind ka : kinds)
    for (Kind kb : kinds) {
      Rng rng(4242 + 4 * uint64_t(ka) + uint64_t(kb));
      test::ShapePool pool;
      int overlapping = 0, close = 0, verdict = 0, deeper = 0;
      for (int i = 0; i < 300; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        const double fast = signedDistance(a, b);
        const CcdResult r = ccdPenetration(a, b);
        INFO(int(ka) << " vs " << int(kb) << " pair " << i << ": fast " << fast << " ccd " << r.intersect
                     << " " << r.depth);
        if (std::abs(fast) > 1e-6 && r.intersect != (fast < 0)) ++verdict;
        if (fast >= -1e-6 || !r.intersect) continue;
        ++overlapping;
        // EPA's polytope lies inside A - B, so its depth can only fall short of the exact one; on
        // polytopes (not capsules, whose round ends EPA approximates) it mostly reaches it (~93-99%
        // of the pairs here).
        if (r.depth > -fast + 1e-9 * (1 - fast)) ++deeper;
        close += std::abs(r.depth + fast) <= 1e-6 * (1 - fast);
      }
      INFO(int(ka) << " vs " << int(kb) << ": " << close << " / " << overlapping << " within 1e-6");
      CHECK(verdict == 0);
      CHECK(deeper == 0);
      const bool round = ka == Kind::Capsule || kb == Kind::Capsule;
      CHECK(close * 100 >= (round ? 50 : 90) * overlapping);
    }
}

TEST_CASE("libccd wrapper handles polytopes and capsules", "[geometry][ccd]") {
  auto tet = Polytope::fromPoints({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  REQUIRE(tet);
  const Shape t = Shape::makePolytope(tet.value());
  const Shape b = Shape::makeBox(Aabb(Vec3(0.2, 0.2, 0.2), Vec3(1, 1, 1)));
  const CcdResult r = ccdPenetration(t, b);
  REQUIRE(r.intersect);
  CHECK(r.depth == Approx(0.4 / std::sqrt(3.0)).epsilon(1e-6));
  // A capsule: libccd sees its support (core + radius), EPA converges to the rounded depth...
  const Shape unit = Shape::makeBox(Aabb(Vec3(0, 0, 0), Vec3(1, 1, 1)));
  const Shape off = Shape::makeCapsule(Vec3(0.51, 0.52, 0.23), Vec3(0.51, 0.52, 0.83), 0.1);
  const CcdResult ro = ccdPenetration(unit, off);
  REQUIRE(ro.intersect);
  CHECK(ro.depth == Approx(0.58).epsilon(1e-3));
  CHECK(signedDistance(unit, off) == Approx(-0.58).epsilon(1e-12));
  // ...except when the capsule's axis passes through the box's centre: GJK's simplex then has the
  // origin on its boundary and libccd returns a depth of ~0 for a 0.6 mm overlap (a screw through
  // the middle of a part is the common case). The fast path has no such case.
  const Shape centred = Shape::makeCapsule(Vec3(0.5, 0.5, 0.2), Vec3(0.5, 0.5, 0.8), 0.1);
  const CcdResult rc = ccdPenetration(unit, centred);
  CHECK(rc.intersect);
  CHECK(signedDistance(unit, centred) == Approx(-0.6).epsilon(1e-12));
  if (rc.depth < 0.3) WARN("libccd: depth " << rc.depth << " for a centred capsule 0.6 mm deep in a box");
}
