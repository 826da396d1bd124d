// The UI's background work without a display: autosave and the recovery decision, Plan on a
// hand-made layout, the rattle / tool-access analysis, the insertion-direction map, and the STL
// export with its preview. Each worker is polled the way the frame loop polls it; a poll must
// never block.
#include "tests/test_common.h"

#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "ui/autosave.h"
#include "ui/background.h"
#include "ui/controller.h"
#include "ui/design_analyses.h"
#include "ui/document.h"
#include "ui/editing.h"
#include "ui/jobs.h"
#include "ui/scene_builder.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <chrono>
#include <filesystem>
#include <thread>
#include <unistd.h>

using namespace mw;
using namespace mw::ui;
namespace fs = std::filesystem;

namespace {

std::string dataPath(const std::string& rel) {
  return (fs::path(__FILE__).parent_path() / "data" / rel).string();
}

std::string tempDir(const char* name) {
  auto d = fs::temp_directory_path() / ("mw_ui_bg_" + std::string(name) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::unique_ptr<AppState> openState(const std::string& path) {
  auto s = std::make_unique<AppState>();
  auto doc = openDocument(path);
  REQUIRE(doc);
  s->document = std::move(doc).value();
  s->camera.setViewport(1000, 800);
  refreshScene(*s, defaultServices());
  return s;
}

Highlight highlightOf(const AppState& s, int component) {
  for (const auto& it : s.scene.items)
    if (it.owner == component && it.role == ItemRole::Component) return it.highlight;
  return Highlight::None;
}

// Polls like the frame loop (every poll timed) until nothing computes.
void pump(AppState& s, double seconds = 60.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    const auto t0 = std::chrono::steady_clock::now();
    pollBackground(s);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(250)); // never waits on a worker
    if (!backgroundBusy(s)) return;
    REQUIRE(std::chrono::steady_clock::now() < end);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

} // namespace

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

// ---- Autosave and recovery ----------------------------------------------------------------------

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
  const std::string dir = tempDir("recovery");
  auto s = openState(test::assetPath("devices/example-n8.device.json"));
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
  const std::string dir = tempDir("autosave");
  const std::string project = dir + "/proj.design.json";
  {
    auto s = openState(test::assetPath("devices/example-n8.device.json"));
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
    auto s = openState(project);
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
    auto s = openState(project);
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
  const std::string dir = tempDir("untitled");
  ::setenv("XDG_STATE_HOME", dir.c_str(), 1);
  const std::string sidecar = dir + "/mountwise/untitled.autosave.json";
  CHECK(untitledAutosavePath() == sidecar);
  CHECK(autosavePathFor("") == sidecar);
  CHECK_FALSE(checkRecovery("").offer);
  Vec3 moved;
  {
    auto s = openState(test::assetPath("devices/example-n8.device.json"));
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
    s.prompt.path = project;
    submitPrompt(s, defaultServices());
    CHECK(s.document->path == project);
    CHECK_FALSE(s.document->dirty);
    CHECK_FALSE(test::exists(sidecar));
  }
  ::unsetenv("XDG_STATE_HOME");
  fs::remove_all(dir);
}

// ---- Plan ----------------------------------------------------------------------------------------

TEST_CASE("Plan fixes the order and paths of a hand-made layout, undoably") {
  auto s = openState(test::assetPath("devices/example-n8.device.json"));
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
  auto s = openState(test::assetPath("devices/example-n8.device.json"));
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

// ---- Rattle and tool access -----------------------------------------------------------------------

TEST_CASE("after the check, loose parts turn yellow with a reason; tool access issues are listed") {
  auto s = openState(dataPath("rattle.device.json"));
  REQUIRE(s->analysis.valid); // valid for the checker, yet a part is loose
  pump(*s);
  const int lipo = s->document->device->indexOf("lipo_1000mah");
  REQUIRE(lipo >= 0);
  REQUIRE(s->extras.data.ran);
  if (!s->extras.data.immobilizationAvailable) {
    WARN("no LP solver in this build: the rattle check is unavailable");
    return;
  }
  const auto loose = loosePartsShown(*s);
  CHECK(std::find(loose.begin(), loose.end(), lipo) != loose.end());
  CHECK(highlightOf(*s, lipo) == Highlight::Loose);
  const int uno = s->document->device->indexOf("arduino_uno");
  CHECK(std::find(loose.begin(), loose.end(), uno) == loose.end()); // screwed down
  CHECK_FALSE(s->extras.data.toolIssues.empty());
  REQUIRE(s->extras.data.looseOf(lipo));
  CHECK(looseText(*s->extras.data.looseOf(lipo)).find("can") == 0);

  // Selection wins over yellow; an edit re-runs the analysis for the new revision.
  selectComponent(*s, lipo);
  CHECK(highlightOf(*s, lipo) == Highlight::Selected);
  const uint64_t rev = s->extras.revision;
  setPosition(*s, uno, s->document->state.components[size_t(uno)].position + Vec3(0.5, 0, 0));
  CHECK(backgroundBusy(*s));
  pump(*s);
  CHECK(s->extras.revision != rev);
  CHECK(s->extras.revision == s->revision);

  // The example has every part screwed to its mount: nothing rattles.
  auto e = openState(test::assetPath("devices/example-n8.device.json"));
  pump(*e);
  CHECK(loosePartsShown(*e).empty());
}

// ---- Insertion-direction map ---------------------------------------------------------------------

TEST_CASE("the insertion map of the selected part: computed off-thread, follows the selection") {
  auto s = openState(test::assetPath("devices/example-n8.device.json"));
  CHECK_FALSE(isEnabled(*s, defaultServices(), Action::InsertionMap)); // nothing selected
  const int c = s->document->device->indexOf("part05");
  selectComponent(*s, c);
  apply(*s, defaultServices(), Action::InsertionMap);
  REQUIRE(s->insertion.open);
  CHECK(isChecked(*s, Action::InsertionMap));
  pump(*s);
  const InsertionMapResult& r = s->insertion.result;
  REQUIRE(r.ok);
  CHECK(s->insertion.component == c);
  CHECK(r.map.rows == 90);
  CHECK(r.map.cols == 180);
  CHECK(r.map.freeCount() > 0);
  CHECK(r.map.freeCount() < int(r.map.cells.size()));
  CHECK(r.currentStatus == DirectionStatus::Free); // the valid design's own approach
  bool partBlocked = false;
  for (const auto& cell : r.map.cells) partBlocked |= cell.status == DirectionStatus::Part;
  CHECK(partBlocked); // part07 goes in before it
  CHECK(s->insertion.sphere.triangleCount() == size_t(2 * r.map.rows * r.map.cols));
  glm::vec3 centre;
  float radius = 0;
  CHECK(insertionSphereFrame(*s, centre, radius));
  CHECK(radius > 12.0f);
  CHECK(cellText(r.map, r.map.bestCell(*s->document->device), *s->document->device).find("free") !=
        std::string::npos);

  // Going in along the most open direction keeps the design valid, and the map follows the edit.
  const DirectionCell& best = r.map.cells[size_t(r.map.bestCell(*s->document->device))];
  setApproach(*s, c, best.alpha, best.beta);
  pump(*s);
  CHECK(s->analysis.valid);
  CHECK(s->insertion.revision == s->revision);
  CHECK(s->insertion.result.currentStatus == DirectionStatus::Free);

  // Another part: the map follows the selection.
  const int other = s->document->device->indexOf("part06");
  selectComponent(*s, other);
  pump(*s);
  CHECK(s->insertion.component == other);
  apply(*s, defaultServices(), Action::InsertionMap);
  CHECK_FALSE(s->insertion.open);
  CHECK_FALSE(insertionSphereFrame(*s, centre, radius));
}

TEST_CASE("the insertion sphere faces outward and puts a direction where the part comes from") {
  InsertionMap m;
  m.rows = 6;
  m.cols = 12;
  m.cells.resize(72);
  m.cells[0].status = DirectionStatus::Free; // travel direction near straight down
  const render::MeshData md = insertionSphere(m, glm::vec3(0.0f), 1.0f);
  REQUIRE(md.triangleCount() == 2u * 72u);
  CHECK(md.colors.size() == md.positions.size());
  int outward = 0, degenerate = 0;
  for (size_t t = 0; t < md.indices.size(); t += 3) {
    const glm::vec3 a = md.positions[md.indices[t]], b = md.positions[md.indices[t + 1]],
                    c = md.positions[md.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-6f) {
      ++degenerate;
      continue;
    }
    outward += glm::dot(n, a + b + c) > 0;
  }
  CHECK(outward + degenerate == int(md.triangleCount()));
  // Cell 0 travels down: it sits at the top of the sphere.
  CHECK(md.positions[0].z > 0.9f);
  CHECK(cellOf(m, -kPi / 2 + 0.01, 0.0) / m.cols == 0);
  CHECK(cellOf(m, kPi / 2 - 0.01, 0.0) / m.cols == m.rows - 1);
}

// ---- Export ---------------------------------------------------------------------------------------

TEST_CASE("Export STL runs on a worker, writes the files and shows them; an edit closes the preview") {
  auto s = openState(test::assetPath("devices/example-n8.device.json"));
  if (!ExportRunner::available()) {
    CHECK_FALSE(isEnabled(*s, defaultServices(), Action::ExportStl));
    CHECK(std::string(disabledReason(*s, defaultServices(), Action::ExportStl)).find("CGAL") !=
          std::string::npos);
    WARN("no CGAL in this build: the export part of this test is skipped");
    return;
  }
  const std::string dir = tempDir("export");
  apply(*s, defaultServices(), Action::ExportStl);
  REQUIRE(s->prompt.purpose == Action::ExportStl);
  s->prompt.path = dir + "/out";
  submitPrompt(*s, defaultServices());
  CHECK_FALSE(s->prompt.isOpen());
  CHECK(s->exporter.active());
  CHECK_FALSE(isEnabled(*s, defaultServices(), Action::ExportStl)); // one at a time
  // The UI keeps working while it runs: an edit goes through at once.
  pump(*s, 300.0);
  CHECK_FALSE(s->statusIsError);
  REQUIRE(s->preview.active);
  REQUIRE(s->preview.bodies.size() >= 2);
  CHECK(s->preview.bodies[0].name == "enclosure");
  CHECK(s->preview.bodies[1].name == "lid_0");
  CHECK(s->preview.bodies[0].pieces == 1);
  CHECK(s->preview.bodies[0].volume > 0);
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
