// Numbers in messages and text files, formatted in one place each.
#pragma once

#include <cstdio>
#include <string>

namespace mw {

// A length for a message: "0.250 mm" (three decimals: the checker's and the tools' tolerances
// are hundredths of a millimetre).
inline std::string formatMm(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f mm", v);
  return buf;
}

// `v` with at most `significantDigits` significant digits, the shortest of fixed and exponent
// form (printf's %g): 4 for messages, 9 for a float's full precision in a text file.
inline std::string formatNumber(double v, int significantDigits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", significantDigits, v);
  return buf;
}

} // namespace mw
