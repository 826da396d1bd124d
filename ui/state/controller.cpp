#include "ui/state/controller.h"

#include "core/io/bom.h"
#include "core/io/file_io.h"
#include "ui/jobs/jobs.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"
#include "ui/state/part_editor.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <filesystem>
#include <utility>

namespace mw::ui {
namespace {

bool hasDoc(const AppState& s) { return s.document.has_value(); }

void startNewDocument(AppState& s, const DocumentServices& services) {
  s.document = Document{};
  s.history.clear();
  s.selection.clear();
  s.infeasibleComponents.clear();
  s.hoveredItem = -1;
  stopAutomatic(s, false);
  stopAnimation(s);
  s.scene.clear();
  s.planNotice = PlanNotice{};
  refreshScene(s, services);
  frameScene(s);
  s.setStatus("New design: drag an enclosure from the palette into the workspace");
}

std::string stemOf(const std::string& path) {
  std::string n = std::filesystem::path(path).filename().string();
  for (const char* suf : {".design.json", ".device.json", ".json", ".csv"}) {
    const std::string x(suf);
    if (n.size() > x.size() && n.compare(n.size() - x.size(), x.size(), x) == 0)
      return n.substr(0, n.size() - x.size());
  }
  return n;
}

void openPrompt(AppState& s, Action purpose) {
  s.prompt = PathPrompt{};
  s.prompt.purpose = purpose;
  FileBrowser& b = s.prompt.browser;
  const std::string project = s.document ? s.document->path : std::string();
  const std::string examples = s.library.assetsDir.empty() ? std::string() : s.library.assetsDir + "/devices";
  const std::string docName = s.document && !project.empty() ? stemOf(project)
                              : s.document && s.document->name != "Untitled" && !s.document->name.empty()
                                  ? s.document->name
                                  : std::string("design");
  switch (purpose) {
  case Action::FileOpen:
    b.mode = BrowseMode::OpenFile;
    b.types = {{"Mountwise projects and devices (*.json)", {".json"}}, {"All files", {}}};
    browseTo(b, defaultFolder(project, s.recent, examples));
    break;
  case Action::FileSaveAs:
    b.mode = BrowseMode::SaveFile;
    b.types = {{"Mountwise project (*.design.json + *.device.json)", {".design.json"}}};
    browseTo(b, defaultFolder(project, s.recent));
    b.name = docName + ".design.json";
    break;
  case Action::ExportStl:
    b.mode = BrowseMode::ChooseFolder;
    browseTo(b, defaultFolder(project, s.recent));
    b.name = "export"; // a folder of its own: enclosure.stl, lid_K.stl, print.3mf
    break;
  case Action::ExportBom:
    b.mode = BrowseMode::SaveFile;
    b.types = {{"CSV (*.csv)", {".csv"}}};
    browseTo(b, defaultFolder(project, s.recent));
    b.name = docName + "-bom.csv";
    break;
  default:
    break;
  }
  s.requestRedraw();
}

void perform(AppState& s, const DocumentServices& services, Action a);

bool saveTo(AppState& s, const DocumentServices& services, const std::string& requested) {
  const std::string path = normalizeDesignPath(requested); // "robot" -> robot.design.json + robot.device.json
  Status st = services.save(*s.document, path);
  if (!st) {
    s.prompt.error = st.message();
    s.setStatus(st.message(), true);
    return false;
  }
  if (s.document->path != path) dropAutosave(s, s.document->path); // also the untitled one
  dropAutosave(s, path); // the project is now newer than any autosave of it
  s.autosavePath.clear();
  s.document->path = path;
  s.document->name = stemOf(path);
  s.document->dirty = false;
  s.prompt = PathPrompt{};
  rememberRecent(s.recent, path);
  s.setStatus("Saved " + path + " (and " + std::filesystem::path(devicePathFor(path)).filename().string() +
              ")");
  if (s.afterSave != Action::Count) { // the unsaved-changes question was answered Save
    const Action next = std::exchange(s.afterSave, Action::Count);
    perform(s, services, next);
  }
  return true;
}

void setView(AppState& s, float yawDeg, float pitchDeg) {
  s.camera.setAngles(glm::radians(yawDeg), glm::radians(pitchDeg));
  frameScene(s);
  updateGizmo(s); // screen-sized handles
}

void setTool(AppState& s, Tool t) {
  s.tool = t;
  if (t != Tool::Measure) s.measure = Measurement{};
  updateGizmo(s); // the selected part's widget follows the tool at once (issue 16, item 5)
  s.requestRedraw(true);
  if (t == Tool::Measure) s.setStatus("Measure: click two points on parts or walls");
}

// Performs an action whose unsaved-changes question, if any, has been answered.
void perform(AppState& s, const DocumentServices& services, Action a) {
  switch (a) {
  case Action::FileNew:
    startNewDocument(s, services);
    return;
  case Action::FileOpen:
    openPrompt(s, Action::FileOpen);
    return;
  case Action::Quit:
    s.quitRequested = true;
    return;
  default:
    return;
  }
}

} // namespace

bool Selection::contains(int component) const {
  return std::find(components.begin(), components.end(), component) != components.end();
}

bool isEnabled(const AppState& s, const DocumentServices& sv, Action a) {
  return disabledReason(s, sv, a)[0] == '\0';
}

const char* disabledReason(const AppState& s, const DocumentServices& sv, Action a) {
  if (const char* why = partEditorDisabledReason(s, a)) return why; // the part editor's rules while open
  const char* noDoc = "Start or open a design first";
  const char* busy = "Pause the optimizer first";
  const bool running = s.automatic == AutoState::Running;
  switch (a) {
  case Action::FileNew:
  case Action::Quit:
  case Action::ViewFit:
  case Action::ViewTop:
  case Action::ViewFront:
  case Action::ViewIso:
  case Action::ViewBack:
  case Action::ViewLeft:
  case Action::ViewRight:
  case Action::ViewBottom:
  case Action::ViewToggleOrtho:
  case Action::ViewToggleSnap:
  case Action::ViewToggleGrid:
  case Action::ViewTogglePaths:
  case Action::ViewToggleEnclosure:
  case Action::ViewToggleSweeps:
  case Action::HelpControls:
  case Action::HelpAbout:
    return "";
  case Action::ToolMeasure:
    return hasDoc(s) && s.document->device ? "" : "Add an enclosure first: there is nothing to measure";
  case Action::EditCopy:
    return s.selection.components.empty() ? "Select parts first" : "";
  case Action::EditDuplicate:
    if (running) return busy;
    return s.selection.components.empty() ? "Select parts first" : "";
  case Action::EditPaste:
    if (running) return busy;
    if (s.clipboard.empty()) return "Copy parts first (Ctrl+C)";
    return hasDoc(s) && s.document->device ? "" : "Add an enclosure first";
  case Action::EditSelectAll:
    return hasDoc(s) && s.document->componentCount() > 0 ? "" : "Add components first";
  case Action::ExportBom:
    if (!hasDoc(s) || !s.document->device) return noDoc;
    return s.document->componentCount() > 0 ? "" : "Add components first";
  case Action::FileOpen:
    return sv.open ? "" : "Reading device files is not connected in this build yet";
  case Action::FileSave:
  case Action::FileSaveAs:
    if (!hasDoc(s)) return noDoc;
    return sv.save ? "" : "Saving is not connected in this build yet";
  case Action::ExportStl:
    if (!hasDoc(s)) return noDoc;
    if (!s.document->hasEnclosure) return "Add an enclosure first";
    if (!ExportRunner::available())
      return "STL export needs CGAL: this build has none (install libcgal-dev and rebuild)";
    if (s.exporter.active()) return "An export is running";
    return running ? busy : "";
  case Action::Undo:
    if (running) return busy;
    return s.history.canUndo() ? "" : "Nothing to undo";
  case Action::Redo:
    if (running) return busy;
    return s.history.canRedo() ? "" : "Nothing to redo";
  case Action::ToolSelect:
    return "";
  case Action::ToolMove:
  case Action::ToolRotate:
    if (!hasDoc(s)) return noDoc;
    return running ? busy : "";
  case Action::Automatic:
    if (!hasDoc(s)) return noDoc;
    if (s.automatic != AutoState::Idle) return "The optimizer is already working";
    if (!s.document->hasEnclosure) return "Add an enclosure first";
    if (s.document->componentCount() == 0) return "Add components first";
    return "";
  case Action::PauseResume:
    return s.automatic == AutoState::Idle ? "Start automatic design first" : "";
  case Action::Stop:
    return s.automatic == AutoState::Idle ? "Start automatic design first" : "";
  case Action::Delete:
    if (running) return busy;
    return s.selection.components.empty() && s.selection.keepout < 0 ? "Select a component first" : "";
  case Action::Plan:
    if (!hasDoc(s)) return noDoc;
    if (running) return busy;
    if (!s.document->hasEnclosure) return "Add an enclosure first";
    return sv.plan ? "" : "Assembly planning is not connected in this build yet";
  case Action::Animate:
    if (!hasDoc(s)) return noDoc;
    if (running) return busy;
    return s.document->hasPlan ? "" : "Add components first";
  case Action::InsertionMap:
    if (s.insertion.open) return ""; // closing is always fine
    if (!hasDoc(s)) return noDoc;
    if (running) return busy;
    return selectedComponent(s) >= 0 ? "" : "Select one part first";
  case Action::Count:
    break;
  }
  return "Unknown action";
}

bool isChecked(const AppState& s, Action a) {
  switch (a) {
  case Action::ToolSelect:
    return s.tool == Tool::Select;
  case Action::ToolMove:
    return s.tool == Tool::Move;
  case Action::ToolRotate:
    return s.tool == Tool::Rotate;
  case Action::ToolMeasure:
    return s.tool == Tool::Measure;
  case Action::ViewToggleOrtho:
    return s.camera.orthographic();
  case Action::ViewToggleSnap:
    return s.view.snap;
  case Action::Automatic:
    return s.automatic != AutoState::Idle;
  case Action::PauseResume:
    return s.automatic == AutoState::Paused;
  case Action::Animate:
    return s.animating;
  case Action::InsertionMap:
    return s.insertion.open;
  case Action::ViewToggleGrid:
    return s.view.grid;
  case Action::ViewTogglePaths:
    return s.view.paths;
  case Action::ViewToggleEnclosure:
    return s.view.enclosure;
  case Action::ViewToggleSweeps:
    return s.view.sweeps;
  default:
    return false;
  }
}

void apply(AppState& s, const DocumentServices& sv, Action a) {
  if (a == Action::Count) return;
  if (const char* why = disabledReason(s, sv, a); why[0] != '\0') {
    s.setStatus(std::string(actionInfo(a).label) + ": " + why);
    return;
  }
  s.requestRedraw();
  if (applyPartEditorAction(s, a)) return;
  switch (a) {
  case Action::FileNew:
  case Action::FileOpen:
  case Action::Quit:
    if (s.document && s.document->dirty) {
      s.confirmDiscard = a;
      return;
    }
    perform(s, sv, a);
    return;
  case Action::FileSave:
    if (s.document->path.empty())
      openPrompt(s, Action::FileSaveAs);
    else
      saveTo(s, sv, s.document->path);
    return;
  case Action::FileSaveAs:
    openPrompt(s, Action::FileSaveAs);
    return;
  case Action::ExportStl:
    openPrompt(s, Action::ExportStl);
    return;
  case Action::Undo:
  case Action::Redo: {
    const bool undo = a == Action::Undo;
    const std::string label = undo ? s.history.undoLabel() : s.history.redoLabel();
    if (undo)
      s.history.undo(*s.document);
    else
      s.history.redo(*s.document);
    if (s.automatic == AutoState::Paused) s.document->syncFlags();
    s.document->dirty = true;
    refreshScene(s, sv);
    s.setStatus(std::string(undo ? "Undid " : "Redid ") + (label.empty() ? "edit" : label));
    return;
  }
  case Action::ToolSelect:
  case Action::ToolMove:
  case Action::ToolRotate:
  case Action::ToolMeasure:
    setTool(s, a == Action::ToolSelect   ? Tool::Select
               : a == Action::ToolMove   ? Tool::Move
               : a == Action::ToolRotate ? Tool::Rotate
                                         : Tool::Measure);
    return;
  case Action::Automatic: {
    Status st = startAutomatic(s);
    if (!st) {
      s.setStatus(st.message(), true);
      return;
    }
    s.setStatus("Automatic design running: the workspace shows the best design so far");
    return;
  }
  case Action::PauseResume:
    if (s.automatic == AutoState::Running)
      pauseAutomatic(s);
    else
      resumeAutomatic(s);
    return;
  case Action::Stop:
    stopAutomatic(s, true);
    s.setStatus("Stopped the optimizer: its best design so far is in the workspace (Undo brings back yours)");
    return;
  case Action::Delete:
    if (s.selection.keepout >= 0) {
      (void)removeKeepout(s, s.selection.keepout);
      return;
    }
    removeComponents(s, s.selection.components);
    return;
  case Action::EditCopy:
    copySelection(s);
    return;
  case Action::EditPaste:
    pasteClipboard(s);
    return;
  case Action::EditDuplicate:
    duplicateSelection(s);
    return;
  case Action::EditSelectAll:
    selectAll(s);
    return;
  case Action::ExportBom:
    openPrompt(s, Action::ExportBom);
    return;
  case Action::Plan: {
    if (s.checkPending) documentChanged(s);
    const Document before = *s.document;
    PlanOutcome outcome;
    Status st = sv.plan(*s.document, outcome);
    if (!st) {
      *s.document = before; // a failed plan leaves the layout as it was
      s.planNotice.show = !outcome.found && !outcome.summary.empty();
      s.planNotice.outcome = outcome;
      s.setStatus(st.message(), true);
      return;
    }
    s.planNotice = PlanNotice{};
    s.history.record("Plan the assembly", before);
    s.document->dirty = true;
    refreshScene(s, sv);
    s.setStatus(outcome.summary.empty() ? std::string("Planned the assembly")
                                        : outcome.summary + " (Ctrl+Z undoes)",
                outcome.checkIssues > 0);
    return;
  }
  case Action::InsertionMap:
    if (s.insertion.open)
      closeInsertionMap(s);
    else
      openInsertionMap(s);
    return;
  case Action::Animate:
    if (s.anim.active)
      stopAnimation(s);
    else
      startAnimation(s);
    return;
  case Action::ViewFit:
    frameScene(s);
    return;
  case Action::ViewTop:
    setView(s, -90.0f, 89.0f);
    return;
  case Action::ViewFront:
    setView(s, -90.0f, 0.0f);
    return;
  case Action::ViewIso:
    setView(s, -60.0f, 28.0f);
    return;
  case Action::ViewBack:
    setView(s, 90.0f, 0.0f);
    return;
  case Action::ViewLeft:
    setView(s, 180.0f, 0.0f);
    return;
  case Action::ViewRight:
    setView(s, 0.0f, 0.0f);
    return;
  case Action::ViewBottom:
    setView(s, -90.0f, -89.0f);
    return;
  case Action::ViewToggleOrtho:
    s.camera.setOrthographic(!s.camera.orthographic());
    updateGizmo(s);
    s.requestRedraw(true);
    s.setStatus(s.camera.orthographic() ? "Orthographic view (5: perspective)"
                                        : "Perspective view (5: orthographic)");
    return;
  case Action::ViewToggleSnap:
    s.view.snap = !s.view.snap;
    s.setStatus(s.view.snap
                    ? "Snapping on: moved parts go flush with walls and parts within 3 mm (Alt: not now)"
                    : "Snapping off");
    return;
  case Action::ViewToggleGrid:
    s.view.grid = !s.view.grid;
    s.sceneDirty = true;
    return;
  case Action::ViewTogglePaths:
    s.view.paths = !s.view.paths;
    s.sceneDirty = true;
    return;
  case Action::ViewToggleEnclosure:
    s.view.enclosure = !s.view.enclosure;
    s.sceneDirty = true;
    return;
  case Action::ViewToggleSweeps:
    s.view.sweeps = !s.view.sweeps;
    refreshHighlights(s);
    return;
  case Action::HelpControls:
    s.showControls = true;
    return;
  case Action::HelpAbout:
    s.showAbout = true;
    return;
  case Action::Count:
    return;
  }
}

void submitPrompt(AppState& s, const DocumentServices& sv) {
  const Action purpose = s.prompt.purpose;
  const std::string path = s.prompt.path();
  std::error_code ec;
  if (path.empty()) {
    s.prompt.error = purpose == Action::FileOpen ? "Pick a file" : "Type a name";
    s.requestRedraw();
    return;
  }
  // A folder typed or picked in a file dialog: go there.
  if (purpose != Action::ExportStl && std::filesystem::is_directory(path, ec)) {
    browseTo(s.prompt.browser, path);
    s.prompt.browser.name.clear();
    s.prompt.error.clear();
    s.requestRedraw();
    return;
  }
  switch (purpose) {
  case Action::FileOpen: {
    if (!sv.open) return;
    auto doc = sv.open(path);
    if (!doc) {
      s.prompt.error = doc.message();
      s.setStatus(doc.message(), true);
      return;
    }
    s.document = std::move(doc).value();
    if (s.document->path.empty()) s.document->path = path;
    s.history.clear();
    s.selection.clear();
    s.infeasibleComponents.clear();
    stopAutomatic(s, false);
    stopAnimation(s);
    s.prompt = PathPrompt{};
    s.planNotice = PlanNotice{};
    rememberRecent(s.recent, path);
    refreshScene(s, sv);
    frameScene(s);
    s.setStatus("Opened " + path + (s.document->openNotice.empty() ? "" : "; " + s.document->openNotice),
                !s.document->openNotice.empty());
    offerRecovery(s);
    return;
  }
  case Action::FileSaveAs:
  case Action::ExportBom: {
    if (!s.document) return;
    // Replacing another file is asked once (the document's own file is simply saved again).
    const bool own = purpose == Action::FileSaveAs && path == s.document->path;
    if (!own && std::filesystem::exists(path, ec) && s.prompt.overwrite != path) {
      s.prompt.overwrite = path;
      s.prompt.error = std::filesystem::path(path).filename().string() + " exists: press " +
                       (purpose == Action::ExportBom ? "Export" : "Save") + " again to replace it";
      s.requestRedraw();
      return;
    }
    if (purpose == Action::FileSaveAs) {
      if (sv.save) saveTo(s, sv, path);
      return;
    }
    Status st = exportBom(s, path);
    if (!st) {
      s.prompt.error = st.message();
      s.setStatus(st.message(), true);
      return;
    }
    s.prompt = PathPrompt{};
    return;
  }
  case Action::ExportStl: {
    if (!s.document) return;
    Status st = startExport(s, path);
    if (!st) {
      s.prompt.error = st.message();
      s.setStatus(st.message(), true);
      return;
    }
    s.prompt = PathPrompt{};
    return;
  }
  default:
    s.prompt = PathPrompt{};
    return;
  }
}

void cancelPrompt(AppState& s) {
  s.prompt.purpose = Action::Count;
  s.prompt.error.clear();
  s.afterSave = Action::Count; // the action that waited for this save is off too
  s.requestRedraw();
}

void answerUnsaved(AppState& s, const DocumentServices& sv, UnsavedAnswer answer) {
  const Action a = s.confirmDiscard;
  s.confirmDiscard = Action::Count;
  s.requestRedraw();
  if (answer == UnsavedAnswer::Cancel || a == Action::Count) return;
  if (answer == UnsavedAnswer::Save) {
    if (!s.document || !s.document->device) { // nothing that can be saved: nothing is lost either
      perform(s, sv, a);
      return;
    }
    if (s.document->path.empty()) { // Save As first, then the action
      s.afterSave = a;
      openPrompt(s, Action::FileSaveAs);
      return;
    }
    if (sv.save && saveTo(s, sv, s.document->path)) perform(s, sv, a);
    return;
  }
  // Discarded on purpose: the autosave of these changes must not come back at the next start.
  if (s.document) dropAutosave(s, s.document->path);
  perform(s, sv, a);
}

void answerDiscard(AppState& s, const DocumentServices& sv, bool discard) {
  answerUnsaved(s, sv, discard ? UnsavedAnswer::Discard : UnsavedAnswer::Cancel);
}

Status exportBom(AppState& s, const std::string& path) {
  if (!s.document || !s.document->device) return Status::badInput("Add an enclosure and parts first");
  Status st = writeFileAtomic(path, bomCsv(billOfMaterials(*s.document->device)));
  if (!st) return st;
  rememberRecent(s.recent, path);
  s.setStatus("Wrote the bill of materials to " + path);
  return Status::ok();
}

void dropPart(AppState& s, const DocumentServices& sv, const PartInfo& part, const glm::vec3& where) {
  if (!sv.addPart) {
    s.setStatus("Adding '" + part.name +
                "' needs the device model, which is not connected in this build yet");
    return;
  }
  if (s.automatic == AutoState::Running) {
    s.setStatus("Pause the optimizer before adding parts");
    return;
  }
  if (s.partEditor.open) {
    s.setStatus("Close the part editor to add parts to the design");
    return;
  }
  if (!s.document) startNewDocument(s, sv);
  Document before = *s.document;
  Status st = sv.addPart(*s.document, part, where);
  if (!st) {
    s.setStatus(st.message(), true);
    return;
  }
  s.history.record("Add " + part.name, before);
  s.document->dirty = true;
  if (part.kind == PartKind::Enclosure) s.document->hasEnclosure = true;
  const bool first = !before.hasEnclosure && part.kind == PartKind::Enclosure;
  refreshScene(s, sv);
  if (first) frameScene(s);
  if (part.kind == PartKind::Component && s.document->componentCount() > 0)
    selectComponent(s, s.document->componentCount() - 1);
  if (isKeepoutEntry(part)) // the new keep-out, with its widget: where it goes next is a drag away
    selectKeepout(s, int(s.document->device->enclosure.keepouts().size()) - 1);
  const std::string notice = std::move(s.document->dropNotice);
  s.document->dropNotice.clear();
  s.setStatus("Added " + part.name + (notice.empty() ? "" : ": " + notice) +
              (s.analysis.valid ? "" : "  (red parts are in conflict: hover them to see why)"));
}

void refreshScene(AppState& s, const DocumentServices&) { documentChanged(s, true); }

void applyHighlights(Scene& scene, const Selection& sel, int hovered, const std::vector<int>& infeasible,
                     const std::vector<int>& costly, const std::vector<int>& loose) {
  for (size_t i = 0; i < scene.items.size(); ++i) {
    SceneItem& it = scene.items[i];
    // Drawn in their own colours; showCollidingSweeps / showAccessCorridors show them.
    if (it.role == ItemRole::Sweep || it.role == ItemRole::Corridor) {
      it.highlight = Highlight::None;
      continue;
    }
    if (it.role == ItemRole::Keepout) { // its own colour; the view brightens its edges
      it.highlight = it.sub == sel.keepout ? Highlight::Selected
                     : int(i) == hovered   ? Highlight::Hovered
                                           : Highlight::None;
      continue;
    }
    const bool isEnclosure = it.role == ItemRole::Enclosure || it.role == ItemRole::Printed;
    Highlight h = Highlight::None;
    if ((it.role == ItemRole::Component || it.role == ItemRole::Port || it.role == ItemRole::Fastener) &&
        std::find(loose.begin(), loose.end(), it.owner) != loose.end())
      h = Highlight::Loose;
    if (!isEnclosure && std::find(costly.begin(), costly.end(), it.owner) != costly.end())
      h = Highlight::Costly;
    if (!isEnclosure && std::find(infeasible.begin(), infeasible.end(), it.owner) != infeasible.end())
      h = Highlight::Infeasible;
    // Selection wins over infeasible: the user is working on that part and needs to see which it is.
    if ((isEnclosure && sel.enclosure) || (!isEnclosure && it.owner >= 0 && sel.contains(it.owner)))
      h = Highlight::Selected;
    else if (int(i) == hovered && h == Highlight::None)
      h = Highlight::Hovered;
    it.highlight = h;
  }
  // Hovering one piece of a component highlights all of it.
  if (hovered >= 0 && size_t(hovered) < scene.items.size() && scene.items[size_t(hovered)].owner >= 0) {
    const int owner = scene.items[size_t(hovered)].owner;
    for (auto& it : scene.items)
      if (it.owner == owner && it.role != ItemRole::Enclosure && it.role != ItemRole::Sweep &&
          it.role != ItemRole::Corridor && it.highlight == Highlight::None)
        it.highlight = Highlight::Hovered;
  }
  ++scene.revision;
}

void frameScene(AppState& s) {
  glm::vec3 lo, hi;
  if (!s.scene.bounds(lo, hi)) {
    lo = glm::vec3(-100.0f, -100.0f, 0.0f); // a 200 mm work area: the size of a small robot
    hi = glm::vec3(100.0f, 100.0f, 60.0f);
  }
  s.camera.fitToBounds(lo, hi);
  s.requestRedraw(true);
}

} // namespace mw::ui
