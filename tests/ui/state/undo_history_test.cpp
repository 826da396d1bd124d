// UndoHistory: snapshots, redo dropped by a new edit, the limit.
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
