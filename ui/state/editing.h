// Edits of the document from the widgets, fields and lists, and what follows every edit: the
// check runs again, the scene is rebuilt, conflicting parts turn red. Each edit is recorded for
// undo under a label ("Move battery"). Pure logic (no GL), unit tested in tests/ui.
#pragma once

#include "ui/state/app_state.h"

#include <functional>
#include <string>

namespace mw::ui {

// Re-analyzes the document (realize + check unless `check` is false, when the last verdict is
// kept: live dragging), rebuilds the scene and the animation timeline, re-applies highlights.
void documentChanged(AppState& s, bool check = true);
// Rebuilds the scene from the current analysis without checking again (the export preview, a
// toggle that changes what is drawn).
void rebuildView(AppState& s);
// The design the workspace shows: the optimizer's best-so-far while automatic mode runs.
void showPreview(AppState& s, const DesignState& preview);
// Highlights from the selection, hover, the check and the optimizer's stall; the colliding
// sweeps of the selected and hovered parts (View > Colliding Sweeps).
void refreshHighlights(AppState& s);
// The components whose colliding sweeps the workspace shows: the selected and the hovered one,
// unless the toggle is off, a check is pending, the optimizer runs, or the animation, the
// exploded view or the export preview is up.
std::vector<int> sweepsShown(const AppState& s);

// Records undo, applies `edit`, marks the document dirty and calls documentChanged.
void commitEdit(AppState& s, const std::string& label, const std::function<void(Document&)>& edit);

std::string componentLabel(const Document& doc, int component); // name, else id

// ---- Component edits ---------------------------------------------------------------------------
// Locked coordinates are kept at their lock value. `record` false: part of a drag already recorded.
void setPosition(AppState& s, int component, const Vec3& position, bool record = true);
// Turns a quarter turn (times `turns`) about world `axis` through the part's centre, to the next
// orientation in its allowed set; false (and a status line) when none is allowed.
bool rotateAbout(AppState& s, int component, int axis, int turns = 1);
// Sets an allowed rotation index directly (keeps the centre).
bool setRotation(AppState& s, int component, int rotationIndex);
// dof 0..2: x, y, z at the current value; 3: the rotation.
void setLock(AppState& s, int component, int dof, bool locked);
void setApproach(AppState& s, int component, double alpha, double beta);
// Straight in through lid face `face` (against its outward normal).
void setApproachFromLid(AppState& s, int component, int face);
// Moves the part at `from` in the assembly order to position `to`.
void moveInOrder(AppState& s, int from, int to);
void removeComponent(AppState& s, int component);
// All of them in one undoable step ("Remove 3 parts").
void removeComponents(AppState& s, std::vector<int> components);

// ---- Edit menu: copy, paste, duplicate, select all ----------------------------------------------
void copySelection(AppState& s); // into s.clipboard
// The clipboard's parts as new ones next to where they were (beside the group, where it fits),
// one undoable step; the copies become the selection.
void pasteClipboard(AppState& s);
void duplicateSelection(AppState& s); // copy and paste, leaving the clipboard alone
void selectAll(AppState& s);

// ---- Selection ---------------------------------------------------------------------------------
void selectComponent(AppState& s, int component, bool additive = false); // -1 clears
int selectedComponent(const AppState& s);                                // the single selection, or -1
// Rebuilds the gizmo for the single selected component (none in automatic mode while running).
void updateGizmo(AppState& s);

// ---- Drags of a gizmo arrow ---------------------------------------------------------------------
struct HandleDrag {
  bool active = false;
  int component = -1;
  int axis = 0;
  float startT = 0.0f; // axis parameter of the press
  Vec3 startPosition = Vec3::Zero();
  std::string snappedTo; // what the last update snapped to ("" none)
};
// Records undo once at the press.
void beginHandleDrag(AppState& s, HandleDrag& d, int component, int axis, float t);
// Moves in `stepMm` steps; with `snap`, a face within 3 mm of a wall or of another part's face
// goes flush with it (ui/state/snapping.h).
void updateHandleDrag(AppState& s, HandleDrag& d, float t, float stepMm = 0.5f, bool snap = false);
void endHandleDrag(AppState& s, HandleDrag& d);

// ---- Automatic mode and animation ---------------------------------------------------------------
Status startAutomatic(AppState& s);
void pauseAutomatic(AppState& s);  // adopts the best-so-far into the document so it can be edited
void resumeAutomatic(AppState& s); // hands the edited state back
void stopAutomatic(AppState& s, bool adopt);
// Once a frame: takes the snapshot and events; adopts the result when the job ends.
void pollAutomatic(AppState& s);

void startAnimation(AppState& s);
void stopAnimation(AppState& s);
void setAnimationTime(AppState& s, double seconds);
// Once a frame while active.
void tickAnimation(AppState& s, double dt);

} // namespace mw::ui
