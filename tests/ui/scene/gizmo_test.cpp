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
