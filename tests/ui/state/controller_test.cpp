// Commands: parts dropped from the palette, and Plan on a hand-made layout.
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
#include "ui/state/enclosure_edit.h"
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
  REQUIRE(comp != s.library.parts.end()); // assets/components is part of the repository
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

TEST_CASE("Plan fixes the order and paths of a hand-made layout, undoably") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  REQUIRE(s->analysis.valid);
  const DesignState good = s->document->state;
  // A hand-made mess: the reverse order, everything coming in sideways.
  commitEdit(*s, "mess", [](Document& d) {
    std::reverse(d.state.order.begin(), d.state.order.end());
    for (auto& c : d.state.components) {
      c.alpha = 0.0;
      c.beta = 0.0;
    }
  });
  REQUIRE_FALSE(s->analysis.valid);
  const DesignState mess = s->document->state;
  apply(*s, defaultServices(), Action::Plan);
  CHECK(s->analysis.valid);
  CHECK_FALSE(s->statusIsError);
  CHECK(s->status.find("Planned the assembly") == 0);
  CHECK(s->history.undoLabel() == "Plan the assembly");
  for (size_t c = 0; c < good.components.size(); ++c) // the layout itself is kept
    CHECK(s->document->state.components[c].position.isApprox(mess.components[c].position, 1e-12));
  apply(*s, defaultServices(), Action::Undo);
  CHECK(s->document->state.order == mess.order);
  CHECK_FALSE(s->analysis.valid);
}

TEST_CASE("Plan with no plan names the blocked parts and leaves the layout alone") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  const Device& dev = *s->document->device;
  const int a = dev.indexOf("part07"), b = dev.indexOf("part05");
  // part07 pushed down into part05: the two lock each other in.
  setPosition(*s, a, s->document->state.components[size_t(b)].position);
  const DesignState before = s->document->state;
  const size_t undos = s->history.undoCount();
  apply(*s, defaultServices(), Action::Plan);
  CHECK(s->statusIsError);
  CHECK(s->status.find("No assembly plan") == 0);
  CHECK(s->status.find("part0") != std::string::npos);
  CHECK(s->planNotice.show);
  CHECK_FALSE(s->planNotice.outcome.stuck.empty());
  CHECK_FALSE(s->planNotice.outcome.details.empty());
  CHECK(s->history.undoCount() == undos); // nothing to undo: nothing changed
  CHECK(s->document->state.order == before.order);
}

// ---- Issue 16 ---------------------------------------------------------------------------------

TEST_CASE("switching tool changes the gizmo of the part already selected") {
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  selectComponent(*s, 3);
  REQUIRE(s->gizmo.visible);
  REQUIRE(s->gizmo.kind == GizmoKind::Translate);
  apply(*s, sv, Action::ToolRotate); // E
  CHECK(s->gizmo.visible);
  CHECK(s->gizmo.kind == GizmoKind::Rotate);
  CHECK(s->gizmo.component == 3);
  apply(*s, sv, Action::ToolMove); // W
  CHECK(s->gizmo.kind == GizmoKind::Translate);
  apply(*s, sv, Action::ToolMeasure); // M: no widget in the way of the picks
  CHECK_FALSE(s->gizmo.visible);
  apply(*s, sv, Action::ToolSelect);
  CHECK(s->gizmo.visible);
}

TEST_CASE("front, back, left, right, top and bottom views, and the orthographic toggle") {
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  struct View {
    Action a;
    glm::vec3 forward;
  } views[] = {{Action::ViewFront, {0, 1, 0}}, {Action::ViewBack, {0, -1, 0}},
               {Action::ViewLeft, {1, 0, 0}},  {Action::ViewRight, {-1, 0, 0}},
               {Action::ViewTop, {0, 0, -1}},  {Action::ViewBottom, {0, 0, 1}}};
  for (const View& v : views) {
    apply(*s, sv, v.a);
    INFO(actionInfo(v.a).label);
    CHECK(glm::dot(s->camera.forward(), v.forward) > 0.999f);
    // Framed: the whole device projects inside the viewport.
    glm::vec3 lo, hi;
    REQUIRE(s->scene.bounds(lo, hi));
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p =
          s->camera.project(glm::vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z));
      CHECK((p.x >= 0 && p.x <= 1000 && p.y >= 0 && p.y <= 800));
    }
  }
  CHECK_FALSE(isChecked(*s, Action::ViewToggleOrtho));
  apply(*s, sv, Action::ViewToggleOrtho); // 5
  CHECK(s->camera.orthographic());
  CHECK(isChecked(*s, Action::ViewToggleOrtho));
  // Orthographic: two rays through different pixels are parallel.
  const render::Ray a = s->camera.screenRay(100, 100), b = s->camera.screenRay(900, 700);
  CHECK(glm::dot(a.dir, b.dir) > 0.99999f);
  apply(*s, sv, Action::ViewToggleOrtho);
  CHECK_FALSE(s->camera.orthographic());
  CHECK(actionForShortcut('5', false, false) == Action::ViewToggleOrtho);
  CHECK(actionForShortcut('1', true, false) == Action::ViewBack);
  CHECK(actionForShortcut('3', false, false) == Action::ViewRight);
  CHECK(actionForShortcut('3', true, false) == Action::ViewLeft);
  CHECK(actionForShortcut('7', true, false) == Action::ViewBottom);
}

TEST_CASE("Help > Controls lists every shortcut; text fields keep their editing chords") {
  const auto rows = controlRows();
  int withKeys = 0;
  for (int i = 0; i < int(Action::Count); ++i) {
    const ActionInfo& info = actionInfo(Action(i));
    if (!info.shortcutText[0]) continue;
    ++withKeys;
    const bool listed = std::any_of(rows.begin(), rows.end(),
                                    [&](const ControlRow& r) { return r.keys == info.shortcutText; });
    INFO(info.label);
    CHECK(listed);
  }
  CHECK(withKeys > 20);
  CHECK(rows.size() >= size_t(withKeys) + 5); // and the mouse gestures
  // Ctrl+A/C/V/X/Z in a focused field edit its text; Ctrl+S still saves.
  for (int k : {'A', 'C', 'V', 'X', 'Z'}) CHECK(isTextEditingChord(k, true, false));
  CHECK(isTextEditingChord('Z', true, true));
  CHECK_FALSE(isTextEditingChord('S', true, false));
  CHECK_FALSE(isTextEditingChord('A', false, false));
}

TEST_CASE("the palette lists each enclosure shape once") {
  PartLibrary lib = loadPartLibrary(test::assetPath(""));
  addBuiltinEnclosures(lib);
  std::set<std::string> names;
  int owls = 0, hexes = 0;
  for (const auto& p : lib.parts) {
    if (p.kind != PartKind::Enclosure) continue;
    CHECK(names.insert(p.name).second);
    owls += p.name.find("Owl") != std::string::npos;
    hexes += p.name.find("Hexagonal prism") != std::string::npos;
  }
  CHECK(owls == 1);
  CHECK(hexes == 1);
  // The plain Box stays (the library has a "Project box", a different size).
  CHECK(std::any_of(lib.parts.begin(), lib.parts.end(),
                    [](const PartInfo& p) { return p.path == "builtin:box"; }));
  // Every library part still loads.
  for (const auto& p : lib.parts)
    if (p.kind == PartKind::Enclosure && !isKeepoutEntry(p))
      CHECK(loadEnclosure(p.path)); // keep-outs: tests/ui/state/enclosure_edit_test.cpp
}

TEST_CASE("unsaved changes: Save saves and then does what was asked; Cancel does nothing") {
  const std::string dir = test::uiTempDir("unsaved");
  auto s = test::openExample();
  const DocumentServices sv = defaultServices();
  s->recent = RecentFiles{};
  REQUIRE(saveDocument(*s->document, dir + "/robot.design.json"));
  s->document->path = dir + "/robot.design.json";
  setPosition(*s, 1, s->document->state.components[1].position + Vec3(2, 0, 0));
  REQUIRE(s->document->dirty);
  const double editedX = s->document->state.components[1].position.x();

  apply(*s, sv, Action::FileNew);
  REQUIRE(s->confirmDiscard == Action::FileNew);
  answerUnsaved(*s, sv, UnsavedAnswer::Cancel);
  CHECK(s->document->componentCount() == 8); // nothing happened
  CHECK(s->document->dirty);

  apply(*s, sv, Action::FileNew);
  answerUnsaved(*s, sv, UnsavedAnswer::Save);
  CHECK(s->document->componentCount() == 0); // saved, then New
  auto back = openDocument(dir + "/robot.design.json");
  REQUIRE(back);
  CHECK(back->state.components[1].position.x() == Approx(editedX)); // the edit was saved first

  // A design never saved: Save asks where first (Save As), then quits.
  auto t = test::openExample();
  t->document->path.clear();
  t->recent = RecentFiles{};
  setPosition(*t, 1, t->document->state.components[1].position + Vec3(2, 0, 0));
  apply(*t, sv, Action::Quit);
  answerUnsaved(*t, sv, UnsavedAnswer::Save);
  REQUIRE(t->prompt.purpose == Action::FileSaveAs);
  CHECK_FALSE(t->quitRequested);
  browseTo(t->prompt.browser, dir);
  t->prompt.browser.name = "later";
  submitPrompt(*t, sv);
  CHECK(test::exists(dir + "/later.design.json"));
  CHECK(test::exists(dir + "/later.device.json"));
  CHECK(t->quitRequested);
  std::filesystem::remove_all(dir);
}
