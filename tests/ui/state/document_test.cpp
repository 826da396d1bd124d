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

// ---- Issue 16, item 4: names without extensions, files that do not belong together -------------

TEST_CASE("Save As 'robot' writes robot.design.json and robot.device.json, which open together") {
  const std::string dir = test::uiTempDir("robot");
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  s->recent = RecentFiles{};
  setPosition(*s, 2, s->document->state.components[2].position + Vec3(0, 1.5, 0));
  apply(*s, sv, Action::FileSaveAs);
  REQUIRE(s->prompt.purpose == Action::FileSaveAs);
  browseTo(s->prompt.browser, dir);
  s->prompt.browser.name = "robot"; // typed without an extension
  submitPrompt(*s, sv);
  CHECK_FALSE(s->prompt.isOpen());
  CHECK(test::exists(dir + "/robot.design.json"));
  CHECK(test::exists(dir + "/robot.device.json"));
  CHECK_FALSE(test::exists(dir + "/robot")); // never a file without its extension
  CHECK(s->document->path == dir + "/robot.design.json");
  CHECK(s->document->name == "robot");
  CHECK_FALSE(s->document->dirty);
  // Opening either file gives the saved layout, valid, nothing piled in the middle.
  for (const std::string& p : {dir + "/robot.device.json", dir + "/robot.design.json"}) {
    auto doc = openDocument(p);
    REQUIRE(doc);
    CHECK(doc->openNotice.empty());
    for (size_t c = 0; c < doc->state.components.size(); ++c)
      CHECK(doc->state.components[c].position.isApprox(s->document->state.components[c].position, 1e-9));
    CHECK(analyze(*doc).valid == s->analysis.valid);
  }
  // The other spellings land on the same pair.
  CHECK(normalizeDesignPath("robot") == "robot.design.json");
  CHECK(normalizeDesignPath("robot.json") == "robot.design.json");
  CHECK(normalizeDesignPath("robot.device.json") == "robot.design.json");
  CHECK(normalizeDesignPath("robot.design.json") == "robot.design.json");
  // saveDocument itself never writes an extensionless file either.
  REQUIRE(saveDocument(*s->document, dir + "/other"));
  CHECK(test::exists(dir + "/other.design.json"));
  CHECK_FALSE(test::exists(dir + "/other"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a design next to a device that is not its own is never paired with it") {
  const std::string dir = test::uiTempDir("pairs");
  auto example = test::openExample();
  REQUIRE(saveDocument(*example->document, dir + "/a.design.json"));
  // b.device.json: crusher; b.design.json: the example's design (another device, other parts).
  auto crusher = openDocument(test::assetPath("devices/crusher.json"));
  REQUIRE(crusher);
  {
    std::ifstream in(test::assetPath("devices/crusher.json"));
    std::ofstream(dir + "/b.device.json") << in.rdbuf();
    std::ifstream d(dir + "/a.design.json");
    std::ofstream(dir + "/b.design.json") << d.rdbuf();
  }
  auto dev = openDocument(dir + "/b.device.json"); // the device opens alone, and says why
  REQUIRE(dev);
  CHECK(dev->path.empty());
  CHECK(dev->openNotice.find("b.design.json") != std::string::npos);
  CHECK(dev->componentCount() == crusher->componentCount());
  auto des = openDocument(dir + "/b.design.json"); // the design names its device: an error
  REQUIRE_FALSE(des);
  CHECK(des.status().kind() == ErrorKind::BadInput);
  // A design of the same device but missing parts does not belong either.
  Design partial = example->analysis.design;
  partial.placements.pop_back();
  CHECK_FALSE(designBelongsTo(partial, *example->document->device, "x.design.json"));
  CHECK(designBelongsTo(example->analysis.design, *example->document->device, "x.design.json"));
  std::filesystem::remove_all(dir);
}
