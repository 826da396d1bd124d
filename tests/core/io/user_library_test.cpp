// The user library: where it lives (XDG), listing with per-file problems, atomic saves that never
// clobber another part, and device files that carry full copies of the parts they use.
#include "core/io/user_library.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"

#include "tests/test_common.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

using namespace mw;

namespace {

namespace fs = std::filesystem;

// A fresh folder under /tmp, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "mw_userlib.XXXXXX").string();
    REQUIRE(::mkdtemp(templ.data()));
    path = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Sets an environment variable for the test's lifetime.
struct ScopedEnv {
  std::string name;
  std::string old;
  bool had;
  ScopedEnv(const char* n, const char* value) : name(n) {
    const char* o = std::getenv(n);
    had = o != nullptr;
    if (o) old = o;
    if (value)
      ::setenv(n, value, 1);
    else
      ::unsetenv(n);
  }
  ~ScopedEnv() {
    if (had)
      ::setenv(name.c_str(), old.c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

Component samplePart(const std::string& id) {
  Component c;
  c.id = id;
  c.name = "My sensor board";
  c.category = "board";
  ComponentBox board, socket;
  board.box = Aabb(Vec3(-20, -15, 0), Vec3(20, 15, 1.6));
  socket.box = Aabb(Vec3(18, -4, 1.6), Vec3(23, 4, 4.6));
  socket.role = BoxRole::Port;
  c.boxes = {board, socket};
  Fastener f;
  f.head = Vec3(-16, -11, 1.6);
  f.length = 8;
  f.radius = 1.5;
  c.fasteners.push_back(f);
  c.mount = true;
  c.rotations = RotationSet::Z4;
  return c;
}

std::string partJson(const Component& c) { return json::write(componentToJson(c)); }

} // namespace

TEST_CASE("user library: the folder follows XDG_DATA_HOME, else HOME", "[userlib]") {
  {
    ScopedEnv x("XDG_DATA_HOME", "/data/me");
    CHECK(userComponentsDir() == "/data/me/mountwise/components");
  }
  {
    ScopedEnv x("XDG_DATA_HOME", nullptr);
    ScopedEnv h("HOME", "/home/maker");
    CHECK(userComponentsDir() == "/home/maker/.local/share/mountwise/components");
  }
  {
    ScopedEnv x("XDG_DATA_HOME", "relative/dir"); // not absolute: ignored, as the XDG spec says
    ScopedEnv h("HOME", "/home/maker");
    CHECK(userComponentsDir() == "/home/maker/.local/share/mountwise/components");
  }
  {
    ScopedEnv x("XDG_DATA_HOME", nullptr);
    ScopedEnv h("HOME", nullptr);
    CHECK(userComponentsDir().empty());
    auto s = saveUserPart(userComponentsDir(), partJson(samplePart("a")));
    REQUIRE_FALSE(s);
    CHECK(s.message() == "no user library folder: set XDG_DATA_HOME or HOME");
  }
}

TEST_CASE("user library: saves are atomic, create the folder and never clobber", "[userlib]") {
  TempDir tmp;
  const std::string dir = (tmp.path / "nested" / "components").string();
  auto first = saveUserPart(dir, partJson(samplePart("sensor")));
  INFO(first.message());
  REQUIRE(first);
  CHECK(*first == dir + "/sensor.json");
  auto back = readComponentFile(*first);
  REQUIRE(back);
  CHECK(back->name == "My sensor board");
  CHECK(back->boxes.size() == 2);
  // Same id again: a new file, the first one untouched.
  auto second = saveUserPart(dir, partJson(samplePart("sensor")));
  REQUIRE(second);
  CHECK(*second == dir + "/sensor_2.json");
  // Overwriting on purpose (the editor's Save of a part it opened).
  SaveUserPartOptions over;
  over.overwrite = true;
  Component renamed = samplePart("sensor");
  renamed.name = "Renamed";
  auto third = saveUserPart(dir, partJson(renamed), over);
  REQUIRE(third);
  CHECK(*third == dir + "/sensor.json");
  CHECK(readComponentFile(*third)->name == "Renamed");
  // Ids that are no file names are made safe.
  CHECK(userPartPath(dir, "a/b c") == dir + "/a_b_c.json");
  // No temporaries are left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    CHECK(e.path().extension() == ".json");
    ++files;
  }
  CHECK(files == 2);
}

TEST_CASE("user library: a part the loader would refuse is not saved", "[userlib]") {
  TempDir tmp;
  Component bad = samplePart("bad");
  bad.boxes[0].box.hi.x() = -30; // max <= min
  auto s = saveUserPart(tmp.path.string(), partJson(bad));
  REQUIRE_FALSE(s);
  CHECK(s.message() ==
        "the part to save is not a valid component: component 'bad': boxes[0].max: must exceed min on "
        "every axis");
  CHECK(fs::is_empty(tmp.path));
  auto junk = saveUserPart(tmp.path.string(), "{\"id\": ");
  REQUIRE_FALSE(junk);
  CHECK(junk.message().find("not valid JSON") != std::string::npos);
}

TEST_CASE("user library: listing reads every part and reports the broken files by name", "[userlib]") {
  TempDir tmp;
  const std::string dir = tmp.path.string();
  CHECK(listUserParts(dir + "/missing").parts.empty());
  CHECK(listUserParts(dir + "/missing").problems.empty());
  REQUIRE(saveUserPart(dir, partJson(samplePart("zeta"))));
  REQUIRE(saveUserPart(dir, partJson(samplePart("alpha"))));
  REQUIRE(writeFileAtomic(dir + "/broken.json", "{\"id\": \"x\", \"boxes\": []}"));
  REQUIRE(writeFileAtomic(dir + "/copy.json", partJson(samplePart("zeta")))); // same id as zeta.json
  REQUIRE(writeFileAtomic(dir + "/notes.txt", "not a part"));
  UserLibraryListing l = listUserParts(dir);
  REQUIRE(l.parts.size() == 2);
  CHECK(l.parts[0].component.id == "alpha");
  CHECK(l.parts[1].component.id == "zeta");
  CHECK(l.parts[0].path == dir + "/alpha.json");
  REQUIRE(l.problems.size() == 2);
  // Sorted by file name: broken.json, copy.json (before zeta.json, so zeta.json is the duplicate).
  CHECK(l.problems[0] ==
        "'" + dir + "/broken.json': component 'x': boxes: a component needs at least one box");
  CHECK(l.problems[1] == "'" + dir + "/zeta.json': id 'zeta' is already used by another part; skipped");
}

TEST_CASE("user library: a device carries full copies of its parts and opens without the library",
          "[userlib]") {
  TempDir tmp;
  const std::string lib = (tmp.path / "lib").string();
  const Component part = samplePart("sensor");
  auto saved = saveUserPart(lib, partJson(part));
  REQUIRE(saved);
  auto fromLib = readComponentFile(*saved);
  REQUIRE(fromLib);

  Device d;
  d.name = "with-user-part";
  auto enc = Enclosure::build({Vec3(-60, -50, -20), Vec3(60, -50, -20), Vec3(60, 50, -20), Vec3(-60, 50, -20),
                               Vec3(-60, -50, 40), Vec3(60, -50, 40), Vec3(60, 50, 40), Vec3(-60, 50, 40)},
                              2.0, {Vec3(0, 0, 1)});
  REQUIRE(enc);
  d.enclosure = std::move(enc).value();
  CHECK(addPartCopy(d, *fromLib) == "sensor");
  CHECK(addPartCopy(d, *fromLib) == "sensor_2"); // the same part twice: two components
  const std::string deviceText = json::write(deviceToJson(d));

  // The library is gone (another machine): the device still has everything.
  fs::remove_all(lib);
  auto root = json::parse(deviceText);
  REQUIRE(root);
  auto back = parseDevice(*root);
  INFO(back.message());
  REQUIRE(back);
  REQUIRE(back->components.size() == 2);
  for (const Component& c : back->components) {
    CHECK(c.name == part.name);
    CHECK(c.category == part.category);
    CHECK(c.mount == part.mount);
    CHECK(c.rotations == part.rotations);
    REQUIRE(c.boxes.size() == part.boxes.size());
    for (size_t k = 0; k < c.boxes.size(); ++k) {
      CHECK(c.boxes[k].box.lo == part.boxes[k].box.lo);
      CHECK(c.boxes[k].box.hi == part.boxes[k].box.hi);
      CHECK(c.boxes[k].role == part.boxes[k].role);
    }
    REQUIRE(c.fasteners.size() == 1);
    CHECK(c.fasteners[0].head == part.fasteners[0].head);
    CHECK(c.fasteners[0].length == part.fasteners[0].length);
  }
  CHECK(back->components[1].id == "sensor_2");
}
