// The assembly animation: the timeline and its poses.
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

TEST_CASE("the assembly timeline and its poses") {
  auto s = test::openExample();
  const Device& dev = *s->document->device;
  const Design& d = s->analysis.design;
  const AssemblyTimeline tl = buildTimeline(dev, d);
  size_t screwSteps = 0;
  for (const auto& c : dev.components) screwSteps += c.fasteners.empty() ? 0 : 1;
  CHECK(tl.steps.size() == dev.components.size() + screwSteps + 1);
  CHECK(tl.steps.front().text.find("Insert part07 from the top lid") == 0);
  CHECK(tl.steps.back().kind == AnimStep::CloseLids);
  CHECK(tl.duration > 0);

  Scene sc = s->scene;
  poseScene(sc, dev, d, tl, 0.0, 0.0f);
  for (const auto& it : sc.items)
    if (it.role == ItemRole::Component && it.owner != d.placements.front().component) CHECK_FALSE(it.visible);
  poseScene(sc, dev, d, tl, tl.duration, 0.0f);
  for (const auto& it : sc.items) {
    CHECK(it.visible);
    CHECK(glm::length(glm::vec3(it.transform[3])) < 1e-3f);
  }
  // Half way: the first part is in, the last not yet.
  poseScene(sc, dev, d, tl, 0.5 * tl.duration, 0.0f);
  int firstVisible = 0, lastVisible = 0;
  for (const auto& it : sc.items) {
    if (it.role != ItemRole::Component) continue;
    if (it.owner == d.placements.front().component) firstVisible += it.visible;
    if (it.owner == d.placements.back().component) lastVisible += it.visible;
  }
  CHECK(firstVisible > 0);
  CHECK(lastVisible == 0);

  const std::vector<Vec3> path = {Vec3(0, 0, 10), Vec3(0, 0, 0), Vec3(10, 0, 0)};
  CHECK(alongPath(path, 0.25).isApprox(Vec3(0, 0, 5)));
  CHECK(alongPath(path, 0.75).isApprox(Vec3(5, 0, 0)));

  AnimationState an;
  an.playing = true;
  an.speed = 2.0f;
  an.advance(tl, 1.0);
  CHECK(an.time == Approx(2.0));
  an.advance(tl, 1e6);
  CHECK(an.time == Approx(tl.duration));
  CHECK_FALSE(an.playing);
}
