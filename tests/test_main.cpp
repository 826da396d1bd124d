// The Catch2 main of every test binary, plus the skips of tests/test_common.h: a binary in which
// some check could not run (MW_SKIP) and nothing failed exits 77, ctest's SKIP_RETURN_CODE, after
// listing what was skipped and why. A missing prerequisite is never a silent pass.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "tests/test_common.h"

#include <cstdio>
#include <mutex>

namespace mw::test {
namespace {
std::mutex& skipsMutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& skips() {
  static std::vector<std::string> s;
  return s;
}
} // namespace

void recordSkip(const std::string& reason) {
  std::lock_guard<std::mutex> lock(skipsMutex());
  for (const auto& s : skips())
    if (s == reason) return; // a helper called in a loop skips once
  skips().push_back(reason);
}

std::vector<std::string> recordedSkips() {
  std::lock_guard<std::mutex> lock(skipsMutex());
  return skips();
}

} // namespace mw::test

int main(int argc, char* argv[]) {
  int failed = Catch::Session().run(argc, argv);
  if (failed == 77) failed = 1; // 77 failures must not read as "skipped"
  const std::vector<std::string> skipped = mw::test::recordedSkips();
  if (skipped.empty()) return failed;
  std::printf("%zu check(s) SKIPPED for a missing prerequisite:\n", skipped.size());
  for (const auto& s : skipped) std::printf("  SKIPPED %s\n", s.c_str());
  std::fflush(stdout);
  return failed ? failed : 77;
}
