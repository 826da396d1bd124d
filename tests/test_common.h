// Shared test helpers: asset paths and the optional shared material (../shared).
#pragma once

#include <string>
#include <sys/stat.h>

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

} // namespace mw::test
