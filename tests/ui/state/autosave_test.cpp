// Autosave and recovery: the decision, the files, and an unsaved project autosaved to the
// state directory.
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

TEST_CASE("the recovery decision: offer only an autosave newer than the project") {
  using T = fs::file_time_type;
  const T t0 = T::clock::now();
  const T later = t0 + std::chrono::seconds(30);
  CHECK_FALSE(shouldOfferRecovery(std::nullopt, std::nullopt)); // nothing at all
  CHECK_FALSE(shouldOfferRecovery(t0, std::nullopt));           // no autosave
  CHECK(shouldOfferRecovery(std::nullopt, t0));                 // the project files are gone
  CHECK(shouldOfferRecovery(t0, later));                        // changed after the last save
  CHECK_FALSE(shouldOfferRecovery(later, t0));                  // saved after the autosave
  CHECK_FALSE(shouldOfferRecovery(t0, t0));                     // same instant: the save wins

  AutosaveClock c;
  c.lastWrite = 100.0;
  CHECK_FALSE(c.due(110.0, true, true, 1));  // too soon
  CHECK(c.due(130.0, true, true, 1));        // 30 s later, changed
  CHECK_FALSE(c.due(130.0, false, true, 1)); // nowhere to write (no HOME for an unsaved project)
  CHECK_FALSE(c.due(130.0, true, false, 1)); // nothing unsaved
  c.wrote(130.0, 1);
  CHECK_FALSE(c.due(200.0, true, true, 1)); // no change since the last autosave
  CHECK(c.due(200.0, true, true, 2));
}

TEST_CASE("checkRecovery looks at the files: newer autosave offered, older or broken not") {
  const std::string dir = test::uiTempDir("recovery");
  auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
  const std::string project = dir + "/proj.design.json";
  REQUIRE(saveDocument(*s->document, project));
  CHECK_FALSE(checkRecovery(project).offer); // no autosave yet

  // An edit, autosaved: the autosave is newer.
  s->document->path = project;
  setPosition(*s, 1, s->document->state.components[1].position + Vec3(2, 0, 0));
  REQUIRE(writeAutosave(*s->document, project, autosavePathFor(project)));
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(project, now - std::chrono::seconds(60));
  fs::last_write_time(devicePathFor(project), now - std::chrono::seconds(60));
  fs::last_write_time(autosavePathFor(project), now);
  RecoveryOffer o = checkRecovery(project);
  CHECK(o.offer);
  CHECK(o.autosavePath == project + ".autosave.json");

  // The device file saved after the autosave counts as a save of the project.
  fs::last_write_time(devicePathFor(project), now + std::chrono::seconds(5));
  CHECK_FALSE(checkRecovery(project).offer);
  fs::last_write_time(devicePathFor(project), now - std::chrono::seconds(60));

  // The sidecar round-trips the edit.
  auto back = readAutosave(autosavePathFor(project));
  REQUIRE(back);
  CHECK(back->dirty);
  CHECK(back->path == project);
  CHECK(back->state.components[1].position.isApprox(s->document->state.components[1].position, 1e-9));

  // A broken autosave is not offered.
  {
    std::FILE* f = std::fopen(autosavePathFor(project).c_str(), "w");
    std::fputs("{\"format\": \"mountwise-autosave/1\"", f);
    std::fclose(f);
  }
  fs::last_write_time(autosavePathFor(project), now);
  o = checkRecovery(project);
  CHECK_FALSE(o.offer);
  CHECK(o.reason.find("cannot be read") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE(
    "autosave writes the sidecar on a worker; Recover brings it back, Discard deletes it, Save removes it") {
  const std::string dir = test::uiTempDir("autosave");
  const std::string project = dir + "/proj.design.json";
  {
    auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
    REQUIRE(saveDocument(*s->document, project));
    s->document->path = project;
    s->autosaveClock.lastWrite = 0.0;
    tickAutosave(*s, 1000.0);
    CHECK_FALSE(s->autosaveTask.active()); // nothing unsaved
    setPosition(*s, 2, s->document->state.components[2].position + Vec3(0, 3, 0));
    tickAutosave(*s, 1000.0);
    CHECK(s->autosaveTask.active());
    while (s->autosaveTask.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    tickAutosave(*s, 1001.0); // collects it; not due again
    CHECK_FALSE(s->autosaveTask.active());
    CHECK(test::exists(autosavePathFor(project)));
    CHECK_FALSE(s->statusIsError);
    for (const auto& e : fs::directory_iterator(dir))
      CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  }
  // "The next start": the project opens as saved, and its autosave is offered.
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(project, now - std::chrono::seconds(60));
  fs::last_write_time(devicePathFor(project), now - std::chrono::seconds(60));
  {
    auto s = test::openState(project);
    const Vec3 saved = s->document->state.components[2].position;
    offerRecovery(*s, false);
    CHECK_FALSE(s->recovery.open); // scripted runs never ask
    offerRecovery(*s);
    REQUIRE(s->recovery.open);
    answerRecovery(*s, true);
    CHECK_FALSE(s->recovery.open);
    CHECK(s->document->dirty);
    CHECK(s->document->path == project);
    CHECK(s->document->state.components[2].position.y() == Approx(saved.y() + 3.0));
    apply(*s, defaultServices(), Action::Undo); // back to the saved project
    CHECK(s->document->state.components[2].position.isApprox(saved, 1e-9));
    apply(*s, defaultServices(), Action::Redo);
    // Saving the project makes the autosave obsolete: it goes.
    apply(*s, defaultServices(), Action::FileSave);
    CHECK_FALSE(s->document->dirty);
    CHECK_FALSE(test::exists(autosavePathFor(project)));
  }
  {
    auto s = test::openState(project);
    REQUIRE(writeAutosave(*s->document, project, autosavePathFor(project)));
    fs::last_write_time(project, now - std::chrono::seconds(60));
    fs::last_write_time(devicePathFor(project), now - std::chrono::seconds(60));
    offerRecovery(*s);
    REQUIRE(s->recovery.open);
    answerRecovery(*s, false);
    CHECK_FALSE(test::exists(autosavePathFor(project)));
    CHECK_FALSE(s->document->dirty);
  }
  fs::remove_all(dir);
}

TEST_CASE("an unsaved project is autosaved to the state directory and offered at the next start") {
  const std::string dir = test::uiTempDir("untitled");
  ::setenv("XDG_STATE_HOME", dir.c_str(), 1);
  const std::string sidecar = dir + "/mountwise/untitled.autosave.json";
  CHECK(untitledAutosavePath() == sidecar);
  CHECK(autosavePathFor("") == sidecar);
  CHECK_FALSE(checkRecovery("").offer);
  Vec3 moved;
  {
    auto s = test::openState(test::assetPath("devices/example-n8.device.json"));
    s->document->path.clear(); // as the app opens the example: never saved
    s->autosaveClock.lastWrite = 0.0;
    setPosition(*s, 2, s->document->state.components[2].position + Vec3(0, 3, 0));
    moved = s->document->state.components[2].position;
    tickAutosave(*s, 1000.0);
    REQUIRE(s->autosaveTask.active());
    while (s->autosaveTask.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    tickAutosave(*s, 1001.0);
    CHECK_FALSE(s->statusIsError);
    CHECK(test::exists(sidecar));
  }
  {
    // The next start with no project: the unsaved work is offered and comes back, still unsaved.
    AppState s;
    offerRecovery(s);
    REQUIRE(s.recovery.open);
    CHECK(s.recovery.reason.find("unsaved project") != std::string::npos);
    answerRecovery(s, true);
    REQUIRE(s.document);
    CHECK(s.document->dirty);
    CHECK(s.document->path.empty());
    CHECK(s.document->state.components[2].position.isApprox(moved, 1e-9));
    // Saving it somewhere makes the untitled autosave obsolete.
    const std::string project = dir + "/kept.design.json";
    apply(s, defaultServices(), Action::FileSave); // never saved: asks where
    s.prompt.browser.name = project;               // a typed path
    submitPrompt(s, defaultServices());
    CHECK(s.document->path == project);
    CHECK_FALSE(s.document->dirty);
    CHECK_FALSE(test::exists(sidecar));
  }
  ::unsetenv("XDG_STATE_HOME");
  fs::remove_all(dir);
}
