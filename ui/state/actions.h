// Everything the menus, the tool bar and the keyboard can ask for, as one enum: the panels only
// emit actions, the controller applies them, so each is testable without a window.
#pragma once

#include <string>
#include <vector>

namespace mw::ui {

enum class Action {
  FileNew,
  FileOpen,
  FileSave,
  FileSaveAs,
  ExportStl,
  Quit,
  Undo,
  Redo,
  Delete,     // remove the selected component
  ToolSelect, // manual mode: pick parts
  ToolMove,   // manual mode: translation widget
  ToolRotate, // manual mode: rotation widget
  Automatic,  // start the optimizer (automatic design mode)
  PauseResume,
  Stop,         // stop the optimizer and keep its best design
  Plan,         // assembly order and paths for the current layout
  InsertionMap, // the selected part's free and blocked straight insertion directions
  Animate,      // play the assembly plan
  ViewFit,
  ViewTop,
  ViewFront,
  ViewIso,
  ViewToggleGrid,
  ViewTogglePaths,
  ViewToggleEnclosure,
  ViewToggleSweeps, // the swept volume of a blocked insertion on the selected or hovered red part
  HelpControls,
  HelpAbout,
  // Issue 16: the views a CAD user expects, the measuring tool, the Edit menu, the BOM.
  ViewBack,
  ViewLeft,
  ViewRight,
  ViewBottom,
  ViewToggleOrtho, // perspective or orthographic projection
  ToolMeasure,     // click two points: their distance in mm, shown in the view
  ViewToggleSnap,  // a moved part snaps to walls and the faces of other parts (Alt: not this time)
  EditDuplicate,   // copies of the selected parts, next to them
  EditCopy,
  EditPaste,
  EditSelectAll,
  ExportBom, // the bill of materials as CSV
  Count
};

// A key chord. `key` is an upper-case letter or digit as GLFW numbers keys (GLFW_KEY_A == 'A'),
// so this header stays free of GLFW; 0 means no shortcut.
struct Shortcut {
  int key = 0;
  bool ctrl = false;
  bool shift = false;
};

struct ActionInfo {
  const char* label;   // menu text
  const char* tooltip; // one line: what it does
  Shortcut shortcut;
  const char* shortcutText; // "Ctrl+S", "" when none
};

const ActionInfo& actionInfo(Action a);

// The action bound to a chord, or Action::Count.
Action actionForShortcut(int key, bool ctrl, bool shift);

// A chord a focused text field uses itself (select all, copy, paste, cut, undo, redo): while one
// has the keyboard it never reaches the app's actions.
bool isTextEditingChord(int key, bool ctrl, bool shift);

// Help > Controls: every mouse gesture and every action with a shortcut, as (keys, what it does).
struct ControlRow {
  std::string keys, what;
};
std::vector<ControlRow> controlRows();

} // namespace mw::ui
