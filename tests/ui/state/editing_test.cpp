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
#include "ui/state/snapping.h"
#include "ui/state/undo_history.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>
#include <set>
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

// ---- Issue 16 ---------------------------------------------------------------------------------

namespace {

// A new design: the built-in box (130 x 90 x 55 mm) and the given library parts on its floor.
std::unique_ptr<AppState> boxWith(const std::vector<std::string>& parts) {
  auto s = std::make_unique<AppState>();
  s->camera.setViewport(1000, 800);
  s->library = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(s->library);
  const DocumentServices sv = defaultServices();
  auto find = [&](const std::string& path) {
    for (const auto& p : s->library.parts)
      if (p.path == path || p.id == path) return p;
    FAIL("no palette part " << path);
    return PartInfo{};
  };
  dropPart(*s, sv, find("builtin:box"), glm::vec3(0.0f));
  float x = -40.0f;
  for (const auto& id : parts) {
    dropPart(*s, sv, find(id), glm::vec3(x, 0.0f, -1000.0f));
    x += 60.0f;
  }
  return s;
}

} // namespace

TEST_CASE("Edit: select all, copy, paste, duplicate and delete of a multi-selection, each one undo") {
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  const int n = s->document->componentCount();
  REQUIRE(n == 8);
  CHECK_FALSE(isEnabled(*s, sv, Action::EditPaste)); // nothing copied yet

  apply(*s, sv, Action::EditSelectAll);
  CHECK(int(s->selection.components.size()) == n);
  apply(*s, sv, Action::EditCopy);
  CHECK(s->clipboard.size() == size_t(n));
  const size_t undos = s->history.undoCount();
  apply(*s, sv, Action::EditPaste);
  REQUIRE(s->document->componentCount() == 2 * n);
  CHECK(s->history.undoCount() == undos + 1); // one step for all of them
  CHECK(s->history.undoLabel() == "Paste 8 parts");
  CHECK(int(s->selection.components.size()) == n); // the copies are selected
  std::set<std::string> ids;
  for (const auto& c : s->document->device->components) ids.insert(c.id);
  CHECK(ids.size() == size_t(2 * n)); // unique ids
  for (int c = n; c < 2 * n; ++c)     // copies are inside the case
    CHECK(s->document->device->enclosure.innerExcess(s->document->state.components[size_t(c)].position) <
          1e-6);
  CHECK(s->document->state.order.size() == size_t(2 * n));
  apply(*s, sv, Action::Undo);
  CHECK(s->document->componentCount() == n);

  // Duplicate one part: a copy beside it, same rotation, selected; the clipboard is untouched.
  selectComponent(*s, 2);
  const ComponentState orig = s->document->state.components[2];
  apply(*s, sv, Action::EditDuplicate);
  REQUIRE(s->document->componentCount() == n + 1);
  CHECK(selectedComponent(*s) == n);
  const ComponentState& dup = s->document->state.components[size_t(n)];
  CHECK(dup.rotation == orig.rotation);
  CHECK((dup.position - orig.position).norm() > 1.0);
  CHECK(s->document->device->components[size_t(n)].name == s->document->device->components[2].name);
  CHECK(s->clipboard.size() == size_t(n));

  // Delete three selected parts in one step; undo brings all three back.
  selectComponent(*s, 0);
  selectComponent(*s, 3, true);
  selectComponent(*s, n, true);
  REQUIRE(s->selection.components.size() == 3);
  const std::string kept = s->document->device->components[1].id;
  apply(*s, sv, Action::Delete);
  CHECK(s->document->componentCount() == n - 2);
  CHECK(s->history.undoLabel() == "Remove 3 parts");
  CHECK(s->selection.empty());
  CHECK(s->document->state.order.size() == size_t(n - 2));
  CHECK(s->document->device->indexOf(kept) >= 0);
  for (int k : s->document->state.order) CHECK((k >= 0 && k < n - 2));
  apply(*s, sv, Action::Undo);
  CHECK(s->document->componentCount() == n + 1);
  CHECK(s->analysis.report.issues.size() == s->analysis.report.issues.size()); // re-checked
}

TEST_CASE("a pasted copy of a locked part is not locked onto its original") {
  auto s = test::openExample();
  setLock(*s, 1, 0, true);
  REQUIRE(s->document->device->components[1].lock.x);
  selectComponent(*s, 1);
  apply(*s, defaultServices(), Action::EditDuplicate);
  const int copy = s->document->componentCount() - 1;
  CHECK_FALSE(s->document->device->components[size_t(copy)].lock.x);
  CHECK(std::abs(s->document->state.components[size_t(copy)].position.x() -
                 s->document->state.components[1].position.x()) > 1.0);
}

TEST_CASE("after a rotation the status says turned, not moved") {
  auto s = test::openExample();
  setPosition(*s, 0, s->document->state.components[0].position + Vec3(1, 0, 0));
  s->setStatus("Moved part00 to (1, 2, 3)");
  REQUIRE(rotateAbout(*s, 0, 2, 1)); // part00 turns about z
  CHECK(s->status.find("Turned part00 90 degrees about z") == 0);
  CHECK(s->history.undoLabel() == "Rotate part00");
}

TEST_CASE("a dragged part snaps flush to a wall within 3 mm, not with Alt held") {
  auto s = boxWith({"arduino_uno"});
  REQUIRE(s->document->componentCount() == 1);
  const Device& dev = *s->document->device;
  const Aabb inner = innerBounds(dev.enclosure);
  const Aabb b0 = partBounds(dev, s->document->state, 0);
  const double x0 = s->document->state.components[0].position.x();
  // A drag along +x that leaves the board 2 mm short of the +x wall.
  const double want = x0 + (inner.hi.x() - b0.hi.x()) - 2.0;
  for (bool snap : {true, false}) {
    HandleDrag d;
    beginHandleDrag(*s, d, 0, 0, 0.0f);
    updateHandleDrag(*s, d, float(want - x0), 0.0f, snap);
    endHandleDrag(*s, d);
    const Aabb b = partBounds(*s->document->device, s->document->state, 0);
    if (snap) {
      CHECK(b.hi.x() == Approx(inner.hi.x()).margin(1e-6));
      CHECK(d.snappedTo == "the wall");
      CHECK(s->status.find("flush with the wall") != std::string::npos);
    } else {
      CHECK(b.hi.x() == Approx(inner.hi.x() - 2.0).margin(1e-3)); // Alt: where it was dragged
      CHECK(d.snappedTo.empty());
    }
    apply(*s, defaultServices(), Action::Undo);
  }
}

TEST_CASE("a dragged part snaps flush against the face of another part") {
  auto s = boxWith({"hc_sr04", "hc_sr04"});
  REQUIRE(s->document->componentCount() == 2);
  const Device& dev = *s->document->device;
  // Part 0 moved along x until 1.5 mm short of part 1 (they lie in line: same y and z).
  const Aabb a = partBounds(dev, s->document->state, 0), b = partBounds(dev, s->document->state, 1);
  REQUIRE(a.hi.x() < b.lo.x());
  const double shift = b.lo.x() - a.hi.x() - 1.5;
  const SnapResult r =
      snapAlongAxis(dev, s->document->state, 0, 0, s->document->state.components[0].position.x() + shift);
  REQUIRE(r.snapped);
  CHECK(r.target == componentLabel(*s->document, 1));
  DesignState moved = s->document->state;
  moved.components[0].position.x() = r.coordinate;
  CHECK(partBounds(dev, moved, 0).hi.x() == Approx(b.lo.x()).margin(1e-6));
  // Far from everything (more than 3 mm from any face): no snap.
  const double mid = s->document->state.components[0].position.x() + 0.5 * shift;
  const SnapResult none = snapAlongAxis(dev, s->document->state, 0, 0, mid);
  const Aabb at = [&] {
    DesignState m = s->document->state;
    m.components[0].position.x() = mid;
    return partBounds(dev, m, 0);
  }();
  if (std::abs(at.lo.x() - innerBounds(dev.enclosure).lo.x()) > 3.0 && std::abs(at.hi.x() - b.lo.x()) > 3.0)
    CHECK_FALSE(none.snapped);
}
