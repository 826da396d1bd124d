#include "ui/state/autosave.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "ui/state/app_state.h"
#include "ui/state/editing.h"

#include <chrono>
#include <cstdlib>
#include <ctime>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "mountwise-autosave/1";

std::optional<fs::file_time_type> mtime(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return std::nullopt;
  auto t = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return t;
}

std::string clockText(fs::file_time_type t) {
  // file_time_type's clock has no portable to_time_t in C++17: go through the offset to now.
  const auto sys =
      std::chrono::system_clock::now() +
      std::chrono::duration_cast<std::chrono::system_clock::duration>(t - fs::file_time_type::clock::now());
  const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
  std::tm tm{};
  localtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

} // namespace

std::string untitledAutosavePath() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return std::string(state) + "/mountwise/untitled.autosave.json";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.local/state/mountwise/untitled.autosave.json";
  return {};
}

std::string autosavePathFor(const std::string& projectPath) {
  return projectPath.empty() ? untitledAutosavePath() : projectPath + ".autosave.json";
}

Result<std::string> autosaveText(const Document& doc, const std::string& projectPath) {
  if (!doc.device) return Status::badInput("nothing to autosave: no enclosure");
  const Device& dev = *doc.device;
  Design design = realizeDesign(dev, doc.state);
  design.device = dev.name;
  design.stats.method = "manual";
  json::Value root = json::Value::object();
  root.set("format", kFormat);
  root.set("project", projectPath);
  root.set("name", doc.name);
  root.set("device", deviceToJson(dev));
  root.set("design", designToJson(design, dev));
  root.set("strict", doc.strict); // the project file's setting (ui/state/project_settings.h)
  return json::write(root);
}

Status writeAutosave(const Document& doc, const std::string& projectPath, const std::string& autosavePath) {
  auto text = autosaveText(doc, projectPath);
  if (!text) return text.status();
  if (projectPath.empty()) { // the untitled sidecar lives in the user's state directory
    std::error_code ec;
    fs::create_directories(fs::path(autosavePath).parent_path(), ec);
    if (ec)
      return Status::error(ErrorKind::Io, "cannot create '" + fs::path(autosavePath).parent_path().string() +
                                              "': " + ec.message());
  }
  return writeFileAtomic(autosavePath, text.value());
}

Result<Document> readAutosave(const std::string& path) {
  auto text = readFile(path);
  if (!text) return text.status();
  auto root = json::parse(text.value());
  if (!root) return Status::badInput(path + ": " + root.message());
  const json::Value* fmt = root->isObject() ? root->find("format") : nullptr;
  if (!fmt || !fmt->isString() || fmt->asString() != kFormat)
    return Status::badInput(path + ": not a Mountwise autosave (format '" + std::string(kFormat) + "')");
  const json::Value* devJ = root->find("device");
  const json::Value* desJ = root->find("design");
  if (!devJ || !desJ) return Status::badInput(path + ": the autosave lacks its device or design");
  auto dev = parseDevice(*devJ);
  if (!dev) return Status::badInput(path + ": device: " + dev.message());
  auto des = parseDesign(*desJ, dev.value());
  if (!des) return Status::badInput(path + ": design: " + des.message());
  Document doc;
  doc.device = std::make_shared<Device>(std::move(dev).value());
  doc.state = stateFromDesign(*doc.device, des.value());
  const json::Value* project = root->find("project");
  doc.path = project && project->isString() ? project->asString() : std::string();
  const json::Value* name = root->find("name");
  doc.name = name && name->isString() ? name->asString() : doc.device->name;
  const json::Value* strict = root->find("strict");
  if (strict && !strict->isBool()) return Status::badInput(path + ": strict: expected true or false");
  if (strict) doc.strict = strict->asBool();
  doc.enclosureName = "recovered";
  doc.dirty = true;
  doc.syncFlags();
  return doc;
}

void removeAutosave(const std::string& projectPath) {
  const std::string path = autosavePathFor(projectPath);
  if (path.empty()) return;
  std::error_code ec;
  fs::remove(path, ec);
}

void dropAutosave(AppState& s, const std::string& projectPath) {
  if (s.autosaveTask.active()) {
    // Not waited for: a write still under way sees the cancel and removes what it wrote.
    s.autosaveTask.reset();
    s.autosavePath.clear();
  }
  removeAutosave(projectPath);
}

bool AutosaveClock::due(double now, bool hasTarget, bool dirty, uint64_t revision) const {
  return hasTarget && dirty && revision != writtenRevision && now - lastWrite >= interval;
}

bool shouldOfferRecovery(std::optional<fs::file_time_type> project,
                         std::optional<fs::file_time_type> autosave) {
  if (!autosave) return false;
  if (!project) return true;
  return *autosave > *project;
}

RecoveryOffer checkRecovery(const std::string& projectPath) {
  RecoveryOffer r;
  r.projectPath = projectPath;
  r.autosavePath = autosavePathFor(projectPath);
  const auto a = mtime(r.autosavePath);
  if (!a) {
    r.reason = projectPath.empty() ? "no autosave of an unsaved project" : "no autosave";
    return r;
  }
  if (projectPath.empty()) { // never saved: there is no project to compare with
    if (auto doc = readAutosave(r.autosavePath); !doc) {
      r.reason = "the autosave cannot be read: " + doc.message();
      return r;
    }
    r.offer = true;
    r.reason = "An autosave of an unsaved project from " + clockText(*a);
    return r;
  }
  // The project's newest file: the design and its device.
  auto p = mtime(projectPath);
  if (auto d = mtime(devicePathFor(projectPath)); d && (!p || *d > *p)) p = d;
  if (!shouldOfferRecovery(p, a)) {
    r.reason = "the project was saved after the autosave";
    return r;
  }
  if (auto doc = readAutosave(r.autosavePath); !doc) {
    r.reason = "the autosave cannot be read: " + doc.message();
    return r;
  }
  r.offer = true;
  r.reason = "An autosave from " + clockText(*a) + " is newer than the project" +
             (p ? " (saved " + clockText(*p) + ")" : std::string(" (its files are missing)"));
  return r;
}

void tickAutosave(AppState& s, double now) {
  if (s.autosaveTask.finished()) {
    Status st = s.autosaveTask.take();
    if (!st) s.setStatus("Autosave failed: " + st.message(), true);
  }
  // One write at a time, a cancelled one included (it may still remove its file).
  if (s.autosaveTask.active() || s.autosaveTask.retiredRunning() > 0 || !s.document || !s.document->device ||
      s.recovery.open)
    return;
  const Document& doc = *s.document;
  const std::string project = doc.path, path = autosavePathFor(doc.path);
  if (!s.autosaveClock.due(now, !path.empty(), doc.dirty, s.revision)) return;
  s.autosaveClock.wrote(now, s.revision);
  s.autosavePath = path;
  Document copy = doc; // shares the immutable device; the state is copied
  s.autosaveTask.start([copy, project, path](const CancelToken& token) {
    if (token.cancelled()) return Status::ok();
    Status st = writeAutosave(copy, project, path);
    // Dropped meanwhile (the project was saved): the UI thread removed the sidecar without waiting
    // for this write, which may have renamed its file into place after that; remove it again.
    if (token.cancelled()) {
      std::error_code ec;
      fs::remove(path, ec);
    }
    return st;
  });
}

void offerRecovery(AppState& s, bool allowed) {
  s.recovery = RecoveryPrompt{};
  if (!allowed) return;
  // An unsaved workspace (the example, or none) offers the untitled autosave.
  const RecoveryOffer o = checkRecovery(s.document ? s.document->path : std::string());
  if (!o.offer) return;
  s.recovery.open = true;
  s.recovery.projectPath = o.projectPath;
  s.recovery.autosavePath = o.autosavePath;
  s.recovery.reason = o.reason;
  s.requestRedraw();
}

void answerRecovery(AppState& s, bool recover) {
  const RecoveryPrompt r = s.recovery;
  s.recovery = RecoveryPrompt{};
  s.requestRedraw();
  if (r.autosavePath.empty()) return;
  if (!recover) {
    std::error_code ec;
    fs::remove(r.autosavePath, ec);
    s.setStatus("Discarded the autosave; the project is as it was saved");
    return;
  }
  auto doc = readAutosave(r.autosavePath);
  if (!doc) {
    s.setStatus("Cannot recover: " + doc.message(), true);
    return;
  }
  Document before = s.document ? *s.document : Document{};
  const bool hadDoc = s.document.has_value();
  s.document = std::move(doc).value();
  if (s.document->path.empty()) s.document->path = r.projectPath;
  s.history.clear();
  if (hadDoc) s.history.record("Recover the autosave", before); // Undo goes back to the saved project
  s.selection.clear();
  documentChanged(s);
  s.setStatus(
      "Recovered the autosave: unsaved changes are back (Ctrl+S keeps them, Ctrl+Z shows the saved project)");
}

} // namespace mw::ui
