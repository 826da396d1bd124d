// Where the bundled assets are: the part library (components/, enclosures/) and the example
// devices (devices/). One lookup for every build of the program, in this order:
//   1. $MOUNTWISE_ASSETS, when set (it must then be an assets folder: a typo is an error, not a
//      silent fall-back to other assets);
//   2. <dir of the binary>/../share/mountwise: the installed layout (<prefix>/bin/mountwise next
//      to <prefix>/share/mountwise). The build tree has the same layout: CMake links
//      <build>/share/mountwise to the source assets/, so build/app/mountwise finds them the same way
//      and no path of the source tree is compiled into the binary.
#pragma once

#include "core/base/result.h"

#include <string>

namespace mw {

constexpr const char* kAssetsEnvironmentVariable = "MOUNTWISE_ASSETS";

// The inputs of the lookup (tests give their own).
struct AssetLookup {
  std::string environment; // the value of $MOUNTWISE_ASSETS; "" when unset
  std::string executable;  // the running binary's path; "" when unknown
};

// $MOUNTWISE_ASSETS and /proc/self/exe of this process.
AssetLookup currentAssetLookup();

// True for a folder with components/ and devices/ in it.
bool isAssetsDir(const std::string& dir);

// The assets folder, or an Io error that says where it looked and how to fix it.
Result<std::string> findAssetsDir(const AssetLookup& lookup = currentAssetLookup());

} // namespace mw
