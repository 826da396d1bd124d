// Devices for tests: small hand-written ones, and the benchmark copies under assets/devices/.
#pragma once

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "test_common.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace mw::test {

inline Device deviceFromJson(const std::string& text) {
  auto v = json::parse(text);
  REQUIRE(v.isOk());
  auto d = parseDevice(*v);
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

inline Status deviceError(const std::string& text) {
  auto v = json::parse(text);
  if (!v) return v.status();
  auto d = parseDevice(*v);
  if (d) return Status::ok();
  return d.status();
}

inline Device assetDevice(const std::string& name) {
  auto d = readDeviceFile(assetPath("devices/" + name));
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

inline Design assetDesign(const std::string& name, const Device& dev) {
  auto d = readDesignFile(assetPath("devices/" + name), dev);
  if (!d) FAIL(d.message());
  return std::move(d).value();
}

// Exit code of ../shared/tools/verify_design.py on (d, g), or -1 when the shared checker is absent.
inline int sharedVerdict(const Device& d, const Design& g, const std::string& tag) {
  if (!haveShared()) return -1;
  std::string base = "/tmp/mw_plan_" + tag + "_" + std::to_string(::getpid());
  std::string dev = base + "_dev.json", des = base + "_des.json";
  REQUIRE(writeFileAtomic(dev, json::write(deviceToJson(d))).isOk());
  REQUIRE(writeFileAtomic(des, json::write(designToJson(g, d))).isOk());
  std::string cmd =
      python() + " " + sharedPath("tools/verify_design.py") + " " + dev + " " + des + " > /dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  if (std::getenv("MW_KEEP_TEST_FILES") == nullptr) {
    ::unlink(dev.c_str());
    ::unlink(des.c_str());
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -2;
}

// A 100 x 80 x 50 box open at the top, one board with two screws.
inline const char* kSmallBox = R"({
  "format": "device/1", "name": "small",
  "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                "wall_thickness": 2, "lids": [[0,0,1]]},
  "margin": 1,
  "components": [
    {"id": "board", "boxes": [{"min": [-20,-15,0], "max": [20,15,10]}],
     "fasteners": [{"head": [-17,-12,10], "dir": [0,0,-1], "length": 16, "radius": 1.5},
                   {"head": [17,12,10], "dir": [0,0,-1], "length": 16, "radius": 1.5}],
     "mount": true, "rotations": "z4"},
    {"id": "cell", "boxes": [{"min": [-10,-10,0], "max": [10,10,20]}], "mount": false, "rotations": "axis24"}
  ]})";

} // namespace mw::test
