// What the part editor keeps between frames (AppState::partEditor): the part being edited, where
// it is saved, its own undo history and selection, the live verdict of the loader, and the scene
// and widget the workspace shows while it is open (the design's stay as they were, untouched).
// Pure logic; the functions are in ui/state/part_editor.h.
#pragma once

#include "render/math/camera.h"
#include "ui/scene/gizmo.h"
#include "ui/scene/scene.h"
#include "ui/state/part_draft.h"
#include "ui/state/undo_history.h"

#include <string>

namespace mw::ui {

enum class PartItem { None, Box, Fastener };

struct PartSelection {
  PartItem kind = PartItem::None;
  int index = -1;
  bool is(PartItem k, int i) const { return kind == k && index == i; }
  bool operator==(const PartSelection& o) const { return kind == o.kind && index == o.index; }
};

// What the arrows do to the selected box: move it, or pull its max corner (the min corner stays).
enum class BoxHandleMode { Move, Resize };

// An arrow drag in the editor, recorded for undo once at the press.
struct PartHandleDrag {
  bool active = false;
  int axis = 0;
  float startT = 0.0f;
  PartSelection item;
  Aabb startBox;                 // Box
  Vec3 startHead = Vec3::Zero(); // Fastener
  glm::vec3 startOrigin{0.0f};   // the widget's origin at the press
};

struct PartEditorState {
  bool open = false;
  PartDraft draft;
  std::string path;   // the user-library file Save writes; empty: a new file named after the id
  std::string origin; // where the part came from, for the panel ("new part", "copy of arduino_uno")
  bool dirty = false; // changed since it was opened or saved
  PartSelection selection;
  BoxHandleMode handleMode = BoxHandleMode::Move;
  UndoHistory<PartDraft> history;
  std::string problem; // validateDraft: the loader's message, empty when the part would load
  ProblemSite problemAt;
  bool confirmClose = false; // "discard the unsaved changes to this part?" is up
  bool quitAfterClose = false;

  Scene scene;      // the part alone, in its own frame
  Gizmo gizmo;      // on the selected box or screw
  int hovered = -1; // scene item under the pointer
  PartHandleDrag drag;
  render::Camera designCamera; // the design's view, given back on close
};

} // namespace mw::ui
