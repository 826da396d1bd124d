// The Measure tool (issue 16, item 14): two picks on the scene and their distance in mm.
#include "tests/ui/ui_fixtures.h"

#include "ui/scene/measure.h"
#include "ui/scene/workspace_input.h"
#include "ui/state/editing.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

using namespace mw;
using namespace mw::ui;

namespace {

PointerState clickAt(glm::vec2 px, bool down, bool pressed, bool released) {
  PointerState p;
  p.pos = px;
  p.down[0] = down;
  p.pressed[0] = pressed;
  p.released[0] = released;
  return p;
}

void click(AppState& s, WorkspaceInput& in, glm::vec2 px, const Rect& ws) {
  handlePointer(s, in, clickAt(px, true, true, false), ws);
  handlePointer(s, in, clickAt(px, false, false, true), ws);
}

} // namespace

TEST_CASE("measuring between the tops of two boxes: the distance in mm, and the faces' gap") {
  // Two unit-free boxes 40 mm apart along x, their tops at z = 10.
  AppState s;
  s.camera.setViewport(1000, 800);
  SceneItem a = SceneItem::box({-30, -5, 0}, {-20, 5, 10}, glm::vec4(1));
  a.role = ItemRole::Component;
  a.owner = 0;
  SceneItem b = SceneItem::box({20, -5, 0}, {30, 5, 10}, glm::vec4(1));
  b.role = ItemRole::Component;
  b.owner = 1;
  s.scene.items = {a, b};
  s.camera.fitToBounds({-30, -5, 0}, {30, 5, 10});
  s.camera.setAngles(glm::radians(-90.0f), glm::radians(89.0f)); // from the top
  s.tool = Tool::Measure;
  const Rect ws{0, 0, 1000, 800};
  WorkspaceInput in;
  const glm::vec3 pa = s.camera.project({-25, 0, 10}), pb = s.camera.project({25, 0, 10});
  click(s, in, glm::vec2(pa), ws);
  REQUIRE(s.measure.points.size() == 1);
  CHECK(s.status.find("second point") != std::string::npos);
  CHECK(s.selection.empty()); // measuring does not select
  click(s, in, glm::vec2(pb), ws);
  REQUIRE(s.measure.complete());
  CHECK(s.measure.distance() == Approx(50.0f).margin(0.2f));
  CHECK(s.measure.delta().x == Approx(50.0f).margin(0.2f));
  // Both points on top faces (normals +z): parallel, 0 mm apart along z.
  CHECK(s.measure.facesParallel());
  CHECK(s.measure.faceGap() == Approx(0.0f).margin(0.05f));
  CHECK(s.status.find("Distance: 50.0 mm") == 0);

  // The facing sides of the boxes: parallel faces 40 mm apart, whatever points on them.
  Measurement m;
  PickHit h1;
  h1.item = 0;
  h1.normal = glm::vec3(1, 0, 0); // the +x face of box a
  h1.point = glm::vec3(-20, 0, 5);
  PickHit h2 = h1;
  h2.normal = glm::vec3(-1, 0, 0);
  h2.point = glm::vec3(20, 3, 7);
  addMeasurePoint(m, h1);
  addMeasurePoint(m, h2);
  CHECK(m.facesParallel());
  CHECK(m.faceGap() == Approx(40.0f));
  CHECK(m.distance() > 40.0f);
  CHECK(m.text().find("faces 40.0 mm apart") != std::string::npos);
  // A third pick starts over; a miss does nothing.
  addMeasurePoint(m, h1);
  CHECK(m.points.size() == 1);
  CHECK_FALSE(addMeasurePoint(m, PickHit{}));
}

TEST_CASE("picks report the face normal") {
  Scene sc;
  SceneItem box = SceneItem::box({0, 0, 0}, {10, 10, 10}, glm::vec4(1));
  sc.items.push_back(box);
  render::Ray r;
  r.origin = {5, 5, 50};
  r.dir = {0, 0, -1};
  PickHit h = pick(sc, r);
  REQUIRE(h);
  CHECK(h.normal.z == Approx(1.0f));
  r.origin = {-50, 5, 5};
  r.dir = {1, 0, 0};
  h = pick(sc, r);
  REQUIRE(h);
  CHECK(h.normal.x == Approx(-1.0f));
  CHECK(h.point.x == Approx(0.0f));
}
