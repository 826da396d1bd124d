// The parts palette: every built-in and asset enclosure builds.
#include "tests/ui/ui_fixtures.h"

#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "tests/core/model_fixtures.h"
#include "ui/jobs/background.h"
#include "ui/jobs/design_analyses.h"
#include "ui/scene/animation.h"
#include "ui/scene/gizmo.h"
#include "ui/scene/workspace_input.h"
#include "ui/state/autosave.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"
#include "ui/state/undo_history.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <thread>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

TEST_CASE("every built-in and asset enclosure builds") {
  PartLibrary lib = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(lib);
  int n = 0;
  for (const auto& p : lib.parts) {
    if (p.kind != PartKind::Enclosure || isKeepoutEntry(p)) continue; // a keep-out is cut out of one
    auto e = loadEnclosure(p.path);
    INFO(p.path);
    CHECK(e);
    ++n;
  }
  CHECK(n >= 4);
}

TEST_CASE("My parts: the user library's components follow the shipped ones, its broken files are named") {
  const std::string dir = test::uiTempDir("palette_user") + "/components";
  fs::create_directories(dir);
  {
    std::ofstream(dir + "/zz_sensor.json")
        << R"({"id": "zz_sensor", "name": "Alpha sensor", "category": "Sensor", "mass_g": 3,
              "boxes": [{"min": [0,0,0], "max": [10,8,2]}, {"min": [2,8,0.5], "max": [6,10,1.5], "role": "port"}],
              "fasteners": [{"head": [1.5,1.5,2], "dir": [0,0,-1], "length": 6, "radius": 1}]})";
    std::ofstream(dir + "/broken.json") << R"({"id": "b", "boxes": [{"min": [0,0,0], "max": [0,1,1]}]})";
  }
  PartLibrary lib = loadPartLibrary(test::assetPath(""));
  const size_t shipped = lib.parts.size();
  addUserParts(lib, dir);
  CHECK(lib.userDir == dir);
  REQUIRE(lib.parts.size() == shipped + 1);
  const PartInfo& mine = lib.parts.back();
  CHECK(mine.user);
  CHECK(mine.id == "zz_sensor");
  CHECK(mine.name == "Alpha sensor");
  CHECK(mine.category == "sensor");
  CHECK(mine.boxCount == 2);
  CHECK(mine.portCount == 1);
  CHECK(mine.fastenerCount == 1);
  CHECK(mine.size.x == Approx(10));
  CHECK(mine.size.y == Approx(10));
  CHECK(std::none_of(lib.parts.begin(), lib.parts.end() - 1, [](const PartInfo& p) { return p.user; }));
  REQUIRE(lib.problems.size() == 1);
  CHECK_THAT(lib.problems[0], Catch::StartsWith("My parts: '" + dir + "/broken.json'"));
  CHECK_THAT(lib.problems[0], Catch::Contains("boxes[0].max: must exceed min"));
  // No folder yet: an empty library, not a problem.
  PartLibrary none = loadPartLibrary(test::assetPath(""));
  addUserParts(none, dir + "/missing");
  CHECK(none.parts.size() == shipped);
  CHECK(none.problems.empty());
}
