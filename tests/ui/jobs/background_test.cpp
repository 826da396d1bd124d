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
  // A cancelled task sees its token; reset drops it without waiting.
  t.start([](const CancelToken& tok) {
    while (!tok.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return -1;
  });
  t.reset();
  CHECK_FALSE(t.active());
}

// The UI thread never waits for a worker: reset() (what closing the insertion map does) returns
// while the function is still running, and the retired worker is collected once it has finished.
TEST_CASE("BackgroundTask: reset and a new start never wait for the running worker") {
  std::atomic<bool> release{false};
  // If reset() waited for the worker, the watchdog would be what frees it, 10 s later: then the
  // worker has finished by the time reset() returns, and the check below fails instead of hanging.
  std::thread watchdog([&] {
    for (int i = 0; i < 10000 && !release.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    release = true;
  });
  BackgroundTask<int> t;
  std::atomic<bool> sawCancel{false};
  t.start([&](const CancelToken& token) {
    while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1)); // ignores the token
    sawCancel = token.cancelled();
    return 1;
  });
  t.reset();
  CHECK_FALSE(t.active());
  CHECK(t.retiredRunning() == 1); // still blocked: reset did not wait for it

  // A new task runs while the retired one is still blocked, and hands over its own result.
  t.start([](const CancelToken&) { return 2; });
  CHECK(t.retiredRunning() == 1);
  while (!t.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(t.take() == 2);

  release = true;
  watchdog.join();
  while (t.retiredRunning() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK(sawCancel.load()); // the retired worker was cancelled
  t.reset();               // collects it
  CHECK(t.retiredRunning() == 0);
}

TEST_CASE("BackgroundTask: a cancelled worker sees its token; the destructor joins what is left") {
  std::atomic<int> ended{0};
  {
    BackgroundTask<int> t;
    for (int i = 0; i < 3; ++i) // each start retires the previous one, cancelled
      t.start([&](const CancelToken& token) {
        while (!token.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++ended;
        return 0;
      });
    t.cancel();
    while (!t.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  } // the destructor joins the three workers
  CHECK(ended.load() == 3);
}
