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
