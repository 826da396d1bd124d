// The panels around the workspace (view side): menu and tool bar, the parts palette, the status
// bar, the workspace overlay and the dialogs. They read the AppState and emit actions.
#pragma once

#include "ui/view/panel_context.h"

namespace mw::ui {

void drawToolPanel(PanelContext& ctx);        // left: menu bar and tool bar (and the inspector)
void drawPartsPanel(PanelContext& ctx);       // right: the parts palette
void drawStatusBar(PanelContext& ctx);        // bottom
void drawWorkspaceOverlay(PanelContext& ctx); // drop hint, axes gizmo, part drops
void drawDialogs(PanelContext& ctx);          // path prompt, unsaved changes, about, controls
// Keyboard shortcuts, unless ImGui wants the keyboard.
void collectShortcuts(PanelContext& ctx);

} // namespace mw::ui
