#include "core/base/format.h"

#include <catch2/catch.hpp>

using namespace mw;

TEST_CASE("formatMm and formatNumber", "[base]") {
  CHECK(formatMm(0.25) == "0.250 mm");
  CHECK(formatMm(-12.0) == "-12.000 mm");
  CHECK(formatNumber(1000.0, 4) == "1000");
  CHECK(formatNumber(12345.0, 4) == "1.234e+04");
  CHECK(formatNumber(0.1f, 9) == "0.100000001"); // a float's nine digits: it reads back exactly
  CHECK(float(std::stod(formatNumber(0.1f, 9))) == 0.1f);
}
