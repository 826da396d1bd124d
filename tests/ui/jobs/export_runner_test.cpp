// Export STL on its worker, the preview, and an edit that closes it.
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

TEST_CASE("Export STL runs on a worker, writes the files and shows them; an edit closes the preview") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  if (!ExportRunner::available()) {
    CHECK_FALSE(isEnabled(*s, defaultServices(), Action::ExportStl));
    CHECK(std::string(disabledReason(*s, defaultServices(), Action::ExportStl)).find("CGAL") !=
          std::string::npos);
    MW_SKIP("no CGAL in this build (MW_BUILD_EXPORT=OFF): the export itself is not tested");
  }
  const std::string dir = test::uiTempDir("export");
  apply(*s, defaultServices(), Action::ExportStl);
  REQUIRE(s->prompt.purpose == Action::ExportStl);
  s->prompt.browser.name = dir + "/out"; // a typed path
  submitPrompt(*s, defaultServices());
  CHECK_FALSE(s->prompt.isOpen());
  CHECK(s->exporter.active());
  CHECK_FALSE(isEnabled(*s, defaultServices(), Action::ExportStl)); // one at a time
  // The UI keeps working while it runs: an edit goes through at once.
  test::pump(*s, 300.0);
  CHECK_FALSE(s->statusIsError);
  REQUIRE(s->preview.active);
  REQUIRE(s->preview.bodies.size() >= 2);
  CHECK(s->preview.bodies[0].name == "enclosure");
  CHECK(s->preview.bodies[1].name == "lid_0");
  CHECK(s->preview.bodies[0].pieces == 1);
  CHECK(s->preview.bodies[0].volume > 0);
  // The printability report reaches the panel: the enclosure prints open side up.
  CHECK(s->preview.bodies[0].printOrientation.rfind("open side up", 0) == 0);
  CHECK(s->preview.bodies[0].supportArea <= s->preview.bodies[0].supportBefore + 1e-9);
  CHECK(s->preview.bodies[1].printOrientation == "outer face down");
  CHECK(test::exists(dir + "/out/enclosure.stl"));
  CHECK(test::exists(dir + "/out/lid_0.stl"));
  int printed = 0, glass = 0, parts = 0;
  for (const auto& it : s->scene.items) {
    printed += it.role == ItemRole::Printed;
    glass += it.role == ItemRole::Enclosure;
    parts += it.owner >= 0;
  }
  CHECK(printed == int(s->preview.bodies.size()));
  CHECK(glass == 0);
  CHECK(parts == 0);
  CHECK(s->scene.hasEnclosure());
  setPreviewShowsParts(*s, true);
  parts = 0;
  for (const auto& it : s->scene.items) parts += it.owner >= 0 && it.role != ItemRole::Mount;
  CHECK(parts > 0);
  // Any edit makes the preview stale: it closes.
  setPosition(*s, 1, s->document->state.components[1].position + Vec3(1, 0, 0));
  CHECK_FALSE(s->preview.active);
  for (const auto& it : s->scene.items) CHECK(it.role != ItemRole::Printed);

  // An invalid design is refused unless "Export anyway".
  setPosition(*s, 0, s->document->state.components[1].position);
  REQUIRE_FALSE(s->analysis.valid);
  Status st = startExport(*s, dir + "/bad");
  CHECK_FALSE(st);
  CHECK(st.message().find("Export anyway") != std::string::npos);
  fs::remove_all(dir);
}
