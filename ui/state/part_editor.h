// The part editor (issue 18): New Part, or Edit on a palette part, opens the part alone in the
// workspace; boxes and screws are added, moved and resized with the arrows and with numeric
// fields; each edit is undoable and checked at once by the loader (the messages a file with this
// content would get); Save writes the component file into the user library atomically. Also the
// palette's "My parts" and a KiCad board dropped on the window. Pure logic (no GL), unit tested.
#pragma once

#include "ui/state/app_state.h"

#include <glm/vec2.hpp>

#include <functional>
#include <string>

namespace mw::ui {

// ---- The palette's user parts -------------------------------------------------------------------
// The shipped library, the built-in enclosures and the user's parts (AppState::library.userDir),
// read again; the status line names the problems.
void reloadLibrary(AppState& s);

// ---- Opening and closing ------------------------------------------------------------------------
// Refused (status line) while the optimizer is at work or an export runs.
Status canOpenPartEditor(const AppState& s);
// A new part (newPartDraft) under an id no user part has ("my_part", "my_part_2", ...).
Status openNewPart(AppState& s);
// Edit on a palette component. A user part is edited in place; a shipped one is first copied into
// the user library (a file and an id of its own) and the copy is edited: the shipped file is never
// written.
Status openPartEditor(AppState& s, const PartInfo& part);
// Gives the workspace back to the design. With unsaved changes and !discard it only raises the
// "discard?" question (confirmClose) and returns false.
bool closePartEditor(AppState& s, bool discard = false);
// The answer to that question.
void answerPartDiscard(AppState& s, bool discard);

// ---- Edits (validated and the scene rebuilt at once) -------------------------------------------
// `record` false: part of an edit already recorded for undo (the keystrokes of one field, a drag).
void editPart(AppState& s, const std::string& label, const std::function<void(PartDraft&)>& edit,
              bool record = true);
void addPartBox(AppState& s, BoxRole role = BoxRole::Body); // next to the others, selected
void setPartBox(AppState& s, int box, const Aabb& bounds, bool record = true);
void setPartBoxRole(AppState& s, int box, BoxRole role); // a body box loses its access
void setPartBoxName(AppState& s, int box, const std::string& name, bool record = true);
void setPartBoxAccess(AppState& s, int box, const std::optional<AccessDraft>& access, bool record = true);
void addPartFastener(AppState& s, int preset); // on the selected box (else box 0), selected
void setPartFastener(AppState& s, int fastener, const Fastener& f, bool record = true);
void removePartSelection(AppState& s); // the selected box or screw
void duplicatePartSelection(AppState& s);
void setPartMount(AppState& s, bool mount);
void setPartRotations(AppState& s, RotationSet rotations);
void setPartSlide(AppState& s, const std::optional<Slide>& slide, bool record = true);
void setPartMass(AppState& s, const std::optional<double>& grams, bool record = true);
void setPartName(AppState& s, const std::string& name, bool record = true);
void setPartCategory(AppState& s, const std::string& category, bool record = true);
void setPartId(AppState& s, const std::string& id, bool record = true);

bool undoPartEdit(AppState& s);
bool redoPartEdit(AppState& s);

// ---- Selection and the arrows -------------------------------------------------------------------
void selectPartItem(AppState& s, PartSelection item);
void setBoxHandleMode(AppState& s, BoxHandleMode mode);
// Rebuilds the scene and the widget from the draft (after an edit, a selection, a camera move).
void refreshPartScene(AppState& s);
void updatePartGizmo(AppState& s);
// Frames the part in the workspace.
void framePart(AppState& s);

// Drag of arrow `axis` at axis parameter t (gizmo.h axisParameter); records undo at the press.
// Move: the box (or the screw's head) follows; Resize: the box's max face on that axis, never
// closer than `kMinBoxSize` to the min face.
inline constexpr double kMinBoxSize = 0.2; // mm
void beginPartDrag(AppState& s, int axis, float t);
void updatePartDrag(AppState& s, float t, float snapMm = 0.5f);
void endPartDrag(AppState& s);

// ---- Saving and importing -----------------------------------------------------------------------
// Writes the part into the user library (saveUserPart / writeFileAtomic): refused with the loader's
// message while the part has a problem, or when another user part already has its id. The
// palette is read again so the part shows in "My parts".
Status savePart(AppState& s);
// A .kicad_pcb: imported (core/io/kicad_board.h) into the user library under an id of its own,
// the palette read again, the import summary on the status line (the error, if any, as one
// message). Returns the saved file.
Result<std::string> importBoardToLibrary(AppState& s, const std::string& boardPath);
bool isKicadBoardPath(const std::string& path);

// ---- How the shell's actions behave while the editor is open -----------------------------------
// nullptr: the action behaves as usual; else why it is disabled (or "" when the editor takes it).
const char* partEditorDisabledReason(const AppState& s, Action a);
// Undo, Redo, Delete, Save, the views and Quit act on the part; true when the editor took `a`.
bool applyPartEditorAction(AppState& s, Action a);

// For the end-to-end test's trace: one line per fact ("part open 1", "part boxes 2", ...); widget
// positions in window pixels (`offset`: the workspace's top-left corner).
std::string partEditorTrace(const AppState& s, const glm::vec2& offset);

// While alive, the workspace (AppState::scene, gizmo) shows the part editor's scene and widget
// when it is open: the view renders through this, the design's scene is put back afterwards.
class PartSceneSwap {
public:
  explicit PartSceneSwap(AppState& s);
  ~PartSceneSwap();
  PartSceneSwap(const PartSceneSwap&) = delete;
  PartSceneSwap& operator=(const PartSceneSwap&) = delete;

private:
  AppState& s_;
  bool swapped_ = false;
};

} // namespace mw::ui
