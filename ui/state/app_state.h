// Everything the shell knows between frames, in one struct owned by the UI thread: the document,
// undo, the tool, selection and highlight state, the camera, the parts library, prompts and the
// status line. Pure logic (render/camera.h is math only): tests drive it without a display.
#pragma once

#include "render/math/camera.h"
#include "render/math/mesh_data.h"
#include "ui/jobs/automatic.h"
#include "ui/jobs/background.h"
#include "ui/jobs/design_analyses.h"
#include "ui/jobs/export_runner.h"
#include "ui/scene/animation.h"
#include "ui/scene/gizmo.h"
#include "ui/scene/measure.h"
#include "ui/scene/part_library.h"
#include "ui/scene/scene.h"
#include "ui/state/actions.h"
#include "ui/state/autosave.h"
#include "ui/state/document.h"
#include "ui/state/file_browser.h"
#include "ui/state/part_editor_state.h"
#include "ui/state/undo_history.h"

#include <optional>
#include <string>
#include <vector>

namespace mw::ui {

enum class Tool { Select, Move, Rotate, Measure };

// Automatic design mode (the optimizer job).
enum class AutoState { Idle, Running, Paused };

struct ViewSettings {
  bool grid = true;
  bool paths = true;
  bool enclosure = true;
  bool sweeps = true; // the colliding swept volume of the selected or hovered red part
  bool snap = true;   // a dragged part snaps to walls and the faces of other parts (Alt: not now)
};

// A copied part (Edit > Copy): the component as the device has it and its pose.
struct ClipboardPart {
  Component component;
  ComponentState state;
};

// The Open / Save As / Export dialog: the in-app file browser and what it is for.
struct PathPrompt {
  Action purpose = Action::Count; // Count: closed
  FileBrowser browser;
  std::string error;     // shown under the field after a failed attempt
  std::string overwrite; // a Save over this existing file was asked once: the next one replaces it
  bool isOpen() const { return purpose != Action::Count; }
  std::string path() const { return chosenPath(browser); }
};

struct Selection {
  std::vector<int> components; // document component indices
  bool enclosure = false;
  int keepout = -1; // a keep-out of the enclosure (then no components): the gizmo moves and resizes it
  bool empty() const { return components.empty() && !enclosure && keepout < 0; }
  bool contains(int component) const;
  void clear() {
    components.clear();
    enclosure = false;
    keepout = -1;
  }
};

// The exported bodies shown in the workspace after File > Export STL (read back from the files).
struct ExportPreview {
  bool active = false;
  bool showParts = false; // the components inside the printed enclosure
  std::string directory;
  std::vector<PreviewBody> bodies;
  std::vector<std::string> files, warnings;
  double seconds = 0.0;
};

// Rattle and tool-access results for one document revision, computed on a worker.
struct ExtrasState {
  DesignExtras data;
  uint64_t revision = ~uint64_t(0);  // document revision of `data`
  int componentCount = -1;           // of that revision (indices stay meaningful while equal)
  uint64_t requested = ~uint64_t(0); // revision of the running task
  BackgroundTask<DesignExtras> task;
};

// An enclosure read from a mesh dropped on the window, on a worker: for a concave mesh the CGAL
// decomposition into keep-outs takes seconds, and the UI thread never waits for it.
struct EnclosureImport {
  std::string path, name; // of the running task
  BackgroundTask<Result<Enclosure>> task;
};

// The insertion-direction map of one component (panel + sphere around the part).
struct InsertionMapView {
  bool open = false;
  int component = -1;               // of `result`
  uint64_t revision = ~uint64_t(0); // document revision of `result`
  int requestedComponent = -1;
  uint64_t requested = ~uint64_t(0);
  InsertionMapResult result;
  render::MeshData sphere;     // unit sphere around the origin, a colour per cell
  uint64_t sphereRevision = 0; // bumped when `sphere` changes (the view re-uploads)
  BackgroundTask<InsertionMapResult> task;
  bool computing() const { return task.active(); }
};

// The last Plan that found nothing: the planner's explanation naming the blocked parts.
struct PlanNotice {
  bool show = false;
  PlanOutcome outcome;
};

struct RecoveryPrompt {
  bool open = false;
  std::string projectPath, autosavePath, reason;
};

// How often the workspace takes the optimizer's best-so-far (each take rebuilds the scene).
inline constexpr double kPreviewHz = 10.0;

struct AppState {
  std::optional<Document> document; // none: the empty workspace with its drop hint
  UndoHistory<Document> history;
  Tool tool = Tool::Select;
  AutoState automatic = AutoState::Idle;
  bool animating = false;
  ViewSettings view;

  Scene scene;
  Selection selection;
  int hoveredItem = -1;                  // scene item under the pointer
  std::vector<int> infeasibleComponents; // from the last check: drawn red
  Analysis analysis;                     // the realized design and its check (after every edit)
  bool checkPending = false;             // a drag moved parts: check again when it ends
  AutoRunner runner;                     // automatic mode: the optimizer job
  bool previewPending = false;           // a snapshot arrived that the workspace does not show yet
  double lastPreview = 0.0;              // when the workspace last took one (steady clock, s)
  AssemblyTimeline timeline;             // of analysis.design
  AnimationState anim;
  Gizmo gizmo;           // on the selected component (Select/Move: arrows, Rotate: rings)
  uint64_t revision = 0; // bumped by every documentChanged: keys the background results

  ExtrasState extras;         // rattle / tool access, after each check
  EnclosureImport meshImport; // a dropped mesh becoming the enclosure
  InsertionMapView insertion; // the map of the selected part, when open
  ExportRunner exporter;      // File > Export STL on its worker
  ExportPreview preview;      // its result in the workspace
  bool exportAnyway = false;  // the export prompt's "even though the check fails"
  PlanNotice planNotice;

  AutosaveClock autosaveClock;
  BackgroundTask<Status> autosaveTask; // the sidecar write, on a worker
  std::string autosavePath;            // the sidecar written last (empty: none yet)
  RecoveryPrompt recovery;             // "recover the autosave?" at start

  PartEditorState partEditor; // the part editor (ui/state/part_editor.h); open: the workspace shows it

  render::Camera camera;
  PartLibrary library;
  std::vector<ClipboardPart> clipboard; // Edit > Copy
  Measurement measure;                  // the Measure tool's picks
  PathPrompt prompt;
  RecentFiles recent;                    // File > Open's recent files (the GUI loads them at start)
  Action confirmDiscard = Action::Count; // New/Open/Quit waiting for "save unsaved changes?"
  Action afterSave = Action::Count;      // ... answered Save on a never-saved design: done after Save As

  std::string paletteFilter; // the parts palette's filter text
  std::string status = "Ready";
  bool statusIsError = false;
  bool showAbout = false;
  bool showControls = false;
  bool quitRequested = false;

  // Redraw bookkeeping (polyscope's requestRedraw): UI frames still owed, and whether the 3-D
  // view must be re-rendered rather than reused.
  int framesOwed = 3;
  bool sceneDirty = true;
  void requestRedraw(bool scene = false) {
    framesOwed = framesOwed < 3 ? 3 : framesOwed; // ImGui settles layout and hover within 2-3 frames
    sceneDirty = sceneDirty || scene;
  }
  void setStatus(std::string text, bool isError = false) {
    status = std::move(text);
    statusIsError = isError;
    requestRedraw();
  }
};

} // namespace mw::ui
