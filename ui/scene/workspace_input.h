// Mouse gestures on the workspace: left-drag orbits, right- or middle-drag (or shift + left) pans,
// the wheel zooms, a left click without a drag picks (with the Measure tool: a measuring point). Input
// reaches here only when ImGui does not want the mouse (io.WantCaptureMouse, per the ImGui FAQ), which the
// caller reports in `captured`. Pure logic: the frame loop fills PointerState from ImGui's IO.
#pragma once

#include "ui/scene/layout.h"
#include "ui/state/app_state.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"

#include <glm/vec2.hpp>

namespace mw::ui {

struct PointerState {
  glm::vec2 pos{0.0f};                      // window pixels, y down
  glm::vec2 delta{0.0f};                    // since the last frame
  bool down[3] = {false, false, false};     // left, right, middle
  bool pressed[3] = {false, false, false};  // went down this frame
  bool released[3] = {false, false, false}; // went up this frame
  float wheel = 0.0f;                       // notches, > 0 away from the user
  bool shift = false;
  bool alt = false;      // held: a dragged part does not snap this time
  bool captured = false; // ImGui wants the mouse (over a window, or a drag that began on one)
};

enum class Gesture { None, Orbit, Pan, Handle, KeepoutHandle };

struct WorkspaceInputOptions {
  float clickSlop = 4.0f; // pixels a press may travel and still count as a click
};

// Between-frame gesture state.
struct WorkspaceInput {
  Gesture gesture = Gesture::None;
  int button = 0;     // the button that started it
  bool shift = false; // shift at the press: pan instead of orbit, or an additive click
  glm::vec2 pressPos{0.0f};
  float travel = 0.0f;        // pixels moved since the press
  HandleDrag drag;            // Gesture::Handle: the gizmo arrow being dragged
  glm::vec3 dragOrigin{0.0f}; // gizmo origin at the press (a keep-out's: the handle's point)
  KeepoutDrag keepoutDrag;    // Gesture::KeepoutHandle: a keep-out's arrow or face handle
};

// Updates camera, hover and selection in `state`; returns true when the view must be redrawn.
bool handlePointer(AppState& state, WorkspaceInput& input, const PointerState& pointer, const Rect& workspace,
                   const WorkspaceInputOptions& options = {});

} // namespace mw::ui
