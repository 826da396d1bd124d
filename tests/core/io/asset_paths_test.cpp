#include "core/io/asset_paths.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <stdlib.h>

using namespace mw;
namespace fs = std::filesystem;

namespace {
// A fake install prefix: <root>/bin/mountwise and <root>/share/mountwise/{components,devices}.
fs::path fakePrefix(bool withAssets) {
  char tmpl[] = "/tmp/mw_asset_paths_XXXXXX";
  REQUIRE(::mkdtemp(tmpl) != nullptr);
  const fs::path root = tmpl;
  fs::create_directories(root / "bin");
  if (withAssets) {
    fs::create_directories(root / "share/mountwise/components");
    fs::create_directories(root / "share/mountwise/devices");
  }
  return root;
}
} // namespace

TEST_CASE("assets are found next to the binary, in the installed layout", "[io][assets]") {
  const fs::path root = fakePrefix(true);
  auto dir = findAssetsDir({"", (root / "bin/mountwise").string()});
  REQUIRE(dir.isOk());
  CHECK(dir.value() == (root / "share/mountwise").string()); // normalized: no "bin/.."
  fs::remove_all(root);
}

TEST_CASE("MOUNTWISE_ASSETS wins over the installed assets, and a wrong one is an error", "[io][assets]") {
  const fs::path root = fakePrefix(true);
  const fs::path other = fakePrefix(true) / "share/mountwise";
  auto dir = findAssetsDir({other.string(), (root / "bin/mountwise").string()});
  REQUIRE(dir.isOk());
  CHECK(dir.value() == other.string());

  // A typo in the variable is reported, not replaced by the installed assets.
  auto typo = findAssetsDir({(root / "shar/mountwise").string(), (root / "bin/mountwise").string()});
  REQUIRE(!typo.isOk());
  CHECK(typo.status().kind() == ErrorKind::Io);
  CHECK_THAT(typo.message(),
             Catch::Contains("MOUNTWISE_ASSETS='" + (root / "shar/mountwise").string() + "'") &&
                 Catch::Contains("components/ and devices/"));
  fs::remove_all(root);
  fs::remove_all(other.parent_path().parent_path());
}

TEST_CASE("no assets: the message says where it looked and what to set", "[io][assets]") {
  const fs::path root = fakePrefix(false);
  auto none = findAssetsDir({"", (root / "bin/mountwise").string()});
  REQUIRE(!none.isOk());
  CHECK_THAT(none.message(),
             Catch::Contains((root / "share/mountwise").string()) && Catch::Contains("MOUNTWISE_ASSETS"));
  // A folder with only one of the two subfolders is not an assets folder.
  fs::create_directories(root / "share/mountwise/components");
  CHECK(!isAssetsDir((root / "share/mountwise").string()));
  CHECK(!findAssetsDir({"", (root / "bin/mountwise").string()}).isOk());
  auto unknown = findAssetsDir({"", ""});
  REQUIRE(!unknown.isOk());
  CHECK_THAT(unknown.message(), Catch::Contains("MOUNTWISE_ASSETS"));
  fs::remove_all(root);
}

TEST_CASE("this process sees MOUNTWISE_ASSETS and its own binary", "[io][assets]") {
  const fs::path root = fakePrefix(true);
  ::setenv("MOUNTWISE_ASSETS", (root / "share/mountwise").c_str(), 1);
  const AssetLookup l = currentAssetLookup();
  ::unsetenv("MOUNTWISE_ASSETS");
  CHECK(l.environment == (root / "share/mountwise").string());
  CHECK(fs::path(l.executable).filename() == "mw_core_tests");
  CHECK(currentAssetLookup().environment.empty());
  fs::remove_all(root);
}

TEST_CASE("the build tree has the installed layout: build/share/mountwise is the source assets",
          "[io][assets]") {
  // Configured by the top-level CMakeLists.txt; build/app/mountwise finds its assets through it.
  const fs::path linked = fs::path(MW_BINARY_DIR) / "share/mountwise";
  REQUIRE(isAssetsDir(linked.string()));
  CHECK(fs::equivalent(linked, MW_ASSETS_DIR));
  auto dir = findAssetsDir({"", (fs::path(MW_BINARY_DIR) / "app/mountwise").string()});
  REQUIRE(dir.isOk());
  CHECK(fs::equivalent(dir.value(), MW_ASSETS_DIR));
}
