// The scene the workspace shows: highlight priorities, and the swept volumes of blocked
// insertions (the ones the checker tested).
#include "tests/ui/ui_fixtures.h"

#include "core/analysis/center_of_mass.h"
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

TEST_CASE("selection wins over red; hover and costly highlights") {
  auto s = test::openExample();
  const int a = 0;
  selectComponent(*s, a);
  CHECK(selectedComponent(*s) == a);
  CHECK(test::highlightOf(*s, a) == Highlight::Selected);
  CHECK(s->gizmo.visible);
  CHECK(s->gizmo.component == a);
  selectComponent(*s, 1, true);
  CHECK(selectedComponent(*s) == -1); // two selected: no gizmo
  CHECK_FALSE(s->gizmo.visible);
  selectComponent(*s, -1);
  CHECK(s->selection.empty());

  Scene& sc = s->scene;
  applyHighlights(sc, s->selection, -1, {2}, {3});
  CHECK(test::highlightOf(*s, 2) == Highlight::Infeasible);
  CHECK(test::highlightOf(*s, 3) == Highlight::Costly);
}

namespace {

std::vector<const SceneItem*> sweepsOf(const Scene& sc, int component) {
  std::vector<const SceneItem*> out;
  for (const auto& it : sc.items)
    if (it.role == ItemRole::Sweep && (component < 0 || it.owner == component)) out.push_back(&it);
  return out;
}

bool containsPoint(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& p, float tol = 1e-3f) {
  return glm::all(glm::greaterThanEqual(p, lo - tol)) && glm::all(glm::lessThanEqual(p, hi + tol));
}

} // namespace

TEST_CASE("a blocked insertion shows the swept volume the checker tested; a valid design has none") {
  auto s = test::openExample();
  REQUIRE(s->analysis.valid);
  CHECK(sweepsOf(s->scene, -1).empty());
  selectComponent(*s, 0);
  CHECK(sweepsOf(s->scene, -1).empty());
  selectComponent(*s, -1);

  // part06 sits above part02; put it first in the order and part02's way down runs into it.
  const Device& dev = *s->document->device;
  const int a = dev.indexOf("part06"), b = dev.indexOf("part02");
  REQUIRE(a >= 0);
  REQUIRE(b >= 0);
  const auto& order = s->document->state.order;
  const int from = int(std::find(order.begin(), order.end(), a) - order.begin());
  moveInOrder(*s, from, 0);
  REQUIRE_FALSE(s->analysis.valid);
  bool blockedByA = false;
  for (const auto& i : s->analysis.report.issues)
    if (i.kind == IssueKind::Insertion && i.component == b && i.other == a) {
      blockedByA = true;
      CHECK(i.segment >= 0);
      CHECK(i.box >= 0);
    }
  REQUIRE(blockedByA);

  const auto sweeps = sweepsOf(s->scene, b);
  REQUIRE_FALSE(sweeps.empty());
  const SceneItem& sw = *sweeps.front();
  CHECK(sw.shape == ItemShape::Polytope);
  CHECK(sw.transparent);
  CHECK_FALSE(sw.pickable);
  CHECK(std::find(sw.blockers.begin(), sw.blockers.end(), SweepBlocker{a, false}) != sw.blockers.end());
  CHECK_FALSE(sw.visible); // nothing selected or hovered yet
  CHECK(test::highlightOf(*s, b) == Highlight::Infeasible);

  // Its vertices span the swept box at both ends of the segment: the final box and the same box
  // moved back to where the path starts (one straight segment here).
  const Placement* p = s->analysis.design.placementOf(b);
  REQUIRE(p);
  REQUIRE(p->path.size() == 2);
  REQUIRE(sw.sub == 0);
  const SceneItem* box = nullptr;
  for (const auto& it : s->scene.items)
    if (it.owner == b && (it.role == ItemRole::Component || it.role == ItemRole::Port) && it.sub == 0)
      box = &it;
  REQUIRE(box);
  glm::vec3 blo, bhi, slo, shi;
  box->bounds(blo, bhi);
  sw.bounds(slo, shi);
  const glm::vec3 back = toGlm(p->path.front() - p->position);
  for (const glm::vec3& corner : {blo, bhi, blo + back, bhi + back}) CHECK(containsPoint(slo, shi, corner));
  CHECK(glm::length(slo - glm::min(blo, blo + back)) < 1e-3f);
  CHECK(glm::length(shi - glm::max(bhi, bhi + back)) < 1e-3f);
  bool nearStart = false, nearEnd = false;
  for (const auto& v : sw.vertices) {
    nearStart = nearStart || glm::length(v - (blo + back)) < 1e-3f || glm::length(v - (bhi + back)) < 1e-3f;
    nearEnd = nearEnd || glm::length(v - blo) < 1e-3f || glm::length(v - bhi) < 1e-3f;
  }
  CHECK(nearStart);
  CHECK(nearEnd);
  // Sweeps stay out of the framing and the grid height.
  Scene without = s->scene;
  without.items.erase(std::remove_if(without.items.begin(), without.items.end(),
                                     [](const SceneItem& it) { return it.role == ItemRole::Sweep; }),
                      without.items.end());
  glm::vec3 lo, hi, lo2, hi2;
  REQUIRE(s->scene.bounds(lo, hi));
  REQUIRE(without.bounds(lo2, hi2));
  CHECK(lo == lo2);
  CHECK(hi == hi2);
  CHECK(s->scene.floorZ() == without.floorZ());

  auto sweepVisible = [&] {
    for (const auto* it : sweepsOf(s->scene, b))
      if (it->visible) return true;
    return false;
  };
  // Selected: the sweep shows and the part it runs into is marked.
  selectComponent(*s, b);
  CHECK(sweepVisible());
  CHECK(test::highlightOf(*s, a) == Highlight::Blocking);
  CHECK(test::highlightOf(*s, b) == Highlight::Selected);
  // View > Colliding Sweeps off and on.
  CHECK(isChecked(*s, Action::ViewToggleSweeps));
  apply(*s, defaultServices(), Action::ViewToggleSweeps);
  CHECK_FALSE(isChecked(*s, Action::ViewToggleSweeps));
  CHECK_FALSE(sweepVisible());
  CHECK(test::highlightOf(*s, a) == Highlight::Infeasible);
  apply(*s, defaultServices(), Action::ViewToggleSweeps);
  CHECK(sweepVisible());
  // Hovered instead of selected: the same.
  selectComponent(*s, -1);
  CHECK_FALSE(sweepVisible());
  for (size_t i = 0; i < s->scene.items.size(); ++i)
    if (s->scene.items[i].owner == b && s->scene.items[i].role == ItemRole::Component)
      s->hoveredItem = int(i);
  refreshHighlights(*s);
  CHECK(sweepVisible());
  CHECK(test::highlightOf(*s, a) == Highlight::Blocking);
  // Not during the animation.
  startAnimation(*s);
  CHECK_FALSE(sweepVisible());
  stopAnimation(*s);

  // Back to the valid order: no sweep left.
  apply(*s, defaultServices(), Action::Undo);
  CHECK(s->analysis.valid);
  CHECK(sweepsOf(s->scene, -1).empty());
}

TEST_CASE("a blocked screw shows its insertion sweep, the capsule the checker tested") {
  // The small box: the cell sits right above the board's first screw, but goes in first.
  const Device d = test::deviceFromJson(test::kSmallBox);
  DesignState st = initialState(d);
  st.components[0].position = Vec3(40, 40, 12);
  st.components[1].position = Vec3(23, 28, 25);
  st.order = {1, 0};
  const Design g = realizeDesign(d, st);
  const CheckReport r = checkDesign(d, g);
  const Infeasibility* screw = nullptr;
  for (const auto& i : r.issues)
    if (i.kind == IssueKind::Fastener && i.component == 0 && i.other == 1) screw = &i;
  REQUIRE(screw);
  REQUIRE(screw->fastener >= 0);

  Scene sc;
  SceneBuildOptions o;
  buildScene(d, g, sc, o);
  CHECK(sweepsOf(sc, -1).empty()); // no report, no sweeps
  o.report = &r;
  buildScene(d, g, sc, o);
  const SceneItem* sw = nullptr;
  for (const auto* it : sweepsOf(sc, 0))
    if (it->shape == ItemShape::Capsule) sw = it;
  REQUIRE(sw);
  CHECK(sw->sub == -1);
  CHECK(std::find(sw->blockers.begin(), sw->blockers.end(), SweepBlocker{1, false}) != sw->blockers.end());
  // It ends at the screw's tip and reaches far out along the screw's axis, where it starts.
  const Placement* p = g.placementOf(0);
  REQUIRE(p);
  const Fastener& f = d.components[0].fasteners[size_t(screw->fastener)];
  const AxisRotation& R = axisRotation(p->rotation);
  const glm::vec3 tip = toGlm(R.apply(f.tip()) + p->position);
  CHECK(glm::length(sw->b - tip) < 1e-3f);
  CHECK(glm::length(sw->a - sw->b) > float(d.enclosure.diameter()));
  CHECK(sw->radius == Approx(f.radius));

  auto highlightIn = [&](int component) {
    for (const auto& it : sc.items)
      if (it.owner == component && it.role == ItemRole::Component) return it.highlight;
    return Highlight::None;
  };
  applyHighlights(sc, Selection{}, -1, r.componentsInConflict());
  showCollidingSweeps(sc, {0});
  CHECK(sw->visible);
  CHECK(highlightIn(1) == Highlight::Blocking);
  CHECK(highlightIn(0) == Highlight::Infeasible);
  applyHighlights(sc, Selection{}, -1, r.componentsInConflict());
  showCollidingSweeps(sc, {});
  CHECK_FALSE(sw->visible);
  CHECK(highlightIn(1) == Highlight::Infeasible);
}

TEST_CASE("the scene marks the centre of mass (with a plumb line) and the balance goal") {
  Device dev = test::assetDevice("example-n8.device.json");
  const Design design = test::assetDesign("example-n8.design.json", dev);
  auto magenta = [](const SceneItem& it) { return it.color == centerOfMassColor(); };
  auto green = [](const SceneItem& it) { return it.color == balanceGoalColor(); };
  Scene sc;
  buildScene(dev, design, sc);
  const MassProperties m = centerOfMass(dev, design);
  std::vector<const SceneItem*> marks;
  for (const auto& it : sc.items)
    if (magenta(it)) marks.push_back(&it);
  REQUIRE(marks.size() == 2); // the ball and its plumb line
  for (const SceneItem* it : marks) {
    CHECK(it->shape == ItemShape::Capsule);
    CHECK_FALSE(it->pickable);
    CHECK(it->owner == -1);
  }
  // The ball is centred on the centre of mass; the line runs from it straight down.
  CHECK(glm::distance(0.5f * (marks[0]->a + marks[0]->b), toGlm(m.center)) < 1e-3f);
  CHECK(glm::distance(marks[1]->a, toGlm(m.center)) < 1e-3f);
  CHECK(marks[1]->b.x == Approx(m.center.x()));
  CHECK(marks[1]->b.y == Approx(m.center.y()));
  CHECK(marks[1]->b.z < marks[1]->a.z);
  CHECK(std::none_of(sc.items.begin(), sc.items.end(), green)); // no goal in this device

  BalanceGoal goal;
  goal.target = Vec3(1, 2, 3);
  dev.balance = goal;
  buildScene(dev, design, sc);
  auto g = std::find_if(sc.items.begin(), sc.items.end(), green);
  REQUIRE(g != sc.items.end());
  CHECK(glm::distance(0.5f * (g->a + g->b), glm::vec3(1, 2, 3)) < 1e-4f);

  SceneBuildOptions off;
  off.centerOfMass = false;
  buildScene(dev, design, sc, off);
  CHECK(std::none_of(sc.items.begin(), sc.items.end(), magenta));
  buildScene(dev, Design(), sc); // nothing placed: no marker
  CHECK(std::none_of(sc.items.begin(), sc.items.end(), magenta));
}
