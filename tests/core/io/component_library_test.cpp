// The asset library: assets/components (one component object each, with library metadata),
// assets/enclosures (enclosure objects) and the maker-* example devices built from them.
#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/model/fit_check.h"

#include "tests/test_common.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

using namespace mw;
using namespace mw::test;

namespace {

namespace fs = std::filesystem;

std::vector<std::string> jsonFiles(const std::string& dir, const std::string& prefix = "") {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".json" && name.rfind(prefix, 0) == 0) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

json::Value readJson(const std::string& path) {
  auto text = readFile(path);
  REQUIRE(text.isOk());
  auto v = json::parse(*text);
  INFO(v.message());
  REQUIRE(v.isOk());
  return std::move(v).value();
}

Component readComponent(const std::string& path) {
  json::Value v = readJson(path);
  auto c = parseComponent(v, fs::path(path).filename().string());
  INFO(c.message());
  REQUIRE(c.isOk());
  return std::move(c).value();
}

// An enclosure object goes through the device reader: a device with it and the given parts.
Result<Device> deviceWith(const json::Value& enclosure, const std::vector<Component>& parts = {}) {
  json::Value d = json::Value::object();
  d.set("format", "device/1");
  d.set("name", "library");
  d.set("enclosure", enclosure);
  json::Value comps = json::Value::array();
  for (const auto& c : parts) comps.push(componentToJson(c));
  d.set("components", std::move(comps));
  return parseDevice(d);
}

const std::set<std::string> kCategories = {"board",   "motor", "power",  "sensor",
                                           "display", "input", "output", "misc"};

} // namespace

TEST_CASE("every library component parses, with its metadata", "[library]") {
  const auto files = jsonFiles(assetPath("components"));
  REQUIRE(files.size() >= 25);
  std::set<std::string> ids;
  for (const auto& f : files) {
    INFO(f);
    Component c = readComponent(f);
    REQUIRE(c.id == fs::path(f).stem().string());
    REQUIRE(ids.insert(c.id).second);
    REQUIRE(!c.name.empty());
    REQUIRE(kCategories.count(c.category) == 1);
    REQUIRE(!c.source.empty());
    REQUIRE(c.bodyVolume() > 0.0);
    // A datasheet mass (docs/components.md), and a plausible density for it: 0.3 to 4 g/cm^3 of
    // body box (a board's box is mostly air; a gear motor is mostly metal).
    REQUIRE(c.massGrams);
    REQUIRE(*c.massGrams / (c.bodyVolume() * 1e-3) > 0.3);
    REQUIRE(*c.massGrams / (c.bodyVolume() * 1e-3) < 4.0);
    REQUIRE(!c.lock.any());
    // Screws point down through their own part, and a screwed part has a mount for them.
    for (const auto& s : c.fasteners) {
      REQUIRE((s.dir - Vec3(0, 0, -1)).norm() < 1e-12);
      REQUIRE(s.length > 0.0);
      REQUIRE(s.radius > 0.0);
    }
    if (!c.fasteners.empty()) REQUIRE(c.mount);
    // The writer keeps what the reader read, metadata included.
    json::Value once = componentToJson(c);
    auto again = parseComponent(once, "again");
    REQUIRE(again.isOk());
    REQUIRE(json::write(componentToJson(*again)) == json::write(once));
    REQUIRE(again->name == c.name);
    REQUIRE(again->category == c.category);
    REQUIRE(again->source == c.source);
  }
}

TEST_CASE("every library enclosure parses, and each part fits one of them", "[library]") {
  const auto encFiles = jsonFiles(assetPath("enclosures"));
  REQUIRE(encFiles.size() >= 4);
  std::vector<json::Value> enclosures;
  for (const auto& f : encFiles) {
    INFO(f);
    json::Value v = readJson(f);
    auto d = deviceWith(v);
    INFO(d.message());
    REQUIRE(d.isOk());
    REQUIRE(d->enclosure.innerVolume() > 0.0);
    REQUIRE(!d->enclosure.walls().empty());
    REQUIRE(!d->enclosure.lidFaces().empty());
    enclosures.push_back(std::move(v));
  }
  for (const auto& f : jsonFiles(assetPath("components"))) {
    INFO(f);
    Component c = readComponent(f);
    bool fits = false;
    for (const auto& e : enclosures) {
      auto d = deviceWith(e, {c});
      REQUIRE(d.isOk());
      if (checkComponentFits(*d, 0).isOk()) fits = true;
    }
    REQUIRE(fits);
  }
}

TEST_CASE("the maker example devices are read and can be built", "[library]") {
  auto files = jsonFiles(assetPath("devices"), "maker-");
  REQUIRE(files.size() >= 2);
  files.push_back(assetPath("devices/example.device.json")); // the distance meter, library parts too
  for (const auto& f : files) {
    INFO(f);
    auto d = readDeviceFile(f);
    INFO(d.message());
    REQUIRE(d.isOk());
    REQUIRE(d->components.size() >= 5);
    REQUIRE(d->fillRatio() > 0.0);
    REQUIRE(d->fillRatio() <= 0.25);
    for (int i = 0; i < int(d->components.size()); ++i) {
      Status fit = checkComponentFits(*d, i);
      INFO(fit.message());
      REQUIRE(fit.isOk());
    }
  }
}
