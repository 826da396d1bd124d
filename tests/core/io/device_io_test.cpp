#include "core/io/device_io.h"

#include "../model_fixtures.h"

#include <regex>

using namespace mw;
using namespace mw::test;

namespace {
// kSmallBox with one substring replaced.
std::string variant(const std::string& from, const std::string& to) {
  std::string s = kSmallBox;
  size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  return s;
}
void expectError(const std::string& text, const std::string& mention) {
  Status s = deviceError(text);
  INFO(text);
  REQUIRE(!s.isOk());
  REQUIRE(s.kind() == ErrorKind::BadInput);
  REQUIRE_THAT(s.message(), Catch::Contains(mention));
}
} // namespace

TEST_CASE("a device file is read with every field", "[device_io]") {
  Device d = deviceFromJson(kSmallBox);
  REQUIRE(d.name == "small");
  REQUIRE(d.margin == 1.0);
  REQUIRE(d.components.size() == 2);
  const Component& b = d.components[0];
  REQUIRE(b.id == "board");
  REQUIRE(b.fasteners.size() == 2);
  REQUIRE((b.fasteners[1].tip() - Vec3(17, 12, -6)).norm() < 1e-12);
  REQUIRE(b.mount);
  REQUIRE(b.rotations == RotationSet::Z4);
  REQUIRE(!d.components[1].mount);
  REQUIRE(d.fillRatio() == Approx((40 * 30 * 10 + 20 * 20 * 20) / (96.0 * 76 * 46)));
}

TEST_CASE("the device writer round-trips", "[device_io]") {
  Device d = deviceFromJson(kSmallBox);
  std::string once = json::write(deviceToJson(d));
  Device again = deviceFromJson(once);
  REQUIRE(json::write(deviceToJson(again)) == once);
}

TEST_CASE("bad device input names the field", "[device_io]") {
  expectError("[1, 2]", "device: expected a JSON object");
  expectError(variant("\"device/1\"", "\"device/2\""), "format: expected \"device/1\"");
  expectError(variant("\"format\": \"device/1\",", ""), "missing required key 'format'");
  expectError(variant("\"wall_thickness\": 2,", ""), "enclosure: missing required key 'wall_thickness'");
  expectError(variant("\"wall_thickness\": 2", "\"wall_thickness\": \"2\""),
              "enclosure.wall_thickness: expected a number");
  expectError(variant("[100,0,0]", "[100,NaN,0]"), "enclosure.hull[1][1]: must be a finite number");
  expectError(variant("[100,0,0]", "[100,Infinity,0]"), "enclosure.hull[1][1]: must be a finite number");
  expectError(variant("[100,0,0]", "[100,0]"), "enclosure.hull[1]: expected 3 numbers");
  expectError(variant("\"lids\": [[0,0,1]]", "\"lids\": [[1,1,1]]"), "enclosure.lids[0]: no hull face");
  expectError(variant("\"max\": [20,15,10]", "\"max\": [20,-15,10]"),
              "components[0] 'board': boxes[0].max: must exceed min");
  expectError(variant("\"length\": 16, \"radius\": 1.5},\n", "\"length\": 0, \"radius\": 1.5},\n"),
              "'board': fasteners[0].length: must be positive");
  expectError(variant("\"dir\": [0,0,-1], \"length\": 16", "\"dir\": [0,0,0], \"length\": 16"),
              "fasteners[0].dir: must not be zero");
  // The first screw moved 10 mm off the board's side (x = -30, the board ends at -20).
  expectError(variant("\"head\": [-17,-12,10]", "\"head\": [-30,-12,10]"),
              "'board': fasteners[0]: outside every box of the part");
  expectError(variant("\"id\": \"cell\"", "\"id\": \"board\""), "components[1].id: duplicate id 'board'");
  expectError(variant("\"rotations\": \"z4\"", "\"rotations\": \"any\""), "'board': rotations: expected");
  expectError(variant("\"mount\": true", "\"mount\": 1"), "'board': mount: expected true or false");
  expectError(
      variant("\"mount\": true", "\"mount\": true, \"lock\": {\"rotation\": [[0,0,1],[0,1,0],[-1,0,0]]}"),
      "'board': lock.rotation: not in the component's allowed set 'z4'");
  expectError(
      variant("\"mount\": true", "\"mount\": true, \"lock\": {\"rotation\": [[2,0,0],[0,1,0],[0,0,1]]}"),
      "lock.rotation: must be a proper rotation");
  expectError(variant("\"mount\": true", "\"mount\": true, \"slide\": {\"dir\": [0,0,1], \"length\": -2}"),
              "slide.length: must be positive");
  expectError(variant("{\"id\": \"cell\"", "{\"idx\": \"cell\""), "components[1]: missing required key 'id'");
  expectError(variant("\"margin\": 1", "\"margin\": -1"), "margin: must not be negative");
  expectError("{\"format\": \"device/1\", ", "malformed JSON at line 1");
}

TEST_CASE("design files: unknown ids are bad input, the writer round-trips", "[device_io]") {
  Device d = deviceFromJson(kSmallBox);
  const char* design = R"({"format": "design/1", "device": "small", "placements": [
      {"id": "board", "position": [30, 30, 12], "rotation": [[1,0,0],[0,1,0],[0,0,1]],
       "path": [[30,30,100],[30,30,12]]},
      {"id": "cell", "position": [70, 40, 3], "rotation": [[0,-1,0],[1,0,0],[0,0,1]],
       "path": [[70,40,100],[70,40,3]]}],
    "mounts": [{"owner": "board", "pieces": [[[10,15,0],[16,15,0],[10,21,0],[16,21,0],[10,15,12],[16,15,12],[10,21,12],[16,21,12]]]}],
    "stats": {"valid": false, "seconds": 1.5, "cost": 2, "seed": 7}})";
  auto v = json::parse(design);
  REQUIRE(v.isOk());
  auto g = parseDesign(*v, d);
  REQUIRE(g.isOk());
  REQUIRE(g->placements.size() == 2);
  REQUIRE(g->placements[1].rotation > 0);
  REQUIRE(g->mounts[0].pieces.size() == 1);
  REQUIRE(g->stats.seed == 7);
  std::string out = json::write(designToJson(*g, d));
  auto g2 = parseDesign(*json::parse(out), d);
  REQUIRE(g2.isOk());
  REQUIRE(json::write(designToJson(*g2, d)) == out);

  std::string unknown = std::regex_replace(std::string(design), std::regex("\"cell\""), "\"gizmo\"");
  auto bad = parseDesign(*json::parse(unknown), d);
  REQUIRE(!bad.isOk());
  REQUIRE_THAT(bad.message(), Catch::Contains("placements[1].id: unknown component 'gizmo'"));
  std::string badOwner =
      std::regex_replace(std::string(design), std::regex("\"owner\": \"board\""), "\"owner\": \"zz\"");
  REQUIRE_THAT(parseDesign(*json::parse(badOwner), d).message(),
               Catch::Contains("mounts[0].owner: unknown component 'zz'"));
  std::string shortPath = std::regex_replace(
      std::string(design), std::regex("\\[\\[70,40,100\\],\\[70,40,3\\]\\]"), "[[70,40,3]]");
  REQUIRE_THAT(parseDesign(*json::parse(shortPath), d).message(),
               Catch::Contains("'cell'.path: needs at least 2 points"));
  std::string fmt = std::regex_replace(std::string(design), std::regex("design/1"), "design/0");
  REQUIRE_THAT(parseDesign(*json::parse(fmt), d).message(), Catch::Contains("format: expected \"design/1\""));
}

TEST_CASE("the benchmark devices in assets are read", "[device_io]") {
  for (const char* name : {"crusher.json", "chirpy.json", "clumsy.json", "example-n8.device.json"}) {
    INFO(name);
    auto d = readDeviceFile(assetPath(std::string("devices/") + name));
    REQUIRE(d.isOk());
    REQUIRE(!d->components.empty());
  }
  auto missing = readDeviceFile(assetPath("devices/does-not-exist.json"));
  REQUIRE(!missing.isOk());
  REQUIRE_THAT(missing.message(), Catch::Contains("does-not-exist.json"));
}

TEST_CASE("a fastener that only touches a box, or passes through it, is fine", "[device_io]") {
  // Its capsule touches the board's side face (x = -20 - radius): not outside.
  Device touching = deviceFromJson(variant("\"head\": [-17,-12,10]", "\"head\": [-21.5,-12,10]"));
  CHECK(touching.components[0].fasteners[0].head.x() == -21.5);
  // Far above the board, pointing down through it.
  Device through = deviceFromJson(variant("\"head\": [-17,-12,10]", "\"head\": [-17,-12,20]"));
  CHECK(through.components[0].fasteners.size() == 2);
}

TEST_CASE("mass_g is kept and round-trips", "[device_io]") {
  Device d = deviceFromJson(variant("\"id\": \"board\",", "\"id\": \"board\", \"mass_g\": 25.5,"));
  REQUIRE(d.components[0].massGrams);
  CHECK(*d.components[0].massGrams == 25.5);
  CHECK(!d.components[1].massGrams);
  Device again = deviceFromJson(json::write(deviceToJson(d)));
  REQUIRE(again.components[0].massGrams);
  CHECK(*again.components[0].massGrams == 25.5);
  // A bad mass_g is bad input naming the field, not silently dropped (a wrong centre of mass):
  // tests/core/model/balance_goal_test.cpp.
}

TEST_CASE("access, box names and keep-outs are read and round-trip", "[device_io][access][keepout]") {
  Device d = assetDevice("crusher-access.json");
  const Component& ctl = d.components[size_t(d.indexOf("controller"))];
  int withAccess = 0;
  for (const auto& b : ctl.boxes)
    if (b.access) {
      ++withAccess;
      REQUIRE(b.role == BoxRole::Port);
      REQUIRE(b.access->dir == Vec3(-1, 0, 0));
      REQUIRE(b.access->clearance == 1.0);
    }
  REQUIRE(withAccess == 2);
  // The USB socket has no reach: the default is wall_thickness + 2; the barrel jack's is 8.
  REQUIRE(ctl.boxes[ctl.boxes.size() - 2].access->reachFor(d.enclosure.wallThickness()) ==
          d.enclosure.wallThickness() + 2);
  REQUIRE(ctl.boxes.back().access->reachFor(2.0) == 8.0);

  Device named =
      deviceFromJson(variant("\"max\": [20,15,10]}", "\"max\": [20,15,10]}, {\"min\": [20,-4,2], \"max\": "
                                                     "[23,4,6], \"role\": \"port\", \"name\": \"USB-B "
                                                     "socket\", \"access\": {\"dir\": [1,0,0]}}"));
  REQUIRE(named.components[0].boxes[1].name == "USB-B socket");
  REQUIRE(named.components[0].boxLabel(1) == "USB-B socket");
  REQUIRE(named.components[0].boxLabel(0) == "box 0");
  REQUIRE(!named.components[0].boxes[1].access->reach);

  for (const char* name : {"crusher-access.json", "keepout-l.device.json", "ushape-n8.json"}) {
    INFO(name);
    Device a = assetDevice(name);
    std::string once = json::write(deviceToJson(a));
    Device again = deviceFromJson(once);
    REQUIRE(json::write(deviceToJson(again)) == once);
    REQUIRE(again.enclosure.keepouts().size() == a.enclosure.keepouts().size());
  }
  std::string once = json::write(deviceToJson(named));
  REQUIRE(deviceFromJson(once).components[0].boxes[1].name == "USB-B socket");
  REQUIRE(!deviceFromJson(once).components[0].boxes[1].access->reach);
}

TEST_CASE("bad access and keep-out input names the field", "[device_io][access][keepout]") {
  auto port = [](const std::string& access) {
    return variant("\"max\": [20,15,10]}", "\"max\": [20,15,10]}, {\"min\": [20,-4,2], \"max\": [23,4,6], "
                                           "\"role\": \"port\", \"access\": " +
                                               access + "}");
  };
  expectError(port("{\"dir\": [1,1,0]}"),
              "'board': boxes[1].access.dir: must be one of the component's six axis");
  expectError(port("{\"dir\": [0,0,0]}"), "boxes[1].access.dir: must be one of");
  expectError(port("{\"dir\": [0.5,0,0]}"), "boxes[1].access.dir: must be one of");
  expectError(port("{}"), "boxes[1].access: missing required key 'dir'");
  expectError(port("[1,0,0]"), "boxes[1].access: expected an object");
  expectError(port("{\"dir\": [1,0,0], \"clearance\": -1}"),
              "boxes[1].access.clearance: must not be negative");
  expectError(port("{\"dir\": [1,0,0], \"reach\": -1}"), "boxes[1].access.reach: must not be negative");
  expectError(port("{\"dir\": [1,0,0], \"reach\": NaN}"), "boxes[1].access.reach: must be a finite number");
  expectError(port("{\"dir\": [1,0,0], \"clearance\": Infinity}"),
              "boxes[1].access.clearance: must be a finite");
  expectError(variant("\"max\": [20,15,10]}", "\"max\": [20,15,10], \"access\": {\"dir\": [0,0,1]}}"),
              "boxes[0].access: only a box with role \"port\" may have access");
  auto keepouts = [](const std::string& k) {
    return variant("\"lids\": [[0,0,1]]", "\"lids\": [[0,0,1]], \"keepouts\": " + k);
  };
  expectError(keepouts("{}"), "enclosure.keepouts: expected an array");
  expectError(keepouts("[3]"), "enclosure.keepouts[0]: expected an object");
  expectError(keepouts("[{}]"), "enclosure.keepouts[0]: missing required key 'hull'");
  expectError(keepouts("[{\"hull\": [[0,0,0],[1,0,0],[0,1,0]]}]"),
              "enclosure.keepouts[0].hull: needs at least 4");
  expectError(keepouts("[{\"hull\": [[0,0,5],[10,0,5],[0,10,5],[10,10,5]]}]"),
              "enclosure.keepouts[0].hull: ");
  expectError(keepouts("[{\"hull\": [[0,0,5],[10,0,5],[0,10,5],[10,10,NaN]]}]"),
              "enclosure.keepouts[0].hull[3][2]: must be a finite number");
  expectError(keepouts("[{\"hull\": [[200,0,0],[210,0,0],[200,10,0],[200,0,10]]}]"),
              "enclosure.keepouts[0]: does not cut into the enclosure");
  // Touching the hull from outside is not cutting into it either.
  expectError(keepouts("[{\"hull\": [[100,0,0],[110,0,0],[100,10,0],[100,0,10]]}]"),
              "enclosure.keepouts[0]: does not cut into the enclosure");
}
