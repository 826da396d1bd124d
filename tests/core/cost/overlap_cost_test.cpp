#include "core/cost/overlap_cost.h"

#include <catch2/catch.hpp>

using namespace mw;

TEST_CASE("o(delta) is C2 at both knots and zero beyond the margin", "[cost]") {
  for (double a1 : {1.0, 100.0})
    for (double eps : {0.5, 1.0, 2.0}) {
      OverlapCost o(a1, eps);
      const double h = 1e-7;
      for (double knot : {0.0, eps}) {
        // Value, slope and curvature agree from both sides.
        REQUIRE(o(knot - h) == Approx(o(knot + h)).margin(1e-5 * a1));
        REQUIRE(o.derivative(knot - h) == Approx(o.derivative(knot + h)).margin(1e-5 * a1));
        REQUIRE(o.secondDerivative(knot - h) == Approx(o.secondDerivative(knot + h)).margin(1e-5 * a1));
      }
      REQUIRE(o(eps) == 0.0);
      REQUIRE(o(eps + 3) == 0.0);
      REQUIRE(o(0.0) == Approx(a1 * eps * eps / 6));
      REQUIRE(o.atContact() == Approx(a1 * eps * eps / 6));
      // Analytic derivatives match central differences everywhere.
      for (double d = -3.0; d < eps + 1; d += 0.137) {
        const double s = 1e-5;
        REQUIRE(o.derivative(d) == Approx((o(d + s) - o(d - s)) / (2 * s)).margin(1e-4 * a1));
        REQUIRE(o.secondDerivative(d) ==
                Approx((o.derivative(d + s) - o.derivative(d - s)) / (2 * s)).margin(1e-3 * a1));
      }
      // Monotone decreasing: more penetration always costs more.
      for (double d = -5.0; d < eps; d += 0.01) REQUIRE(o(d) > o(d + 0.01) - 1e-12);
      // Quadratic growth with stiffness a1 in the penetrating regime.
      REQUIRE(o.secondDerivative(-2.0) == Approx(a1));
    }
}

TEST_CASE("o(delta) with zero margin is the pure quadratic", "[cost]") {
  OverlapCost o(10.0, 0.0);
  REQUIRE(o(0.0) == 0.0);
  REQUIRE(o(1.0) == 0.0);
  REQUIRE(o(-2.0) == Approx(20.0));
}
