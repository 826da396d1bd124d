// Edits on the document: moves that collide (red, with reasons, undoable), rotation snapping
// and locks.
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

TEST_CASE("a move into another part turns both red, with reasons; undo clears it") {
  auto s = test::openExample();
  const Device& dev = *s->document->device;
  const int a = dev.indexOf("part07"), b = dev.indexOf("part05");
  REQUIRE(a >= 0);
  REQUIRE(b >= 0);
  const Vec3 before = s->document->state.components[size_t(a)].position;
  setPosition(*s, a, s->document->state.components[size_t(b)].position);
  CHECK(s->document->dirty);
  CHECK_FALSE(s->analysis.valid);
  CHECK(std::find(s->infeasibleComponents.begin(), s->infeasibleComponents.end(), a) !=
        s->infeasibleComponents.end());
  CHECK(std::find(s->infeasibleComponents.begin(), s->infeasibleComponents.end(), b) !=
        s->infeasibleComponents.end());
  CHECK(test::highlightOf(*s, a) == Highlight::Infeasible);
  CHECK(test::highlightOf(*s, b) == Highlight::Infeasible);
  const auto issues = s->analysis.issuesOf(a);
  REQUIRE_FALSE(issues.empty());
  CHECK_FALSE(issues.front()->reason.empty());
  CHECK(s->history.undoLabel() == "Move part07");

  apply(*s, defaultServices(), Action::Undo);
  CHECK(s->analysis.valid);
  CHECK(s->document->state.components[size_t(a)].position.isApprox(before));
  CHECK(test::highlightOf(*s, a) == Highlight::None);
  apply(*s, defaultServices(), Action::Redo);
  CHECK_FALSE(s->analysis.valid);
}

TEST_CASE("rotation snaps to the allowed set; locks hold") {
  auto s = test::openExample();
  const int c = 0; // part00 is "z4"
  REQUIRE(s->document->device->components[0].rotations == RotationSet::Z4);
  const int r0 = s->document->state.components[0].rotation;
  CHECK_FALSE(rotateAbout(*s, c, 0)); // about x: not in z4
  CHECK(s->document->state.components[0].rotation == r0);
  CHECK(rotateAbout(*s, c, 2)); // about z: allowed
  CHECK(s->document->state.components[0].rotation != r0);
  CHECK(isAllowed(RotationSet::Z4, s->document->state.components[0].rotation));

  const double x = s->document->state.components[0].position.x();
  setLock(*s, c, 0, true);
  REQUIRE(s->document->device->components[0].lock.x);
  Vec3 p = s->document->state.components[0].position;
  p.x() += 20;
  p.y() += 3;
  setPosition(*s, c, p);
  CHECK(s->document->state.components[0].position.x() == Approx(x));
  CHECK(s->document->state.components[0].position.y() == Approx(p.y()));
  setLock(*s, c, 3, true);
  CHECK_FALSE(rotateAbout(*s, c, 2));
  // Undo the lock: the device goes back too.
  apply(*s, defaultServices(), Action::Undo);
  CHECK_FALSE(s->document->device->components[0].lock.rotation);
}
