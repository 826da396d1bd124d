// Automatic mode: the optimizer improves the design on its worker while the UI polls.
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

TEST_CASE("the final automatic-design message says how long it took, also for a run under a second") {
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  s->runner.options.threads = 1;
  // Start from the example's valid design: the optimizer converges at once.
  apply(*s, defaultServices(), Action::Automatic);
  const auto t0 = std::chrono::steady_clock::now();
  while (s->runner.active() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    pollAutomatic(*s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  REQUIRE(s->automatic == AutoState::Idle);
  INFO(s->status);
  // "Automatic design found a valid design in 0.42 s" (or the notice "... (after 0.42 s)").
  const auto in = s->status.find(" in ");
  const auto after = s->status.find("(after ");
  REQUIRE((in != std::string::npos || after != std::string::npos));
  CHECK(s->status.back() == (after != std::string::npos ? ')' : 's'));
  const std::string number = s->status.substr(in != std::string::npos ? in + 4 : after + 7);
  CHECK(std::atof(number.c_str()) >= 0.0);
  CHECK(number.find(" s") != std::string::npos);
}

TEST_CASE("stopping automatic mode hands the job over without waiting; the worker ends on its own") {
  AppState s;
  auto doc = openDocument(test::assetPath("devices/crusher.json"));
  REQUIRE(doc);
  s.document = std::move(doc).value();
  refreshScene(s, defaultServices());
  s.runner.options.threads = 2;
  for (int round = 0; round < 3; ++round) { // start, stop at once; again: the stopped jobs pile up
    apply(s, defaultServices(), Action::Automatic);
    REQUIRE(s.automatic == AutoState::Running);
    stopAutomatic(s, false);
    CHECK(s.automatic == AutoState::Idle);
    CHECK_FALSE(s.runner.active());
  }
  CHECK(s.runner.retiredCount() >= 1);
  // The cancelled workers stop at their next checkpoint and are collected by the next poll.
  const auto t0 = std::chrono::steady_clock::now();
  while (s.runner.retiredCount() > 0 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    pollAutomatic(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  CHECK(s.runner.retiredCount() == 0);
}
