// The analyses after each check (rattle, tool access) and the insertion-direction map of the
// selected part, each computed off the UI thread and polled like the frame loop polls them.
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

TEST_CASE("after the check, loose parts turn yellow with a reason; tool access issues are listed") {
  auto s = test::openState(test::uiDataPath("rattle.device.json"));
  REQUIRE(s->analysis.valid); // valid for the checker, yet a part is loose
  test::pump(*s);
  const int lipo = s->document->device->indexOf("lipo_1000mah");
  REQUIRE(lipo >= 0);
  REQUIRE(s->extras.data.ran);
  REQUIRE(s->extras.data.immobilizationAvailable); // Clp is required by the build
  const auto loose = loosePartsShown(*s);
  CHECK(std::find(loose.begin(), loose.end(), lipo) != loose.end());
  CHECK(test::highlightOf(*s, lipo) == Highlight::Loose);
  const int uno = s->document->device->indexOf("arduino_uno");
  CHECK(std::find(loose.begin(), loose.end(), uno) == loose.end()); // screwed down
  CHECK_FALSE(s->extras.data.toolIssues.empty());
  REQUIRE(s->extras.data.looseOf(lipo));
  CHECK(looseText(*s->extras.data.looseOf(lipo)).find("can") == 0);

  // Selection wins over yellow; an edit re-runs the analysis for the new revision.
  selectComponent(*s, lipo);
  CHECK(test::highlightOf(*s, lipo) == Highlight::Selected);
  const uint64_t rev = s->extras.revision;
  setPosition(*s, uno, s->document->state.components[size_t(uno)].position + Vec3(0.5, 0, 0));
  CHECK(backgroundBusy(*s));
  test::pump(*s);
  CHECK(s->extras.revision != rev);
  CHECK(s->extras.revision == s->revision);

  // The example has every part screwed to its mount: nothing rattles.
  auto e = test::openState(test::assetPath("devices/example-n8.device.json"));
  test::pump(*e);
  CHECK(loosePartsShown(*e).empty());
}

TEST_CASE("the insertion map of the selected part: computed off-thread, follows the selection") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  CHECK_FALSE(isEnabled(*s, defaultServices(), Action::InsertionMap)); // nothing selected
  const int c = s->document->device->indexOf("part05");
  selectComponent(*s, c);
  apply(*s, defaultServices(), Action::InsertionMap);
  REQUIRE(s->insertion.open);
  CHECK(isChecked(*s, Action::InsertionMap));
  test::pump(*s);
  const InsertionMapResult& r = s->insertion.result;
  REQUIRE(r.ok);
  CHECK(s->insertion.component == c);
  CHECK(r.map.rows == 90);
  CHECK(r.map.cols == 180);
  CHECK(r.map.freeCount() > 0);
  CHECK(r.map.freeCount() < int(r.map.cells.size()));
  CHECK(r.currentStatus == DirectionStatus::Free); // the valid design's own approach
  bool partBlocked = false;
  for (const auto& cell : r.map.cells) partBlocked |= cell.status == DirectionStatus::Part;
  CHECK(partBlocked); // part07 goes in before it
  CHECK(s->insertion.sphere.triangleCount() == size_t(2 * r.map.rows * r.map.cols));
  glm::vec3 centre;
  float radius = 0;
  CHECK(insertionSphereFrame(*s, centre, radius));
  CHECK(radius > 12.0f);
  CHECK(cellText(r.map, r.map.bestCell(*s->document->device), *s->document->device).find("free") !=
        std::string::npos);

  // Going in along the most open direction keeps the design valid, and the map follows the edit.
  const DirectionCell& best = r.map.cells[size_t(r.map.bestCell(*s->document->device))];
  setApproach(*s, c, best.alpha, best.beta);
  test::pump(*s);
  CHECK(s->analysis.valid);
  CHECK(s->insertion.revision == s->revision);
  CHECK(s->insertion.result.currentStatus == DirectionStatus::Free);

  // Another part: the map follows the selection.
  const int other = s->document->device->indexOf("part06");
  selectComponent(*s, other);
  test::pump(*s);
  CHECK(s->insertion.component == other);
  apply(*s, defaultServices(), Action::InsertionMap);
  CHECK_FALSE(s->insertion.open);
  CHECK_FALSE(insertionSphereFrame(*s, centre, radius));
}

TEST_CASE("the insertion sphere faces outward and puts a direction where the part comes from") {
  InsertionMap m;
  m.rows = 6;
  m.cols = 12;
  m.cells.resize(72);
  m.cells[0].status = DirectionStatus::Free; // travel direction near straight down
  const render::MeshData md = insertionSphere(m, glm::vec3(0.0f), 1.0f);
  REQUIRE(md.triangleCount() == 2u * 72u);
  CHECK(md.colors.size() == md.positions.size());
  int outward = 0, degenerate = 0;
  for (size_t t = 0; t < md.indices.size(); t += 3) {
    const glm::vec3 a = md.positions[md.indices[t]], b = md.positions[md.indices[t + 1]],
                    c = md.positions[md.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-6f) {
      ++degenerate;
      continue;
    }
    outward += glm::dot(n, a + b + c) > 0;
  }
  CHECK(outward + degenerate == int(md.triangleCount()));
  // Cell 0 travels down: it sits at the top of the sphere.
  CHECK(md.positions[0].z > 0.9f);
  CHECK(cellOf(m, -kPi / 2 + 0.01, 0.0) / m.cols == 0);
  CHECK(cellOf(m, kPi / 2 - 0.01, 0.0) / m.cols == m.rows - 1);
}

TEST_CASE("a result computed for an older revision is dropped, not shown as current") {
  auto s = test::openState(test::uiDataPath("rattle.device.json"));
  pollBackground(*s); // requests the analysis of this revision
  REQUIRE(s->extras.task.active());
  const uint64_t asked = s->revision;
  const uint64_t shownBefore = s->extras.revision;
  const int uno = s->document->device->indexOf("arduino_uno");
  setPosition(*s, uno, s->document->state.components[size_t(uno)].position + Vec3(0.5, 0, 0));
  REQUIRE(s->revision != asked);
  while (!s->extras.task.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  pollBackground(*s);                       // takes the finished, stale result
  CHECK(s->extras.revision == shownBefore); // dropped: still what was shown before
  CHECK(s->extras.revision != asked);
  test::pump(*s); // the current revision is analysed again
  CHECK(s->extras.revision == s->revision);
  CHECK(s->extras.data.ran);
}

TEST_CASE("closing the insertion map cancels its worker without waiting; the analyses stop on cancel") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  const int c = s->document->device->indexOf("part05");
  selectComponent(*s, c);
  apply(*s, defaultServices(), Action::InsertionMap);
  REQUIRE(s->insertion.task.active());
  apply(*s, defaultServices(), Action::InsertionMap); // close
  CHECK_FALSE(s->insertion.open);
  CHECK_FALSE(s->insertion.task.active()); // retired: collected by a later start or reset

  // The analyses themselves honour the token (what the retired worker sees).
  const Device& dev = *s->document->device;
  const Design& design = s->analysis.design;
  CancelToken cancelled;
  cancelled.cancel();
  const InsertionMapResult m = computeInsertionMap(dev, design, c, 2.0, &cancelled);
  CHECK_FALSE(m.ok);
  CHECK(m.map.cancelled);
  CHECK(m.error == "cancelled");
  const DesignExtras x = analyzeExtras(dev, design, &cancelled);
  CHECK(x.cancelled);
  CHECK(x.loose.empty());
  CHECK(x.toolIssues.empty());
  const DesignExtras full = analyzeExtras(dev, design);
  CHECK_FALSE(full.cancelled);
  CHECK(full.ran);
}
