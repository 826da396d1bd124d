#include "ui/state/actions.h"

#include "core/base/assert.h"

#include <array>
#include <cstddef>

namespace mw::ui {
namespace {

constexpr Shortcut ctrl(int k) { return Shortcut{k, true, false}; }
constexpr Shortcut ctrlShift(int k) { return Shortcut{k, true, true}; }
constexpr Shortcut key(int k) { return Shortcut{k, false, false}; }

// Indexed by Action; the order must match the enum (checked in actionInfo).
const std::array<ActionInfo, size_t(Action::Count)> kInfo = {{
    {"New", "Start an empty design", ctrl('N'), "Ctrl+N"},
    {"Open...", "Open a device or design file", ctrl('O'), "Ctrl+O"},
    {"Save", "Save the design", ctrl('S'), "Ctrl+S"},
    {"Save As...", "Save the design under a new name", ctrlShift('S'), "Ctrl+Shift+S"},
    {"Export STL...", "Write the enclosure, mounts and lids for 3-D printing", ctrl('E'), "Ctrl+E"},
    {"Quit", "Close Mountwise", ctrl('Q'), "Ctrl+Q"},
    {"Undo", "Undo the last edit", ctrl('Z'), "Ctrl+Z"},
    {"Redo", "Redo the last undone edit", ctrlShift('Z'), "Ctrl+Shift+Z"},
    {"Delete", "Remove the selected parts (or keep-out)", key(261), "Del"},
    {"Select", "Pick parts in the workspace", key('Q'), "Q"},
    {"Move", "Translate the selected part with the widget", key('W'), "W"},
    {"Rotate", "Turn the selected part by quarter turns", key('E'), "E"},
    {"Automatic", "Let the optimizer find a layout and an assembly plan", key('A'), "A"},
    {"Pause", "Pause or resume the optimizer to edit its current best design", key('P'), "P"},
    {"Stop", "Stop the optimizer and keep its best design so far", Shortcut{}, ""},
    {"Plan Assembly",
     "Find an assembly order and straight paths for your layout (the parts stay where they are)", key('L'),
     "L"},
    {"Insertion Map",
     "From where can the selected part go in? Free (green) and blocked (red) straight directions", key('I'),
     "I"},
    {"Animate", "Play the assembly plan", key('N'), "N"},
    {"Fit View", "Frame everything in the workspace", key('F'), "F"},
    {"Top", "Look down the z axis", key('7'), "7"},
    {"Front", "Look along +y", key('1'), "1"},
    {"Isometric", "The default three-quarter view", key('0'), "0"},
    {"Grid", "Show the ground grid", key('G'), "G"},
    {"Assembly Paths", "Show the assembly paths", key('H'), "H"},
    {"Enclosure", "Show the enclosure", key('X'), "X"},
    {"Colliding Sweeps",
     "Show colliding sweeps: the swept volume that blocks a red part's way in, when it is selected or "
     "hovered",
     key('V'), "V"},
    {"Controls", "Mouse and keyboard controls", Shortcut{}, ""},
    {"About Mountwise", "Version and renderer", Shortcut{}, ""},
    {"Back", "Look along -y", ctrl('1'), "Ctrl+1"},
    {"Left", "Look along +x (from the left)", ctrl('3'), "Ctrl+3"},
    {"Right", "Look along -x (from the right)", key('3'), "3"},
    {"Bottom", "Look up the z axis", ctrl('7'), "Ctrl+7"},
    {"Orthographic", "Orthographic projection (parallel lines stay parallel), or perspective", key('5'), "5"},
    {"Measure", "Click two points on parts or walls: their distance in mm", key('M'), "M"},
    {"Snap", "A moved part snaps to walls and the faces of other parts within 3 mm (hold Alt: no snap)",
     key('S'), "S"},
    {"Duplicate", "Copies of the selected parts next to them", ctrl('D'), "Ctrl+D"},
    {"Copy", "Copy the selected parts", ctrl('C'), "Ctrl+C"},
    {"Paste", "Paste the copied parts next to where they were", ctrl('V'), "Ctrl+V"},
    {"Select All", "Select every part", ctrl('A'), "Ctrl+A"},
    {"Export BOM...", "Write the bill of materials (parts, counts, screws by size) as CSV", Shortcut{}, ""},
}};

} // namespace

const ActionInfo& actionInfo(Action a) {
  MW_ASSERT(a != Action::Count, "actionInfo(Action::Count)");
  return kInfo[size_t(a)];
}

bool isTextEditingChord(int key, bool ctrl, bool shift) {
  if (!ctrl) return false;
  switch (key) {
  case 'A':
  case 'C':
  case 'V':
  case 'X':
  case 'Y':
    return !shift;
  case 'Z':
    return true;
  default:
    return false;
  }
}

std::vector<ControlRow> controlRows() {
  std::vector<ControlRow> rows = {{"Left drag", "Orbit"},
                                  {"Right or middle drag, Shift + left drag", "Pan"},
                                  {"Wheel", "Zoom"},
                                  {"Click", "Select a part (Shift: add or remove)"},
                                  {"Drag an arrow of the selected part", "Move it (Alt: no snapping)"},
                                  {"Click a ring (Rotate tool)", "Turn a quarter turn"},
                                  {"Click a keep-out, drag an arrow or a face handle",
                                   "Move it, or move that face (the opposite face stays)"},
                                  {"Drag from the palette", "Add a part"}};
  for (size_t i = 0; i < kInfo.size(); ++i) {
    const ActionInfo& a = kInfo[i];
    if (a.shortcutText[0] == '\0') continue;
    std::string what = a.label;
    while (!what.empty() && what.back() == '.') what.pop_back(); // "Open..." -> "Open"
    rows.push_back({a.shortcutText, what + ": " + a.tooltip});
  }
  return rows;
}

Action actionForShortcut(int key, bool ctrl, bool shift) {
  for (size_t i = 0; i < kInfo.size(); ++i) {
    const Shortcut& s = kInfo[i].shortcut;
    if (s.key != 0 && s.key == key && s.ctrl == ctrl && s.shift == shift) return Action(i);
  }
  return Action::Count;
}

} // namespace mw::ui
