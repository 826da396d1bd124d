// The ImGui panels around the workspace (view side). They read the AppState and emit actions;
// the frame loop applies those after all panels are drawn, before the 3-D view renders.
#pragma once

#include "ui/app_state.h"
#include "ui/imgui_layer.h"
#include "ui/layout.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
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
  std::string glInfo;           // for Help > About
  std::vector<Action> actions;  // filled by the panels
  std::optional<PartDrop> drop; // filled by drawWorkspaceOverlay
  bool rescanLibrary = false;   // the palette's Rescan button
  std::vector<std::pair<int, glm::vec2>> rowCentres;
  std::vector<std::pair<int, int>> keyPresses; // (GLFW key, modifier bits) since the last frame // palette
                                               // rows drawn this frame (tests' trace)
};

void drawToolPanel(PanelContext& ctx);        // left: menu bar and tool bar
void drawPartsPanel(PanelContext& ctx);       // right: the parts palette
void drawStatusBar(PanelContext& ctx);        // bottom
void drawWorkspaceOverlay(PanelContext& ctx); // drop hint, axes gizmo, part drops
void drawDialogs(PanelContext& ctx);          // path prompt, unsaved changes, about, controls
void drawInspector(PanelContext& ctx);        // inside the tool panel: the selected part, the order
void drawAutomaticPanel(PanelContext& ctx);   // over the workspace: stage, cost, time, stall notice
void drawAnimationPanel(PanelContext& ctx);   // over the workspace: play, scrub, speed, steps
void drawExportPanel(PanelContext& ctx); // over the workspace: export progress, then the preview's legend
void drawInsertionMapPanel(PanelContext& ctx); // over the workspace: the selected part's direction map
void drawCheckWarnings(PanelContext& ctx); // inside the inspector: loose parts, tool access, the plan notice
// Keyboard shortcuts, unless ImGui wants the keyboard.
void collectShortcuts(PanelContext& ctx);

// The name ImGui drag-and-drop uses for palette parts (payload: int index).
inline constexpr const char* kPartPayload = "MW_PART";

} // namespace mw::ui
