// The concave import (core/export/concave_import.h) on the meshes of make_concave_stl.py, which
// the ctest `concave_import` (run_concave_import.sh) writes to $MW_CONCAVE_MESHES before running
// these cases ("[concave]"; the plain `export` test leaves them out).
#include "core/export/concave_import.h"

#include "core/export/printable_export.h"
#include "core/io/device_io.h"
#include "core/io/json.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace mw;

namespace {

std::string meshPath(const std::string& name) {
  const char* dir = std::getenv("MW_CONCAVE_MESHES");
  INFO("MW_CONCAVE_MESHES is not set: run these cases through `ctest -R concave_import`");
  REQUIRE(dir != nullptr);
  const std::string p = std::string(dir) + "/" + name;
  INFO(p << " is missing (tests/core/export/make_concave_stl.py writes it)");
  REQUIRE(std::filesystem::exists(p));
  return p;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mw_concave_" + name)).string();
}

// Each keep-out satisfies the spec's input rules and the device survives our writer and parser.
void requireLoads(const Enclosure& e) {
  for (const Keepout& k : e.keepouts()) {
    CHECK(k.points.size() >= 4);
    CHECK(k.hull.volume > 1.0); // not flat
  }
  Device dev;
  dev.name = "concave";
  dev.enclosure = e;
  auto parsed = json::parse(json::write(deviceToJson(dev)));
  REQUIRE(parsed);
  auto back = parseDevice(parsed.value());
  INFO(back.message());
  REQUIRE(back);
  CHECK(back->enclosure.keepouts().size() == e.keepouts().size());
}

} // namespace

TEST_CASE("an L-shaped mesh imports as its hull less one keep-out", "[concave]") {
  ConcaveImportReport rep;
  auto e = enclosureFromConcaveMesh(meshPath("l-shape.stl"), {}, {}, &rep);
  INFO(e.message() << rep.note);
  REQUIRE(e);
  REQUIRE(rep.decomposed);
  CHECK(rep.meshVolume == Approx(475000).epsilon(1e-9));
  CHECK(rep.notchVolume == Approx(87500).epsilon(1e-9));
  CHECK(rep.keepouts == 1);
  CHECK(e->keepouts().size() == 1);
  // The notch is one triangular prism: nothing of the mesh is given away, nothing of the notch kept.
  CHECK(rep.givenAway <= 1e-6 * rep.meshVolume);
  CHECK(rep.uncovered <= 1e-6 * rep.meshVolume);
  CHECK(e->keepouts()[0].hull.volume == Approx(87500).epsilon(1e-6));
  requireLoads(e.value());
}

TEST_CASE("a U-shaped mesh imports as its hull less the slot", "[concave]") {
  ConcaveImportReport rep;
  auto e = enclosureFromConcaveMesh(meshPath("u-shape.stl"), {}, {}, &rep);
  INFO(e.message() << rep.note);
  REQUIRE(e);
  REQUIRE(rep.decomposed);
  CHECK(rep.meshVolume == Approx(810000).epsilon(1e-9));
  CHECK(rep.notchVolume == Approx(180000).epsilon(1e-9));
  CHECK(rep.keepouts == 1);
  CHECK(rep.givenAway <= 1e-6 * rep.meshVolume);
  CHECK(rep.uncovered <= 1e-6 * rep.meshVolume);
  // The slot's box: 50 < x < 100, 50 < y < 110, the whole height.
  const Aabb b = e->keepouts()[0].solid.bounds;
  CHECK(b.lo.x() == Approx(50));
  CHECK(b.hi.x() == Approx(100));
  CHECK(b.lo.y() == Approx(50));
  CHECK(b.hi.y() == Approx(110));
  requireLoads(e.value());
}

TEST_CASE("the keep-out cap merges the cheapest pieces and reports what that gives away", "[concave]") {
  ConcaveImportReport all;
  auto three = enclosureFromConcaveMesh(meshPath("comb.stl"), {}, {}, &all);
  REQUIRE(three);
  REQUIRE(all.decomposed);
  CHECK(all.keepouts == 3);
  CHECK(all.notchVolume == Approx(3 * 36000).epsilon(1e-9));
  CHECK(all.givenAway <= 1e-6 * all.meshVolume);

  ConcaveImportOptions two;
  two.maxKeepouts = 2;
  ConcaveImportReport rep;
  auto e = enclosureFromConcaveMesh(meshPath("comb.stl"), {}, two, &rep);
  REQUIRE(e);
  CHECK(rep.keepouts == 2);
  CHECK(e->keepouts().size() == 2);
  CHECK(rep.merged >= 1);
  // Two neighbouring slots merged: the 20 x 40 x 30 mm tooth between them is given away.
  CHECK(rep.givenAway == Approx(24000).epsilon(1e-6));
  CHECK(rep.uncovered <= 1e-6 * rep.meshVolume);
  requireLoads(e.value());

  ConcaveImportOptions one;
  one.maxKeepouts = 1;
  auto single = enclosureFromConcaveMesh(meshPath("comb.stl"), {}, one, &rep);
  REQUIRE(single);
  CHECK(rep.keepouts == 1);
  CHECK(rep.givenAway == Approx(2 * 24000).epsilon(1e-6));
}

TEST_CASE("a piece under minPieceVolume is not a keep-out", "[concave]") {
  ConcaveImportOptions o;
  o.minPieceVolume = 0.2; // the L's notch is 87500 / 562500 = 15.6% of its hull
  ConcaveImportReport rep;
  auto e = enclosureFromConcaveMesh(meshPath("l-shape.stl"), {}, o, &rep);
  REQUIRE(e);
  CHECK(e->keepouts().empty());
  CHECK(!rep.note.empty());
}

TEST_CASE("convex, open and switched-off imports give the convex hull with a note", "[concave]") {
  // Off: as --convex.
  ConcaveImportOptions off;
  off.maxKeepouts = 0;
  ConcaveImportReport rep;
  auto e = enclosureFromConcaveMesh(meshPath("u-shape.stl"), {}, off, &rep);
  REQUIRE(e);
  CHECK(e->keepouts().empty());
  CHECK(!rep.decomposed);
  CHECK(rep.note.find("off") != std::string::npos);

  // A convex mesh: a box.
  std::vector<Vec3> corners;
  for (double x : {0.0, 40.0})
    for (double y : {0.0, 30.0})
      for (double z : {0.0, 20.0}) corners.emplace_back(x, y, z);
  auto box = convexHull(corners);
  REQUIRE(box);
  const std::string boxPath = tempPath("box.stl");
  REQUIRE(writeBinaryStl(boxPath, meshOf(box.value()), "box"));
  e = enclosureFromConcaveMesh(boxPath, {}, {}, &rep);
  REQUIRE(e);
  CHECK(e->keepouts().empty());
  CHECK(rep.note.find("convex") != std::string::npos);

  // An open mesh: the L without one triangle.
  auto l = readBinaryStl(meshPath("l-shape.stl"));
  REQUIRE(l);
  TriangleMesh open = l.value();
  open.triangles.pop_back();
  const std::string openPath = tempPath("open-l.stl");
  REQUIRE(writeBinaryStl(openPath, open, "open L"));
  e = enclosureFromConcaveMesh(openPath, {}, {}, &rep);
  REQUIRE(e);
  CHECK(e->keepouts().empty());
  CHECK(rep.note.find("not closed") != std::string::npos);
  std::filesystem::remove(boxPath);
  std::filesystem::remove(openPath);
}

TEST_CASE("bad concave options name the field", "[concave]") {
  ConcaveImportOptions o;
  o.minPieceVolume = 1.5;
  auto e = enclosureFromConcaveMesh(meshPath("l-shape.stl"), {}, o);
  REQUIRE(!e);
  CHECK(e.status().kind() == ErrorKind::BadInput);
  CHECK(e.message().find("minPieceVolume") != std::string::npos);
}
