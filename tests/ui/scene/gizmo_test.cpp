// The move gizmo: arrows picked where they are drawn, drags along their axis.
#include "tests/ui/ui_fixtures.h"

#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "tests/core/model_fixtures.h"
#include "ui/jobs/background.h"
#include "ui/jobs/design_analyses.h"
#include "ui/scene/animation.h"
#include "ui/scene/gizmo.h"
#include "ui/scene/workspace_input.h"
#include "ui/state/autosave.h"
#include "ui/state/editing.h"
#include "ui/state/undo_history.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <thread>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

TEST_CASE("gizmo arrows are picked where they are drawn and drag along their axis") {
  auto s = test::openExample();
  selectComponent(*s, 2);
  REQUIRE(s->gizmo.visible);
  const Gizmo& g = s->gizmo;
  const render::Camera& cam = s->camera;
  for (int axis = 0; axis < 3; ++axis) {
    const glm::vec3 mid = g.origin + 0.7f * g.length * axisVector(axis);
    const glm::vec2 px(cam.project(mid));
    const int hit = pickGizmo(g, cam, px);
    CHECK(hit == axis);
  }
  CHECK(pickGizmo(g, cam, glm::vec2(-100.0f, -100.0f)) == -1);

  float t = 0;
  const render::Ray ray =
      cam.screenRay(glm::vec2(cam.project(g.tip(0))).x, glm::vec2(cam.project(g.tip(0))).y);
  REQUIRE(axisParameter(ray, g.origin, axisVector(0), t));
  CHECK(t == Approx(g.length).margin(0.05f * g.length));

  // A drag through the pointer handler: press on the x arrow, move right, release.
  const size_t undos = s->history.undoCount();
  const Vec3 before = s->document->state.components[2].position;
  const Rect ws{0, 0, 1000, 800};
  WorkspaceInput in;
  PointerState p;
  const glm::vec2 start(cam.project(g.origin + 0.7f * g.length * axisVector(0)));
  const glm::vec2 end(cam.project(g.origin + 0.7f * g.length * axisVector(0) + glm::vec3(15, 0, 0)));
  p.pos = start;
  p.pressed[0] = p.down[0] = true;
  handlePointer(*s, in, p, ws);
  REQUIRE(in.gesture == Gesture::Handle);
  p.pressed[0] = false;
  p.delta = end - start;
  p.pos = end;
  handlePointer(*s, in, p, ws);
  p.delta = glm::vec2(0);
  p.down[0] = false;
  p.released[0] = true;
  handlePointer(*s, in, p, ws);
  CHECK(in.gesture == Gesture::None);
  const Vec3 after = s->document->state.components[2].position;
  CHECK(after.x() - before.x() == Approx(15.0).margin(1.0));
  CHECK(after.y() == Approx(before.y()));
  CHECK(after.z() == Approx(before.z()));
  CHECK(s->history.undoCount() == undos + 1); // one entry for the whole drag
  CHECK_FALSE(s->checkPending);
}

TEST_CASE("a keep-out clicked in the workspace gets the gizmo; a face handle dragged resizes it, one undo") {
  auto s = test::openState(test::assetPath("devices/access-port.device.json"));
  REQUIRE(addKeepout(*s, Vec3(31, 42, 0))); // a notch through the +y wall
  frameScene(*s);
  const Aabb k0 = keepoutBounds(s->document->device->enclosure.keepouts()[0]);
  const render::Camera& cam = s->camera;
  const Rect ws{0, 0, 1000, 800};
  WorkspaceInput in;
  PointerState p;
  auto press = [&](glm::vec2 at) {
    p = PointerState{};
    p.pos = at;
    p.pressed[0] = p.down[0] = true;
    handlePointer(*s, in, p, ws);
    p.pressed[0] = false;
  };
  auto moveTo = [&](glm::vec2 at) {
    p.delta = at - p.pos;
    p.pos = at;
    handlePointer(*s, in, p, ws);
  };
  auto release = [&] {
    p.delta = glm::vec2(0);
    p.down[0] = false;
    p.released[0] = true;
    handlePointer(*s, in, p, ws);
    p.released[0] = false;
  };
  // A click on the middle of its top (above the hull's top: no part in front of it) selects it.
  const glm::vec3 top(float(0.5 * (k0.lo.x() + k0.hi.x())), float(0.5 * (k0.lo.y() + k0.hi.y())),
                      float(k0.hi.z()));
  press(glm::vec2(cam.project(top)));
  release();
  REQUIRE(s->selection.keepout == 0);
  REQUIRE(s->gizmo.visible);
  REQUIRE(s->gizmo.keepout == 0);
  // Each face handle is picked where it is drawn (the nearer one when two overlap on screen).
  for (int f = 0; f < 6; ++f) {
    const int hit = pickFaceHandle(s->gizmo, cam, glm::vec2(cam.project(s->gizmo.faceCentre(f))));
    CHECK(hit >= 0);
    if (hit >= 0) CHECK(hit / 2 == f / 2);
  }
  CHECK(pickFaceHandle(s->gizmo, cam, glm::vec2(-100.0f, -100.0f)) == -1);

  // The -x face handle dragged 12 mm towards -x: only lo.x moves.
  const size_t undos = s->history.undoCount();
  const glm::vec3 face = s->gizmo.faceCentre(0);
  REQUIRE(pickFaceHandle(s->gizmo, cam, glm::vec2(cam.project(face))) == 0);
  press(glm::vec2(cam.project(face)));
  REQUIRE(in.gesture == Gesture::KeepoutHandle);
  CHECK(s->gizmo.hot == 3);
  moveTo(glm::vec2(cam.project(face - glm::vec3(6, 0, 0))));
  moveTo(glm::vec2(cam.project(face - glm::vec3(12, 0, 0))));
  release();
  CHECK(in.gesture == Gesture::None);
  const Aabb k1 = keepoutBounds(s->document->device->enclosure.keepouts()[0]);
  CHECK(k1.lo.x() == Approx(k0.lo.x() - 12.0).margin(0.6));
  CHECK(k1.hi.x() == Approx(k0.hi.x()));
  CHECK(k1.lo.y() == Approx(k0.lo.y()));
  CHECK(k1.hi.z() == Approx(k0.hi.z()));
  CHECK(s->history.undoCount() == undos + 1);
  CHECK_FALSE(s->checkPending);

  // The z arrow: the whole box moves up 4 mm.
  const glm::vec3 o = s->gizmo.origin;
  glm::vec3 mid = o; // a point of the arrow clear of the face handles
  for (float f = 0.5f; f < 1.0f && mid == o; f += 0.05f) {
    const glm::vec3 q = o + f * s->gizmo.length * axisVector(2);
    if (pickFaceHandle(s->gizmo, cam, glm::vec2(cam.project(q))) == -1) mid = q;
  }
  REQUIRE(mid != o);
  REQUIRE(pickGizmo(s->gizmo, cam, glm::vec2(cam.project(mid))) == 2);
  press(glm::vec2(cam.project(mid)));
  REQUIRE(in.gesture == Gesture::KeepoutHandle);
  moveTo(glm::vec2(cam.project(mid + glm::vec3(0, 0, 4))));
  release();
  const Aabb k2 = keepoutBounds(s->document->device->enclosure.keepouts()[0]);
  CHECK(k2.lo.z() == Approx(k1.lo.z() + 4.0).margin(0.6));
  CHECK(k2.hi.z() - k2.lo.z() == Approx(k1.hi.z() - k1.lo.z()));
  CHECK(s->history.undoCount() == undos + 2);

  // A click on empty space clears the selection and the gizmo.
  press(glm::vec2(2.0f, 2.0f));
  release();
  CHECK(s->selection.keepout == -1);
  CHECK_FALSE(s->gizmo.visible);
}
