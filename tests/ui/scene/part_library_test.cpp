// The parts palette: every built-in and asset enclosure builds.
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
