#include "ui/jobs/jobs.h"

#include "ui/scene/scene_builder.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace mw::ui {
namespace {

bool haveDesign(const AppState& s) {
  return s.document && s.document->device && !s.document->device->components.empty() &&
         s.analysis.design.placements.size() == s.document->device->components.size();
}

// The analyses judge the document's own design, not the optimizer's preview or a drag in
// progress: wait for the check after the drag, and for the optimizer to pause or stop.
bool settled(const AppState& s) { return !s.checkPending && s.automatic != AutoState::Running; }

void pollExtras(AppState& s) {
  ExtrasState& x = s.extras;
  if (x.task.finished()) {
    DesignExtras d = x.task.take();
    if (x.requested == s.revision && !d.cancelled) { // still the current document
      x.data = std::move(d);
      x.revision = x.requested;
      x.componentCount = s.document ? s.document->componentCount() : 0;
      refreshHighlights(s);
    }
    x.requested = ~uint64_t(0);
  }
  if (x.task.active() || !settled(s) || x.revision == s.revision) return;
  if (!haveDesign(s)) {
    x.data = DesignExtras{};
    x.revision = s.revision;
    x.componentCount = s.document ? s.document->componentCount() : 0;
    return;
  }
  std::shared_ptr<const Device> dev = s.document->device;
  Design design = s.analysis.design;
  x.requested = s.revision;
  x.task.start([dev, design](const CancelToken& token) { return analyzeExtras(*dev, design, &token); });
}

void pollMap(AppState& s) {
  InsertionMapView& m = s.insertion;
  if (m.task.finished()) {
    InsertionMapResult r = m.task.take();
    if (m.open && m.requested == s.revision && m.requestedComponent == selectedComponent(s)) {
      m.result = std::move(r);
      m.component = m.requestedComponent;
      m.revision = m.requested;
      m.sphere = m.result.ok ? insertionSphere(m.result.map, glm::vec3(0.0f), 1.0f) : render::MeshData{};
      ++m.sphereRevision;
      s.requestRedraw(true);
    }
    m.requested = ~uint64_t(0);
    m.requestedComponent = -1;
  }
  if (!m.open || m.task.active() || !settled(s)) return;
  const int c = selectedComponent(s);
  if (c < 0 || !haveDesign(s) || (m.component == c && m.revision == s.revision)) return;
  std::shared_ptr<const Device> dev = s.document->device;
  Design design = s.analysis.design;
  m.requested = s.revision;
  m.requestedComponent = c;
  m.task.start([dev, design, c](const CancelToken& token) {
    return computeInsertionMap(*dev, design, c, 2.0, &token);
  });
}

void pollExport(AppState& s) {
  if (!s.exporter.active() || !s.exporter.poll()) return;
  ExportOutcome o = s.exporter.take();
  if (!o.ok) {
    s.setStatus("Export failed: " + o.message, true);
    return;
  }
  showExportPreview(s, std::move(o));
}

} // namespace

void startEnclosureImport(AppState& s, const std::string& path) {
  if (s.automatic == AutoState::Running) {
    s.setStatus("Pause the optimizer before changing the enclosure");
    return;
  }
  s.meshImport.path = path;
  s.meshImport.name = std::filesystem::path(path).stem().string();
  s.meshImport.task.start([path](const CancelToken&) { return loadEnclosure(path); });
  s.setStatus("Reading " + s.meshImport.name + " (a concave mesh is cut into keep-outs)...");
  s.requestRedraw();
}

namespace {
void pollEnclosureImport(AppState& s) {
  if (!s.meshImport.task.finished()) return;
  Result<Enclosure> enc = s.meshImport.task.take();
  if (!enc) {
    s.setStatus("Cannot use " + s.meshImport.path + " as the enclosure: " + enc.message(), true);
    return;
  }
  if (s.automatic == AutoState::Running || s.partEditor.open) {
    s.setStatus("The enclosure from " + s.meshImport.name +
                    " was not applied: the optimizer or the part editor is open",
                true);
    return;
  }
  if (!s.document) s.document = Document{};
  const bool first = !s.document->hasEnclosure;
  const size_t keepouts = enc.value().keepouts().size();
  s.history.record("Enclosure " + s.meshImport.name, *s.document);
  setEnclosure(*s.document, std::move(enc).value(), s.meshImport.name);
  s.document->dirty = true;
  documentChanged(s);
  if (first) frameScene(s);
  s.setStatus(
      "Enclosure " + s.meshImport.name +
      (keepouts ? " with " + std::to_string(keepouts) + " keep-out(s) where the mesh is concave" : ""));
}
} // namespace

void pollBackground(AppState& s) {
  pollEnclosureImport(s);
  pollExtras(s);
  pollMap(s);
  pollExport(s);
  if (s.exporter.active()) s.requestRedraw(); // the progress bar moves
}

bool backgroundBusy(const AppState& s) {
  if (s.exporter.active() || s.meshImport.task.active() || s.extras.task.active() ||
      s.insertion.task.active() || s.autosaveTask.active() || s.autosaveTask.retiredRunning() > 0)
    return true;
  if (!settled(s)) return false; // nothing will be requested until then
  if (haveDesign(s) && s.extras.revision != s.revision) return true;
  if (s.insertion.open && selectedComponent(s) >= 0 && haveDesign(s) &&
      (s.insertion.revision != s.revision || s.insertion.component != selectedComponent(s)))
    return true;
  return false;
}

bool waitForBackground(AppState& s, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    pollBackground(s);
    if (!backgroundBusy(s)) return true;
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<int> loosePartsShown(const AppState& s) {
  if (!s.document || s.automatic == AutoState::Running ||
      s.extras.componentCount != s.document->componentCount())
    return {};
  return s.extras.data.looseComponents();
}

void openInsertionMap(AppState& s) {
  if (!s.document || selectedComponent(s) < 0) {
    s.setStatus("Insertion directions: select a part first");
    return;
  }
  s.insertion.open = true;
  s.requestRedraw(true);
  pollMap(s);
  s.setStatus("Insertion directions of " + componentLabel(*s.document, selectedComponent(s)) +
              ": green is free, red blocked (click a green cell to go in that way)");
}

void closeInsertionMap(AppState& s) {
  s.insertion.open = false;
  s.insertion.task.reset(); // cancels; never waits for the worker (BackgroundTask retires it)
  s.insertion.requested = ~uint64_t(0);
  s.requestRedraw(true);
}

bool insertionSphereFrame(const AppState& s, glm::vec3& centre, float& radius) {
  const InsertionMapView& m = s.insertion;
  if (!m.open || !m.result.ok || m.component < 0 || m.component != selectedComponent(s) || s.anim.active ||
      s.preview.active || s.automatic == AutoState::Running)
    return false;
  glm::vec3 lo, hi;
  if (!componentBounds(s.scene, m.component, lo, hi)) return false;
  centre = 0.5f * (lo + hi);
  radius = 0.5f * glm::length(hi - lo) + 12.0f;
  return true;
}

Status startExport(AppState& s, const std::string& dir) {
  if (!s.document || !s.document->device) return Status::badInput("Add an enclosure first");
  if (s.exporter.active()) return Status::badInput("An export is already running");
  if (s.checkPending) documentChanged(s);
  if (!s.analysis.valid && !s.exportAnyway)
    return Status::badInput("The check reports " + std::to_string(s.analysis.report.issues.size()) +
                            " issue(s): fix the red parts first, or tick 'Export anyway'");
  Design design = s.analysis.design;
  design.device = s.document->device->name;
  Status st = s.exporter.start(*s.document->device, design, dir, !s.exportAnyway);
  if (st) s.setStatus("Exporting STL to " + dir + " ...");
  return st;
}

void showExportPreview(AppState& s, ExportOutcome o) {
  ExportPreview& p = s.preview;
  p.directory = o.directory;
  p.bodies = std::move(o.bodies);
  p.files = std::move(o.files);
  p.warnings = std::move(o.warnings);
  p.seconds = o.seconds;
  p.active = s.document && s.document->device;
  if (!p.active) return;
  stopAnimation(s);
  rebuildView(s);
  // Look down into the open box, keeping the heading.
  s.camera.setAngles(s.camera.yaw(), std::max(s.camera.pitch(), glm::radians(48.0f)));
  frameScene(s);
  size_t tris = 0;
  for (const auto& b : p.bodies) tris += b.triangles.size();
  char buf[96];
  std::snprintf(buf, sizeof buf, " (%zu bodies, %zu triangles, %.1f s)", p.bodies.size(), tris, p.seconds);
  std::string names;
  for (const auto& b : p.bodies)
    names += (names.empty() ? "" : ", ") + std::filesystem::path(b.file).filename().string();
  s.setStatus("Exported " + names + " to " + p.directory + buf);
}

void closeExportPreview(AppState& s) {
  if (!s.preview.active) return;
  s.preview.active = false;
  rebuildView(s);
  frameScene(s);
}

std::vector<ExportFileRow> otherExportFiles(const ExportPreview& p) {
  std::vector<ExportFileRow> out;
  for (const auto& f : p.files) {
    const std::string name = std::filesystem::path(f).filename().string();
    bool body = false;
    for (const auto& b : p.bodies) body |= std::filesystem::path(b.file).filename().string() == name;
    if (body) continue;
    ExportFileRow r;
    r.name = name;
    std::error_code ec;
    r.bytes = std::filesystem::file_size(f, ec);
    if (ec) r.bytes = 0;
    const std::string ext = std::filesystem::path(f).extension().string();
    r.what = ext == ".3mf" ? "every body laid out for the print bed" : "";
    out.push_back(std::move(r));
  }
  return out;
}

void setPreviewShowsParts(AppState& s, bool show) {
  s.preview.showParts = show;
  if (s.preview.active) rebuildView(s);
}

} // namespace mw::ui
