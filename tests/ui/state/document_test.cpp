// The document: opening (the embedded example) and saving the device and design pair.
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

TEST_CASE("the embedded example opens with its design and checks valid") {
  auto s = test::openExample();
  REQUIRE(s->document->device);
  CHECK(s->document->componentCount() == 8);
  CHECK(s->document->path.find("example-n8.design.json") != std::string::npos);
  CHECK(s->analysis.valid);
  CHECK(s->infeasibleComponents.empty());
  CHECK(s->scene.hasEnclosure());
  // Every component has boxes in the scene, mounts and fasteners too.
  int boxes = 0, fasteners = 0, mounts = 0;
  for (const auto& it : s->scene.items) {
    boxes += it.role == ItemRole::Component || it.role == ItemRole::Port;
    fasteners += it.role == ItemRole::Fastener;
    mounts += it.role == ItemRole::Mount;
  }
  CHECK(boxes >= 8);
  CHECK(fasteners > 0);
  CHECK(mounts > 0);
  CHECK(s->scene.paths.size() == 8);
}

TEST_CASE("save writes the device and design pair atomically; the check agrees") {
  auto s = test::openExample();
  const std::string dir = test::uiTempDir("save");
  const std::string path = dir + "/mine.design.json";
  setPosition(*s, 1, s->document->state.components[1].position + Vec3(1, 0, 0));
  REQUIRE(saveDocument(*s->document, path));
  CHECK(devicePathFor(path) == dir + "/mine.device.json");
  CHECK(test::exists(dir + "/mine.device.json"));
  auto dev = readDeviceFile(dir + "/mine.device.json");
  REQUIRE(dev);
  auto des = readDesignFile(path, *dev);
  REQUIRE(des);
  CHECK(checkDesign(*dev, *des).valid() == s->analysis.valid);
  // No temporaries left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  // Reopening (device or design) gives the same poses.
  for (const std::string& p : {path, dir + "/mine.device.json"}) {
    auto doc = openDocument(p);
    REQUIRE(doc);
    for (size_t c = 0; c < doc->state.components.size(); ++c)
      CHECK(doc->state.components[c].position.isApprox(s->document->state.components[c].position, 1e-9));
    CHECK(doc->state.order == s->document->state.order);
  }
  std::filesystem::remove_all(dir);
}
