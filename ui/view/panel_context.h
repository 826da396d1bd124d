// What every ImGui panel (view side) gets each frame: the AppState it reads, and the outputs it
// fills (actions, a palette drop). The frame loop applies the actions after all panels are
// drawn, before the 3-D view renders.
#pragma once

#include "ui/scene/layout.h"
#include "ui/state/app_state.h"
#include "ui/view/imgui_layer.h"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mw::ui {

// A palette part released over the workspace.
struct PartDrop {
  int part = -1;    // index into AppState::library.parts
  glm::vec2 pos{0}; // window pixels
};

struct PanelContext {
  AppState& state;
  const DocumentServices& services;
  const Layout& layout;
  const Fonts& fonts;
  float uiScale = 1.0f;
  std::string glInfo;                                      // for Help > About
  std::vector<Action> actions;                             // filled by the panels
  std::optional<PartDrop> drop;                            // filled by drawWorkspaceOverlay
  bool rescanLibrary = false;                              // the palette's Rescan button
  std::vector<std::pair<int, glm::vec2>> rowCentres;       // palette rows drawn this frame (tests' trace)
  std::vector<std::pair<Action, glm::vec2>> buttonCentres; // action buttons drawn this frame (the same)
  std::vector<std::pair<int, int>> keyPresses;             // (GLFW key, modifier bits) in this frame's input
  std::vector<std::pair<std::string, glm::vec2>> widgetCentres; // named buttons drawn (tests' trace)
  std::optional<glm::vec2> filterCentre;                        // the palette's filter field (tests' trace)
};

// Records where the last ImGui item (a button for `a`) was drawn, for MW_GUI_TRACE.
void traceButton(PanelContext& ctx, Action a);

// The name ImGui drag-and-drop uses for palette parts (payload: int index).
inline constexpr const char* kPartPayload = "MW_PART";

} // namespace mw::ui
