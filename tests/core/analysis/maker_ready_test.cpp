// The maker-ready test and the holdings it relies on (issue 15): each mount type holds its part as
// the immobilization LP sees it, and a strict check fails on a rattling design and passes once it
// is fixed (by hand, and by the optimizer's local moves).
#include "core/analysis/maker_ready.h"
#include "core/base/lp_solver.h"
#include "core/model/panel_seat.h"
#include "core/optim/maker_moves.h"

#include "tests/core/plan/plan_fixtures.h"

using namespace mw;
using namespace mw::test;

namespace {

// A 100 x 80 x 50 box (inner volume [2, 98] x [2, 78] x [2, 48]), lid on top, with `comps`.
Device box(const std::string& comps) {
  return deviceFromJson(std::string(R"({"format": "device/1", "name": "maker",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1, "components": [)") +
                        comps + "]}");
}

// A battery-sized screwless part; `holding` is "clip", "cradle" or "" (auto: a cradle).
std::string battery(const std::string& holding) {
  return std::string(R"({"id": "battery", "boxes": [{"min": [-24, -13, 0], "max": [24, 13, 17]}],
    "mount": true, "rotations": "none")") +
         (holding.empty() ? "" : R"(, "holding": ")" + holding + "\"") + "}";
}

// A 12 mm panel pushbutton, axis +z: body 0..20, bushing 20..28 (a port box), bezel with access.
const char* kButton = R"({"id": "button", "boxes": [{"min": [-6,-6,0], "max": [6,6,20]},
    {"min": [-4,-4,20], "max": [4,4,28], "role": "port"},
    {"min": [-7,-7,28], "max": [7,7,30.5], "role": "port", "access": {"dir": [0,0,1], "clearance": 2, "reach": 4}}],
    "mount": false, "slide": {"dir": [0,0,1], "length": 12}, "rotations": "none", "holding": "panel"})";

Design at(const Device& d, const std::vector<Vec3>& positions) {
  DesignState s = initialState(d);
  for (size_t c = 0; c < positions.size(); ++c) {
    s.components[c].position = positions[c];
    s.components[c].rotation = 0;
  }
  for (auto& c : s.components) approachAngles(Vec3(0, 0, -1), c.alpha, c.beta); // in from above
  return realizeDesign(d, s);
}

const PartMobility* mobility(const ImmobilizationReport& r, int c) {
  for (const auto& p : r.parts)
    if (p.component == c) return &p;
  return nullptr;
}

bool needLp() {
  if (lpAvailable()) return true;
  FAIL("no LP backend in this build: the maker-ready test cannot judge immobilization");
  return false;
}

} // namespace

TEST_CASE("holding: parsed from our extension key, kept on write, bad values name the field", "[maker]") {
  Device d = box(battery("clip"));
  CHECK(d.components[0].holding == Holding::Clip);
  CHECK(d.components[0].effectiveHolding() == Holding::Clip);
  CHECK(box(battery("")).components[0].effectiveHolding() == Holding::Cradle);
  Status bad = deviceError(std::string(R"({"format": "device/1", "name": "m",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1, "components": [)") +
                           battery("glue") + "]}");
  CHECK(bad.message().find("'battery': holding") != std::string::npos);
  Status panelNoAccess = deviceError(std::string(R"({"format": "device/1", "name": "m",
    "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                  "wall_thickness": 2, "lids": [[0,0,1]]}, "margin": 1, "components": [)") +
                                     battery("panel") + "]}");
  CHECK(panelNoAccess.message().find("holding: \"panel\" needs a port box with access") != std::string::npos);
}

TEST_CASE("a clip (cradle and two cheeks) holds a screwless part; a cradle alone does not", "[maker]") {
  if (!needLp()) return;
  for (const std::string h : {"clip", "cradle"}) {
    Device d = box(battery(h));
    Design g = at(d, {Vec3(50, 40, 2.0 + 3.0)}); // 3 mm above the floor: the cradle fills the gap
    REQUIRE(g.mounts[0].ok());
    INFO(h);
    CHECK(g.mounts[0].pieces.size() == (h == "clip" ? 3u : 1u));
    CHECK(checkDesign(d, g).valid());
    expectSharedValid(d, g, "clip-" + h);
    ImmobilizationReport r = analyzeImmobilization(d, g);
    REQUIRE(r.available);
    const PartMobility* m = mobility(r, 0);
    REQUIRE(m);
    if (h == "clip") {
      CHECK_FALSE(m->movable);
      CHECK(m->heldBy == "its printed clip");
    } else {
      CHECK(m->movable); // it can lift off its cradle
    }
  }
}

TEST_CASE("a panel part is held by the wall its bushing passes through, and seated by a local move",
          "[maker]") {
  if (!needLp()) return;
  Device d = box(kButton);
  // Seated: the bushing (z 20..28 + origin) passes the lid's inner surface z = 48: origin z = 27
  // puts the body top at 47 and the bushing's top at 55.
  Design seated = at(d, {Vec3(50, 40, 27)});
  CHECK(checkDesign(d, seated).valid());
  expectSharedValid(d, seated, "panel-seated");
  ImmobilizationReport r = analyzeImmobilization(d, seated);
  REQUIRE(r.available);
  REQUIRE(mobility(r, 0));
  CHECK_FALSE(mobility(r, 0)->movable);
  CHECK(mobility(r, 0)->heldBy.find("panel nut") != std::string::npos);

  // 11 mm lower the bezel's face is 3.5 mm inside the outer surface (within its 4 mm reach: spec-
  // valid), but no box passes the lid's inner surface: nothing clamps it, it is loose.
  DesignState s = stateFromDesign(d, seated);
  s.components[0].position.z() = 16;
  Design low = realizeDesign(d, s);
  MakerReadyReport rep = checkMakerReady(d, low);
  REQUIRE(rep.specValid());
  {
    CHECK_FALSE(rep.makerReady());
    REQUIRE(rep.loose.size() == 1);
    CHECK(rep.failed().front() == MakerRequirement::Immobilized);
    PlacedComponent pc;
    placeComponent(d, 0, s.components[0].position, 0, {s.components[0].position}, ComponentMount(), pc);
    PanelSeat seat = panelSeat(d, pc);
    CHECK_FALSE(seat.seated);
    CHECK(seat.shift == Approx(48 + 1 - (16 + 30.5)));
    Rng rng(1);
    auto cands = makerFixCandidates(d, s, low, rep, rng);
    REQUIRE_FALSE(cands.empty());
    CHECK(cands.front().what.find("seat button") == 0);
    CHECK(checkMakerReady(d, realizeDesign(d, cands.front().state)).makerReady());
  }
}

// A slide switch as the shared files give it (chirpy's power switch): no screws, no mount, no
// "holding" key, an actuator port box without access. Auto holding makes it a panel part.
const char* kSlideSwitch = R"({"id": "switch", "boxes": [{"min": [-6,-4,0], "max": [6,4,12]},
    {"min": [-3,-2,12], "max": [3,2,20], "role": "port"}],
    "mount": false, "slide": {"dir": [0,0,1], "length": 9}, "rotations": "none"})";

TEST_CASE("a screwless part with a port and no mount is a panel part, seated by the wall its port passes",
          "[maker]") {
  if (!needLp()) return;
  Device d = box(kSlideSwitch);
  CHECK(d.components[0].holding == Holding::Auto);
  CHECK(d.components[0].effectiveHolding() == Holding::Panel);
  CHECK(box(R"({"id": "block", "boxes": [{"min": [-6,-4,0], "max": [6,4,12]}], "mount": false,
               "rotations": "none"})")
            .components[0]
            .effectiveHolding() == Holding::Wedge);
  // Origin z = 35.5: the body's top at 47.5, the actuator up to 55.5, past the lid's inner surface (48).
  Design through = at(d, {Vec3(50, 40, 35.5)});
  REQUIRE(checkDesign(d, through).valid());
  expectSharedValid(d, through, "slide-switch-seated");
  ImmobilizationReport r = analyzeImmobilization(d, through);
  REQUIRE(r.available);
  REQUIRE(mobility(r, 0));
  CHECK_FALSE(mobility(r, 0)->movable);
  CHECK(mobility(r, 0)->heldBy.find("panel nut") != std::string::npos);

  // 10 mm lower the actuator stops 2 mm short of the lid: loose, and the local move seats it.
  DesignState s = stateFromDesign(d, through);
  s.components[0].position.z() = 26;
  Design low = realizeDesign(d, s);
  MakerReadyReport rep = checkMakerReady(d, low);
  REQUIRE(rep.specValid());
  CHECK_FALSE(rep.makerReady());
  REQUIRE(rep.loose.size() == 1);
  PlacedComponent pc;
  placeComponent(d, 0, s.components[0].position, 0, {s.components[0].position}, ComponentMount(), pc);
  PanelSeat seat = panelSeat(d, pc);
  CHECK_FALSE(seat.seated);
  CHECK(seat.dir.isApprox(Vec3(0, 0, 1)));
  CHECK(seat.shift == Approx(48 + 1 - (26 + 20)));
  Rng rng(1);
  auto cands = makerFixCandidates(d, s, low, rep, rng);
  REQUIRE_FALSE(cands.empty());
  CHECK(cands.front().what.find("seat switch") == 0);
  CHECK(checkMakerReady(d, realizeDesign(d, cands.front().state)).makerReady());
}

TEST_CASE("strict: a rattling hand-made design fails, the wedged one passes", "[maker]") {
  if (!needLp()) return;
  // A wedge-held block (no mount) 10 mm below the lid: it rattles up and down.
  Device d = box(R"({"id": "block", "boxes": [{"min": [0,0,0], "max": [96,76,36]}], "mount": false,
                     "rotations": "none"})");
  Design loose = at(d, {Vec3(2, 2, 2)});
  MakerReadyReport a = checkMakerReady(d, loose);
  REQUIRE(a.specValid());
  CHECK_FALSE(a.makerReady());
  REQUIRE(a.loose.size() == 1);
  CHECK(a.failed() == std::vector<MakerRequirement>{MakerRequirement::Immobilized});
  CHECK(a.warnings(d).front().find("immobilization: block can rattle") == 0);

  // A push along its free motion closes the gap above and opens one below: no local move can
  // wedge a lone block, and every candidate still rattles (the search then reports it).
  DesignState s = stateFromDesign(d, loose);
  Rng rng(3);
  for (const auto& c : makerFixCandidates(d, s, loose, a, rng)) {
    MakerReadyReport r = checkMakerReady(d, realizeDesign(d, c.state));
    CHECK_FALSE(r.makerReady());
  }

  // The same fix by hand: a block that fills the height.
  Device tall = box(R"({"id": "block", "boxes": [{"min": [0,0,0], "max": [96,76,46]}], "mount": false,
                        "rotations": "none"})");
  Design wedged = at(tall, {Vec3(2, 2, 2)});
  MakerReadyReport b = checkMakerReady(tall, wedged);
  CHECK(b.specValid());
  CHECK(b.makerReady());
  CHECK(b.failed().empty());
}

TEST_CASE("strict: a design that breaks the spec fails the spec first and skips the analyses", "[maker]") {
  Device d =
      box(R"({"id": "a", "boxes": [{"min": [0,0,0], "max": [30,30,30]}], "mount": false, "rotations": "none"},
                    {"id": "b", "boxes": [{"min": [0,0,0], "max": [30,30,30]}], "mount": false, "rotations": "none"})");
  Design g = at(d, {Vec3(10, 10, 2), Vec3(20, 20, 2)});
  MakerReadyReport r = checkMakerReady(d, g);
  CHECK_FALSE(r.specValid());
  CHECK_FALSE(r.analysesRun);
  CHECK(r.failed().front() == MakerRequirement::SpecValid);
}
