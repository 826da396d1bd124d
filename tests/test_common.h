// Shared test helpers: asset paths and the optional shared material (../shared).
#pragma once

#include <string>
#include <sys/stat.h>
#include <vector>

namespace mw::test {

inline std::string assetPath(const std::string& rel) { return std::string(MW_ASSETS_DIR) + "/" + rel; }
inline std::string sharedPath(const std::string& rel) { return std::string(MW_SHARED_DIR) + "/" + rel; }
// Files kept in the repository next to the tests ("tests/core/io/meshes/box.stl").
inline std::string sourcePath(const std::string& rel) { return std::string(MW_SOURCE_DIR) + "/" + rel; }
inline bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}
// The shared checker runs only with a Python that has numpy (found by CMake).
inline std::string python() { return MW_PYTHON; }
inline bool haveShared() { return !python().empty() && exists(sharedPath("tools/verify_design.py")); }

// Catch2 v2 has no SKIP. A check that cannot run for a missing prerequisite records why with
// MW_SKIP or MW_SKIP_CHECK (below); tests/test_main.cpp then makes the binary
// exit 77, which ctest reports as skipped (SKIP_RETURN_CODE 77), unless something failed.
void recordSkip(const std::string& reason);
std::vector<std::string> recordedSkips();

} // namespace mw::test

// Records a skipped check and carries on (the rest of the test still runs).
#define MW_SKIP_CHECK(reason)                                                                                \
  do {                                                                                                       \
    const std::string mwSkipReason_ = (reason);                                                              \
    ::mw::test::recordSkip(Catch::getResultCapture().getCurrentTestName() + ": " + mwSkipReason_);           \
    WARN("SKIPPED: " << mwSkipReason_);                                                                      \
  } while (false)
// Records a skipped check and returns from the calling function.
#define MW_SKIP(reason)                                                                                      \
  do {                                                                                                       \
    MW_SKIP_CHECK(reason);                                                                                   \
    return;                                                                                                  \
  } while (false)

namespace mw::test {} // namespace mw::test
