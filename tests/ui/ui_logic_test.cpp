// The UI logic without a display: document, edits, undo, selection, highlighting, the gizmo,
// the animation timeline, saving and automatic mode.
#include "tests/core/model_fixtures.h"
#include "tests/test_common.h"

#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "ui/animation.h"
#include "ui/controller.h"
#include "ui/document.h"
#include "ui/editing.h"
#include "ui/gizmo.h"
#include "ui/scene_builder.h"
#include "ui/undo_history.h"
#include "ui/workspace_input.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <chrono>
#include <filesystem>
#include <thread>
#include <unistd.h>

using namespace mw;
using namespace mw::ui;

namespace {

std::unique_ptr<AppState> openExample() {
  auto s = std::make_unique<AppState>();
  auto doc = openDocument(test::assetPath("devices/example-n8.device.json"));
  REQUIRE(doc);
  s->document = std::move(doc).value();
  s->camera.setViewport(1000, 800);
  refreshScene(*s, defaultServices());
  frameScene(*s);
  return s;
}

Highlight highlightOf(const AppState& s, int component) {
  for (const auto& it : s.scene.items)
    if (it.owner == component && it.role == ItemRole::Component) return it.highlight;
  return Highlight::None;
}

std::string tempDir(const char* name) {
  auto d = std::filesystem::temp_directory_path() /
           ("mw_ui_test_" + std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

} // namespace

TEST_CASE("UndoHistory swaps snapshots and drops redo on a new edit") {
  UndoHistory<int> h(3);
  int v = 1;
  h.record("a", v);
  v = 2;
  h.record("b", v);
  v = 3;
  REQUIRE(h.undo(v));
  CHECK(v == 2);
  CHECK(h.redoLabel() == "b");
  REQUIRE(h.undo(v));
  CHECK(v == 1);
  REQUIRE(h.redo(v));
  CHECK(v == 2);
  h.record("c", v);
  CHECK_FALSE(h.canRedo());
  for (int i = 0; i < 5; ++i) h.record("x", v);
  CHECK(h.undoCount() == 3); // the limit
}

TEST_CASE("the embedded example opens with its design and checks valid") {
  auto s = openExample();
  REQUIRE(s->document->device);
  CHECK(s->document->componentCount() == 8);
  CHECK(s->document->path.find("example-n8.design.json") != std::string::npos);
  CHECK(s->analysis.valid);
  CHECK(s->infeasibleComponents.empty());
  CHECK(s->scene.hasEnclosure());
  // Every component has boxes in the scene, mounts and fasteners too.
  int boxes = 0, fasteners = 0, mounts = 0;
  for (const auto& it : s->scene.items) {
    boxes += it.role == ItemRole::Component || it.role == ItemRole::Port;
    fasteners += it.role == ItemRole::Fastener;
    mounts += it.role == ItemRole::Mount;
  }
  CHECK(boxes >= 8);
  CHECK(fasteners > 0);
  CHECK(mounts > 0);
  CHECK(s->scene.paths.size() == 8);
}

TEST_CASE("a move into another part turns both red, with reasons; undo clears it") {
  auto s = openExample();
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
  CHECK(highlightOf(*s, a) == Highlight::Infeasible);
  CHECK(highlightOf(*s, b) == Highlight::Infeasible);
  const auto issues = s->analysis.issuesOf(a);
  REQUIRE_FALSE(issues.empty());
  CHECK_FALSE(issues.front()->reason.empty());
  CHECK(s->history.undoLabel() == "Move part07");

  apply(*s, defaultServices(), Action::Undo);
  CHECK(s->analysis.valid);
  CHECK(s->document->state.components[size_t(a)].position.isApprox(before));
  CHECK(highlightOf(*s, a) == Highlight::None);
  apply(*s, defaultServices(), Action::Redo);
  CHECK_FALSE(s->analysis.valid);
}

TEST_CASE("selection wins over red; hover and costly highlights") {
  auto s = openExample();
  const int a = 0;
  selectComponent(*s, a);
  CHECK(selectedComponent(*s) == a);
  CHECK(highlightOf(*s, a) == Highlight::Selected);
  CHECK(s->gizmo.visible);
  CHECK(s->gizmo.component == a);
  selectComponent(*s, 1, true);
  CHECK(selectedComponent(*s) == -1); // two selected: no gizmo
  CHECK_FALSE(s->gizmo.visible);
  selectComponent(*s, -1);
  CHECK(s->selection.empty());

  Scene& sc = s->scene;
  applyHighlights(sc, s->selection, -1, {2}, {3});
  CHECK(highlightOf(*s, 2) == Highlight::Infeasible);
  CHECK(highlightOf(*s, 3) == Highlight::Costly);
}

TEST_CASE("rotation snaps to the allowed set; locks hold") {
  auto s = openExample();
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

TEST_CASE("gizmo arrows are picked where they are drawn and drag along their axis") {
  auto s = openExample();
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

TEST_CASE("parts from the palette: built-in enclosure, then a library component") {
  AppState s;
  s.library = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(s.library);
  const DocumentServices sv = defaultServices();
  const auto box = std::find_if(s.library.parts.begin(), s.library.parts.end(),
                                [](const PartInfo& p) { return p.path == "builtin:box"; });
  REQUIRE(box != s.library.parts.end());
  dropPart(s, sv, *box, glm::vec3(0.0f));
  REQUIRE(s.document);
  REQUIRE(s.document->hasEnclosure);
  CHECK(s.scene.hasEnclosure());
  CHECK(s.document->componentCount() == 0);

  // Any library component; dropped twice, the ids stay unique.
  const auto comp = std::find_if(s.library.parts.begin(), s.library.parts.end(),
                                 [](const PartInfo& p) { return p.kind == PartKind::Component; });
  if (comp == s.library.parts.end()) {
    WARN("assets/components is empty: the library part of this test is skipped");
    return;
  }
  dropPart(s, sv, *comp, glm::vec3(-30, 0, 20));
  dropPart(s, sv, *comp, glm::vec3(30, 0, 20));
  REQUIRE(s.document->componentCount() == 2);
  CHECK(s.document->device->components[0].id != s.document->device->components[1].id);
  CHECK(s.document->state.order.size() == 2);
  CHECK(selectedComponent(s) == 1);
  // Inside the inner volume.
  for (int c = 0; c < 2; ++c)
    CHECK(s.document->device->enclosure.innerExcess(s.document->state.components[size_t(c)].position) < 1e-6);
  apply(s, sv, Action::Undo);
  CHECK(s.document->componentCount() == 1);
  // Delete removes the selection.
  selectComponent(s, 0);
  apply(s, sv, Action::Delete);
  CHECK(s.document->componentCount() == 0);
}

TEST_CASE("every built-in and asset enclosure builds") {
  PartLibrary lib = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(lib);
  int n = 0;
  for (const auto& p : lib.parts) {
    if (p.kind != PartKind::Enclosure) continue;
    auto e = loadEnclosure(p.path);
    INFO(p.path);
    CHECK(e);
    ++n;
  }
  CHECK(n >= 4);
}

TEST_CASE("the assembly timeline and its poses") {
  auto s = openExample();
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

TEST_CASE("save writes the device and design pair atomically; the check agrees") {
  auto s = openExample();
  const std::string dir = tempDir("save");
  const std::string path = dir + "/mine.design.json";
  setPosition(*s, 1, s->document->state.components[1].position + Vec3(1, 0, 0));
  REQUIRE(saveDocument(*s->document, path));
  CHECK(devicePathFor(path) == dir + "/mine.device.json");
  CHECK(test::exists(dir + "/mine.device.json"));
  auto dev = readDeviceFile(dir + "/mine.device.json");
  REQUIRE(dev);
  auto des = readDesignFile(path, *dev);
  REQUIRE(des);
  CHECK(checkDesign(*dev, *des).valid() == s->analysis.valid);
  // No temporaries left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  // Reopening (device or design) gives the same poses.
  for (const std::string& p : {path, dir + "/mine.device.json"}) {
    auto doc = openDocument(p);
    REQUIRE(doc);
    for (size_t c = 0; c < doc->state.components.size(); ++c)
      CHECK(doc->state.components[c].position.isApprox(s->document->state.components[c].position, 1e-9));
    CHECK(doc->state.order == s->document->state.order);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("automatic mode: the worker improves the design while the UI polls, then it is adopted") {
  AppState s;
  auto doc = openDocument(test::assetPath("devices/crusher.json"));
  REQUIRE(doc);
  s.document = std::move(doc).value();
  refreshScene(s, defaultServices());
  REQUIRE_FALSE(s.analysis.valid); // every part starts in the middle
  s.runner.options.threads = 1;
  apply(s, defaultServices(), Action::Automatic);
  REQUIRE(s.automatic == AutoState::Running);
  CHECK_FALSE(isEnabled(s, defaultServices(), Action::Undo)); // no edits while it runs

  // Pause and resume once while it works.
  const auto t0 = std::chrono::steady_clock::now();
  bool paused = false;
  while (s.runner.active() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    const auto f0 = std::chrono::steady_clock::now();
    pollAutomatic(s);
    CHECK(std::chrono::steady_clock::now() - f0 < std::chrono::milliseconds(500)); // never blocks
    if (!paused && s.runner.preview()) {
      apply(s, defaultServices(), Action::PauseResume);
      CHECK(s.automatic == AutoState::Paused);
      apply(s, defaultServices(), Action::PauseResume);
      CHECK(s.automatic == AutoState::Running);
      paused = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  CHECK(s.automatic == AutoState::Idle);
  CHECK(s.analysis.valid);
  CHECK(s.history.canUndo());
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
  auto s = openExample();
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
  CHECK(highlightOf(*s, b) == Highlight::Infeasible);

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
  CHECK(highlightOf(*s, a) == Highlight::Blocking);
  CHECK(highlightOf(*s, b) == Highlight::Selected);
  // View > Colliding Sweeps off and on.
  CHECK(isChecked(*s, Action::ViewToggleSweeps));
  apply(*s, defaultServices(), Action::ViewToggleSweeps);
  CHECK_FALSE(isChecked(*s, Action::ViewToggleSweeps));
  CHECK_FALSE(sweepVisible());
  CHECK(highlightOf(*s, a) == Highlight::Infeasible);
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
  CHECK(highlightOf(*s, a) == Highlight::Blocking);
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
