// The part editor's workspace: the part alone, its screws, each access corridor and slide, the
// selected and the broken item lit, and picks that map back to boxes and screws.
#include "tests/ui/ui_fixtures.h"

#include "ui/scene/part_scene.h"

using namespace mw;
using namespace mw::ui;

TEST_CASE("part scene: boxes, screws, access corridors and the slide; picks map back") {
  PartDraft d = newPartDraft("p"); // board -25..25 x -15..15 x 0..1.6
  ComponentBox port;
  port.role = BoxRole::Port;
  port.box = Aabb(Vec3(20, -4, 1.6), Vec3(28, 4, 4.6));
  addBox(d, port);
  AccessDraft a;
  a.dir = Vec3(1, 0, 0);
  a.clearance = 1.0;
  a.reach = 3.0;
  setBoxAccess(d, 1, a);
  d.part.fasteners.push_back(presetFastener(d, 2, 0));
  d.part.slide = Slide{Vec3(0, 0, -1), 6.0};

  PartSceneOptions o;
  o.selection = PartSelection{PartItem::Fastener, 0};
  o.problem = ProblemSite{1, 1};
  Scene scene;
  buildPartScene(d, o, scene);
  REQUIRE(scene.items.size() == 4); // two boxes, one screw, one corridor
  CHECK(scene.items[0].role == ItemRole::Component);
  CHECK(scene.items[1].role == ItemRole::Port);
  CHECK(scene.items[1].highlight == Highlight::Infeasible);
  CHECK(scene.items[2].role == ItemRole::Fastener);
  CHECK(scene.items[2].highlight == Highlight::Selected);
  const SceneItem& corridor = scene.items[3];
  CHECK_FALSE(corridor.pickable);
  CHECK(corridor.transparent);
  // Grown by the clearance across +x, from the port's +x face out to its reach.
  CHECK(corridor.a.x == Approx(28));
  CHECK(corridor.b.x == Approx(31));
  CHECK(corridor.a.y == Approx(-5));
  CHECK(corridor.b.z == Approx(5.6));
  CHECK(scene.paths.size() == 2); // the access arrow and the slide
  CHECK_FALSE(scene.hasEnclosure());

  CHECK(partItemOf(scene, 1) == PartSelection{PartItem::Box, 1});
  CHECK(partItemOf(scene, 2) == PartSelection{PartItem::Fastener, 0});
  CHECK(partItemOf(scene, 3).kind == PartItem::None);
  CHECK(partItemOf(scene, 99).kind == PartItem::None);
  // A ray straight down through the board's middle hits box 0.
  const PickHit hit = pick(scene, render::Ray{glm::vec3(0, 0, 50), glm::vec3(0, 0, -1)});
  REQUIRE(hit);
  CHECK(partItemOf(scene, hit.item) == PartSelection{PartItem::Box, 0});

  // A screw the loader refuses (no radius, no length) is still drawn where it is.
  d.part.fasteners[0].radius = 0;
  d.part.fasteners[0].length = -2;
  buildPartScene(d, o, scene);
  CHECK(scene.items[2].shape == ItemShape::Capsule);
  CHECK(scene.items[2].radius > 0);

  // The default reach: the spec's wall thickness + 2 for 2 mm walls.
  a.reach.reset();
  const Aabb c = accessCorridor(port.box, a, o.defaultReach);
  CHECK(c.hi.x() == Approx(28 + 4.0));
  a.dir = Vec3(0, 0, -1);
  const Aabb down = accessCorridor(port.box, a, 4.0);
  CHECK(down.hi.z() == Approx(1.6));
  CHECK(down.lo.z() == Approx(-2.4));
}
