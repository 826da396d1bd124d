// The part editor's model: the file format (names and access travel with the boxes), the one
// validation (the loader's own messages), the screw presets and the axis directions.
#include "tests/ui/ui_fixtures.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/user_library.h"
#include "ui/state/part_draft.h"

#include <filesystem>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

namespace {

// What the user library's reader says about the part once it is a file: the loader's verdict.
std::string loaderMessage(const PartDraft& d, const std::string& dir) {
  const std::string path = dir + "/part.json";
  REQUIRE(writeFileAtomic(path, json::write(draftToJson(d))));
  auto c = readComponentFile(path);
  return c ? std::string() : c.message();
}

} // namespace

TEST_CASE("part draft: a new part is a valid board that survives its own file") {
  PartDraft d = newPartDraft("my_part");
  CHECK(validateDraft(d).empty());
  REQUIRE(d.part.boxes.size() == 1);
  CHECK(d.part.mount);
  CHECK(d.part.rotations == RotationSet::Z4);
  CHECK(boxName(d, 0) == "board");
  auto back = draftFromJson(draftToJson(d), "component");
  REQUIRE(back);
  CHECK(json::write(draftToJson(*back)) == json::write(draftToJson(d)));
}

TEST_CASE("part draft: the editor's verdict is the loader's message, word for word") {
  const std::string dir = test::uiTempDir("part_draft_messages");
  PartDraft d = newPartDraft("bracket");
  ComponentBox second;
  second.box = Aabb(Vec3(30, -5, 0), Vec3(40, 5, 6));
  addBox(d, second);
  d.part.fasteners.push_back(presetFastener(d, 2, 0));
  REQUIRE(validateDraft(d).empty());
  CHECK(loaderMessage(d, dir).empty());

  struct Case {
    const char* what;
    std::function<void(PartDraft&)> edit;
    const char* mention;
    ProblemSite site;
  };
  const std::vector<Case> cases = {
      {"a box with max <= min",
       [](PartDraft& x) { x.part.boxes[1].box.hi.y() = x.part.boxes[1].box.lo.y(); },
       "component 'bracket': boxes[1].max: must exceed min on every axis",
       {1, 1}},
      {"a screw outside every box",
       [](PartDraft& x) { x.part.fasteners[0].head = Vec3(0, 80, 1.6); },
       "component 'bracket': fasteners[0]: outside every box of the part",
       {2, 0}},
      {"a screw of no length",
       [](PartDraft& x) { x.part.fasteners[0].length = 0; },
       "component 'bracket': fasteners[0].length: must be positive",
       {2, 0}},
      {"a screw of no radius",
       [](PartDraft& x) { x.part.fasteners[0].radius = -1; },
       "fasteners[0].radius: must be positive",
       {2, 0}},
      {"no id", [](PartDraft& x) { x.part.id.clear(); }, "component: id must not be empty", {0, -1}},
      {"no boxes",
       [](PartDraft& x) {
         x.part.boxes.clear();
         x.extras.clear();
         x.part.fasteners.clear();
       },
       "boxes: a component needs at least one box",
       {0, -1}},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    PartDraft bad = d;
    c.edit(bad);
    const std::string msg = validateDraft(bad);
    CHECK_THAT(msg, Catch::Contains(c.mention));
    // Exactly what reading the saved file says, after the file name.
    CHECK(loaderMessage(bad, dir) == "'" + dir + "/part.json': " + msg);
    const ProblemSite site = problemSite(msg);
    CHECK(site.kind == c.site.kind);
    CHECK(site.index == c.site.index);
  }
}

TEST_CASE("part draft: box names and a port's access are written with the boxes and read back") {
  PartDraft d = newPartDraft("usb_board");
  ComponentBox port;
  port.role = BoxRole::Port;
  port.box = Aabb(Vec3(20, -4, 1.6), Vec3(28, 4, 4.6));
  addBox(d, port);
  setBoxName(d, 1, "USB-C socket");
  AccessDraft a;
  a.dir = Vec3(1, 0, 0);
  a.clearance = 1.5;
  a.reach = 3.0;
  setBoxAccess(d, 1, a);
  const json::Value v = draftToJson(d);
  const json::Value& b = (*v.find("boxes"))[1];
  REQUIRE(b.find("name"));
  CHECK(b.find("name")->asString() == "USB-C socket");
  REQUIRE(b.find("access"));
  CHECK(b.find("access")->find("clearance")->asNumber() == 1.5);
  CHECK(b.find("access")->find("reach")->asNumber() == 3.0);
  CHECK(b.find("role")->asString() == "port");

  auto root = json::parse(json::write(v));
  REQUIRE(root);
  auto back = draftFromJson(*root, "component");
  REQUIRE(back);
  CHECK(boxName(*back, 1) == "USB-C socket");
  REQUIRE(boxAccess(*back, 1));
  CHECK(boxAccess(*back, 1)->dir == Vec3(1, 0, 0));
  CHECK(boxAccess(*back, 1)->clearance == 1.5);
  CHECK(boxAccess(*back, 1)->reach == std::optional<double>(3.0));
  CHECK_FALSE(boxAccess(*back, 0));
  // The default reach (wall thickness + 2) is not written: the file says only what was chosen.
  a.reach.reset();
  setBoxAccess(d, 1, a);
  CHECK_FALSE((*draftToJson(d).find("boxes"))[1].find("access")->has("reach"));
  // Removing a box keeps the names with their boxes.
  removeBox(d, 0);
  CHECK(boxName(d, 0) == "USB-C socket");
}

TEST_CASE("part draft: screw presets are ISO sizes into the top of the box, one corner each") {
  PartDraft d = newPartDraft("p");
  const Aabb board = d.part.boxes[0].box;
  const auto& presets = fastenerPresets();
  REQUIRE(presets.size() == 4);
  CHECK(std::string(presets[0].name) == "M2");
  CHECK(std::string(presets[3].name) == "M4");
  std::vector<Vec3> heads;
  for (int k = 0; k < 4; ++k) {
    const Fastener f = presetFastener(d, k, 0);
    CHECK(f.radius == Approx(presets[size_t(k)].diameter / 2));
    CHECK(f.length == presets[size_t(k)].length);
    CHECK(f.dir == Vec3(0, 0, -1));
    CHECK(f.head.z() == board.hi.z());
    CHECK(f.head.x() > board.lo.x());
    CHECK(f.head.x() < board.hi.x());
    CHECK(f.head.y() > board.lo.y());
    CHECK(f.head.y() < board.hi.y());
    d.part.fasteners.push_back(f);
    heads.push_back(f.head);
    CHECK(validateDraft(d).empty());
  }
  // Four screws, four corners (two per side, never on top of each other).
  for (size_t i = 0; i < heads.size(); ++i)
    for (size_t j = i + 1; j < heads.size(); ++j) CHECK((heads[i] - heads[j]).norm() > 5.0);
  CHECK(presets[2].diameter == 3.0);
  CHECK(presetFastener(d, 2, 0).radius == 1.5); // M3 as in assets/components
}

TEST_CASE("part draft: the six axis directions and a port's default access") {
  for (int i = 0; i < 6; ++i) {
    CHECK(axisDirectionIndex(axisDirection(i)) == i);
    CHECK(axisDirection(i).norm() == 1.0);
  }
  CHECK(std::string(axisDirectionName(3)) == "-y");
  CHECK(axisDirectionIndex(Vec3(0.1, -0.9, 0.2)) == 3);
  PartDraft d = newPartDraft("p"); // board 50 x 30, x from -25 to 25
  ComponentBox port;
  port.role = BoxRole::Port;
  port.box = Aabb(Vec3(-4, 10, 1.6), Vec3(4, 17, 4)); // over the +y edge
  addBox(d, port);
  CHECK(defaultAccess(d, 1).dir == Vec3(0, 1, 0));
  CHECK(defaultAccess(d, 1).clearance == 0.0);
  CHECK_FALSE(defaultAccess(d, 1).reach);
}
