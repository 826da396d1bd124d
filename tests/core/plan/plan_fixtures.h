// Layouts for the planner and analysis tests: the interlocked pair with no straight plan, a part
// with a slide, and the shared checker's verdict on a design.
#pragma once

#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/model/design.h"
#include "tests/core/model_fixtures.h"

#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace mw::test {

// A 100 x 60 x 60 box open at the top. "hook" is a C open towards +x (floor plate, post, roof),
// "block" sits in its mouth: the roof stops the block going up, the block stops the plate going
// up, and the walls stop both sideways, so neither can come out first. "free" stands apart.
// Every box is given in world coordinates (position 0, identity rotation).
inline const char* kInterlocked = R"({
  "format": "device/1", "name": "interlocked",
  "enclosure": {"hull": [[0,0,0],[100,0,0],[0,60,0],[100,60,0],[0,0,60],[100,0,60],[0,60,60],[100,60,60]],
                "wall_thickness": 2, "lids": [[0,0,1]]},
  "margin": 1,
  "components": [
    {"id": "hook", "boxes": [{"min": [10,10,2], "max": [70,50,10]}, {"min": [10,10,10], "max": [20,50,40]},
                             {"min": [10,10,40], "max": [40,50,48]}], "mount": false, "rotations": "none"},
    {"id": "block", "boxes": [{"min": [22,10,12], "max": [60,50,38]}], "mount": false, "rotations": "none"},
    {"id": "free", "boxes": [{"min": [75,10,2], "max": [95,30,20]}], "mount": false, "rotations": "none"}
  ]})";

// A 160 x 60 x 60 box open at the top. "frame" has a floor plate, a roof at the left and a low block
// at the right; "cart" rests on the plate under the roof, so the frame must come first, and the
// cart can then only come in along a sliver of directions about 33.4 degrees below the horizontal
// (tan of the tilt from vertical between 1.500 and 1.530): the roof's corner and the block's
// corner leave half a degree. No lid-cone sample, cube direction or 2- or 3-degree grid row hits it.
inline const char* kChannel = R"({
  "format": "device/1", "name": "channel",
  "enclosure": {"hull": [[0,0,0],[160,0,0],[0,60,0],[160,60,0],[0,0,60],[160,0,60],[0,60,60],[160,60,60]],
                "wall_thickness": 2, "lids": [[0,0,1]]},
  "margin": 1,
  "components": [
    {"id": "frame", "boxes": [{"min": [2,2,38], "max": [28,58,56]}, {"min": [42,2,2], "max": [150,58,13.843]},
                              {"min": [2,2,2], "max": [40,58,6]}], "mount": false, "rotations": "none"},
    {"id": "cart", "boxes": [{"min": [10,10,6], "max": [30,50,26]}], "mount": false, "rotations": "none"}
  ]})";

// A layout whose every part sits at the origin with the identity rotation, in `order`.
inline Design originLayout(const Device& d, const std::vector<int>& order) {
  DesignState s = initialState(d);
  for (auto& c : s.components) {
    c.position = Vec3::Zero();
    c.rotation = 0;
  }
  s.order = order;
  return realizeDesign(d, s);
}

inline void expectSharedValid(const Device& d, const Design& g, const std::string& tag) {
  int v = sharedVerdict(d, g, tag);
  if (v == -1) MW_SKIP("../shared/tools/verify_design.py not found (or no Python with numpy)");
  INFO("verify_design.py exit code " << v);
  REQUIRE(v == 0);
}

} // namespace mw::test
