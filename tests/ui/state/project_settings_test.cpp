// The project file (ui/state/project_settings.h): the maker-ready ("strict") setting is saved
// beside the interchange pair and read back; the shared design file stays the spec.
#include "tests/ui/ui_fixtures.h"

#include "core/io/file_io.h"
#include "ui/state/autosave.h"
#include "ui/state/project_settings.h"

#include <filesystem>
#include <fstream>

using namespace mw;
using namespace mw::ui;

TEST_CASE("the project file's path sits beside the device and design pair") {
  CHECK(projectSettingsPathFor("/p/robot.design.json") == "/p/robot.mountwise.json");
  CHECK(projectSettingsPathFor("/p/robot.device.json") == "/p/robot.mountwise.json");
  CHECK(projectSettingsPathFor("/p/robot.json") == "/p/robot.mountwise.json");
  CHECK(projectSettingsPathFor("/p/robot") == "/p/robot.mountwise.json");
}

TEST_CASE("the strict setting is saved in the project file and read back") {
  const std::string dir = test::uiTempDir("project-settings");
  auto s = test::openExample();
  CHECK(s->document->strict); // on for a project without a project file
  const std::string path = dir + "/mine.design.json";
  for (bool strict : {false, true}) {
    s->document->strict = strict;
    REQUIRE(saveDocument(*s->document, path));
    REQUIRE(test::exists(dir + "/mine.mountwise.json"));
    for (const std::string& p : {path, dir + "/mine.device.json"}) {
      auto doc = openDocument(p);
      REQUIRE(doc);
      CHECK(doc->strict == strict);
      CHECK(doc->openNotice.empty());
    }
  }
  // The shared design file does not carry it.
  auto design = readFile(path);
  REQUIRE(design);
  CHECK(design->find("strict") == std::string::npos);
  CHECK(design->find("mountwise-project") == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a project file that does not parse leaves the default and the notice names the field") {
  const std::string dir = test::uiTempDir("project-settings-bad");
  auto s = test::openExample();
  s->document->strict = false;
  const std::string path = dir + "/mine.design.json";
  REQUIRE(saveDocument(*s->document, path));
  {
    std::ofstream f(dir + "/mine.mountwise.json");
    f << R"({"format": "mountwise-project/1", "strict": 1})";
  }
  auto doc = openDocument(path);
  REQUIRE(doc);
  CHECK(doc->strict);
  CHECK(doc->openNotice.find("strict") != std::string::npos);
  CHECK(doc->openNotice.find("mine.mountwise.json") != std::string::npos);
  std::filesystem::remove(dir + "/mine.mountwise.json");
  auto plain = openDocument(path); // no project file: the default, no notice
  REQUIRE(plain);
  CHECK(plain->strict);
  CHECK(plain->openNotice.empty());
  std::filesystem::remove_all(dir);
}

TEST_CASE("an autosave keeps the strict setting") {
  const std::string dir = test::uiTempDir("project-settings-autosave");
  auto s = test::openExample();
  s->document->strict = false;
  const std::string side = dir + "/mine.design.json.autosave.json";
  REQUIRE(writeAutosave(*s->document, dir + "/mine.design.json", side));
  auto doc = readAutosave(side);
  REQUIRE(doc);
  CHECK_FALSE(doc->strict);
  std::filesystem::remove_all(dir);
}
