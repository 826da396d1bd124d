// BackgroundTask: one computation on its own thread, handed over once.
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

TEST_CASE("BackgroundTask runs off the calling thread and hands the result over once") {
  BackgroundTask<int> t;
  CHECK_FALSE(t.active());
  std::atomic<bool> go{false};
  const auto caller = std::this_thread::get_id();
  std::thread::id worker;
  t.start([&](const CancelToken&) {
    worker = std::this_thread::get_id();
    while (!go.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return 42;
  });
  CHECK(t.running());
  CHECK_FALSE(t.finished());
  go = true;
  while (!t.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(t.take() == 42);
  CHECK(worker != caller);
  CHECK_FALSE(t.active());
  // A cancelled task sees its token; reset joins.
  t.start([](const CancelToken& tok) {
    while (!tok.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return -1;
  });
  t.reset();
  CHECK_FALSE(t.active());
}
