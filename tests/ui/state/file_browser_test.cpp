// The in-app file browser (issue 16, item 9): folders, the type filter, recent files, the start
// folder following the project, and the unsaved-changes prompt's Save.
#include "tests/ui/ui_fixtures.h"

#include "ui/state/editing.h"
#include "ui/state/file_browser.h"

#include <filesystem>
#include <fstream>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

namespace {

void touch(const std::string& p, const std::string& text = "{}") { std::ofstream(p) << text; }

} // namespace

TEST_CASE("the browser lists folders first, then the files of the chosen type") {
  const std::string dir = test::uiTempDir("browse");
  fs::create_directories(dir + "/zeta");
  fs::create_directories(dir + "/Alpha");
  fs::create_directories(dir + "/.hidden");
  touch(dir + "/robot.design.json");
  touch(dir + "/robot.device.json");
  touch(dir + "/notes.txt");
  touch(dir + "/case.stl");
  FileBrowser b;
  b.mode = BrowseMode::OpenFile;
  b.types = {{"Mountwise projects and devices (*.json)", {".json"}}, {"All files", {}}};
  REQUIRE(browseTo(b, dir));
  CHECK(b.folder == fs::path(dir).lexically_normal().string());
  std::vector<std::string> names;
  for (const auto& e : b.entries) names.push_back((e.folder ? "/" : "") + e.name);
  CHECK(names == std::vector<std::string>{"/Alpha", "/zeta", "robot.design.json", "robot.device.json"});
  b.type = 1; // All files
  refreshListing(b);
  CHECK(b.entries.size() == 6);
  b.showHidden = true;
  refreshListing(b);
  CHECK(b.entries.size() == 7);

  // Into a folder and back up.
  clickEntry(b, FileEntry{"zeta", true, 0});
  CHECK(b.folder == (fs::path(dir) / "zeta").string());
  CHECK(b.entries.empty());
  browseUp(b);
  CHECK(b.folder == fs::path(dir).lexically_normal().string());
  // A file click fills the name; the chosen path is in the folder shown.
  clickEntry(b, FileEntry{"robot.design.json", false, 2});
  CHECK(b.name == "robot.design.json");
  CHECK(chosenPath(b) == dir + "/robot.design.json");
  // A whole path typed in the name field wins over the folder.
  b.name = dir + "/zeta/other.json";
  CHECK(chosenPath(b) == dir + "/zeta/other.json");
  // A folder that cannot be listed leaves the browser where it was, with a message.
  CHECK_FALSE(browseTo(b, dir + "/missing"));
  CHECK(b.folder == fs::path(dir).lexically_normal().string());
  CHECK(b.listError.find("missing") != std::string::npos);
  // Choosing a folder lists folders only.
  FileBrowser f;
  f.mode = BrowseMode::ChooseFolder;
  REQUIRE(browseTo(f, dir));
  for (const auto& e : f.entries) CHECK(e.folder);
  f.name = "export";
  CHECK(chosenPath(f) == dir + "/export");
  fs::remove_all(dir);
}

TEST_CASE("a save adds the type's extension") {
  FileBrowser b;
  b.mode = BrowseMode::SaveFile;
  b.folder = "/tmp/x";
  b.types = {{"Mountwise project", {".design.json"}}};
  for (const auto& [typed, want] :
       std::vector<std::pair<std::string, std::string>>{{"robot", "/tmp/x/robot.design.json"},
                                                        {"robot.json", "/tmp/x/robot.design.json"},
                                                        {"robot.design.json", "/tmp/x/robot.design.json"},
                                                        {"  robot  ", "/tmp/x/robot.design.json"},
                                                        {"sub/robot", "/tmp/x/sub/robot.design.json"}}) {
    b.name = typed;
    CHECK(chosenPath(b) == want);
  }
  b.types = {{"CSV", {".csv"}}};
  b.name = "bom";
  CHECK(chosenPath(b) == "/tmp/x/bom.csv");
  b.name = "";
  CHECK(chosenPath(b).empty());
}

TEST_CASE("recent files: most recent first, at most ten, gone files dropped") {
  const std::string dir = test::uiTempDir("recent");
  const std::string list = dir + "/state/recent.txt";
  RecentFiles r;
  for (int i = 0; i < 12; ++i) {
    touch(dir + "/p" + std::to_string(i) + ".design.json");
    rememberRecent(r, dir + "/p" + std::to_string(i) + ".design.json", list);
  }
  rememberRecent(r, dir + "/p5.design.json", list); // again: moves to the front, no duplicate
  REQUIRE(r.paths.size() == 10);
  CHECK(r.paths.front() == dir + "/p5.design.json");
  CHECK(r.paths[1] == dir + "/p11.design.json");
  fs::remove(dir + "/p11.design.json");
  const RecentFiles back = loadRecentFiles(list);
  CHECK(back.paths.size() == 9);
  CHECK(back.paths.front() == dir + "/p5.design.json");
  // The start folder follows the project, else the last file, else the fallback.
  fs::create_directories(dir + "/proj");
  CHECK(defaultFolder(dir + "/proj/a.design.json", back) == dir + "/proj");
  CHECK(defaultFolder("", back) == dir);
  CHECK(defaultFolder("", RecentFiles{}, dir + "/proj") == dir + "/proj");
  fs::remove_all(dir);
}

TEST_CASE("File dialogs start in the project's folder; Open remembers the file") {
  const std::string dir = test::uiTempDir("dialogs");
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  s->recent = RecentFiles{};
  REQUIRE(saveDocument(*s->document, dir + "/proj.design.json"));
  s->document->path = dir + "/proj.design.json";
  for (Action a : {Action::FileSaveAs, Action::ExportStl, Action::ExportBom}) {
    apply(*s, sv, a);
    if (a == Action::ExportStl && !isEnabled(*s, sv, a)) continue; // no CGAL in this build
    REQUIRE(s->prompt.isOpen());
    CHECK(s->prompt.browser.folder == fs::path(dir).lexically_normal().string());
    cancelPrompt(*s);
  }
  apply(*s, sv, Action::ExportBom);
  CHECK(s->prompt.browser.name == "proj-bom.csv");
  submitPrompt(*s, sv);
  CHECK(test::exists(dir + "/proj-bom.csv"));
  // Save over another existing file asks once.
  apply(*s, sv, Action::FileSaveAs);
  touch(dir + "/taken.design.json");
  s->prompt.browser.name = "taken";
  submitPrompt(*s, sv);
  CHECK(s->prompt.isOpen());
  CHECK(s->prompt.error.find("exists") != std::string::npos);
  submitPrompt(*s, sv);
  CHECK_FALSE(s->prompt.isOpen());
  CHECK(s->document->path == dir + "/taken.design.json");
  // Open: the file goes first in the recent list.
  apply(*s, sv, Action::FileOpen);
  REQUIRE(s->prompt.purpose == Action::FileOpen);
  s->prompt.browser.name = dir + "/proj.design.json";
  submitPrompt(*s, sv);
  CHECK_FALSE(s->prompt.isOpen());
  REQUIRE_FALSE(s->recent.paths.empty());
  CHECK(s->recent.paths.front() == dir + "/proj.design.json");
  // A folder typed in the Open dialog is entered, not opened.
  apply(*s, sv, Action::FileOpen);
  s->prompt.browser.name = dir;
  submitPrompt(*s, sv);
  CHECK(s->prompt.isOpen());
  CHECK(s->prompt.browser.folder == fs::path(dir).lexically_normal().string());
  cancelPrompt(*s);
  fs::remove_all(dir);
}
