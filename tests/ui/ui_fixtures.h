// What the tests/ui suites share: opening a document into an AppState the way the app does,
// reading a part's highlight, scratch directories, and polling the background work the way the
// frame loop polls it.
#pragma once

#include "tests/test_common.h"

#include "ui/jobs/jobs.h"
#include "ui/scene/scene_builder.h"
#include "ui/state/controller.h"
#include "ui/state/document.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <unistd.h>

namespace mw::test {

// tests/ui/data/REL.
inline std::string uiDataPath(const std::string& rel) {
  return (std::filesystem::path(__FILE__).parent_path() / "data" / rel).string();
}

// A fresh, empty directory under the system temp directory, unique to this process.
inline std::string uiTempDir(const char* name) {
  auto d = std::filesystem::temp_directory_path() /
           ("mw_ui_test_" + std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

// The document at `path`, opened and checked, in a 1000x800 workspace (not framed).
inline std::unique_ptr<ui::AppState> openState(const std::string& path) {
  auto s = std::make_unique<ui::AppState>();
  auto doc = ui::openDocument(path);
  REQUIRE(doc);
  s->document = std::move(doc).value();
  s->camera.setViewport(1000, 800);
  ui::refreshScene(*s, ui::defaultServices());
  return s;
}

// The bundled example, framed.
inline std::unique_ptr<ui::AppState> openExample() {
  auto s = openState(assetPath("devices/example-n8.device.json"));
  ui::frameScene(*s);
  return s;
}

inline ui::Highlight highlightOf(const ui::AppState& s, int component) {
  for (const auto& it : s.scene.items)
    if (it.owner == component && it.role == ui::ItemRole::Component) return it.highlight;
  return ui::Highlight::None;
}

// A poll's own work on the UI thread (building the insertion map's sphere) is 5-15x slower under the
// sanitizers, and more on a starved core; a join on a worker would still take longer than this.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr int kPollLimitMs = 2500;
#else
constexpr int kPollLimitMs = 250;
#endif

// Polls like the frame loop (every poll timed) until nothing computes.
inline void pump(ui::AppState& s, double seconds = 60.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    const auto t0 = std::chrono::steady_clock::now();
    ui::pollBackground(s);
    CHECK(std::chrono::steady_clock::now() - t0 <
          std::chrono::milliseconds(kPollLimitMs)); // never waits on a worker
    if (!ui::backgroundBusy(s)) return;
    REQUIRE(std::chrono::steady_clock::now() < end);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

} // namespace mw::test
