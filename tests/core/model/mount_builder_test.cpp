#include "core/model/mount_builder.h"

#include "../model_fixtures.h"
#include "core/geometry/signed_distance.h"

using namespace mw;
using namespace mw::test;

TEST_CASE("a board gets one coaxial pillar per screw, from its underside into the floor", "[mount]") {
  Device d = deviceFromJson(kSmallBox);
  ComponentMount m = buildMount(d, 0, Vec3(30, 30, 12), 0);
  REQUIRE(m.ok());
  REQUIRE(m.pieces.size() == 2);
  for (size_t k = 0; k < 2; ++k) {
    const MountPiece& p = m.pieces[k];
    REQUIRE(p.fastener == int(k));
    REQUIRE(p.direction == 0);
    REQUIRE(p.solid.isAabb);
    REQUIRE(p.solid.bounds.hi.z() == Approx(12.0)); // touches the board's underside
    REQUIRE(p.solid.bounds.lo.z() == Approx(1.0));  // 1 mm into the 2 mm floor
    REQUIRE(p.solid.bounds.size().x() == Approx(2 * (1.5 + 0.8)));
    Vec3 tip = Vec3(30, 30, 12) + d.components[0].fasteners[k].tip();
    REQUIRE(signedDistance(tip, Shape::makeBox(p.solid.bounds)) < 0);
  }
}

TEST_CASE("mount direction choices and fallbacks", "[mount]") {
  Device d = deviceFromJson(kSmallBox);
  // Asked for +e1 (= +x for a downward screw): an arm to the x = 100 wall.
  ComponentMount side = buildMount(d, 0, Vec3(30, 30, 12), 0, {1, kMountAuto});
  REQUIRE(side.ok());
  REQUIRE(side.pieces[0].direction == 1);
  REQUIRE(side.pieces[0].solid.bounds.hi.x() == Approx(99.0));
  REQUIRE(side.pieces[0].solid.bounds.hi.z() == Approx(12.0));
  REQUIRE(side.pieces[1].direction == 0);
  // Screws pointing up at the lid: the coaxial boss is impossible, an arm is used instead.
  d.components[0].fasteners[0].dir = Vec3(0, 0, 1);
  d.components[0].fasteners[0].head = Vec3(-17, -12, 0);
  ComponentMount up = buildMount(d, 0, Vec3(30, 30, 12), 0);
  REQUIRE(up.ok());
  REQUIRE(up.pieces[0].direction != 0);
  // A screw too short to leave its part cannot be mounted.
  d.components[0].fasteners[1].length = 5;
  ComponentMount bad = buildMount(d, 0, Vec3(30, 30, 12), 0);
  REQUIRE(!bad.ok());
  REQUIRE_THAT(bad.problem, Catch::Contains("screw 2"));
}

TEST_CASE("a part without screws gets a cradle; a part without mount gets nothing", "[mount]") {
  Device d = deviceFromJson(kSmallBox);
  REQUIRE(buildMount(d, 1, Vec3(70, 40, 13), 0).pieces.empty());
  d.components[1].mount = true;
  ComponentMount c = buildMount(d, 1, Vec3(70, 40, 13), 0);
  REQUIRE(c.ok());
  REQUIRE(c.pieces.size() == 1);
  REQUIRE(c.pieces[0].fastener == -1);
  REQUIRE(c.pieces[0].solid.bounds.hi.z() == Approx(13.0)); // under the part, down to the floor
  REQUIRE(c.pieces[0].solid.bounds.lo.z() == Approx(1.0));
}

TEST_CASE("benchmark parts get sound mounts at their locked poses", "[mount]") {
  for (const char* name : {"crusher.json", "chirpy.json", "clumsy.json"}) {
    Device d = assetDevice(name);
    for (size_t c = 0; c < d.components.size(); ++c) {
      const Component& comp = d.components[c];
      if (!comp.lock.fullyLocked() || !comp.mount) continue;
      INFO(name << " " << comp.id);
      ComponentMount m =
          buildMount(d, int(c), Vec3(*comp.lock.x, *comp.lock.y, *comp.lock.z), *comp.lock.rotation);
      REQUIRE(m.ok());
      REQUIRE(m.pieces.size() == comp.fasteners.size());
      for (const auto& p : m.pieces)
        REQUIRE(d.enclosure.hullPolytope().planeExcess(p.solid.bounds.center()) < 0);
    }
  }
}

TEST_CASE("a saved design keeps its mount directions when it is read back", "[mount]") {
  Device d = deviceFromJson(kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(30, 30, 12);
  st.components[0].rotation = 0;
  st.components[0].mountChoice = {1, kMountAuto}; // screw 1 on an arm to the x wall, not the floor
  const Design saved = realizeDesign(d, st);
  REQUIRE(saved.mounts[0].pieces.size() == 2);
  REQUIRE(saved.mounts[0].pieces[0].direction == 1);

  // Written and read: the file holds the pieces, not the choices.
  auto back = parseDesign(designToJson(saved, d), d);
  REQUIRE(back.isOk());
  const DesignState again = stateFromDesign(d, back.value());
  CHECK(again.components[0].mountChoice == std::vector<uint8_t>{1, kMountAuto});
  const Design rebuilt = realizeDesign(d, again);
  REQUIRE(rebuilt.mounts[0].pieces.size() == 2);
  for (size_t k = 0; k < 2; ++k) {
    CHECK(rebuilt.mounts[0].pieces[k].direction == saved.mounts[0].pieces[k].direction);
    CHECK((rebuilt.mounts[0].pieces[k].solid.bounds.lo - saved.mounts[0].pieces[k].solid.bounds.lo).norm() <
          1e-9);
    CHECK((rebuilt.mounts[0].pieces[k].solid.bounds.hi - saved.mounts[0].pieces[k].solid.bounds.hi).norm() <
          1e-9);
  }
  // All automatic: nothing to recover.
  CHECK(recoverMountChoices(d, 0, Vec3(30, 30, 12), 0, buildMount(d, 0, Vec3(30, 30, 12), 0)).empty());
}

TEST_CASE("a pillar may attach to a keep-out wall K+ and never enters the keep-out K", "[mount][keepout]") {
  // The small box with a step: the keep-out K fills x >= 50, z <= 20, so its wall K+ is a shelf
  // at z = 22 over the right half.
  std::string dev = kSmallBox;
  const std::string lids = "\"lids\": [[0,0,1]]";
  dev.replace(dev.find(lids), lids.size(),
              lids + ", \"keepouts\": [{\"hull\": [[50,-10,-10],[110,-10,-10],[50,90,-10],[110,90,-10],"
                     "[50,-10,20],[110,-10,20],[50,90,20],[110,90,20]]}]");
  Device d = deviceFromJson(dev);
  REQUIRE(d.enclosure.walls().back().keepout == 0);
  // The board above the shelf: both coaxial pillars stand on K+ (its top at z = 22), 1 mm into it.
  ComponentMount m = buildMount(d, 0, Vec3(75, 40, 30), 0);
  REQUIRE(m.ok());
  REQUIRE(m.pieces.size() == 2);
  for (const auto& p : m.pieces) {
    CHECK(p.direction == 0);
    CHECK(p.wallKeepout == 0);
    CHECK(p.wallFace == -1);
    CHECK(p.solid.bounds.lo.z() == Approx(21.0));
    CHECK(p.solid.bounds.lo.z() > 20.0); // out of K
  }
  // Over the left half the hull's walls carry them (the floor, or the x = 0 wall beside a screw).
  ComponentMount left = buildMount(d, 0, Vec3(25, 40, 30), 0);
  REQUIRE(left.ok());
  for (const auto& p : left.pieces) {
    CHECK(p.wallKeepout == -1);
    CHECK(p.wallFace >= 0);
  }
  // A sideways arm toward the step ends 1 mm inside K+'s side face (x = 48), not in K (x >= 50).
  ComponentMount arm = buildMount(d, 0, Vec3(25, 40, 14), 0, {1, 1});
  REQUIRE(arm.ok());
  for (const auto& p : arm.pieces) {
    CHECK(p.direction == 1);
    CHECK(p.wallKeepout == 0);
    CHECK(p.solid.bounds.hi.x() == Approx(49.0));
  }
}
